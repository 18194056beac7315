"""The wind: a mean speed and direction at a reference height, a profile with height, and seeded gusts.

Frame: x east, y north, z up (m above the pad). ``from_bearing`` is where the wind blows FROM, degrees
clockwise from north (the meteorological convention): a wind "from 270°" blows towards the east (+x).

Profiles of the mean speed with height z (both standard in wind engineering):
- ``power``: U(z) = U_ref (z / z_ref)^p, p = 1/7 over open country (Hellmann; e.g. ESDU 82026's simpler form);
- ``log``: U(z) = U_ref ln(z/z0) / ln(z_ref/z0), z0 = 0.03 m, open flat terrain (Davenport roughness class);
- ``uniform``: U(z) = U_ref everywhere (OpenRocket's "average" wind model).
Below 0.5 m the profile is held at its 0.5 m value (a rocket on the pad stands in it, not at z = 0). Both laws
describe the atmospheric boundary layer only: above its top, the gradient height, the wind no longer grows with
height (the gradient wind), so the profile is held at its value there. Over open country that height is 274 m
(ASCE 7-16 Table 26.11-1, exposure C: z_g = 900 ft; Davenport 1960 gives 270-300 m); without the cap a rocket that
climbs 3 km would meet twice the 10 m wind, a wind the 10 m reading says nothing of.

Turbulence: a gust field u'(t) added to the mean wind, a sum of sinusoids with random phases (Shinozuka &
Jan 1972) whose amplitudes follow the von Kármán spectrum n S(n)/σ² = 4 f / (1 + 70.8 f²)^(5/6), f = n L/U
(IEC 61400-1 / ESDU), integral scale L = 100 m. The along-wind standard deviation is σ_u = I · U_ref with
the turbulence intensity I; across-wind and vertical 0.8 σ_u and 0.5 σ_u (surface-layer ratios, Kaimal et
al. 1972). It is a function of time only, evaluated once on a 40 ms grid and interpolated (cubic), so the same seed
gives the same flight. A rocket climbs through the gusts in seconds; frozen-turbulence (Taylor) advection
with height is left out.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from numbers import Integral

import numpy as np

PROFILES = ("power", "log", "uniform")
POWER_EXPONENT = 1.0 / 7.0      # Hellmann exponent, open country
ROUGHNESS_LENGTH = 0.03         # m, open flat terrain
REFERENCE_HEIGHT = 10.0         # m, the meteorological standard anemometer height
MIN_HEIGHT = 0.5                # m
GRADIENT_HEIGHT = 274.0         # m, the boundary layer's top over open country (ASCE 7-16, exposure C)
GUST_SCALE = 100.0              # m, integral length scale of the along-wind gusts
GUST_RATIOS = (1.0, 0.8, 0.5)   # σ_u : σ_v : σ_w
GUST_STEP = 0.04                # s, grid of the precomputed gust field (8 points a period at 3 Hz)
GUST_MODES = 48                 # sinusoids per component


@dataclass(frozen=True)
class Wind:
    speed: float = 0.0                    # m/s at the reference height
    from_bearing: float = 270.0           # deg clockwise from north, where the wind comes from
    profile: str = "power"
    reference_height: float = REFERENCE_HEIGHT
    turbulence: float = 0.0               # intensity I = σ_u / U_ref
    seed: int = 1
    _gusts: dict = field(default_factory=dict, compare=False, repr=False, hash=False)

    def __post_init__(self):
        # a Wind built from Python is checked as the command line's is: one InputError naming the argument (its
        # ranges, the fly options', are checked where it is flown: api_launch.checked)
        from ..api_args import real
        from ..errors import InputError
        if self.profile not in PROFILES:
            raise InputError("", "Wind.profile", f"unknown wind profile {self.profile!r} (choose from "
                                                 f"{', '.join(PROFILES)})"[:200])
        for name in ("speed", "reference_height", "turbulence"):
            real(getattr(self, name), f"Wind.{name}")
        if isinstance(self.from_bearing, str):   # --wind-from takes a compass point ("W"); here it is degrees
            from ..units import UnitError, bearing
            try:
                hint = f" ({self.from_bearing.strip()} is {bearing(self.from_bearing):g})"
            except UnitError:
                hint = ""
            raise InputError("", "Wind.from_bearing", f"expected degrees clockwise from north, got "
                                                      f"{self.from_bearing!r}"[:200] + hint)
        real(self.from_bearing, "Wind.from_bearing", "degrees clockwise from north")
        if isinstance(self.seed, bool) or not isinstance(self.seed, Integral):
            raise InputError("", "Wind.seed", f"expected a whole number (the gusts' seed), got {self.seed!r}"[:200])
        b = math.radians(self.from_bearing)
        self._gusts["downwind"] = (-math.sin(b), -math.cos(b))

    @property
    def calm(self) -> bool:
        return self.speed == 0.0

    @property
    def downwind(self) -> tuple[float, float]:
        """Unit vector (east, north) the wind blows towards."""
        return self._gusts["downwind"]

    def mean_speed(self, z: float) -> float:
        """The profile's mean speed at height ``z`` above the pad."""
        if self.speed == 0.0:
            return 0.0
        if self.profile == "uniform":
            return self.speed
        z = min(max(z, MIN_HEIGHT), GRADIENT_HEIGHT)
        ref = min(self.reference_height, GRADIENT_HEIGHT)
        if self.profile == "power":
            return self.speed * (z / ref) ** POWER_EXPONENT
        return self.speed * math.log(z / ROUGHNESS_LENGTH) / math.log(ref / ROUGHNESS_LENGTH)

    def mean_speed_array(self, z) -> np.ndarray:
        return np.array([self.mean_speed(float(zi)) for zi in np.ravel(z)])

    def at(self, z: float, t: float) -> tuple[float, float, float]:
        """Wind velocity (east, north, up) m/s at height ``z`` and time ``t``: mean profile plus gusts."""
        if self.speed == 0.0:
            return 0.0, 0.0, 0.0
        ex, ey = self.downwind
        u = self.mean_speed(z)
        if self.turbulence <= 0.0:
            return u * ex, u * ey, 0.0
        gu, gv, gw = self.gust(t)
        u += gu
        # across-wind gust to the left of the wind direction
        return u * ex - gv * ey, u * ey + gv * ex, gw

    def mean(self, z: float) -> tuple[float, float, float]:
        """The mean wind velocity (east, north, up) at height ``z``: no gusts (the descent under canopy)."""
        ex, ey = self.downwind
        u = self.mean_speed(z)
        return u * ex, u * ey, 0.0

    def mean_speed_function(self):
        """``mean_speed`` as a function of z with the wind's constants bound (the rigid flight's inner loop):
        the same operations."""
        speed, ref, top = self.speed, min(self.reference_height, GRADIENT_HEIGHT), GRADIENT_HEIGHT
        if speed == 0.0:
            return lambda z: 0.0
        if self.profile == "uniform":
            return lambda z: speed
        # min(max(z, MIN_HEIGHT), top), written out: this runs every derivative step
        if self.profile == "power":
            return lambda z: speed * ((MIN_HEIGHT if MIN_HEIGHT > z else top if z > top else z) / ref) ** POWER_EXPONENT
        scale = math.log(ref / ROUGHNESS_LENGTH)
        return lambda z: speed * math.log((MIN_HEIGHT if MIN_HEIGHT > z else top if z > top else z)
                                          / ROUGHNESS_LENGTH) / scale

    def at_function(self):
        """``at`` as a function of (z, t) with the wind's constants bound: the same operations."""
        if self.speed == 0.0:
            return lambda z, t: (0.0, 0.0, 0.0)
        (ex, ey), mean_speed = self.downwind, self.mean_speed_function()
        if self.turbulence <= 0.0:
            def at(z: float, t: float) -> tuple[float, float, float]:
                u = mean_speed(z)
                return u * ex, u * ey, 0.0
            return at
        gust = self.gust

        def gusty(z: float, t: float) -> tuple[float, float, float]:
            gu, gv, gw = gust(t)
            u = mean_speed(z) + gu
            return u * ex - gv * ey, u * ey + gv * ex, gw
        return gusty

    def mean_function(self):
        """``mean`` as a function of z with the wind's constants bound: the same operations."""
        (ex, ey), mean_speed = self.downwind, self.mean_speed_function()

        def mean(z: float) -> tuple[float, float, float]:
            u = mean_speed(z)
            return u * ex, u * ey, 0.0
        return mean

    def gust(self, t: float) -> tuple[float, float, float]:
        """Gust components (along, across, up) m/s at time ``t``, interpolated on the precomputed grid."""
        grid = self._gusts.get("grid")
        if grid is None or t > self._gusts["end"]:
            self._extend(max(t * 2.0, 60.0))
            grid = self._gusts["grid"]
        x = max(t, 0.0) / GUST_STEP
        i = int(x)
        w = x - i
        # Catmull–Rom: a cubic through the grid with a continuous slope, so the integrator's error control
        # sees a smooth wind (a kink every grid step would cut its steps short)
        p0, p1, p2, p3 = grid[i - 1 if i > 0 else 0], grid[i], grid[i + 1], grid[i + 2]
        w2, w3 = w * w, w * w * w
        c0, c1 = -0.5 * w3 + w2 - 0.5 * w, 1.5 * w3 - 2.5 * w2 + 1.0
        c2, c3 = -1.5 * w3 + 2.0 * w2 + 0.5 * w, 0.5 * w3 - 0.5 * w2
        return (c0 * p0[0] + c1 * p1[0] + c2 * p2[0] + c3 * p3[0], c0 * p0[1] + c1 * p1[1] + c2 * p2[1] + c3 * p3[1],
                c0 * p0[2] + c1 * p1[2] + c2 * p2[2] + c3 * p3[2])

    def _extend(self, end: float) -> None:
        """Evaluate the three gust components on the grid from 0 to ``end`` s (the same seed, the same field)."""
        t = np.arange(0.0, end + 3 * GUST_STEP, GUST_STEP)
        columns = []
        for comp, (amplitudes, frequencies, phases) in enumerate(self._modes()):
            columns.append(np.sin(np.outer(t, 2 * np.pi * frequencies) + phases) @ amplitudes)
        self._gusts["grid"] = [tuple(row) for row in np.column_stack(columns).tolist()]
        self._gusts["end"] = float(t[-3])

    def _modes(self):
        """Per component: amplitudes, frequencies (Hz) and phases of the sinusoids (Shinozuka & Jan 1972)."""
        rng = np.random.default_rng(self.seed)
        sigma_u = self.turbulence * self.speed
        n = np.geomspace(0.005, 3.0, GUST_MODES + 1)
        centres = np.sqrt(n[1:] * n[:-1])
        f = centres * GUST_SCALE / self.speed
        spectrum = 4.0 * f / (1.0 + 70.8 * f * f) ** (5.0 / 6.0) / centres   # S(n)/σ², von Kármán
        weights = spectrum * np.diff(n)
        weights /= weights.sum()                                             # the modes carry σ² in all
        out = []
        for ratio in GUST_RATIOS:
            sigma = sigma_u * ratio
            amplitudes = sigma * np.sqrt(2.0 * weights)
            out.append((amplitudes, centres, rng.uniform(0.0, 2 * np.pi, GUST_MODES)))
        return out

    def describe(self) -> str:
        if self.calm:
            return "still air"
        from ..units import height_text
        text = (f"wind {self.speed:.3g} m/s from {self.from_bearing:g}° at {height_text(self.reference_height)}"
                f" ({self.profile} profile)")
        if self.turbulence > 0:
            text += f", turbulence {100 * self.turbulence:g} % (seed {self.seed})"
        return text

    def to_dict(self) -> dict:
        return {"speed": self.speed, "from_deg": self.from_bearing, "profile": self.profile,
                "reference_height": self.reference_height, "turbulence": self.turbulence,
                "seed": self.seed if self.turbulence > 0 else None}


CALM = Wind()
