"""Tube fin sets and pods in one another's place, as fin sets are (test_fin_overlap.py): a [[tube_fins]] or [[pod]]
table pasted twice is one set, not two summed (refused, naming the table); sets standing apart (rolled between one
another's tubes, pods on other sides) are summed; sets sharing only some places are incomplete; an OpenRocket file's
(which OpenRocket accepts) is incomplete."""
from __future__ import annotations

import copy
import tomllib
from pathlib import Path

import pytest

import windtunnel
from windtunnel.errors import InputError
from windtunnel.inputs.design import from_dict
from test_ork_components import nose, ork_xml, tube

ALPHA = Path(__file__).resolve().parents[1] / "examples" / "alpha.toml"
TUBES = {"count": 6, "length": 60, "diameter": 18, "thickness": 0.5, "material": "cardboard"}
POD = {"name": "side pods", "count": 2, "offset": 20, "roll": 90, "position": 150,
       "component": [{"kind": "nose", "length": 20, "diameter": 12, "material": "polystyrene"},
                     {"kind": "body", "length": 60, "diameter": 12, "thickness": 0.5, "material": "cardboard"}],
       "fins": [{"count": 3, "root_chord": 20, "tip_chord": 10, "span": 12, "thickness": 1.5, "material": "balsa"}]}


def tube_finned(*sets: dict) -> dict:
    """The Alpha with tube fins in place of its fins (and a nose weight): six 18 mm tubes round its 24 mm body,
    marginal at 0.97 cal."""
    data = tomllib.loads(ALPHA.read_text())
    del data["fins"]
    data["mass"].append({"name": "nose weight", "mass": 1.6, "position": 40})
    data["tube_fins"] = [copy.deepcopy(s) for s in sets]
    return data


def podded(*pods: dict) -> dict:
    data = tomllib.loads(ALPHA.read_text())
    data["pod"] = [copy.deepcopy(p) for p in pods]
    return data


def test_a_tube_fins_table_pasted_twice_is_refused_naming_it(tmp_path, run_cli):
    """Twelve 18 mm tubes cannot stand round a 24 mm body: summed as two sets they read stable, 1.04 cal, GO."""
    single = windtunnel.analyze(from_dict(tube_finned(TUBES), "tubes.toml"))
    assert single.verdict == "marginal" and single.launch_margin.calibers == pytest.approx(0.97, abs=0.005)
    with pytest.raises(InputError) as raised:
        from_dict(tube_finned(TUBES, TUBES), "tubes.toml")
    assert str(raised.value) == ("tubes.toml: tube_fins[1]: the same tubes as tube_fins[0] (same position, count and "
                                 "roll): a table pasted twice? Give each set once")
    path = tmp_path / "pasted.toml"
    text = ALPHA.read_text()
    block = "[[tube_fins]]\n" + "".join(f"{k} = {v!r}\n".replace("'", '"') for k, v in TUBES.items()) + "\n"
    path.write_text(text[:text.index("[[fins]]")] + block + block + text[text.index("[[mass]]"):])
    code, out, err = run_cli("analyze", path)
    assert code == 2 and out == ""
    assert err.strip().splitlines() == [f"windtunnel: error: {path}: tube_fins[1]: the same tubes as tube_fins[0] "
                                        "(same position, count and roll): a table pasted twice? Give each set once"]


def test_a_pasted_tube_fins_table_edited_after_is_still_in_the_same_place():
    with pytest.raises(InputError, match=r"tube_fins\[1\]: in the place of tube_fins\[0\]'s tubes .*then edited"):
        from_dict(tube_finned(TUBES, {**TUBES, "length": 50}), "tubes.toml")
    with pytest.raises(InputError, match=r"tube_fins\[1\]: in the place of tube_fins\[0\]'s tubes"):   # 18 mm tubes
        from_dict(tube_finned(TUBES, {**TUBES, "roll": 10}), "tubes.toml")          # 10° apart cross


def test_tube_sets_that_fit_between_one_another_are_summed():
    """Six 8 mm tubes and six more rolled 30° round a 24 mm body: 8.3 mm between the axes, twelve tubes that fit;
    and a set behind another at the same roll: two sets."""
    small = {**TUBES, "diameter": 8, "length": 40}
    rolled = from_dict(tube_finned(small, {**small, "roll": 30}), "tubes.toml")
    assert not rolled.incomplete and len(rolled.tube_fins) == 2
    behind = from_dict(tube_finned(small, {**small, "position": 150}), "tubes.toml")
    assert not behind.incomplete


def test_tube_sets_sharing_some_places_are_incomplete():
    rocket = from_dict(tube_finned({**TUBES, "count": 3}, {**TUBES, "diameter": 10}), "tubes.toml")
    (reason,) = rocket.incomplete
    assert reason == ("tube_fins[0] and tube_fins[1] overlap, 3 of the 6 tubes of tube_fins[1] crossing one of "
                      "tube_fins[0]: one part there, which the sum of two sets would count twice")
    assert windtunnel.analyze(rocket).verdict == "incomplete"


