"""What the docs say, held to what the commands do (find_readme2): each --help default is the one flown."""
from __future__ import annotations

import json

from conftest import EXAMPLES

LAUNCH = '\n[launch]\nwind = "4 m/s"\nwind_from = 90\nturbulence = "20%"\nrail_angle = 5\n'


def test_dispersion_help_names_the_design_launch_defaults_it_flies(run_cli, write_design):
    """`dispersion --help` said --wind-from "[default: 270]", --turbulence "[default: none]" and --angle
    "[default: 0]", while a design's [launch] wind_from 90, turbulence 20 % and rail_angle 5 are what it flies
    (as the README says, and as --wind's own help says of the design's wind)."""
    path = write_design((EXAMPLES / "alpha.toml").read_text() + LAUNCH)
    code, out, err = run_cli("dispersion", path, "-n", "1", "--workers", "1", "--json")
    assert code == 0, err
    data = json.loads(out)
    drawn = data["uncertainties"]
    assert drawn["wind_from_deg"]["nominal"] == 90 and drawn["rail_angle_deg"]["nominal"] == 5
    assert data["turbulence"] == 0.2
    code, out, err = run_cli("dispersion", "--help")
    assert code == 0, err
    text = " ".join(out.split())   # click wraps the help at the terminal's width
    for option, key, plain in (("--wind-from", "wind_from", "270"), ("--turbulence", "turbulence", "none"),
                               ("--angle", "rail_angle", "0")):
        said = text.split(f" {option} ", 1)[1].split(" --", 1)[0]
        assert f"[default: the design's [launch] {key}, else {plain}]" in said, (option, said)


def test_a_test_reading_the_shared_reference_folder_says_what_it_does_without_it():
    """The README's second command, `pip install -e '.[test]' && python -m pytest`, failed in a fresh clone: two
    tests read /work/shared/reference/... (this project's shared folder, not in the repository) with no skip,
    the two-stage .ork that tests/data/ork holds and AeroTech_H128.eng that the bundled archive holds. A test file
    naming that folder skips, or globs it, where it is missing (as every other such file does)."""
    import re

    from conftest import ROOT

    guard = re.compile(r"skipif|importorskip|pytest\.skip|is_dir\(\)|exists\(\)|\.glob\(")
    unguarded = [path.name for path in sorted((ROOT / "tests").glob("*.py"))
                 if re.search(r'/work/shared|"shared"', text := path.read_text(encoding="utf-8"))
                 and not guard.search(text)]
    assert not unguarded, unguarded


def test_the_dispersion_plots_ellipses_are_drawn_over_the_landings(monkeypatch, tmp_path):
    """The README's dispersion (1,000 flights) drew its ellipses under the landing dots: the 1σ one, which the
    key and the summary lead with, was covered whole (docs/dispersion.png). They are lines over the dots now."""
    import numpy as np
    from matplotlib.collections import PathCollection
    from matplotlib.patches import Ellipse

    from windtunnel.present import dispersion_plot as dp
    from windtunnel.studies import dispersion_summary as ds
    rng = np.random.default_rng(1)
    rows = [{**{k: 1.0 for k in ds.SPREAD}, "landing_east": e, "landing_north": n, "ready": "go", "failed_checks": ""}
            for e, n in zip(rng.normal(600, 300, 300), rng.normal(0, 300, 300))]
    figures = []
    monkeypatch.setattr(dp, "_save", lambda fig, path: figures.append(fig))
    dp.dispersion_plot(rows, ds.summary(rows, 1.0), str(tmp_path / "d.png"), 1.0, "t")
    ground = figures[0].axes[0]
    ellipses = [p for p in ground.patches if isinstance(p, Ellipse)]
    dots = [c for c in ground.collections if isinstance(c, PathCollection)]
    assert len(ellipses) == 3 and dots
    assert min(e.get_zorder() for e in ellipses) > max(d.get_zorder() for d in dots)


def test_the_checkout_cli_names_the_python_it_needs():
    """The README never said which Python: on Python 3.10 (Ubuntu 22.04's python3) `pip install -e .` is refused
    ("requires a different Python"), and `python cli.py` with its dependencies there met `import tomllib` (the
    standard library's from 3.11): a traceback, "internal error (a bug in windtunnel …)", exit 3. cli.py says the
    version in one line; the README says it too."""
    import importlib.util
    import tomllib

    from conftest import ROOT
    spec = importlib.util.spec_from_file_location("checkout_cli", ROOT / "cli.py")
    cli = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cli)   # (defines; runs nothing: not __main__)
    needs = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]["requires-python"]
    assert needs == ">={}.{}".format(*cli.NEEDS)
    assert cli._too_old((3, 11, 0)) is None and cli._too_old((4, 0, 0)) is None
    said = cli._too_old((3, 10, 13))
    assert said.startswith("windtunnel: needs Python 3.11 or later, and this is 3.10.13") and "\n" not in said
    assert "Python 3.11 or later" in (ROOT / "README.md").read_text(encoding="utf-8").split("## ", 1)[0]
