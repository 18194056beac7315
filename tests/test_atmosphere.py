"""US Standard Atmosphere 1976 against its published table, and the launch-site options."""
import math

import pytest

from windtunnel.flight.atmosphere import R_AIR, Atmosphere, standard

# U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF, NASA-TM-X-74335), Table I, geometric altitude (m):
# temperature K, pressure Pa, density kg/m³, speed of sound m/s, dynamic viscosity Pa·s — as printed,
# five significant figures.
USSA76 = {
    0: (288.15, 1.01325e5, 1.2250, 340.29, 1.7894e-5),
    1000: (281.65, 8.9876e4, 1.1117, 336.43, 1.7579e-5),
    2000: (275.15, 7.9501e4, 1.0066, 332.53, 1.7260e-5),
    5000: (255.68, 5.4048e4, 0.73643, 320.55, 1.6282e-5),
    11000: (216.77, 2.2700e4, 0.36480, 295.15, 1.4223e-5),
    20000: (216.65, 5.5293e3, 0.088910, 295.07, 1.4216e-5),
}


@pytest.mark.parametrize("z", sorted(USSA76))
def test_matches_the_published_table(z):
    t, p, rho, a, mu = USSA76[z]
    s = Atmosphere().state(z)
    assert s.temperature == pytest.approx(t, abs=0.006)
    assert s.pressure == pytest.approx(p, rel=1e-4)
    assert s.density == pytest.approx(rho, rel=1e-4)
    assert s.speed_of_sound == pytest.approx(a, abs=0.006)
    assert s.viscosity == pytest.approx(mu, rel=2e-4)


def test_tropopause_is_isothermal_and_continuous():
    below, above = standard(11019.0), standard(11020.0)   # geopotential 11 km is geometric 11 019 m
    assert below[0] == pytest.approx(216.65, abs=0.01) and above[0] == pytest.approx(216.65, abs=1e-9)
    assert above[1] == pytest.approx(below[1], rel=2e-4)   # pressure has no jump at the layer boundary
    assert standard(15000.0)[0] == pytest.approx(216.65)


def test_fast_path_agrees_with_the_full_state():
    atm = Atmosphere.at_site(1400.0, 300.0)
    for h in (0.0, 250.0, 3000.0, 12000.0):
        s = atm.state(h)
        rho, a, nu = atm.fast(h)
        assert (rho, a, nu) == pytest.approx((s.density, s.speed_of_sound, s.kinematic_viscosity), rel=1e-12)
    rho, a, nu = atm.fast_array([0.0, 250.0, 3000.0, 12000.0])
    assert list(rho) == pytest.approx([atm.state(h).density for h in (0.0, 250.0, 3000.0, 12000.0)], rel=1e-12)


def test_site_altitude_shifts_the_origin():
    site = Atmosphere(site_altitude=1500.0)
    assert site.state(0.0).density == pytest.approx(Atmosphere().state(1500.0).density)
    assert site.state(500.0).pressure == pytest.approx(Atmosphere().state(2000.0).pressure)


def geopotential(z):
    return 6356766.0 * z / (6356766.0 + z)      # USSA76 eq. 18


def test_ground_temperature_sets_the_site_and_the_line_to_the_tropopause():
    hot = Atmosphere.at_site(0.0, temperature=273.15 + 35.0)
    s, std = hot.state(0.0), Atmosphere().state(0.0)
    assert s.temperature == pytest.approx(308.15)
    assert s.pressure == pytest.approx(std.pressure)            # the site keeps its standard pressure
    assert s.density == pytest.approx(std.pressure / (R_AIR * 308.15))
    assert s.speed_of_sound == pytest.approx(math.sqrt(1.4 * R_AIR * 308.15))
    # OpenRocket's ExtendedISAModel: linear from the ground's 308.15 K to 216.65 K at (geopotential) 11 km ...
    for z in (1000.0, 5000.0, 10000.0):
        assert hot.state(z).temperature == pytest.approx(308.15 - 91.5 * geopotential(z) / 11000.0, abs=1e-9)
    # ... and the standard day's temperatures above it, where a ground's warmth does not reach
    for z in (11100.0, 15000.0, 25000.0, 40000.0):
        assert hot.state(z).temperature == pytest.approx(standard(z)[0], abs=1e-9)


