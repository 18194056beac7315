"""A tester's OpenRocket files (recheck 11): a motor mount on the axis inside an off-axis tube read as on the axis
(GO)."""
from __future__ import annotations

from test_ork_structure_findings import SIMPLE, edited

from windtunnel import load

MOUNT_START = "              <innertube>\n                <name>Inner Tube</name>"
ADAPTER = ("<innertube><name>Adapter</name><axialoffset method=\"bottom\">0.005</axialoffset><position "
           "type=\"bottom\">0.005</position><length>0.08</length><radialposition>{r}</radialposition><radialdirection>"
           "{deg}</radialdirection><outerradius>0.0109</outerradius><thickness>5.0E-4</thickness><subcomponents>")


def _nested(tmp_path, adapter_r: float, mount_r: float = 0.0, mount_deg: float = 0.0, name: str = "nested.ork"):
    """The simple rocket with its motor mount (moved to the adapter's aft end) inside an "Adapter" tube
    ``adapter_r`` off the axis at 0°, the mount itself ``mount_r`` off the adapter's axis at ``mount_deg``."""
    gap = "\n" + " " * 16
    material = f'{gap}<material type="bulk" density="680.0" group="PaperProducts">Cardboard</material>'
    return edited(tmp_path, SIMPLE, (MOUNT_START, "              " + ADAPTER.format(r=adapter_r, deg=0.0)
                                     + MOUNT_START.strip()),
                  (f"<radialposition>0.0</radialposition>{gap}<radialdirection>0.0</radialdirection>{gap}"
                   "<outerradius>0.0095</outerradius>",
                   f"<radialposition>{mount_r}</radialposition>{gap}<radialdirection>{mount_deg}</radialdirection>"
                   f"{gap}<outerradius>0.0095</outerradius>"),
                  (f'<axialoffset method="bottom">0.005</axialoffset>{gap}<position type="bottom">0.005</position>'
                   f"{material}{gap}<length>0.075</length>",
                   f'<axialoffset method="bottom">0.0</axialoffset>{gap}<position type="bottom">0.0</position>'
                   f"{material}{gap}<length>0.075</length>"),
                  ("</innertube>\n", "</innertube></subcomponents></innertube>\n"), name=name)


def _off_axis(rocket) -> list[str]:
    return [r for r in rocket.incomplete if "off the rocket's axis" in r]


def test_a_mount_on_the_axis_of_an_off_axis_tube_fires_off_the_axis(tmp_path):
    """The tester's nested_off.ork: the mount at radial position 0 inside an adapter 1.5 mm off the axis was GO
    with no word; OpenRocket places a child relative to its parent, so its motor fires 1.5 mm off the axis, as the
    same offset on the mount itself (direct15.ork) says."""
    rocket = load(_nested(tmp_path, 0.0015))
    assert [m for m in rocket.masses if m.name == "Adapter"]      # (the adapter is there, and the mount in it)
    reason, = _off_axis(rocket)
    assert reason.startswith("Inner Tube: its motor") and "fires 1.5 mm off the rocket's axis" in reason
    assert "tubes it stands in" in reason
    assert not _off_axis(load(_nested(tmp_path, 0.0, name="centred.ork")))   # the adapter on the axis: none


def test_the_offsets_of_nested_tubes_add_as_vectors(tmp_path):
    """1.5 mm out at 0° in an adapter and 1.5 mm back at 180° in it puts the mount on the axis; 2 mm at 90° in a
    1.5 mm adapter puts it 2.5 mm off (radial directions in degrees, OpenRocket RingComponentSaver)."""
    assert not _off_axis(load(_nested(tmp_path, 0.0015, 0.0015, 180.0, name="back.ork")))
    reason, = _off_axis(load(_nested(tmp_path, 0.0015, 0.002, 90.0, name="square.ork")))
    assert "fires 2.5 mm off the rocket's axis" in reason
