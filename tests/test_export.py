"""``windtunnel export``: watertight meshes of design files, checked with trimesh (an independent reader)."""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import mass as mass_mod
from windtunnel.model import Structure

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted((ROOT / "examples").glob("*.toml"))


def solid_volume(design) -> float:
    """The design's volume from mass.py's own integrals: every part a solid of density 1."""
    one = Structure(density=1.0)
    solid = dataclasses.replace(
        design, body=tuple(dataclasses.replace(s, structure=one) for s in design.body),
        fins=tuple(dataclasses.replace(f, structure=one) for f in design.fins),
        lugs=tuple(dataclasses.replace(g, structure=one) for g in design.lugs), masses=(), motor=None)
    return sum(p.mass for p in mass_mod.structure_parts(solid))


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.stem)
def test_export_is_watertight_and_holds_the_designs_volume(example, tmp_path, run_cli):
    import trimesh

    out = tmp_path / "r.stl"
    code, stdout, err = run_cli("export", example, "-o", out)
    assert code == 0, err
    assert out.stat().st_size < 3_000_000
    assert out.read_bytes()[:5].lower() != b"solid"                # binary
    mesh = trimesh.load(out, force="mesh")
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert mesh.volume > 0
    design = windtunnel.load(example)
    assert mesh.volume * 1e-9 == pytest.approx(solid_volume(design), rel=2e-3)   # mm³ → m³
    assert mesh.bounds[1][0] - mesh.bounds[0][0] == pytest.approx(design.length * 1000, rel=1e-6)
    assert f"{len(mesh.faces)} triangles" in stdout


def test_units_option_scales_the_coordinates(tmp_path, run_cli):
    import trimesh

    out = tmp_path / "r.stl"
    assert run_cli("export", EXAMPLES[0], "-o", out, "--units", "in")[0] == 0
    length = np.ptp(trimesh.load(out, force="mesh").vertices[:, 0])
    assert length == pytest.approx(windtunnel.load(EXAMPLES[0]).length / 0.0254, rel=1e-6)


@pytest.mark.parametrize("suffix", [".obj", ".ply"])
def test_other_mesh_formats(tmp_path, run_cli, suffix):
    import trimesh

    out = tmp_path / f"r{suffix}"
    code, _, err = run_cli("export", EXAMPLES[0], "-o", out)
    assert code == 0, err
    mesh = trimesh.load(out, force="mesh")
    assert mesh.is_watertight
    assert mesh.volume * 1e-9 == pytest.approx(solid_volume(windtunnel.load(EXAMPLES[0])), rel=2e-3)


def test_toml_output_goes_to_the_design_writer(tmp_path, run_cli):
    out = tmp_path / "copy.toml"
    code, _, err = run_cli("export", EXAMPLES[0], "-o", out)
    try:
        import windtunnel.design_writer  # noqa: F401
    except ImportError:
        assert code == 2 and "not available" in err and not out.exists()
        return
    assert code == 0, err
    again = windtunnel.analyze(windtunnel.load(out))
    ref = windtunnel.analyze(windtunnel.load(EXAMPLES[0]))
    assert again.aero.cp == pytest.approx(ref.aero.cp, rel=1e-6)


def test_bad_output_and_design(tmp_path, run_cli):
    code, _, err = run_cli("export", EXAMPLES[0], "-o", tmp_path / "r.png")
    assert code == 2 and "unknown output type" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "r.png").exists()
    code, _, err = run_cli("export", tmp_path / "missing.toml", "-o", tmp_path / "r.stl")
    assert code == 2 and "no such file" in err
    assert list(tmp_path.iterdir()) == []                        # nothing half-written left behind


def test_bundled_meshes_are_the_exports_of_the_examples(tmp_path, run_cli):
    """meshes/<example>.stl are this command's output for examples/<example>.toml (regenerate if this fails)."""
    for example in EXAMPLES:
        bundled = ROOT / "meshes" / f"{example.stem}.stl"
        assert bundled.exists(), bundled
        out = tmp_path / bundled.name
        assert run_cli("export", example, "-o", out)[0] == 0
        # Numerically, not byte for byte: sin/cos may differ in the last bit between CPUs and numpy builds.
        from windtunnel.inputs.mesh.read import read
        fresh, _, _ = read(out)
        stored, _, _ = read(bundled)
        assert fresh.shape == stored.shape, bundled
        assert np.abs(fresh - stored).max() < 1e-3, bundled      # mm


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.stem)
def test_bundled_mesh_analyses_from_the_cli(example, run_cli):
    code, out, err = run_cli("analyze", ROOT / "meshes" / f"{example.stem}.stl")
    assert code == 0, err
    assert "assumed mm" in out and "verdict" in out


