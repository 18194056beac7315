"""Findings of the fast, air and study testers (fixer site): a landing off the launch site warns, fly judges each
spent stage's landing, the report's Mach page says whose burn it gives, an unstable stack's banner on top, the
staged plot's colours and labels, dispersion's rail bearing, and the dispersion plot's limits."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import EXAMPLES

DATA = Path(__file__).parent / "data"

FOOT = 0.3048


def _analyze(run_cli, *args) -> dict:
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    return json.loads(out)


def _check(doc: dict, name: str) -> dict:
    return next(c for c in doc["checks"] if c["name"] == name)


def test_a_landing_beyond_half_the_launch_sites_side_warns_and_is_counted(run_cli, tmp_path):
    """The Alpha in 5 m/s lands 828 m from the pad, a 122 m field asked for: it was info, the verdict GO with
    'Every check passes' and the report's banner not counting it."""
    from windtunnel.api import assess
    from windtunnel.present.report_summary import banner_words
    doc = _analyze(run_cli, EXAMPLES / "alpha.toml", "--wind", "5 m/s")
    row = _check(doc, "launch_site")
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--wind", "5", "--json")
    distance = json.loads(out)["flight"]["landing_distance"]
    assert distance > row["value"] / 2
    assert row["status"] == "warn"
    assert row["message"].startswith(f"In the 5.0 m/s wind it lands {distance:.0f} m from the pad, beyond half "
                                     f"({row['value'] / 2:.0f} m) the 400 ft (122 m) side of the site it needs")
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--wind", "5 m/s")
    ready = next(s for s in out.splitlines() if s.strip().startswith("ready:"))
    assert "1 warning" in ready and f"lands {distance:.0f} m from the pad" in ready
    windy = tmp_path / "windy.toml"
    windy.write_text((EXAMPLES / "alpha.toml").read_text() + "\n[launch]\nwind = 5\n")
    word, reason = banner_words(assess(windy))
    assert word == "STABLE · GO" and "1 warning" in reason and "off such a field" in reason


def test_a_landing_within_half_the_side_stays_information():
    """Inside the field (the pad at its middle): the row says where it lands and stays info."""
    import windtunnel
    from windtunnel.checks.safety import _class_of, _lift_off_mass
    from windtunnel.launch_site import launch_site
    a = windtunnel.analyze(EXAMPLES / "alpha.toml")
    found = _class_of(a.rocket, _lift_off_mass(a))
    side = launch_site(found).metres
    inside, outside = launch_site(found, 300.0, (side / 2 - 1, 2.0)), launch_site(found, 300.0, (side / 2 + 1, 2.0))
    assert not inside.beyond and inside.sentence.endswith(f"; in the 2.0 m/s wind it lands {side / 2 - 1:.0f} m "
                                                          "from the pad.")
    assert outside.beyond and outside.sentence.startswith(f"In the 2.0 m/s wind it lands {side / 2 + 1:.0f} m")


def test_a_dispersion_row_warns_of_a_landing_off_the_field(run_cli, tmp_path):
    out_csv = tmp_path / "d.csv"
    code, out, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "1", "--workers", "1", "--wind", "5",
                             "-o", out_csv)
    assert code == 0, err
    import csv
    row = next(csv.DictReader(out_csv.open()))
    assert "launch_site" in row["warned_checks"].split()


def _booster_streamer(tmp_path):
    """The two-stage example with the tester's C6-3 booster under a 600×50 mm streamer: it lands at 10.7 m/s."""
    text = (EXAMPLES / "two_stage.toml").read_text()
    text = text.replace('designation = "C6-0"', 'designation = "C6-3"')
    text = text.replace('[[stage]]\nname = "booster"', '[[stage]]\nname = "booster"\nseparation = "burnout"')
    text = text.replace("[[stage]]\nname = \"sustainer\"", "[[stage]]\nname = \"sustainer\"\nignition = \"burnout\"")
    path = tmp_path / "bstream.toml"
    path.write_text(text + '\n[stage.recovery]\nkind = "streamer"\nlength = 600\nwidth = 50\n')
    return path


