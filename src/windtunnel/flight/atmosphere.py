"""US Standard Atmosphere 1976 (NOAA/NASA/USAF, NASA-TM-X-74335) from sea level to 86 km.

Closed-form layers in geopotential altitude H = r0·z/(r0 + z): linear temperature T = Tb + L(H − Hb) with
hydrostatic pressure P = Pb (Tb/T)^(g0 M0/(R* L)) (L ≠ 0) or P = Pb exp(−g0 M0 (H − Hb)/(R* Tb)) (L = 0);
ρ = P/(R T), a = sqrt(γ R T), Sutherland viscosity μ = β T^1.5/(T + S).

The ``ambiance`` package (ICAO 1993, identical to USSA76 below 32 km) was weighed and not used: it costs about
0.3 ms a call, and a flight asks the atmosphere a few thousand times. The tests compare these values with
the published USSA76 table instead.

A launch site is an altitude above sea level and a ground temperature (kept as its offset ΔT from the standard
day there), and its air is the column OpenRocket's ExtendedISAModel builds (core/.../atmosphere/ExtendedISAModel.java,
the model OpenRocket's users compare our flights with): from the site's temperature the temperature falls linearly
to the standard 216.65 K at the tropopause (11 km), lapse L = (216.65 − T_site)/(11000 − H_site), the same line
extended below the site to sea level; the standard layers above 11 km; the site's pressure the standard one at its
altitude and the pressure everywhere hydrostatic (dp/dH = −ρ g0) through that column. Shifting the standard
temperature by ΔT at every height instead (the column before) carried a 37.8 °C Spaceport ground into the
stratosphere, which varies far less than the surface does; it left a team's O5500 flight to 9.5 km 2.0 % over
OpenRocket's stored apogee.

Heights: the layers are in geopotential height H, as USSA76's (and so the standard day, ΔT = 0, is exactly the
USSA76 column above, not a number changed). OpenRocket puts the same layer bounds at geometric heights with
constant g0: at 9.5 km above a 1401 m site on a 37.8 °C day the two columns differ by 0.18 K and 0.2 % in density
(geopotential is the right one of the two: it is the height gravity's fall with altitude makes hydrostatic).
"""
from __future__ import annotations

import math
from dataclasses import InitVar, dataclass, field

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


def _base_pressures(layers=_LAYERS) -> tuple[float, ...]:
    """The base pressures of ``layers`` from sea level up, hydrostatic, from the standard sea-level pressure."""
    pressures = [SEA_LEVEL_PRESSURE]
    for (hb, tb, lapse), (h_next, _, _) in zip(layers, layers[1:]):
        pressures.append(_layer_pressure(pressures[-1], tb, lapse, h_next - hb))
    return tuple(pressures)


def _layer_pressure(pb: float, tb: float, lapse: float, dh: float) -> float:
    if lapse == 0.0:
        return pb * math.exp(-_GMR * dh / tb)
    return pb * (tb / (tb + lapse * dh)) ** (_GMR / lapse)


_PRESSURES = _base_pressures()
_TROPOPAUSE = _LAYERS[1][0]
_T0, _LAPSE0 = _LAYERS[0][1], _LAYERS[0][2]
_EXPONENT0 = _GMR / _LAPSE0


def site_column(site_altitude: float, offset: float) -> tuple[tuple, tuple[float, ...]]:
    """(layers, base pressures) of OpenRocket's extended ISA (ExtendedISAModel) for a site at ``site_altitude`` m
    whose ground is ``offset`` K off the standard day: the first layer the line from the site's temperature to
    216.65 K at the tropopause, extended down to sea level; the pressures hydrostatic, scaled so that the site's
    pressure is the standard day's there (hydrostatic balance is kept by any scale)."""
    if offset == 0.0:
        return _LAYERS, _PRESSURES
    h_site = R0 * site_altitude / (R0 + site_altitude)
    t_site = standard(site_altitude)[0] + offset
    lapse = (_LAYERS[1][1] - t_site) / (_TROPOPAUSE - h_site)
    if abs(lapse) < 1e-9:     # a ground at the tropopause's 216.65 K: the isothermal limit (< 1e-5 K off)
        lapse = 0.0
    layers = ((0.0, t_site - lapse * h_site, lapse),) + _LAYERS[1:]
    unscaled = _base_pressures(layers)
    scale = standard(site_altitude)[1] / column(site_altitude, layers, unscaled)[1]
    return layers, tuple(p * scale for p in unscaled)


