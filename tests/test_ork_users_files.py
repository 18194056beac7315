"""OpenRocket files as users make them: a motor modelled as a mass component (inputs/ork/motor_like.py)."""
import re
from pathlib import Path

import pytest

from test_ork_findings import _ork   # (a copy of the simple rocket, its rocket.ork edited)
from windtunnel.inputs.ork.motor_like import named_like_a_motor

SIMPLE = Path(__file__).parent / "data" / "ork" / "a-simple-model-rocket.ork"


def _motor_as_mass(text: str) -> str:
    """The wadding made a 24.5 g "Estes C6-5 motor" at the motor's station, as a user models a motor."""
    return (text.replace("<name>Wadding</name>", "<name>Estes C6-5 motor</name>")
            .replace("<mass>0.002</mass>", "<mass>0.0245</mass>")
            .replace('<axialoffset method="top">0.08</axialoffset>', '<axialoffset method="top">0.235</axialoffset>')
            .replace('<position type="top">0.08</position>', '<position type="top">0.235</position>'))


@pytest.mark.parametrize("name, like", [("Estes C6-5 motor", True), ("D12-0", True), ("H128W-14", True),
                                        ("Engine", True), ("Motor (dummy)", True), ("B6-P", True),
                                        ("Engine block weight", False), ("Motor mount ballast", False),
                                        ("Nose weight", False), ("Altimeter", False), ("Payload A2", False),
                                        # Estes' mini motors' T; a place numbered like a designation is a label
                                        ("1/2A3-4T", True), ("A10-3T motor", True), ("Estes C6-5", True),
                                        ("Bay 2 C6-5 motor", True), ("Spent C6-0 casing", True),
                                        ("Bay A2-1", False), ("Avionics bay C1", False), ("Avionics bay C1-2", False),
                                        ("Section B2-3", False), ("A1-2 tube", False), ("Bay A2-1 weight", False)])
def test_a_mass_named_like_a_motor(name, like):
    """"Bay A2-1" was warned of as a motor (its A2-1 read as a designation): a designation right after or before a
    place in the airframe is that place's label; the real case, a designation or the word, is still said."""
    assert named_like_a_motor(name) is like


def test_a_motor_modelled_as_a_mass_is_said(tmp_path, run_cli):
    """The simple rocket with a 24.5 g mass component "Estes C6-5 motor" beside its C6 weighed 93.8 g (the motor
    counted twice, as OpenRocket counts both) in silence; with no motor in the mount, the "no motor" line offered a
    --motor that would count it twice. Each is now said, with the mass and the motor flown."""
    import json
    both = _ork(tmp_path, "both.ork", _motor_as_mass)
    data = json.loads(run_cli("analyze", both, "--json")[1])
    said = [w for w in data["warnings"] if "named like a motor" in w]
    assert said == ["mass component 'Estes C6-5 motor' (24.5 g) is named like a motor, beside the Estes C6 this "
                    "configuration flies: both are counted, as OpenRocket counts them; if the mass stands for the "
                    "motor, delete it (the motor's mass is otherwise counted twice, and the CG with it)"], said
    plain = json.loads(run_cli("analyze", SIMPLE, "--json")[1])
    assert not [w for w in plain["warnings"] if "named like a motor" in w]   # (its 2 g wadding)
    # the mass counted as OpenRocket counts it: the file's own mass less the 2 g wadding, plus the 24.5 g
    assert data["launch"]["mass"] == pytest.approx(plain["launch"]["mass"] - 0.002 + 0.0245, abs=1e-6)
    alone = _ork(tmp_path, "alone.ork", lambda t: re.sub(r"<motor configid=.*?</motor>", "", _motor_as_mass(t),
                                                         flags=re.S))
    data = json.loads(run_cli("analyze", alone, "--json")[1])
    assert data["ready"] == "incomplete"
    assert any(w.startswith("mass component 'Estes C6-5 motor' (24.5 g) is named like a motor: a mass flies no "
                            "thrust") for w in data["warnings"]), data["warnings"]
