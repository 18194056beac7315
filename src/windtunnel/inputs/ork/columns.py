"""The columns of OpenRocket's stored flight data, by their English names whatever language saved them.

OpenRocket writes a databranch's column names (its ``types``) in the language the program ran in: each is
FlightDataType's translated name (core/src/main/resources/l10n/messages_*.properties). A Brazilian team's
OpenRocket 24.12 file names them "Tempo", "Impulso", "Localização do CP", … ; read by the English names only,
its stored flight was "no simulation data" and its motor, no bundled curve, not flown although its thrust was
stored. The names windtunnel reads are mapped here from each translation known; a file in another language is
said to be so, not called empty.
"""
from __future__ import annotations

# The English names read from a databranch (compare.COLUMNS, motor.stored_thrust).
READ = ("Time", "Mass", "Motor mass", "CP location", "CG location", "Stability margin calibers", "Mach number",
        "Angle of attack", "Thrust")

# messages_pt.properties: FlightDataType.TYPE_TIME, _MASS, _MOTOR_MASS, _CP_LOCATION, _CG_LOCATION, _STABILITY,
# _MACH_NUMBER, _AOA, _THRUST_FORCE, in READ's order.
TRANSLATIONS = {
    "pt": ("Tempo", "Massa.", "Massa do propelente", "Localização do CP", "Localização do CG",
           "Calibres da margem de estabilidade", "Número de Mach", "Ângulo de ataque", "Impulso"),
}
_ENGLISH = {name: english for names in TRANSLATIONS.values() for name, english in zip(names, READ)}


def english(types: list[str]) -> list[str]:
    """A databranch's column names with every translated name windtunnel reads put in English."""
    return [_ENGLISH.get(name.strip(), name.strip()) for name in types]


def unread_language(types: list[str]) -> bool:
    """Whether a databranch has columns but names none of them as any language windtunnel knows does: its
    time column is missing after translation, so it was saved in another language."""
    return any(t.strip() for t in types) and "Time" not in english(types)