def test_fly_judges_a_spent_stages_landing_under_its_own_recovery_as_analyze_does(run_cli, tmp_path):
    """fly said only "landing 20.12 s at 10.7 m/s" where analyze warned spent_stage_2; a tumbling booster it did
    warn of. Now the same rule (checks.spent_landing) gives fly's warning."""
    path = _booster_streamer(tmp_path)
    row = _check(_analyze(run_cli, path), "spent_stage_2")
    assert row["status"] == "warn" and row["value"] > 6
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    assert (f"warning: the spent booster: it lands under its own recovery at {row['value']:.1f} m/s, above the 6 m/s "
            "of the landing check: fast enough to damage it on landing") in out


def test_a_spent_stage_landing_softly_gets_no_warning_in_fly(run_cli, tmp_path):
    path = _booster_streamer(tmp_path)
    path.write_text(path.read_text().replace("length = 600\nwidth = 50", 'length = 2000\nwidth = 150'))
    row = _check(_analyze(run_cli, path), "spent_stage_2")
    assert row["status"] == "pass"
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    assert "under its recovery from" in out and "the spent booster:" not in out


def test_a_staged_reports_mach_page_says_its_maxima_are_the_first_burns(run_cli, tmp_path):
    """hp2's page 6 gave max Mach 1.12 and max q 85.8 kPa unlabelled: the whole stack's first burn, the sustainer
    reaching Mach 1.48 on its own page only. A single-stage report's stays "In flight"."""
    import pypdf
    pdf = tmp_path / "ts.pdf"
    code, out, err = run_cli("report", EXAMPLES / "two_stage.toml", "-o", pdf)
    assert code == 0, err
    page = next(" ".join(p.extract_text().split()) for p in pypdf.PdfReader(pdf).pages
                if "CNα, CP and the margins against Mach" in p.extract_text())
    assert "In flight: the first burn (the whole stack)" in page
    assert "at the whole stack's first burn's max Mach" in page
    assert "From the point-mass powered flight of the whole stack's first burn" in page
    code, out, err = run_cli("report", EXAMPLES / "alpha.toml", "-o", pdf)
    page = next(" ".join(p.extract_text().split()) for p in pypdf.PdfReader(pdf).pages
                if "CNα, CP and the margins against Mach" in p.extract_text())
    assert "In flight" in page and "first burn" not in page


@pytest.mark.parametrize("where, mass, position, whose", [
    ("booster", 60, 380, "Two-stage 24 mm: UNSTABLE: the CP is"),   # the tester's: the stack at -0.17 cal
    ("sustainer", 60, 318, "Two-stage 24 mm (stage 1 of 2: sustainer): UNSTABLE at the start (separation)")])
def test_a_staged_fly_puts_an_unstable_stack_or_upper_stage_on_top(run_cli, tmp_path, where, mass, position, whose):
    """fly printed the 481 m apogee first and "UNSTABLE …" only among the warnings at the end; single-stage fly
    puts its *** UNSTABLE *** banner on top."""
    text = (EXAMPLES / "two_stage.toml").read_text()
    if where == "booster":
        text = text.replace('[stage.motor]\ndesignation = "C6-0"', f'[[stage.mass]]\nname = "ballast"\nmass = {mass}\n'
                            f'position = {position}\n\n[stage.motor]\ndesignation = "C6-0"')
    else:
        text = text.replace("mass = 9\nposition = 140", f"mass = {mass}\nposition = {position}")
    path = tmp_path / "unstable.toml"
    path.write_text(text)
    assert text != (EXAMPLES / "two_stage.toml").read_text()
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    assert out.splitlines()[1].startswith(f"  *** {whose}") and out.splitlines()[1].endswith(" ***")


def test_a_stable_staged_fly_has_no_banner(run_cli):
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml")
    assert code == 0, err
    assert "***" not in out and "UNSTABLE" not in out


