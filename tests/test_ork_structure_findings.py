"""A tester's edited OpenRocket files that were read as another rocket, each read now as OpenRocket reads it or
refused: a configuration switching a stage off, a motor off the axis, a nose weight ahead of the tip, cluster names
OpenRocket does not know, two configurations marked default, side boosters kept on, a lug past the tail, and the
small ones (a ring of no wall, a freeform fin dipping into the body, no fin count, UTF-16, a staging refusal in
batch)."""
from __future__ import annotations

import codecs
from pathlib import Path

import pytest

from windtunnel import load
from windtunnel.errors import InputError, NotCovered
from windtunnel.inputs import stage_count, staged
from windtunnel.inputs.ork import container

REFERENCE = Path(__file__).parent / "data" / "ork"
TWO_STAGE = REFERENCE / "two-stage-high-power-rocket.ork"
SIMPLE = REFERENCE / "a-simple-model-rocket.ork"


def edited(tmp_path, reference: Path, *changes: tuple[str, str], count: int = 1, name: str = "edited.ork",
           after: str = "") -> Path:
    """The reference file as plain XML with each (old, new) text replaced ``count`` times (0: all) after the text
    ``after``, the old text required to be there (as the tester's mk.py made the variants)."""
    text = container.read_xml_bytes(reference).decode("utf-8")
    head, anchor, text = text.partition(after) if after else ("", "", text)
    for old, new in changes:
        assert old in text, old
        text = text.replace(old, new, count) if count else text.replace(old, new)
    path = tmp_path / name
    path.write_text(head + anchor + text, encoding="utf-8")
    return path


def config2_booster_off(tmp_path, number: str = "1") -> Path:
    """The two-stage file with its second configuration's stage ``number`` (OpenRocket's, from 0) switched off."""
    return edited(tmp_path, TWO_STAGE, (f'<stage number="{number}" active="true"/>',
                                        f'<stage number="{number}" active="false"/>'),
                  after='configid="fadeeef3-4aa4-49e9-9581-71e14fa91c14">', name="inactive.ork")


def test_a_configuration_that_switches_the_booster_off_flies_the_sustainer_alone(tmp_path):
    """OpenRocket flies a configuration without the stages it switches off: the booster off leaves the sustainer on
    the pad (1.43 cal, NO-GO), which was judged as the whole stack (2.09 cal, GO) with only a warning."""
    path = config2_booster_off(tmp_path)
    rocket = load(path, config="2")
    stack = load(path, config="2", stage=2)
    assert rocket.name.endswith("(stage 1 of 2: Sustainer)")
    assert rocket.length == pytest.approx(load(path, config="2", stage=1).length)
    assert rocket.length < stack.length - 0.5
    # (its I59WN-P lights at a burnout below, and none is below: OpenRocket lights nothing, staging.unlit_on_pad)
    assert rocket.motor is None and "no motor lights on the pad" in rocket.unlit and rocket.upper_motors == 0
    assert any("switches off stage 2 (Booster): analysed as OpenRocket flies it, stage 1 (Sustainer)" in w
               for w in rocket.warnings)
    assert any("analysed are stages 1–2, as --stage asks (OpenRocket flies 1 (Sustainer))" in w
               for w in stack.warnings)
    assert stage_count(path, "2") == 1 and stage_count(path) == 2   # its first configuration flies both
    assert not staged.flies_staged(path, "2") and staged.flies_staged(path)


def test_a_configuration_switching_off_the_top_stage_is_refused_unless_stage_says_which(tmp_path):
    path = config2_booster_off(tmp_path, number="0")
    with pytest.raises(InputError) as error:
        load(path, config="2")
    assert error.value.field == "config"   # (windtunnel.load names its argument)
    assert "switches off stage 1 (Sustainer), flying 2 (Booster) below it" in error.value.message
    assert load(path, config="2", stage=2).motor is not None


def test_the_analyze_command_judges_the_stage_the_configuration_flies(tmp_path, run_cli):
    code, out, _ = run_cli("analyze", str(config2_booster_off(tmp_path)), "--config", "2", "--json")
    import json
    data = json.loads(out)
    assert data["launch"]["margin_cal"] == pytest.approx(1.43, abs=0.01)
    assert data["ready"] == "no-go"
    assert not data.get("configurations")


def test_a_motor_mount_off_the_axis_gives_no_verdict(tmp_path):
    """A single mount 25 mm off the axis (<radialposition>) fires its thrust off it: GO in silence, where an
    off-axis pod is incomplete."""
    path = edited(tmp_path, TWO_STAGE, ("<radialposition>0.0</radialposition>",
                                        "<radialposition>0.025</radialposition>"),
                  after="<name>Booster motor mount</name>")
    rocket = load(path)
    reason = next(r for r in rocket.incomplete if "off the rocket's axis" in r)
    assert "fires 25 mm off the rocket's axis" in reason and "N·m" in reason
    assert load(TWO_STAGE).incomplete == ()


