"""A sweep chunk's outline moments of each fin set alone on a body of several sets (a two-stage stack's), worked out
together (``alpha.keep_shadows_ahead``), against each stack's α model worked out alone."""
import tomllib

from conftest import EXAMPLES

from windtunnel.aero import alpha, lateral, lateral_chunk
from windtunnel.inputs import design
from windtunnel.studies import vary

TWO_STAGE = EXAMPLES / "two_stage.toml"


def test_the_stacks_fin_shadows_worked_out_together_are_each_stacks_own(monkeypatch):
    """``alpha.keep_shadows_ahead``: the outline moments of each fin set alone on a stack's body (a stack has two
    sets), worked out together, give each stack's α model as worked out alone, to the bit; a fin set not in the
    batch (a changed value) is worked out afresh, not served another's."""
    file = str(TWO_STAGE)
    data = tomllib.loads(TWO_STAGE.read_text())
    span, count = [vary.parse_path("stage[0].fins[0].span")], [vary.parse_path("stage[1].fins[0].count")]
    datas = [vary.apply(data, span, [f"{s} mm"]) for s in range(26, 62, 4)] + [vary.apply(data, count, [4])]
    rockets = [design.from_dict(d, file, base=TWO_STAGE.parent) for d in datas]
    fresh = [design.from_dict(d, file, base=TWO_STAGE.parent) for d in datas]
    alpha._fin_set_shadow.cache_clear()
    alone = [alpha.alpha_model(r, 0.3, lateral=lateral.lateral_area(r)) for r in fresh]
    lateral_chunk.fill(rockets)
    alpha._fin_set_shadow.cache_clear()
    alpha.keep_shadows_ahead(rockets + [None])
    def alone_again(*args):
        raise AssertionError("a shadow in the batch worked out alone")
    monkeypatch.setattr(lateral, "plate_moments", alone_again)
    together = [alpha.alpha_model(r, 0.3, lateral=lateral.lateral_area(r)) for r in rockets[:-1]]
    assert [m.terms for m in together] == [m.terms for m in alone[:-1]]
    monkeypatch.undo()
    changed = design.from_dict(vary.apply(data, span, ["63 mm"]), file, base=TWO_STAGE.parent)
    roll = lateral.lateral_area(changed).roll_angle
    assert alpha.SHADOWS_AHEAD.get((changed.body, changed.fins[0], roll)) is None   # not another's
    assert alpha.SHADOWS_AHEAD.get((changed.body, changed.fins[1], roll)) is not None   # the booster's: the same
    alpha.SHADOWS_AHEAD.keep({})
    alpha._fin_set_shadow.cache_clear()
    assert alpha.alpha_model(rockets[-1], 0.3, lateral=lateral.lateral_area(rockets[-1])).terms == alone[-1].terms
