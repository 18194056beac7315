"""Items the lead left "still weak" at earlier stops, fixed: an .ork part-mass override of the whole rocket's weight
not asked about, staged fly silent on a sustainer's margin analyze fails, analyze --json without a tilted rail's
tilt and lean, the README's Studies commands writing over tracked pictures."""
from __future__ import annotations

import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SIMPLE = ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"
NOSE_END = "<isflipped>false</isflipped>\n          </nosecone>"


def _simple(tmp_path: Path, name: str, nose: str = "", span: str = "0.03") -> Path:
    """The simple rocket's .ork (unzipped, its XML edited, zipped again) with ``nose`` written into its nose cone and
    its fins' span ``span`` m."""
    with zipfile.ZipFile(SIMPLE) as z:
        text = z.read("rocket.ork").decode("utf-8")
    assert text.count(NOSE_END) == 1 and text.count("<height>0.03</height>") == 1
    text = text.replace(NOSE_END, nose + NOSE_END).replace("<height>0.03</height>", f"<height>{span}</height>")
    path = tmp_path / name
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("rocket.ork", text)
    return path


def _ready(out: str) -> str:
    return next(line.strip() for line in out.splitlines() if line.strip().startswith("ready:"))


def test_an_ork_nose_overridden_to_the_whole_rockets_weight_is_asked_about(run_cli, tmp_path):
    """The simple rocket on 15 mm fins is −0.50 cal, NO-GO; its nose cone's <overridemass> set to 48 g, what the
    rocket weighs without its motor (3.65 times the nose's 13.2 g of polystyrene, shoulder included), read STABLE
    1.91 cal, GO, with no word, where a design's nose `mass` of the whole rocket is asked (the same check)."""
    code, out, _ = run_cli("analyze", _simple(tmp_path, "whole.ork", "<overridemass>0.048</overridemass>", "0.015"))
    assert code == 0
    ready = _ready(out)
    assert ready.startswith("ready: INCOMPLETE — One reading of the design is GO, the other NO-GO: 'Nose cone': its "
                            "mass override 48 g (not for its subcomponents), 3.65 times what its Polystyrene weighs "
                            "for its size (13.2 g), and what the whole rocket weighs with it at that (45.1 g without "
                            "its motor): is it the whole rocket, weighed?"), ready
    assert "read as its material's 13.2 g, the launch margin is -0.50 cal, not 1.91" in ready
    _, plain, _ = run_cli("analyze", _simple(tmp_path, "plain.ork", span="0.015"))
    assert "-0.50 cal" in _ready(plain) or "0.50 cal ahead" in _ready(plain)


def test_an_ork_override_for_its_subcomponents_or_a_heavy_nose_is_not_asked(run_cli, tmp_path):
    """'Override for all subcomponents' is meant to weigh a part with its children (OpenRocket's way to give the
    whole's weight), and a 30 g nose is 2.3 times its material (a weight built in): neither is asked; the 48 g own
    override is, on the full-span rocket too (a warning: both readings GO)."""
    heavy = "<overridemass>0.048</overridemass><overridesubcomponentsmass>true</overridesubcomponentsmass>"
    for nose in (heavy, "<overridemass>0.030</overridemass>"):
        _, out, _ = run_cli("analyze", _simple(tmp_path, "not.ork", nose))
        assert "whole rocket, weighed" not in out
    _, out, _ = run_cli("analyze", _simple(tmp_path, "whole.ork", "<overridemass>0.048</overridemass>"))
    assert _ready(out).startswith("ready: GO — 4 warnings, the first: 'Nose cone': its mass override 48 g")
    assert "the launch margin is 2.40 cal, not 4.81" in out


def test_staged_fly_says_the_sustainers_margin_analyze_fails(run_cli, tmp_path):
    """The SS two-stage stack: analyze fails margin_stage_1 at 0.73 cal at ignition (its static margin, as each upper
    configuration is judged); staged fly worked the margin out again at the Mach it lights at (1.06), 1.0 cal, and
    said nothing. It now says analyze's row, its numbers, once."""
    import json
    from test_supersonic import _SS_TWO_STAGE
    design = tmp_path / "ss.toml"
    design.write_text(_SS_TWO_STAGE)
    _, out, _ = run_cli("analyze", design, "--json")
    row = next(c for c in json.loads(out)["checks"] if c["name"] == "margin_stage_1")
    assert row["status"] == "fail" and row["message"].startswith(
        "Stage 1 after separation: the margin at ignition is 0.73 cal, below the 1 cal required"), row
    code, out, err = run_cli("fly", design, "--json")
    assert code == 0, err
    said = [w for w in json.loads(out)["flight"]["warnings"] if "ignition" in w and "margin" in w]
    assert said == [row["message"] + " (analyze: no-go)"], said