def test_below_a_site_the_same_line_continues_to_sea_level():
    site, ground = 1400.556, 310.9277777777778     # a team's 37.8 °C Spaceport day (OpenRocket 23.09 stored)
    atm = Atmosphere.at_site(site, ground)
    lapse = (216.65 - ground) / (11000.0 - geopotential(site))
    assert lapse * 1000.0 == pytest.approx(-9.82, abs=0.005)          # not the standard −6.5 K/km
    assert atm.state(-site).temperature == pytest.approx(ground - lapse * geopotential(site), abs=1e-9)
    assert atm.state(-site).pressure > atm.state(0.0).pressure


@pytest.mark.parametrize("site", [0.0, 1400.556, -300.0, 4000.0])
def test_the_standard_day_is_unchanged_by_a_site(site):
    """ΔT = 0 takes the standard day's own path: every number equal to ``standard`` at the same altitude."""
    atm = Atmosphere.at_site(site, standard(site)[0])
    assert atm.temperature_offset == 0.0
    for height in (0.0, 700.0, 9000.0, 30000.0):
        assert (atm.state(height).temperature, atm.state(height).pressure) == standard(site + height)


@pytest.mark.parametrize("site,ground_c", [(1400.556, 37.78), (0.0, -20.0), (4000.0, 10.0)])
def test_a_hot_or_cold_days_air_is_in_hydrostatic_balance(site, ground_c):
    """dp/dH = −ρ g0 (H geopotential, USSA76 eq. 18) integrated here by quadrature of our own temperatures from
    the site's (standard) pressure, up to 16 km through the tropopause: our pressure within 1e-6. (Keeping the
    standard pressure at every height under a warmer temperature is no column of air: on a team's hot Spaceport
    day, 1401 m and 37.8 °C, it left the air 12 % thin at 9.4 km and the flight 5.3 % over OpenRocket's.)"""
    from scipy.integrate import quad
    atm = Atmosphere.at_site(site, 273.15 + ground_c)
    p0 = atm.state(0.0).pressure
    assert p0 == pytest.approx(Atmosphere(site_altitude=site).state(0.0).pressure)   # the site's own: standard
    for height in (500.0, 3600.0, 8000.0, 16000.0 - site):
        z = site + height
        # ∫ dH / T over geopotential height, T of each geometric height our model gives
        def inverse_t(h_geo):
            return 1.0 / atm.state(6356766.0 * h_geo / (6356766.0 - h_geo) - site).temperature
        integral, _ = quad(inverse_t, geopotential(site), geopotential(z), points=[11000.0], limit=200)
        expected = p0 * math.exp(-9.80665 / R_AIR * integral)
        assert atm.state(height).pressure == pytest.approx(expected, rel=1e-6), height
        rho = atm.fast(height)[0]
        assert rho == pytest.approx(expected / (R_AIR * atm.state(height).temperature), rel=1e-6)


def test_hydrostatic_balance_by_finite_differences():
    """dp/dz = −ρ g(z) at geometric heights, g = g0 (r0/(r0 + z))² (the gravity USSA76's geopotential stands
    for), by central differences of our own pressures: within 1e-6 of ρ g, below, through and above the tropopause."""
    atm = Atmosphere.at_site(1400.556, 310.9277777777778)
    for height in (-1000.0, 10.0, 5000.0, 9617.0, 9700.0, 20000.0):
        step = 0.5
        dp = (atm.state(height + step).pressure - atm.state(height - step).pressure) / (2 * step)
        z = 1400.556 + height
        g = 9.80665 * (6356766.0 / (6356766.0 + z)) ** 2
        assert -dp == pytest.approx(atm.state(height).density * g, rel=1e-6), height


def test_the_array_air_is_fast_air_and_its_parts_the_whole():
    """``air_array`` and ``sound_array`` (the temperature's part alone) are ``fast_array``'s numbers bit for bit, of
    heights in the first layer alone and through the layers above, at sea level and at a hot high site."""
    import numpy as np
    for atm in (Atmosphere(), Atmosphere.at_site(1400.556, 310.9277777777778)):
        for heights in (np.linspace(-600.0, 9000.0, 50), np.linspace(-600.0, 60000.0, 50)):
            rho, a, nu = atm.fast_array(heights)
            air_rho, air_a, _ = atm.air_array(heights)
            assert air_rho.tolist() == rho.tolist() and air_a.tolist() == a.tolist()
            assert atm.sound_array(heights).tolist() == a.tolist()
            for h, *air in zip(heights[:3].tolist(), rho, a, nu):
                assert atm.fast(h) == pytest.approx(air, rel=1e-12)