def test_a_cluster_is_not_written_as_one_motor(run_cli, tmp_path):
    """An .ork's 2 × C6 cluster was refused as "2×C6 cannot be named in a design file (not a bundled motor nor the
    first motor of its .eng file)": it is the cluster that a design's one [motor] cannot hold."""
    from test_ork_components import MOUNT, nose, ork_xml, tube
    cluster = ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset>"
               "<material type='bulk' density='700'>P</material><length>0.07</length><outerradius>0.0095"
               "</outerradius><thickness>0.0005</thickness><clusterconfiguration>double</clusterconfiguration>"
               + MOUNT.format(overhang=0, designation="C6", delay="3") + "</innertube>")
    path = tmp_path / "cluster.ork"
    path.write_text(ork_xml(nose() + tube(children=cluster)), encoding="utf-8")
    code, out, err = run_cli("export", path, "-o", tmp_path / "c.toml")
    assert code == 2 and out == "" and not (tmp_path / "c.toml").exists()
    assert err.strip().endswith("motor: a cluster of 2 × C6 cannot be written in a design file, whose [motor] is one "
                                "motor: analyze and fly the .ork")


def test_an_ork_parachutes_deploy_delay_survives_the_export(run_cli, tmp_path):
    """epr1's parachute opens 3 s after its charge (<deploydelay>3.0</deploydelay>): the exported design dropped the
    delay and its checks read a deployment at 28.9 m/s, 2.7 s early, where the .ork's read 3.1 m/s."""
    from test_realmesh import REAL
    ork = REAL / "epr1_rocket.ork"
    if not ork.exists():
        pytest.skip("the shared reference files are not here")
    out = tmp_path / "epr1.toml"
    assert run_cli("export", ork, "-o", out)[0] == 0
    assert windtunnel.load(out).recovery.deploy_delay == windtunnel.load(ork).recovery.deploy_delay == 3.0
    from windtunnel.checks import assess
    checks = [{c.name: (c.status, c.value) for c in assess(windtunnel.analyze(windtunnel.load(p))).checks
               if c.name in ("deployment_speed", "ejection_delay")} for p in (ork, out)]
    assert checks[0] == checks[1] and len(checks[0]) == 2


def test_an_ork_freeform_outline_exports_without_its_float_noise(run_cli, tmp_path):
    """OpenRocket writes a double's noise (the two-stage example's offsets of -2.47e-17 m): a freeform fin's root
    ending at y = -1.39e-17 m read as the trapezoid it is, but export wrote [50.8, -1.38777878078e-14] mm, which
    the design reader refuses ("1.38778e-17 m is outside 1e-05–150 m"). The noise is written 0: the design file
    reads back the .ork's fins."""
    import re
    import zipfile
    with zipfile.ZipFile(ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork") as z:
        text = z.read("rocket.ork").decode("utf-8")
    points = ('<finpoints><point x="0" y="0"/><point x="0.0254" y="0.03"/><point x="0.0762" y="0.03"/>'
              '<point x="0.0508" y="-1.3877787807814457E-17"/></finpoints>')
    fins = re.search(r"<trapezoidfinset>.*?</trapezoidfinset>", text, re.S).group(0)
    freeform = re.sub(r"<rootchord>.*?</height>", "", fins, flags=re.S).replace("trapezoidfinset", "freeformfinset")
    ork = tmp_path / "noise.ork"
    ork.write_text(text.replace(fins, freeform.replace("<filletmaterial", points + "<filletmaterial", 1)),
                   encoding="utf-8")
    out = tmp_path / "noise.toml"
    assert run_cli("export", ork, "-o", out)[0] == 0
    assert "[50.8, 0.0]]" in out.read_text(encoding="utf-8")
    read, written = windtunnel.load(ork), windtunnel.load(out)
    assert np.allclose(written.fins[0].planform, read.fins[0].planform, atol=1e-12)


def test_a_plugged_single_use_motor_is_refused_for_what_it_is(run_cli, tmp_path):
    """An .ork flying the Estes C6 with OpenRocket's delay "none" (plugged) was refused as "C6 cannot be named in a
    design file (not a bundled motor nor the first motor of its .eng file)": it is bundled; what a design file
    cannot say is a single-use motor plugged (its delay = "P" is a reload's or a motor sold plugged)."""
    import zipfile
    with zipfile.ZipFile(ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork") as z:
        text = z.read("rocket.ork").decode("utf-8")
    ork = tmp_path / "plugged.ork"
    ork.write_text(text.replace("<delay>5.0</delay>", "<delay>none</delay>"), encoding="utf-8")
    code, out, err = run_cli("export", ork, "-o", tmp_path / "plugged.toml")
    assert code == 2 and "not a bundled motor" not in out + err
    assert "motor: the Estes C6 is flown plugged (an .ork's delay 'none'), which a design file cannot say (the C6 " \
           "is a single-use motor made with 0, 3, 5, 7 s delays, not plugged" in out + err


def test_an_empty_or_folder_output_is_named_so_not_an_unknown_type(run_cli, tmp_path):
    """``export -o ""`` and ``-o folder/`` read "unknown output type ''" (the suffix of "." and of a folder): the
    README's "Writing" promises "the path is empty" and a folder named as one, as report and demo say."""
    code, out, err = run_cli("export", ROOT / "examples" / "alpha.toml", "-o", "")
    assert code == 2 and "the path is empty" in err and "unknown output type" not in err
    code, out, err = run_cli("export", ROOT / "examples" / "alpha.toml", "-o", f"{tmp_path}/")
    assert code == 2 and "directory" in err and "unknown output type" not in err
