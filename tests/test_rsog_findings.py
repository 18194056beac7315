"""A range safety officer's and a teacher's findings (round g): a measured CG labelled as assumed, ..."""
from __future__ import annotations

from conftest import ROOT

MESH = ROOT / "meshes" / "alpha.stl"          # a bare mesh: its build, so its CG, only assumed


def test_a_cg_given_with_cg_is_not_called_assumed_by_pivot(run_cli):
    """pivot meshes/alpha.stl --cg 184mm listed "CG (launch) 184.0 mm (assumed: as solid PLA)", and its plot's legend
    and the report's angle-of-attack and Mach pages said the same, where page 1 says "given, --cg": the point was
    measured, only the mass is assumed. (The bare mesh's CG stays "assumed": test_trial_findings.)"""
    code, out, err = run_cli("pivot", MESH, "--cg", "184 mm")
    assert code == 0, err
    row = next(line for line in out.splitlines() if line.strip().startswith("CG"))
    assert row.rstrip().endswith("184.0 mm") and "assumed" not in row, row
