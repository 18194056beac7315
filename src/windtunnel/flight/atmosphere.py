"""US Standard Atmosphere 1976 (NOAA/NASA/USAF, NASA-TM-X-74335) from sea level to 86 km.

Closed-form layers in geopotential altitude H = r0·z/(r0 + z): linear temperature T = Tb + L(H − Hb) with
hydrostatic pressure P = Pb (Tb/T)^(g0 M0/(R* L)) (L ≠ 0) or P = Pb exp(−g0 M0 (H − Hb)/(R* Tb)) (L = 0);
ρ = P/(R T), a = sqrt(γ R T), Sutherland viscosity μ = β T^1.5/(T + S).

The ``ambiance`` package (ICAO 1993, identical to USSA76 below 32 km) was weighed and not used: it costs about
0.3 ms a call, and a flight asks the atmosphere a few thousand times. The tests compare these values with
the published USSA76 table instead.

A launch site is an altitude above sea level and a temperature offset ΔT from the standard day: the site's
pressure is the standard one at its altitude, the temperature is shifted by ΔT at every height, and the pressure
above the site follows from hydrostatic balance (dp/dz = −ρ g) in that shifted column, the layer formulas with
Tb + ΔT, as OpenRocket's ExtendedISAModel builds its air up from the launch site. (Keeping the standard pressure
at every height, aviation's "ISA + ΔT" in pressure altitude, is not that column at geometric heights: on a
+32 K day it left the air 5 % thin at 5 km and 12 % at 9.4 km, and a 10 km flight 5 % high.)
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

G0 = 9.80665            # m/s², standard gravity (USSA76)
R_STAR = 8314.32        # J/(kmol·K), USSA76 gas constant
M0 = 28.9644            # kg/kmol, sea-level mean molar mass
R_AIR = R_STAR / M0     # 287.053 J/(kg·K)
GAMMA = 1.4
R0 = 6356766.0          # m, the effective Earth radius USSA76 uses for geopotential altitude
SUTHERLAND_BETA = 1.458e-6   # kg/(m·s·K^0.5)
SUTHERLAND_S = 110.4         # K
TOP = 86000.0           # m geometric: where USSA76's first part (uniformly mixed air) ends

# (base geopotential altitude m, base temperature K, lapse rate K/m) — USSA76 Table 4
_LAYERS = ((0.0, 288.15, -0.0065), (11000.0, 216.65, 0.0), (20000.0, 216.65, 0.001),
           (32000.0, 228.65, 0.0028), (47000.0, 270.65, 0.0), (51000.0, 270.65, -0.0028),
           (71000.0, 214.65, -0.002), (84852.0, 186.946, 0.0))
_GMR = G0 / R_AIR


SEA_LEVEL_PRESSURE = 101325.0   # Pa, USSA76


def _base_pressures(offset: float = 0.0) -> tuple[float, ...]:
    """The layers' base pressures from sea level up, hydrostatic, in the column ``offset`` K off the standard day."""
    pressures = [SEA_LEVEL_PRESSURE]
    for (hb, tb, lapse), (h_next, _, _) in zip(_LAYERS, _LAYERS[1:]):
        pressures.append(_layer_pressure(pressures[-1], tb + offset, lapse, h_next - hb))
    return tuple(pressures)


def _layer_pressure(pb: float, tb: float, lapse: float, dh: float) -> float:
    if lapse == 0.0:
        return pb * math.exp(-_GMR * dh / tb)
    return pb * (tb / (tb + lapse * dh)) ** (_GMR / lapse)


_PRESSURES = _base_pressures()
_TROPOPAUSE = _LAYERS[1][0]
_T0, _LAPSE0 = _LAYERS[0][1], _LAYERS[0][2]
_EXPONENT0 = _GMR / _LAPSE0


def column_pressures(site_altitude: float, offset: float) -> tuple[float, ...]:
    """The layers' base pressures of the standard day shifted by ``offset`` K, hydrostatic, scaled so that the
    pressure at ``site_altitude`` is the standard day's there (hydrostatic balance is kept by any scale)."""
    if offset == 0.0:
        return _PRESSURES
    shifted = _base_pressures(offset)
    scale = standard(site_altitude)[1] / column(site_altitude, offset, shifted)[1]
    return tuple(p * scale for p in shifted)


def column(z: float, offset: float, pressures: tuple[float, ...]) -> tuple[float, float]:
    """(temperature K, pressure Pa) at geometric altitude ``z`` in the column ``offset`` K off the standard day
    with layer base ``pressures`` (``column_pressures``)."""
    h = R0 * z / (R0 + z)
    i = len(_LAYERS) - 1
    while i > 0 and h < _LAYERS[i][0]:
        i -= 1
    hb, tb, lapse = _LAYERS[i]
    return tb + offset + lapse * (h - hb), _layer_pressure(pressures[i], tb + offset, lapse, h - hb)