def test_a_nose_weight_ahead_of_the_tip_is_refused(tmp_path):
    """30 g at top -0.15 in the nose lay 145 mm ahead of the tip: OVERSTABLE 3.13 cal and GO (0.92 and NO-GO in
    the nose), and export wrote a design file windtunnel refuses."""
    weight = ("<masscomponent><name>Nose weight</name><axialoffset method=\"top\">{0}</axialoffset><position "
              "type=\"top\">{0}</position><packedlength>0.01</packedlength><packedradius>0.005</packedradius><mass>"
              "0.03</mass></masscomponent>")
    nose_end = "</nosecone>"
    ahead = edited(tmp_path, SIMPLE, (nose_end, f"<subcomponents>{weight.format(-0.15)}</subcomponents>{nose_end}"))
    with pytest.raises(InputError) as error:
        load(ahead)
    assert error.value.field == "masscomponent 'Nose weight'.axialoffset"
    assert "'Nose weight' has its CG 145 mm ahead of the nose tip, outside the rocket" in error.value.message
    inside = edited(tmp_path, SIMPLE, (nose_end, f"<subcomponents>{weight.format(0.02)}</subcomponents>{nose_end}"),
                    name="inside.ork")
    assert any(m.name == "Nose weight" for m in load(inside).masses)


@pytest.mark.parametrize("placement,refused", [(('method="bottom">0.1', 'type="bottom">0.1'), True),
                                               (('method="middle">0.0', 'type="middle">0.0'), False)])
def test_a_launch_lug_past_the_tail_is_refused(tmp_path, placement, refused):
    """A lug 100 mm behind the tail was the rail exit's guide (17.4 m/s for 16.0): it guides nothing."""
    method, position = placement
    path = edited(tmp_path, SIMPLE, ('<axialoffset method="middle">0.0</axialoffset>\n'
                                     '                <position type="middle">0.0</position>',
                                     f'<axialoffset {method}</axialoffset>\n'
                                     f'                <position {position}</position>'))
    if not refused:
        assert load(path).lugs
        return
    with pytest.raises(InputError) as error:
        load(path)
    assert "'Launch lug' reaches 100 mm behind the aft end" in error.value.message
    assert "a lug off the body guides nothing on the rail" in error.value.message


def test_the_second_of_two_lugs_past_the_tail_is_refused(tmp_path):
    path = edited(tmp_path, SIMPLE, ("<instancecount>1</instancecount>\n                <instanceseparation>0.0",
                                     "<instancecount>2</instancecount>\n                <instanceseparation>0.2"))
    with pytest.raises(InputError, match="'Launch lug 2' reaches 67.5 mm behind the aft end"):
        load(path)


def test_an_interstage_coupler_reaching_into_the_stage_above_is_no_slip(tmp_path):
    """The booster's interstage coupler reaches 19 mm into the sustainer: the booster by itself (a spent stage, or
    the stages a configuration flies) holds it outside its own tubes, as it is built."""
    from windtunnel.inputs.ork.load import stack
    phases, parts, _ = stack(TWO_STAGE)
    assert len(parts) == 1 and parts[0].length > 0


def _cluster(tmp_path, layout: str, radius: str = "0.0125"):
    from test_ork_components import MOUNT, nose, ork_xml, tube
    inner = ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset>"
             "<material type='bulk' density='700'>P</material><length>0.07</length><outerradius>0.009"
             f"</outerradius><thickness>0.0005</thickness><clusterconfiguration>{layout}</clusterconfiguration>"
             + MOUNT.format(overhang=0, designation="C6", delay="3") + "</innertube>")
    path = tmp_path / f"{layout}.ork"
    path.write_text(ork_xml(nose() + tube(children=inner, radius=radius)), encoding="utf-8")
    return path


@pytest.mark.parametrize("layout", ["7-ring", "triple", "3-rnig", "quad", "3-RING"])
def test_a_cluster_name_openrocket_does_not_know_is_one_motor(tmp_path, layout):
    """OpenRocket matches the name exactly among its layouts and otherwise keeps one motor, warning; a "7-ring"
    was 7×C6 "fitting" a 25 mm rocket's mount, no fit check made."""
    rocket = load(_cluster(tmp_path, layout))
    assert rocket.motor.count == 1 and rocket.motor.motor.designation == "C6"
    assert any(f"cluster configuration {layout!r} is not one of OpenRocket's" in w and "Illegal cluster" in w
               for w in rocket.warnings)


@pytest.mark.parametrize("layout,count", [("9-grid", 9), ("9-star", 9), ("5-star", 6)])
def test_every_cluster_openrocket_knows_is_fitted_to_its_tube(tmp_path, layout, count):
    with pytest.raises(InputError, match=f"the {count} mount tubes of 18 mm in a {layout}"):
        load(_cluster(tmp_path, layout))
    assert load(_cluster(tmp_path, layout, radius="0.08")).motor.count == count


