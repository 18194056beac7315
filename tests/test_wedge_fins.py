"""The sharp fin section ``wedge``: its drag against Ackeret's closed form, the flights it gives, and every input that
carries a fin section (design file top level and per fin set, --fin-section, --vary, export, the JSON)."""
import json
import math
import tomllib

import numpy as np
import pytest

from windtunnel.errors import InputError
from windtunnel.flight import body, drag
from windtunnel.flight.rail import Launch
from windtunnel.flight.vehicle import vehicle_of
from windtunnel.inputs import design
from windtunnel.inputs.design import from_dict

from conftest import EXAMPLES
from test_design_errors import GOOD   # a small rocket whose [[fins]] is its last table
from test_lockstep import N as N_LOCKSTEP, assert_same_flights, close, still, variants

R = 0.02                                     # m: a 40 mm body
ROOT, TIP, SPAN, T, N = 0.06, 0.03, 0.05, 0.003, 3
AREA = 0.5 * (ROOT + TIP) * SPAN             # one fin's planform, m²
MEAN_CHORD = AREA / SPAN
A_REF = math.pi * R * R


def rocket(section=None, bevel=None, top_section=None):
    fins = {"kind": "trapezoidal", "count": N, "root_chord": ROOT, "tip_chord": TIP, "span": SPAN, "sweep": 0.02,
            "thickness": T, "material": "balsa"}
    if section:
        fins["fin_section"] = section
    if bevel is not None:
        fins["bevel"] = bevel
    data = {"component": [{"kind": "nose", "shape": "conical", "length": 0.1, "diameter": 2 * R, "material": "PLA"},
                          {"kind": "body", "length": 0.4, "diameter": 2 * R, "thickness": 0.001,
                           "material": "cardboard"}],
            "fins": [fins]}
    if top_section:
        data["fin_section"] = top_section
    return from_dict(data)


def ackeret(mach: float, tau: float, faces: float = 4.0) -> float:
    """Linearised supersonic wave drag of a thin symmetric section on its planform: (τ²/β) Σ c/a over its faces'
    chordwise lengths a (a double wedge's four faces, each c/2 long, give 4 τ²/β); written out here apart."""
    return faces * tau**2 / math.sqrt(mach * mach - 1.0)


@pytest.mark.parametrize("mach", [1.15, 1.5, 2.0, 3.0])
def test_a_double_wedge_s_wave_drag_is_ackerets_4_tau_squared_over_beta(mach):
    tau = T / MEAN_CHORD
    expected = N * ackeret(mach, tau) * AREA / A_REF
    model = drag.build(rocket("wedge"))
    assert model.terms(mach, 3e6).fin_edges == pytest.approx(expected, rel=1e-12)
    assert model.terms(mach, 3e6).total == pytest.approx(model.cd(mach, 3e6), rel=1e-12)   # the flight's own path


@pytest.mark.parametrize("mach", [1.2, 2.5])
def test_bevelled_edges_give_their_faces_wave_drag(mach):
    """A flat plate with 5 mm bevels: four faces of 5 mm on the mean chord, (τ²/β)(c̄/a + c̄/a) (Ackeret); a bevel
    past half the mean chord is the double wedge."""
    tau, a = T / MEAN_CHORD, 0.005
    bevelled = drag.build(rocket("wedge", bevel=a)).terms(mach, 3e6).fin_edges
    assert bevelled == pytest.approx(N * ackeret(mach, tau, faces=2 * MEAN_CHORD / a) * AREA / A_REF, rel=1e-12)
    assert bevelled > 4 * drag.build(rocket("wedge")).terms(mach, 3e6).fin_edges   # 9× the diamond's
    assert drag.build(rocket("wedge", bevel=0.029)).terms(mach, 3e6).fin_edges == pytest.approx(
        drag.build(rocket("wedge")).terms(mach, 3e6).fin_edges, rel=1e-12)


