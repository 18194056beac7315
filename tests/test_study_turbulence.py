"""A bare [launch] turbulence below 1 is read as a fraction and said so by analyze, fly and dispersion: sweep and
batch read the same field for their rows (the launch_wind check's gusts, a --fly variant's flight) and said
nothing."""
from conftest import EXAMPLES

TURBULENT = (EXAMPLES / "alpha.toml").read_text().split("\n[launch]")[0] + \
    '\n[launch]\nwind = "4 m/s"\nturbulence = 0.2\n'


def test_sweep_says_the_design_s_bare_turbulence(run_cli, write_design):
    design = write_design(TURBULENT)
    code, _, err = run_cli("sweep", design, "--vary", "fins[0].span=30 mm:60 mm:2", "--workers", "1")
    assert code == 0, err
    assert "launch.turbulence = 0.2 is read as the fraction 20 %" in err, err


def test_sweep_says_varied_bare_turbulences_not_the_design_s(run_cli, write_design):
    design = write_design(TURBULENT)
    code, _, err = run_cli("sweep", design, "--vary", "launch.turbulence=0.1,5%,0.3", "--workers", "1")
    assert code == 0, err
    assert "--vary launch.turbulence 0.1, 0.3: read as fractions (10 %, 30 %)" in err, err
    assert "= 0.2" not in err   # the design's own value is not the one flown


def test_batch_says_each_design_s_bare_turbulence(run_cli, write_design):
    design = write_design(TURBULENT)
    code, _, err = run_cli("batch", design, EXAMPLES / "alpha.toml", "--workers", "1")
    assert code == 0, err
    assert err.count("is read as the fraction") == 1 and f"{design}: launch.turbulence = 0.2" in err, err