def test_a_three_stage_plot_tells_the_stacks_apart_and_keeps_a_long_label_off_the_curves():
    """The tester's three-stage in 4 m/s: "stack" and "stack without the booster" were the same grey in the plot
    and legend, and "burnout, separation, ignition 1.6 s" ran down over the climbing curves at the top left."""
    from windtunnel.flight import drag as drag_mod
    from windtunnel.flight.staging import fly_staged
    from windtunnel.flight.trajectory import Launch
    from windtunnel.flight.wind import Wind
    from windtunnel.inputs import design_stages
    from windtunnel.present.staged_plot import staged_figure
    staged = fly_staged(*design_stages.stack(DATA / "three_stage.toml"), Launch(wind=Wind(speed=4.0)), drag_mod.build)
    fig = staged_figure(staged)
    colours = {ln.get_gid(): ln.get_color() for ax in fig.axes for ln in ax.get_lines()
               if (ln.get_gid() or "").startswith("stage ")}
    assert colours["stage stack"] != colours["stage stack without the booster"]
    legend = {t.get_text(): h.get_color() for g in fig.legends for t, h in zip(g.get_texts(), g.legend_handles)}
    assert legend["stack"] != legend["stack without the booster"]
    altitude = fig.axes[0]
    placed = [t.get_text() for t in altitude.texts]
    assert not any(t.startswith("burnout, separation, ignition 1.6") for t in placed)
    assert "burnout, separation, ignition 1.6 s" in altitude.get_title(loc="left")


@pytest.mark.parametrize("bearing", [True, False])
def test_dispersion_says_a_rail_bearing_is_kept_in_every_sample(run_cli, tmp_path, bearing):
    """The design's [launch] rail_bearing = 90 kept the rail leaning east in a wind drawn from the north (it landed
    48.7 m east, 668 m south), and the summary said only "rail 5° from the vertical"."""
    launch = "[launch]\nrail_angle = 5\n" + ("rail_bearing = 90\n" if bearing else "") + "wind = 4\nwind_from = 270\n\n"
    path = tmp_path / "rb.toml"
    path.write_text((EXAMPLES / "alpha.toml").read_text().replace("[recovery]", launch + "[recovery]"))
    out_csv = tmp_path / "d.csv"
    code, out, err = run_cli("dispersion", path, "-n", "1", "--workers", "1", "--wind-from", "0±0.01", "-o", out_csv)
    assert code == 0, err
    fixed = next(s for s in out.splitlines() if s.startswith("  fixed: "))
    kept = ("rail 5° from the vertical, leaning towards 90° in every sample (the design's rail_bearing), "
            "not into its wind")
    assert (kept in fixed) is bearing
    assert "rail 5° from the vertical" in fixed
    import csv
    row = next(csv.DictReader(out_csv.open()))
    assert (float(row["landing_east"]) > 10) is bearing   # east of the pad only on the rail kept leaning east


@pytest.mark.parametrize("north", [0.0, -0.01])   # on a line (a wind with no spread of bearing), or at the pad
def test_a_dispersion_plot_of_landings_on_a_line_says_nothing_on_stderr(monkeypatch, tmp_path, caplog, north):
    """matplotlib logged "Ignoring fixed y limits to fulfill fixed data aspect with adjustable data limits." twice:
    both axes' limits fixed under an equal aspect. The ground plot stays at least ±10 m wide and high."""
    import logging

    from windtunnel.present import dispersion_plot as plot
    figures = []
    monkeypatch.setattr(plot, "_save", lambda fig, path: (fig.canvas.draw(), figures.append(fig)))
    rows = [{"ready": "go", "landing_east": 300.0 * k * (north == 0) + 0.01 * k, "landing_north": north * k,
             "apogee_altitude": 414.0, "min_margin_cal": 1.2} for k in range(3)]
    with caplog.at_level(logging.WARNING, logger="matplotlib"):
        plot.dispersion_plot(rows, {}, str(tmp_path / "d.png"), 1.0, "line")
    assert not [r for r in caplog.records if "Ignoring fixed" in r.getMessage()]
    ground = figures[0].axes[0]
    for low, high in (ground.get_xlim(), ground.get_ylim()):
        assert high - low >= 2 * plot.GROUND_HALF_WIDTH - 1e-9
    assert ground.get_xlim()[1] >= 600.0 * (north == 0)   # the landings' own span where wider