def test_analyze_json_gives_the_tilted_rails_tilt_and_lean(run_cli, tmp_path):
    """analyze --json off a tilted rail gave its tilt in flight_facts alone, and neither the bearing the flight
    leaned towards nor the lean the envelope's crosswind is met off (8.6 m/s off a 20° rail, 9.4 plumb): now
    flight_facts.rail_bearing_deg and envelope.rail_angle_deg / rail_lean_deg, in degrees as their neighbours."""
    import json
    from conftest import ROOT
    _, out, _ = run_cli("analyze", ROOT / "examples" / "alpha.toml", "--angle", "20", "--json")
    doc = json.loads(out)
    assert doc["flight_facts"]["rail_angle_deg"] == 20.0 and doc["flight_facts"]["rail_bearing_deg"] == 90.0
    assert doc["envelope"]["rail_angle_deg"] == 20.0 and doc["envelope"]["rail_lean_deg"] is None   # (worst taken)
    text = (ROOT / "examples" / "alpha.toml").read_text()
    design = tmp_path / "leaning.toml"
    design.write_text(text + '\n[launch]\nrail_angle = 20\nrail_bearing = 90\nwind = "5 m/s"\nwind_from = 270\n')
    _, out, _ = run_cli("analyze", design, "--json")
    doc = json.loads(out)
    assert doc["flight_facts"]["rail_bearing_deg"] == 90.0   # towards the east, the wind from the west: downwind
    assert abs(doc["envelope"]["rail_lean_deg"] - 20.0) < 1e-9 and doc["envelope"]["rail_angle_deg"] == 20.0
    _, out, _ = run_cli("analyze", ROOT / "examples" / "alpha.toml", "--json")
    doc = json.loads(out)
    assert doc["flight_facts"]["rail_bearing_deg"] is None and doc["envelope"]["rail_lean_deg"] is None


def test_the_readmes_study_commands_write_no_tracked_picture_and_docs_figures_remakes_them(tmp_path):
    """The README's Studies commands wrote `--plot docs/sweep_map.png` and `docs/dispersion.png`, over the tracked
    pictures the README shows: a user pasting them dirtied their checkout. They now write to the working directory;
    docs/figures.py runs the same commands with the pictures written where the README shows them."""
    import re
    import sys
    sys.path.insert(0, str(ROOT / "docs"))
    try:
        import figures
    finally:
        sys.path.remove(str(ROOT / "docs"))
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    study = readme.split("## Studies", 1)[1].split("```", 2)[1]
    plots = re.findall(r"--plot (\S+)", study)
    assert plots == ["sweep_map.png", "dispersion.png"], plots   # (no folder: the working directory)
    commands = figures.study_commands(tmp_path)
    made = [Path(args[args.index("--plot") + 1]) for args in commands]
    assert made == [ROOT / "docs" / "sweep_map.png", ROOT / "docs" / "dispersion.png"]
    assert all(f"]({p.relative_to(ROOT).as_posix()})" in readme and p.exists() for p in made)
    assert all(Path(args[args.index("-o") + 1]).parent == tmp_path for args in commands)   # (not the README's)


def test_pivot_takes_a_motor_as_analyze_does(run_cli):
    """pivot had no --motor: the classroom pivot test with another motor loaded (the Alpha on a B6-4, not its C6-5)
    could not be run. It takes analyze's own option, the motor resolved as analyze resolves it (common.load_input):
    the launch CG is analyze's with that motor, and a motor not found is refused in one line."""
    import json
    from conftest import ROOT
    alpha = ROOT / "examples" / "alpha.toml"
    _, out, _ = run_cli("analyze", alpha, "--motor", "B6-4", "--json")
    analyzed = json.loads(out)["launch"]
    quick = ("--pivots", "2", "--alpha", "0:10:5")   # (the test's grid is not what is asked)
    code, out, _ = run_cli("pivot", alpha, *quick, "--motor", "B6-4", "--json")
    assert code == 0
    pivoted = json.loads(out)["launch"]
    assert pivoted["cg"] == analyzed["cg"] and pivoted["mass"] == analyzed["mass"]
    _, out, _ = run_cli("pivot", alpha, *quick, "--json")
    assert json.loads(out)["launch"]["cg"] > pivoted["cg"] + 0.005   # (the C6-5's 6 mm aft)
    code, _, err = run_cli("pivot", alpha, *quick, "--motor", "Z9-9")
    assert code == 2 and "--motor: no motor 'Z9-9'" in err and "Traceback" not in err


def test_docs_figures_remakes_the_pivot_picture_by_the_readmes_command(tmp_path, run_cli):
    """docs/pivot-plot.png was an older 980 x 568 render that docs/figures.py did not remake (the README's `pivot
    examples/alpha.toml --plot pivot.png` writes 1680 x 974): figures.py now runs that command, written where the
    README shows it, and the tracked picture is the size the command writes."""
    import sys

    from PIL import Image
    sys.path.insert(0, str(ROOT / "docs"))
    try:
        import figures
    finally:
        sys.path.remove(str(ROOT / "docs"))
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    args = figures.pivot_command()
    shown = ROOT / "docs" / "pivot-plot.png"
    assert Path(args[args.index("--plot") + 1]) == shown and "](docs/pivot-plot.png)" in readme
    said = args[:]
    said[said.index("--plot") + 1] = "pivot.png"
    assert "windtunnel " + " ".join(said) + "\n" in readme     # the README's own command, but for the folder
    fresh = tmp_path / "pivot.png"
    code, _, err = run_cli(*args[:args.index("--plot") + 1], fresh)
    assert code == 0, err
    with Image.open(fresh) as new, Image.open(shown) as tracked:
        assert tracked.size == new.size, (tracked.size, new.size)
