"""Findings of the second fix round on real CAD exports (r2mesh): an ASCII STL whose words are separated by tabs
or runs of spaces read as "0 facets"."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from windtunnel import meshing
from windtunnel.inputs.mesh import read as mesh_read

ROOT = Path(__file__).resolve().parents[1]
REAL = ROOT.parent / "shared" / "reference" / "realmesh"
if not REAL.is_dir():
    REAL = ROOT.parent.parent / "shared" / "reference" / "realmesh"


def _ascii(triangles: np.ndarray, gap: bytes, end: bytes, indent: bytes, upper: bool) -> bytes:
    """``triangles`` as ASCII STL with ``gap`` between every two words, ``end`` line ends, ``indent`` before each
    line, the keywords upper case if ``upper`` (as exporters write them)."""
    def line(*words: str) -> bytes:
        return indent + gap.join((w.upper() if upper and w.isalpha() else w).encode() for w in words) + end
    out = [line("solid", "probe")]
    for tri in triangles:
        out.append(line("facet", "normal", "0", "0", "0"))
        out.append(line("outer", "loop"))
        out += [line("vertex", *(f"{v:.6f}" for v in corner)) for corner in tri]
        out += [line("endloop"), line("endfacet")]
    out.append(line("endsolid", "probe"))
    return b"".join(out)


@pytest.mark.parametrize("gap, end, indent, upper", [
    (b"\t", b"\n", b"", False), (b"  ", b"\r\n", b"  ", False), (b" \t ", b"\n", b"\t", True),
    (b" ", b"\r\n", b"    ", True)])
def test_an_ascii_stl_reads_with_any_whitespace_between_its_words(tmp_path, gap, end, indent, upper):
    """rt_demo written with a tab between "facet" and "normal" was refused: "malformed ASCII STL: 0 facets but
    49152 readable vertex lines" (the facets were counted as the bytes "facet normal"). STL's words are separated
    by any whitespace; the independent number: the same triangles read from a binary STL."""
    tris = meshing.revolve([0.0, 0.0, 0.3, 0.35], [0.0, 0.02, 0.02, 0.0], 24) * 1000.0
    binary = tmp_path / "b.stl"
    binary.write_bytes(meshing.stl_bytes(tris))
    text = tmp_path / "a.stl"
    text.write_bytes(_ascii(tris, gap, end, indent, upper))
    want, _, _ = mesh_read.read(binary)
    got, kind, _ = mesh_read.read(text)
    assert kind == "ASCII STL"
    assert got.shape == want.shape
    assert np.allclose(got, want, atol=1e-5)