def test_a_sharp_section_has_no_edge_drag_subsonic_and_a_linear_blend_through_mach_1():
    tau = T / MEAN_CHORD
    model = drag.build(rocket("wedge"))
    for mach in (0.0, 0.3, 0.85, 0.9):   # Hoerner: a sharp edge has no leading-edge pressure drag
        assert model.terms(mach, 3e6).fin_edges == 0.0
    at_1_1 = N * ackeret(1.1, tau) * AREA / A_REF
    for mach in (0.95, 1.0, 1.05):       # from none at 0.9 to Ackeret's value at 1.1, linearly
        assert model.terms(mach, 3e6).fin_edges == pytest.approx((mach - 0.9) / 0.2 * at_1_1, rel=1e-12)
    # subsonic, an airfoil section (rounded leading edge, no trailing-edge drag) has only its leading edge's more:
    # Niskanen eq. 3.92's (1 − M²)^−0.417 − 1 on N·span·t·cos²Λ (the 20 mm sweep over the 50 mm span: tan Λ = 0.4)
    airfoil, mach = drag.build(rocket("airfoil")), 0.3
    le = ((1 - mach**2) ** -0.417 - 1) * N * SPAN * T / (1 + 0.4**2) / A_REF
    assert airfoil.cd(mach, 3e6) - model.cd(mach, 3e6) == pytest.approx(le, rel=1e-9)
    assert model.cd(2.0, 3e6) < airfoil.cd(2.0, 3e6) < drag.build(rocket("rounded")).cd(2.0, 3e6)


def test_the_drag_table_and_the_stacked_rows_are_the_scalar_wedge_drag():
    """The flights' drag-table corners (shared Mach terms) and the lock-step rows give the wedge's scalar cd."""
    from windtunnel.flight.drag_rows import DragRows
    model = drag.build(rocket("wedge"))
    table = body.DragTable(model.cd)
    for i, j in [(3, 150), (85, 330), (95, 330), (100, 330), (120, 360), (250, 400)]:
        assert table._at(i, j) == model.cd(i * table.MACH_STEP, 10.0 ** (j * table.LOG_RE_STEP))
    path = EXAMPLES / "supersonic.toml"
    data = tomllib.loads(path.read_text())
    data["fin_section"] = "wedge"
    models = []
    for span in range(40, 56):
        data["fins"][0]["span"] = span
        models.append(vehicle_of(design.from_dict(data, str(path), path.parent), Launch().atmosphere).drag)
    rows = DragRows(models)
    mach = np.linspace(0.5, 2.4, len(models))
    re = np.full(len(models), 5e6)
    for given in (mach, np.where(np.arange(len(mach)) == 3, np.nan, mach), mach[-4:], mach[:5]):
        with np.errstate(all="ignore"):   # (a row of NaN Mach among them, as the lock-step flights may give)
            cd, _ = rows.take(np.arange(len(given))).cd(given, re[:len(given)])
        fine = ~np.isnan(given)
        assert close(cd[fine], [m.cd(float(x), 5e6) for m, x, ok in zip(models, given, fine) if ok])
        assert np.isnan(cd[~fine]).all()


def test_a_sweep_of_wedge_fins_flies_in_lock_step_as_the_scalar_flights(tmp_path):
    text = (EXAMPLES / "supersonic.toml").read_text().replace('fin_section = "rounded"', 'fin_section = "wedge"')
    path = tmp_path / "wedge.toml"
    path.write_text(text)
    rockets = variants(path, "fins[0].span", np.linspace(0.04, 0.08, N_LOCKSTEP).tolist())
    assert assert_same_flights(rockets, still(rockets)) == N_LOCKSTEP   # every one of them in lock-step


