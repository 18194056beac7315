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

# Each language's FlightDataType.TYPE_TIME, _MASS, _MOTOR_MASS, _CP_LOCATION, _CG_LOCATION, _STABILITY,
# _MACH_NUMBER, _AOA, _THRUST_FORCE, in READ's order, as OpenRocket's core/src/main/resources/l10n/messages_<lang>
# .properties give them (\uXXXX escapes decoded; a value's trailing space is OpenRocket's and is stripped when read).
# None: the file has no such key, so OpenRocket writes the English name (messages.properties), read as it is.
# messages_uk_UA.properties (36afea51) gives the English names and messages_tr.properties (2b134f59) no
# FlightDataType keys at all: nothing to add for them.
TRANSLATIONS = {
    # messages_pt.properties, commit 92859640faf769528b87b4268a3038a9e16cd5e6
    "pt": ("Tempo", "Massa.", "Massa do propelente", "Localização do CP", "Localização do CG",
           "Calibres da margem de estabilidade", "Número de Mach", "Ângulo de ataque", "Impulso"),
    # messages_de.properties, commit 92859640faf769528b87b4268a3038a9e16cd5e6
    "de": ("Zeit", "Masse", None, "Position vom CP", "Position vom CG", "Stabilität in Kalibern", "Machzahl",
           "Angriffswinkel", "Schub"),
    # messages_es.properties, commit 92859640faf769528b87b4268a3038a9e16cd5e6
    "es": ("Tiempo", "Masa", "Masa del propulsor", "Situación del CP", "Situación del CG",
           "Margen de estabilidad en Calibres", "Número Mach", "Ángulo de ataque", "Empuje"),
    # messages_fr.properties, commit 92859640faf769528b87b4268a3038a9e16cd5e6 (its Mach number is in English)
    "fr": ("Temps", "Masse", "Masse du propergol", "Emplacement du CP", "Emplacement du CG",
           "Calibres marge de stabilité", "Mach number", "Angle d'attaque", "Poussée"),
    # messages_it.properties, commit 92859640faf769528b87b4268a3038a9e16cd5e6
    "it": ("Tempo", "Massa", None, "posizione CP", "posizione CG", "Calibri del margine di stabilita'",
           "Numero di Mach", "Angolo d'attacco", "Spinta"),
    # messages_cs.properties, commit 92859640faf769528b87b4268a3038a9e16cd5e6 (its carons as the file has them:
    # "Cas", not "Čas")
    "cs": ("Cas", "Hmotnost", None, "Umístení pusobište tlaku", "Umístení težište", "Kvalita bezpecnosti stability",
           "Machovo císlo", "Úhel nábehu", "Tah"),
    # messages_nl.properties, commit 92859640faf769528b87b4268a3038a9e16cd5e6
    "nl": ("Tijd", "Massa", "Motormassa", "DP locatie", "ZP locatie", "Stabiliteitsmarge kalibers", "Mach-getal",
           "Invalshoek", "Stuwkracht"),
    # messages_pl.properties, commit 36afea51f2a957918e4fc3ed174c6bd611c512e2
    "pl": ("Czas", "Masa", None, "Położenie ŚP", "Położenie ŚC", "Zapas stabilności w kalibrach", "Liczba Macha",
           "Kąt natarcia", "Siła siągu"),
    # messages_ru.properties, commit c272a140eeec76772ed1391b92dd1103233a21e7
    "ru": ("Время", "Масса", "Масса топлива", "Положение ЦД", "Положение ЦТ", "Запас устойчивости в калибрах",
           "Число Маха", "Угол атаки", "Тяга"),
    # messages_uk.properties, commit 6df473eb575eb54ed2129b17f82bcf5b5b47fe26
    "uk": ("Час", "Маса", "Маса двигуна", "Позиція ЦП", "Позиція ЦГ", "Запас стабільності", "Число Маха",
           "Кут атаки", "Сила тяги"),
    # messages_ja.properties, commit c272a140eeec76772ed1391b92dd1103233a21e7 (its motor mass reads "axial moment
    # of inertia", a slip of the translation, but it is the name written; its stability is in English)
    "ja": ("時間", "質量", "軸方向慣性モーメント", "CP位置", "CG位置", None, "マッハ数", "迎え角", "推力"),
    # messages_zh.properties, commit 50b09deaf279c1f1502cb6ebab5de8c61195abc6; messages_zh_CN.properties (commit
    # 92859640faf769528b87b4268a3038a9e16cd5e6) gives the same names
    "zh": ("时间", "质量", "推进剂质量", "CP 压心位置", "CG 重心位置", "稳定裕量", "马赫数", "攻角", "推力"),
    # messages_ar.properties, commit 92859640faf769528b87b4268a3038a9e16cd5e6 (its angle of attack is in English)
    "ar": ("الوقت", "الكتلة", "كتلة المحرك", "موقع مركز الضغط", "موقع مركز الجاذبية", "عيارات هامش الإستقرار",
           "رقمم ماخ", None, "الدفع"),
}
_ENGLISH = {name: english for names in TRANSLATIONS.values() for name, english in zip(names, READ) if name}


def english(types: list[str]) -> list[str]:
    """A databranch's column names with every translated name windtunnel reads put in English."""
    return [_ENGLISH.get(name.strip(), name.strip()) for name in types]


def unread_language(types: list[str]) -> bool:
    """Whether a databranch has columns but names none of them as any language windtunnel knows does: its
    time column is missing after translation, so it was saved in another language."""
    return any(t.strip() for t in types) and "Time" not in english(types)