def test_of_two_configurations_marked_default_the_last_is_and_both_are_said(tmp_path):
    path = edited(tmp_path, SIMPLE, ('<motorconfiguration configid="da326836-0959-4c94-bcd5-49dee07235a4">',
                                     '<motorconfiguration configid="da326836-0959-4c94-bcd5-49dee07235a4" '
                                     'default="true">'))
    rocket = load(path)
    chosen = rocket.motor_configuration
    assert chosen.number == 4 and chosen.default[0] == 4 and rocket.motor.motor.designation == "C6"
    assert any(w.startswith("the file marks 2 configurations default (1 [A8-3], 4 [C6-5])") for w in rocket.warnings)
    from windtunnel.inputs.ork.load import configurations
    assert [c["number"] for c in configurations(path) if c["default"]] == [4]


def test_side_boosters_kept_on_past_their_separation_give_no_verdict(tmp_path):
    boosters = ("<parallelstage><name>Side boosters</name><instancecount>2</instancecount><radiusoffset "
                "method=\"surface\">0.0</radiusoffset><axialoffset method=\"bottom\">0.0</axialoffset>"
                "<separationevent>{event}</separationevent><subcomponents><nosecone><name>SB nose</name><length>0.03"
                "</length><thickness>0.002</thickness><shape>ogive</shape><aftradius>0.01</aftradius></nosecone>"
                "<bodytube><name>SB tube</name><length>0.1</length><thickness>0.0005</thickness><radius>0.01"
                "</radius></bodytube></subcomponents></parallelstage>")
    fins = "<trapezoidfinset>"
    dropped = load(edited(tmp_path, SIMPLE, (fins, boosters.format(event="burnout") + fins)))
    assert any("side boosters that OpenRocket drops at burnout are kept on here" in r
               for r in dropped.incomplete)
    kept = load(edited(tmp_path, SIMPLE, (fins, boosters.format(event="never") + fins), name="kept.ork"))
    assert not any("side boosters" in r for r in kept.incomplete)


def test_a_ring_of_no_wall_a_fin_below_its_root_and_no_fin_count_are_said(tmp_path):
    from test_ork_components import nose, ork_xml, tube
    ring = ("<centeringring><name>Ring</name><axialoffset method='top'>0.1</axialoffset><length>0.005</length>"
            "<outerradius>0.005</outerradius><innerradius>0.01</innerradius></centeringring>")
    fins = ("<trapezoidfinset><name>Fins</name><rootchord>0.05</rootchord><tipchord>0.03</tipchord>"
            "<sweeplength>0.02</sweeplength><height>0.03</height><thickness>0.003</thickness></trapezoidfinset>")
    path = tmp_path / "r.ork"
    path.write_text(ork_xml(nose() + tube(children=ring + fins)), encoding="utf-8")
    rocket = load(path)
    assert any(w.startswith("Ring: its inner radius 10 mm is larger than its outer radius 5 mm") for w in
               rocket.warnings)
    assert any(w.startswith("Fins: no <fincount> or <instancecount> in the file; OpenRocket's default 3 used")
               for w in rocket.warnings)
    below = fins.replace("<trapezoidfinset>", "<freeformfinset>").replace("</trapezoidfinset>", "</freeformfinset>")
    below = below.replace("<rootchord>", '<finpoints><point x="0" y="0"/><point x="0.025" y="0.03"/><point '
                          'x="0.076" y="0.03"/><point x="0.06" y="-0.01"/><point x="0.05" y="0"/></finpoints>'
                          '<fincount>3</fincount><rootchord>')
    path.write_text(ork_xml(nose() + tube(children=below)), encoding="utf-8")
    with pytest.raises(InputError, match=r"a point lies inside the body, y < 0 \(x = 60 mm, y = -10 mm"):
        load(path)


@pytest.mark.parametrize("bom,codec", [(codecs.BOM_UTF16_LE, "utf-16-le"), (codecs.BOM_UTF16_BE, "utf-16-be")])
def test_a_utf16_file_whose_declaration_says_utf8_is_read_by_its_byte_order_mark(tmp_path, bom, codec):
    text = container.read_xml_bytes(SIMPLE).decode("utf-8")
    assert text.startswith("<?xml version='1.0' encoding='utf-8'?>")
    path = tmp_path / "utf16.ork"
    path.write_bytes(bom + text.encode(codec))
    assert load(path).length == pytest.approx(load(SIMPLE).length)


def test_a_staging_refusal_is_said_in_batch_as_a_case_not_covered(tmp_path, run_cli):
    """The booster separating 3 s after the sustainer lights: analyze refuses it in one line, and batch said it was a
    bug (an internal error)."""
    path = edited(tmp_path, TWO_STAGE, ("<separationdelay>0.0</separationdelay>",
                                        "<separationdelay>3.0</separationdelay>"), count=0)
    from windtunnel.studies.rows import failure
    assert failure(NotCovered("x")) == "not assessed: x"
    code, out, err = run_cli("batch", str(path), "--workers", "1", "--json")
    import json
    row = json.loads(out)["rows"][0]
    assert row["error"].startswith("not assessed: the Booster separates 3.00 s after the Sustainer motor ignites")
    assert code == 2   # its one file not analysed, as analyze exits on it (the row holds why)