def _apogee(run_cli, design_path, section):
    code, out, err = run_cli("fly", design_path, "--fin-section", section, "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["conditions"]["fin_section"] == section
    behind = [w for w in doc["flight"]["warnings"] if "stays behind the Mach cone" in w]
    # supersonic.toml's 58° leading edge (tan Λ = 110/70) stays behind the Mach cone at its top speed, Mach 1.6
    assert len(behind) == (section == "wedge" and doc["flight"]["max_mach"] > 1.0)
    return doc["flight"]["apogee"]["altitude"], doc["flight"]["max_mach"]


def test_sharp_fins_fly_higher_than_rounded_past_mach_1_and_about_equal_subsonic(run_cli):
    wedge, mach = _apogee(run_cli, EXAMPLES / "supersonic.toml", "wedge")
    rounded, _ = _apogee(run_cli, EXAMPLES / "supersonic.toml", "rounded")
    assert mach > 1.3 and wedge > 1.05 * rounded
    # subsonic (Alpha, Mach 0.4) a sharp section flies as the airfoil one, whose trailing edge has no drag either
    # (its rounded leading edge's small drag apart); both above rounded's half base drag on the trailing edge
    slow_wedge, slow_mach = _apogee(run_cli, EXAMPLES / "alpha.toml", "wedge")
    slow_airfoil, _ = _apogee(run_cli, EXAMPLES / "alpha.toml", "airfoil")
    slow_rounded, _ = _apogee(run_cli, EXAMPLES / "alpha.toml", "rounded")
    assert slow_mach < 0.5 and slow_airfoil < slow_wedge < 1.03 * slow_airfoil
    assert slow_rounded < slow_airfoil and wedge / rounded > slow_wedge / slow_rounded   # past Mach 1 it gains more




@pytest.mark.parametrize("top, fins, field, said", [
    ('fin_section = "diamond"', "", "fin_section", "unknown value 'diamond' (did you mean 'wedge'?"),
    ("", 'fin_section = "knife"', "fins[0].fin_section", "unknown value 'knife'"),
    ("", 'fin_section = "double wedge"', "fins[0].fin_section", "did you mean 'wedge'?"),
    ("", "bevel = 8", "fins[0].bevel", "a bevel is a wedge section's"),
    ('fin_section = "airfoil"', "bevel = 8", "fins[0].bevel", "a bevel is a wedge section's"),
    ("", 'fin_section = "rounded"\nbevel = 8', "fins[0].bevel", "fin_section is rounded"),
    ("", 'fin_section = "wedge"\nbevel = 26', "fins[0].bevel", "longer than the 50 mm root chord"),
], ids=["top-unknown", "fins-unknown", "fins-spelling", "bevel-default-rounded", "bevel-top-airfoil",
        "bevel-own-rounded", "bevel-too-long"])
def test_an_unknown_section_or_a_misplaced_bevel_is_one_line_exit_2(write_design, run_cli, top, fins, field, said):
    path = write_design(top + "\n" + GOOD + fins + "\n")
    code, out, err = run_cli("fly", path)
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and f"{field}:" in lines[0] and said in lines[0] and "Traceback" not in err


def test_a_wedge_on_its_fins_and_its_bevel_are_exported_and_read_back(write_design, run_cli, tmp_path):
    path = write_design(GOOD + 'fin_section = "wedge"\nbevel = "8 mm"\n')
    out = tmp_path / "back.toml"
    code, _, err = run_cli("export", path, "-o", out)
    assert code == 0, err
    back = design.load(out)
    assert (back.fins[0].section, back.fins[0].bevel) == ("wedge", pytest.approx(0.008))
    first = design.load(path)
    assert drag.build(back).cd(1.5, 3e6) == pytest.approx(drag.build(first).cd(1.5, 3e6), rel=1e-9)


def test_a_sweep_of_the_section_names_wedge_and_flies_it(run_cli):
    code, out, err = run_cli("sweep", EXAMPLES / "supersonic.toml", "--vary", "fin_section=rounded,wedge", "--fly",
                             "--workers", "1", "--json")
    assert code == 0, err
    rows = json.loads(out)["rows"]
    apogees = {row["fin_section"]: row["apogee_altitude"] for row in rows}
    assert apogees["wedge"] > 1.05 * apogees["rounded"]


def test_an_openrocket_file_keeps_its_three_sections():
    from windtunnel.inputs.ork import read
    assert read.FIN_SECTIONS == ("square", "rounded", "airfoil")


def test_a_bevel_under_the_file_s_wedge_in_any_case_is_read_and_a_misspelt_one_answered_first(write_design):
    rocket = design.load(write_design('fin_section = "Wedge"\n' + GOOD + "bevel = 8\n"))
    assert (rocket.fin_section, rocket.fins[0].section, rocket.fins[0].bevel) == ("wedge", None, pytest.approx(0.008))
    with pytest.raises(InputError, match=r"fin_section: unknown value 'dimond' \(did you mean 'wedge'\?"):
        design.load(write_design('fin_section = "dimond"\n' + GOOD + "bevel = 8\n"))


def test_a_pod_s_and_a_stage_s_bevel_are_held_to_their_section():
    pod_fins = {"count": 2, "root_chord": 30, "tip_chord": 20, "span": 20, "sweep": 10, "thickness": 2,
                "material": "balsa", "bevel": 5}   # (GOOD is in mm)
    data = tomllib.loads(GOOD)
    data["pod"] = [{"offset": 20, "position": 150, "fins": [pod_fins]}]
    with pytest.raises(InputError, match=r"pod\[0\]\.fins\[0\]\.bevel: a bevel is a wedge section's"):
        from_dict(data)
    pod = from_dict({**data, "fin_section": "wedge"}).pods[0]
    assert pod.fins[0].bevel == pytest.approx(0.005)
    staged = tomllib.loads((EXAMPLES / "two_stage.toml").read_text())
    staged["stage"][0]["fins"][0]["bevel"] = 5
    with pytest.raises(InputError, match=r"fins\[0\]\.bevel: a bevel is a wedge section's"):
        from_dict(staged, str(EXAMPLES / "two_stage.toml"), EXAMPLES)
    assert from_dict({**staged, "fin_section": "wedge"}, str(EXAMPLES / "two_stage.toml"), EXAMPLES).fin_section == \
        "wedge"


def test_the_swept_wedge_warning_names_the_sweep_and_holds_its_peace_where_the_edge_is_supersonic():
    swept = rocket("wedge")   # 20 mm sweep over the 50 mm span: Λ = 21.8°, cos Λ = 0.928
    said = drag.swept_wedges_said(swept, None, 1.05)
    assert len(said) == 1 and "22° leading edge" in said[0] and "M cos Λ ≤ 0.97" in said[0]
    assert drag.swept_wedges_said(swept, None, 1.2) == []          # 1.2 × 0.928 > 1: the edge is supersonic
    assert drag.swept_wedges_said(swept, None, 0.85) == []         # no wave drag charged below Mach 0.9
    assert drag.swept_wedges_said(swept, "rounded", 1.05) == []    # --fin-section over the fins' own
    assert len(drag.swept_wedges_said(rocket(), "wedge", 1.05)) == 1


def test_a_wedge_s_mass_from_its_material_is_said_to_be_the_flat_plate_s():
    from windtunnel.plausibility import review

    def said(r):
        return [f.message for f in review(r) if "wedge section whose mass" in f.message]
    assert said(rocket("rounded")) == [] and said(rocket(top_section="rounded")) == []
    diamond = said(rocket(top_section="wedge"))
    assert len(diamond) == 1 and "a double wedge leaves about 50%" in diamond[0]
    # 9 mm bevels on the 45 mm mean chord cut 9/45 away: 80 % left
    assert "their bevels leave about 80%" in said(rocket("wedge", bevel=0.009))[0]
    assert said(from_dict({**tomllib.loads(GOOD), "fin_section": "wedge"}))   # GOOD's fins from their balsa: said
    data = tomllib.loads(GOOD)   # weighed: not
    data["fins"][0].update(fin_section="wedge", mass=6)
    assert said(from_dict(data)) == []