def column(z: float, layers, pressures: tuple[float, ...]) -> tuple[float, float]:
    """(temperature K, pressure Pa) at geometric altitude ``z`` in the column of ``layers`` (base geopotential
    height, temperature, lapse) with base ``pressures`` (``site_column``)."""
    h = R0 * z / (R0 + z)
    i = len(layers) - 1
    while i > 0 and h < layers[i][0]:
        i -= 1
    hb, tb, lapse = layers[i]
    return tb + lapse * (h - hb), _layer_pressure(pressures[i], tb, lapse, h - hb)


def standard(z: float) -> tuple[float, float]:
    """(temperature K, pressure Pa) of the standard day at geometric altitude ``z`` m above sea level.

    Above 86 km the last layer is continued isothermally (no model rocket gets there; it stays finite).
    """
    h = R0 * z / (R0 + z)    # geopotential altitude (USSA76 eq. 18)
    if h < _TROPOPAUSE:      # the first layer, where every model rocket flies: _layer_pressure inlined
        return _T0 + _LAPSE0 * h, _PRESSURES[0] * (_T0 / (_T0 + _LAPSE0 * h)) ** _EXPONENT0
    return column(z, _LAYERS, _PRESSURES)


def standard_array(z, layers=_LAYERS, pressures: tuple[float, ...] = _PRESSURES) -> tuple:
    """``standard`` for an array of altitudes (post-processing a flight's samples); with ``layers`` and their
    ``pressures`` (``site_column``), that column's."""
    import numpy as np
    h, t, i = _temperature_array(z, layers)
    if i is None:   # all in the first layer (a model rocket's flight)
        _, tb, lapse = layers[0]
        return t, pressures[0] * (tb / t) ** (_GMR / lapse)
    hb, tb = np.array([layer[0] for layer in layers])[i], np.array([layer[1] for layer in layers])[i]
    lapse, pb = np.array([layer[2] for layer in layers])[i], np.array(pressures)[i]
    flat = lapse == 0.0
    safe = np.where(flat, 1.0, lapse)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        p = np.where(flat, pb * np.exp(-_GMR * (h - hb) / tb), pb * (tb / t) ** (_GMR / safe))
    return t, p


