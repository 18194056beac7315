"""A sweep chunk's drag worked out together gives each table and body its own numbers to the bit: drag tables sharing
their grid corners (``body.SharedCorners``), and the rail's build-up and motor on columns (``body.RailRows``), in a
mix of models that stack, others that do not (a polished, laminar one; a measured C_D) and rockets of other motors."""
import tomllib

import numpy as np

from conftest import EXAMPLES

from windtunnel.flight import body, drag
from windtunnel.flight.vehicle import vehicle_of
from windtunnel.flight.wind import CALM
from windtunnel.inputs import design
from windtunnel.studies import vary

ALPHA = EXAMPLES / "alpha.toml"
TWO_STAGE = EXAMPLES / "two_stage.toml"


def _rockets(path, field: str, values: list) -> list:
    data = tomllib.loads(path.read_text())
    at = [vary.parse_path(field)]
    return [design.from_dict(vary.apply(data, at, [v]), str(path), path.parent) for v in values]


def _models() -> list:
    """Models of one structure: Alpha's of other fin spans, one of four fins, and staged stacks of other lengths (their
    lugs' bores at other Reynolds numbers); and models that share with none: square edges (alone in their structure),
    polished (laminar), a measured C_D."""
    alphas = _rockets(ALPHA, "fins[0].span", [f"{s} mm" for s in range(30, 75, 5)])
    alphas += _rockets(ALPHA, "fins[0].count", [4])
    stacks = _rockets(TWO_STAGE, "stage[0].component[1].length", [f"{s} mm" for s in range(200, 280, 10)])
    return ([drag.build(r) for r in alphas + stacks]
            + [drag.build(alphas[0], fin_section="square"), drag.build(alphas[0], finish="polished"),
               drag.constant(alphas[0], 0.5)])


def test_shared_corners_and_cells_are_each_tables_own():
    models = _models()
    tables = [body.DragTable(m.cd) for m in models]
    body.SharedCorners.share(tables)
    groups = [t.shared for t in tables]
    assert groups[0] is not None and groups[:18] == [groups[0]] * 18 and groups[18:] == [None] * 3
    corners = [(0, 0), (3, 150), (30, 290), (85, 330), (120, 360), (int(drag.MAX_MACH * 100) + 5, 400)]
    for model, table in zip(models, tables):
        fresh = body.DragTable(model.cd)
        for i, j in corners:
            assert table._at(i, j) == fresh._at(i, j) == model.cd(i * fresh.MACH_STEP, 10.0 ** (j * fresh.LOG_RE_STEP))
            if table.shared is not None:
                cell = table.shared.cells(i, j)[:, table.row].tolist()
                assert cell == list(fresh.cell(i, j)) == list(table.cell(i, j))


def test_rail_rows_are_each_bodys_rail():
    """Bodies whose build-ups stack and others, of three motors (one with a mass table), at rest, creeping off the
    pad, at speed, past Mach 0.8 (its C_D the body's own), and after burnout (its thrust and mass its own)."""
    rockets = _rockets(ALPHA, "fins[0].span", [f"{s} mm" for s in range(30, 75, 5)])
    rockets += _rockets(ALPHA, "motor.designation", ["C6-5", "D12-5"])
    models = [drag.build(r) for r in rockets] + [drag.build(rockets[0], finish="polished"),
                                                 drag.constant(rockets[0], 0.5)]
    rockets += rockets[:2]
    bodies = [body.RigidBody(r, vehicle_of(r, drag=m), CALM) for r, m in zip(rockets, models)]
    lean = (0.0, 0.0871557, 0.9961947)
    directions = [lean if n % 2 else (0.0, 0.0, 1.0) for n in range(len(bodies))]
    rows = body.RailRows(bodies, directions)
    assert [len(members) for members, _ in rows.stacks] == [11]
    n = len(bodies)
    speeds = np.linspace(0.0, 60.0, n)
    speeds[3], speeds[5] = 1e-3, 300.0
    for t in (np.linspace(0.0, 0.5, n), np.full(n, 0.05), np.linspace(0.2, 9.0, n)):
        s = np.zeros((12, n))
        s[:3] = np.array(directions).T * speeds * 0.01
        s[3:6] = np.array(directions).T * speeds
        s[6:9] = np.array(directions).T
        columns = rows(t, s).T.tolist()
        alpha, airspeed, a = rows.seen
        for k, (b, u) in enumerate(zip(bodies, directions)):
            assert columns[k] == b.rail(float(t[k]), s[:, k].tolist(), *u)
            assert (alpha[k], airspeed[k], a[k]) == b.last