def standard(z: float) -> tuple[float, float]:
    """(temperature K, pressure Pa) of the standard day at geometric altitude ``z`` m above sea level.

    Above 86 km the last layer is continued isothermally (no model rocket gets there; it stays finite).
    """
    h = R0 * z / (R0 + z)    # geopotential altitude (USSA76 eq. 18)
    if h < _TROPOPAUSE:      # the first layer, where every model rocket flies: _layer_pressure inlined
        return _T0 + _LAPSE0 * h, _PRESSURES[0] * (_T0 / (_T0 + _LAPSE0 * h)) ** _EXPONENT0
    return column(z, 0.0, _PRESSURES)


def standard_array(z, offset: float = 0.0, pressures: tuple[float, ...] = _PRESSURES) -> tuple:
    """``standard`` for an array of altitudes (post-processing a flight's samples); with ``offset`` and its
    ``pressures`` (``column_pressures``), the shifted column's."""
    import numpy as np
    z = np.asarray(z, dtype=float)
    h = R0 * z / (R0 + z)
    bases = np.array([layer[0] for layer in _LAYERS])
    i = np.clip(np.searchsorted(bases, h, side="right") - 1, 0, len(_LAYERS) - 1)
    hb, tb = bases[i], np.array([layer[1] for layer in _LAYERS])[i] + offset
    lapse, pb = np.array([layer[2] for layer in _LAYERS])[i], np.array(pressures)[i]
    t = tb + lapse * (h - hb)
    flat = lapse == 0.0
    safe = np.where(flat, 1.0, lapse)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        p = np.where(flat, pb * np.exp(-_GMR * (h - hb) / tb), pb * (tb / t) ** (_GMR / safe))
    return t, p


def viscosity(temperature: float) -> float:
    """Dynamic viscosity, Pa·s (Sutherland's law, USSA76 eq. 51)."""
    return SUTHERLAND_BETA * temperature**1.5 / (temperature + SUTHERLAND_S)


@dataclass(frozen=True)
class State:
    altitude: float          # m above sea level
    temperature: float       # K
    pressure: float          # Pa
    density: float           # kg/m³
    speed_of_sound: float    # m/s
    viscosity: float         # Pa·s

    @property
    def kinematic_viscosity(self) -> float:
        return self.viscosity / self.density


@dataclass(frozen=True)
class Atmosphere:
    """The air at a launch site: heights passed to its methods are above the site (launch-pad level)."""
    site_altitude: float = 0.0       # m above sea level
    temperature_offset: float = 0.0  # K added to the standard temperature at every height
    _pressures: tuple = field(default=_PRESSURES, init=False, repr=False, compare=False)   # column_pressures

    def __post_init__(self):
        object.__setattr__(self, "_pressures", column_pressures(self.site_altitude, self.temperature_offset))

    @classmethod
    def at_site(cls, altitude: float = 0.0, temperature: float | None = None) -> "Atmosphere":
        """A site at ``altitude`` m with a measured ground ``temperature`` (K; None: the standard day)."""
        if temperature is None:
            return cls(altitude, 0.0)
        return cls(altitude, temperature - standard(altitude)[0])

    def state(self, height: float) -> State:
        z = self.site_altitude + height
        t, pressure = self._air(z)
        rho = pressure / (R_AIR * t)
        return State(z, t, pressure, rho, math.sqrt(GAMMA * R_AIR * t), viscosity(t))

    def fast(self, height: float) -> tuple[float, float, float]:
        """(density, speed of sound, kinematic viscosity) at ``height`` above the site: the flight's inner loop."""
        t, pressure = self._air(self.site_altitude + height)
        rho = pressure / (R_AIR * t)
        return rho, math.sqrt(GAMMA * R_AIR * t), SUTHERLAND_BETA * t**1.5 / (t + SUTHERLAND_S) / rho

    def _air(self, z: float) -> tuple[float, float]:
        if self.temperature_offset == 0.0:
            return standard(z)
        return column(z, self.temperature_offset, self._pressures)

    def fast_array(self, height):
        """``fast`` for an array of heights above the site."""
        import numpy as np
        t, pressure = standard_array(self.site_altitude + np.asarray(height, dtype=float), self.temperature_offset,
                                     self._pressures)
        rho = pressure / (R_AIR * t)
        return rho, np.sqrt(GAMMA * R_AIR * t), SUTHERLAND_BETA * t**1.5 / (t + SUTHERLAND_S) / rho