def test_a_pod_table_pasted_twice_is_refused_and_pods_apart_are_summed():
    with pytest.raises(InputError) as raised:
        from_dict(podded(POD, {**POD, "name": "side pods 2"}), "pods.toml")
    assert str(raised.value) == ("pods.toml: pod[1]: the same pods as pod[0] (same position, offset, count and roll): "
                                 "a table pasted twice? Give each set once")
    with pytest.raises(InputError, match=r"pod\[1\]: in the place of pod\[0\]'s pods .*then edited"):
        from_dict(podded(POD, {**POD, "offset": 22}), "pods.toml")   # 2 mm out: the 12 mm bodies still cross
    apart = from_dict(podded(POD, {**POD, "roll": 0}), "pods.toml")   # four pods round the body
    assert not apart.incomplete and windtunnel.analyze(apart).verdict != "incomplete"
    some = from_dict(podded(POD, {**POD, "count": 4}), "pods.toml")   # two of the four in the two's place
    (reason,) = some.incomplete
    assert reason.startswith("pod[0] and pod[1] overlap, 2 of the 4 pods of pod[1] crossing one of pod[0]")


def test_pods_of_fins_alone_on_one_axis_are_one_set():
    """OpenRocket's phantom body: a pod of fins only. Two on one axis with their fins in one place are refused;
    with their fins rolled apart they are two sets of fins there. (30 mm out: at 20 the fin rolled 180° ran 4 mm
    into the 12 mm radius body, pod_place.py.)"""
    fins_only = {"name": "stabiliser", "count": 1, "offset": 30, "position": 230,
                 "fins": [{"count": 2, "root_chord": 20, "tip_chord": 10, "span": 12, "thickness": 1.5,
                           "material": "balsa", "position": 230}]}
    with pytest.raises(InputError, match=r"pod\[1\]: the same pods as pod\[0\]"):
        from_dict(podded(fins_only, fins_only), "pods.toml")
    rolled = copy.deepcopy(fins_only)
    rolled["fins"][0]["roll"] = 90
    assert not from_dict(podded(fins_only, rolled), "pods.toml").incomplete


TUBE_FINSET = ("<tubefinset><name>{name}</name><fincount>6</fincount><axialoffset method='bottom'>0</axialoffset>"
               "<material type='bulk' density='900'>P</material><radius>auto</radius><length>0.07</length>"
               "<thickness>0.0004</thickness></tubefinset>")
PODSET = ("<podset><name>{name}</name><instancecount>2</instancecount><radiusoffset method='relative'>0"
          "</radiusoffset><axialoffset method='bottom'>0</axialoffset><subcomponents>"
          + tube(name="Pod body", length=0.1, radius="0.01") + "</subcomponents></podset>")


@pytest.mark.parametrize("part, kind", [(TUBE_FINSET, "tube fins"), (PODSET, "pods")])
def test_an_ork_with_a_tube_fin_set_or_a_pod_set_twice_is_incomplete(tmp_path, part, kind):
    path = tmp_path / "twice.ork"
    path.write_text(ork_xml(nose() + tube(children=part.format(name="A") + part.format(name="A copy"))),
                    encoding="utf-8")
    twice = windtunnel.load(path)
    (reason,) = twice.incomplete
    member = "tubes" if kind == "tube fins" else kind
    assert reason == (f"the {kind} 'A' and the {kind} 'A copy' are the same {member} in the same place (position, "
                      f"{'offset, ' if kind == 'pods' else ''}count and roll): one set given twice: one part there, "
                      "which the sum of two sets would count twice")
    assert windtunnel.analyze(twice).verdict == "incomplete"
    with pytest.raises(InputError, match=f"{kind} 'A copy': in the place of the {kind} 'A' .*gives them once"):
        windtunnel.export(twice, tmp_path / "twice.toml")   # read back, the design would be refused
    path.write_text(ork_xml(nose() + tube(children=part.format(name="A"))), encoding="utf-8")
    assert not windtunnel.load(path).incomplete


def test_one_set_of_more_tubes_than_fit_round_the_body_is_no_go():
    """Twelve 18 mm tubes in one [[tube_fins]] table round a 24 mm body, where seven fit (neighbours' axes 2R sin(π/n)
    apart, R = 21 mm): their lift summed tube by tube counts the places they share twice. Seven touch, and pass."""
    from windtunnel.checks import assess
    for count, fails in ((12, True), (7, False), (6, False)):
        rocket = from_dict(tube_finned({**TUBES, "count": count}), str(ALPHA), ALPHA.parent)
        found = [c for c in assess(windtunnel.analyze(rocket)).checks if c.name == "fins" and "tubes of" in c.message]
        assert bool(found) == fails, (count, found)
        if fails:
            assert found[0].status == "fail" and "The 12 tubes of" in found[0].message and "where 7 fit" in \
                found[0].message, found
