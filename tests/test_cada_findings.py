"""Findings of the cad tester: a measured --cg on a mesh built of what is stated is checked against that build
(measured_cg, the report's sign-off), as a design file's is."""
from __future__ import annotations

import json

import pytest

from conftest import EXAMPLES, ROOT

ALPHA_STL = ROOT / "meshes" / "alpha.stl"
ALPHA_EXTRAS = ROOT / "meshes" / "extras" / "alpha.toml"


def analyze(run_cli, *args):
    code, out, err = run_cli("analyze", *map(str, args), "--json")
    assert code == 0, err
    return json.loads(out)


def checks(data: dict) -> dict:
    return {c["name"]: c for c in data["checks"]}


@pytest.mark.parametrize("build", [("--material", "PLA"), ("--density", "400 kg/m3"),
                                   ("--wall", "0.8 mm", "--infill", "15"), ("--mass", "150 g", "--wall", "0.8 mm")])
def test_a_measured_cg_far_from_a_stated_mesh_build_warns(run_cli, build):
    """--cg 160 on a solid-PLA mesh whose build puts the CG at 224.3 mm read STABLE 2.72 cal, GO, with no
    measured_cg line (without --cg: MARGINAL 0.15 cal, NO-GO): a mesh's own CG is known once its build is stated."""
    parts = analyze(run_cli, ALPHA_STL, *build, "--with", ALPHA_EXTRAS)["launch"]["cg"]
    measured = parts - 0.060                      # 60 mm ahead: 2.5 cal on the 24 mm body
    found = checks(analyze(run_cli, ALPHA_STL, *build, "--with", ALPHA_EXTRAS, "--cg", f"{measured * 1000:.3f}"))
    c = found["measured_cg"]
    assert c["status"] == "warn" and c["value"] == pytest.approx(60 / 24, abs=0.01)
    assert (f"is 60 mm (2.5 cal) ahead of the {parts * 1000:.4g} mm the mesh's stated build and the masses given "
            "with it put it at") in c["message"]
    near = analyze(run_cli, ALPHA_STL, *build, "--with", ALPHA_EXTRAS, "--cg", f"{(parts - 0.01) * 1000:.1f}")
    assert "measured_cg" not in checks(near)
    # --mass gives a weight, not where it is: no stated build to check the measured one against; only a point that,
    # read from the tail, lies nearer where its builds would put it is questioned (110 mm: 160 mm from the tail,
    # where a uniform solid and a thin shell put it at 168–192 mm; test_cadc_findings)
    weighed = checks(analyze(run_cli, ALPHA_STL, "--mass", "150 g", "--with", ALPHA_EXTRAS, "--cg", "110"))
    said = weighed["measured_cg"]["message"]
    assert "stated build" not in said and "measured from the tail? 270 − 110 = 160 mm" in said


def test_a_cg_measured_from_the_tail_is_named(run_cli):
    """174 mm given for a rocket whose parts balance 322 mm from the nose tip of its 496 mm: the slip said."""
    parts = analyze(run_cli, EXAMPLES / "alpha.toml")["launch"]["cg"] * 1000        # 184.3 mm of 270 mm
    c = checks(analyze(run_cli, EXAMPLES / "alpha.toml", "--cg", f"{270 - parts:.1f}"))["measured_cg"]
    assert f"(measured from the tail? 270 − {270 - parts:.1f} = {parts:.1f} mm from the nose tip" in c["message"]
    far = checks(analyze(run_cli, EXAMPLES / "alpha.toml", "--cg", "110"))["measured_cg"]["message"]
    assert "from the tail?" not in far


def test_the_report_sign_off_shows_the_stated_builds_cg(run_cli):
    """The report's sign-off read only "given 160.0 mm (--cg)" for a solid-PLA mesh: the parts' CG stands beside."""
    from windtunnel import load
    from windtunnel.judging.analysis import run
    from windtunnel.present import report, report_summary
    parts = analyze(run_cli, ALPHA_STL, "--material", "PLA", "--with", ALPHA_EXTRAS)["launch"]["cg"]
    rocket = load(ALPHA_STL, material="PLA", extras=ALPHA_EXTRAS)
    a = run(rocket, cg_text="120 mm", design=ALPHA_STL)
    pages = report.Pages("a4", a.rocket.name)
    pages.new_page(None)
    report_summary.sign_off(pages, a, "the test")
    text = " ".join(t.get_text() for t in pages.fig.texts)
    assert f"given 120.0 mm (--cg; its parts: {parts * 1000:.1f} mm)" in text


def _doubled_alpha(path):
    """The alpha design as a mesh whose body is exported twice, faceted otherwise (96 and 97 sides)."""
    import numpy as np
    from windtunnel import load, meshing
    design = load(EXAMPLES / "alpha.toml")
    x, r = meshing.body_profile(design)
    fins = [meshing.fin_plate(design.fins[0], a) for a in design.fins[0].fin_angles()]
    body = [meshing.revolve(x, r, 96), meshing.revolve(x, r, 97, phase=0.01)]
    path.write_bytes(meshing.stl_bytes(np.concatenate(body + fins) / 0.001))
    return path


def test_a_shell_counted_twice_keeps_the_cp_of_the_whole_rocket(run_cli, tmp_path):
    """A shell exported twice said "CP, centre of lateral area: not assessed (the model is not of a whole
    rocket)": the rocket is whole, only weighed twice. Its CP is the one shell's; the verdict says what is wrong."""
    code, out, err = run_cli("analyze", _doubled_alpha(tmp_path / "doubled.stl"), "--material", "PLA")
    assert code == 0, err
    assert "not of a whole rocket" not in out
    verdict = next(line for line in out.splitlines() if "verdict:" in line)
    assert "INCOMPLETE" in verdict and "its mass counted twice" in verdict
    cp = float(next(line for line in out.splitlines() if "CP (Barrowman)" in line).split()[2])
    one = analyze(run_cli, ROOT / "meshes" / "alpha.stl", "--material", "PLA")["cp"]
    assert cp == pytest.approx(one * 1000, abs=1.0)


def test_a_mesh_report_says_its_own_mass_method_and_fin_outline(run_cli, tmp_path):
    """A mesh's report described a design's parts ("outer minus inner solid of revolution") on its method page,
    and called its trapezoid fins "3 fins (freeform)" on page 1."""
    from pypdf import PdfReader
    pdf = tmp_path / "alpha.pdf"
    code, _, err = run_cli("report", ALPHA_STL, "--material", "PLA", "--with", ALPHA_EXTRAS, "--cg", "170", "-o", pdf)
    assert code == 0, err
    texts = [" ".join(p.extract_text().split()) for p in PdfReader(pdf).pages]
    assert "3 fins (trapezoidal)" in texts[0]
    method = next(t for t in texts if "Formulas and their sources" in t)
    assert "outer minus inner solid of revolution" not in method
    assert "exact volume integrals of its closed surface (divergence theorem" in method
    assert "the density of PLA (1240 kg/m³)" in method and "m_mesh·Δx = M·(x − CG)" in method


def test_a_mesh_fin_outline_not_four_cornered_is_said_measured():
    from windtunnel import load
    from windtunnel.present.report_summary import _fin_kind
    rocket = load(ROOT / "meshes" / "freeform.stl", material="PLA")      # six corners
    assert [_fin_kind(rocket, f) for f in rocket.fins] == ["outline measured from the mesh"]
    design = load(EXAMPLES / "freeform.toml")
    assert [_fin_kind(design, f) for f in design.fins] == [f.kind for f in design.fins]