def _temperature_array(z, layers) -> tuple:
    """(geopotential heights, temperatures, each one's layer: None when all are in the first, not isothermal) at
    the geometric altitudes ``z`` in the column of ``layers``: ``standard_array``'s."""
    import numpy as np
    z = np.asarray(z, dtype=float)
    h = R0 * z / (R0 + z)
    hb, tb, lapse = layers[0]
    if lapse != 0.0 and h.size and h.max() < layers[1][0]:
        return h, tb + lapse * (h - hb if hb else h), None   # (x − 0.0 is x)
    bases = np.array([layer[0] for layer in layers])
    i = np.clip(np.searchsorted(bases, h, side="right") - 1, 0, len(layers) - 1)
    tb, lapse = np.array([layer[1] for layer in layers])[i], np.array([layer[2] for layer in layers])[i]
    return h, tb + lapse * (h - bases[i]), i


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
    temperature_offset: float = 0.0  # K: the ground's temperature less the standard day's at the site
    _layers: tuple = field(default=_LAYERS, init=False, repr=False, compare=False)         # site_column
    _pressures: tuple = field(default=_PRESSURES, init=False, repr=False, compare=False)   # site_column
    # the ground's temperature with its unit, "30 C", "86 F", "303 K", as --temperature takes it (in place of the
    # offset; a bare number is refused: 30 meant °C was a TypeError, and in SI it would be 30 K)
    temperature: InitVar[object] = None

    def __post_init__(self, temperature=None):
        # built from Python, checked as Wind is: a string ("1400 m") is refused naming the argument, not concatenated
        from ..api_args import real
        real(self.site_altitude, "Atmosphere.site_altitude", "a number of metres above sea level")
        real(self.temperature_offset, "Atmosphere.temperature_offset", "a number of kelvin")
        if temperature is not None:
            from ..api_args import ground_temperature
            kelvin = ground_temperature(temperature, "Atmosphere.temperature", self.temperature_offset)
            object.__setattr__(self, "temperature_offset", kelvin - standard(self.site_altitude)[0])
        layers, pressures = site_column(self.site_altitude, self.temperature_offset)
        object.__setattr__(self, "_layers", layers)
        object.__setattr__(self, "_pressures", pressures)

    @classmethod
    def at_site(cls, altitude: float = 0.0, temperature: float | None = None) -> "Atmosphere":
        """A site at ``altitude`` m with a measured ground ``temperature`` (K, or with its unit, "30 C"; None: the
        standard day); one no launch day has is refused (``api_args.site_kelvin``: a bare 30 flew as 30 K)."""
        if temperature is None:
            return cls(altitude, 0.0)
        from ..api_args import site_kelvin
        return cls(altitude, site_kelvin(temperature, "Atmosphere.at_site.temperature") - standard(altitude)[0])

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
        return column(z, self._layers, self._pressures)

    def density_and_sound(self, heights) -> tuple:
        """(density, speed of sound) arrays at an array of heights (any shape): ``fast``'s numbers to the bit (its
        arithmetic elementwise, the power libm's per element: numpy's can differ by an ulp); out of the first layer
        of the standard day, each height ``fast``'s own."""
        import numpy as np
        heights = np.array(heights, dtype=float)
        z = self.site_altitude + heights if self.site_altitude != 0.0 else heights
        h = R0 * z / (R0 + z)
        if self.temperature_offset != 0.0 or not h.size or not h.max() < _TROPOPAUSE:   # (a NaN: each alone)
            rho, a, _ = np.array([self.fast(x) for x in heights.ravel().tolist()]).T
            return rho.reshape(heights.shape), a.reshape(heights.shape)
        t = _T0 + _LAPSE0 * h   # standard's first layer
        powers = [r ** _EXPONENT0 for r in (_T0 / t).ravel().tolist()]
        pressure = _PRESSURES[0] * np.array(powers).reshape(t.shape)
        return pressure / (R_AIR * t), np.sqrt(GAMMA * R_AIR * t)

    def fast_array(self, height):
        """``fast`` for an array of heights above the site."""
        rho, a, t = self.air_array(height)
        return rho, a, kinematic_viscosity(t, rho)

    def air_array(self, height):
        """(density, speed of sound, temperature) at an array of heights above the site: ``fast_array`` less the
        viscosity, for what needs that at few of the heights or none (``kinematic_viscosity``)."""
        import numpy as np
        t, pressure = standard_array(self._altitudes(height), self._layers, self._pressures)
        rho = pressure / (R_AIR * t)
        return rho, np.sqrt(GAMMA * R_AIR * t), t

    def sound_array(self, height):
        """``air_array``'s speed of sound alone (of the temperature alone: no pressure worked out)."""
        import numpy as np
        return np.sqrt(GAMMA * R_AIR * _temperature_array(self._altitudes(height), self._layers)[1])

    def _altitudes(self, height):
        """Heights above the site (an array) above sea level."""
        import numpy as np
        z = np.asarray(height, dtype=float)
        if self.site_altitude != 0.0:   # (at sea level as it is: 0.0 + z is z, a zero's sign changes nothing)
            z = self.site_altitude + z
        return z


def kinematic_viscosity(t, rho):
    """ν = μ/ρ at temperature ``t`` and density ``rho`` (Sutherland's μ, ``viscosity``), as ``fast`` has it."""
    return viscosity(t) / rho
