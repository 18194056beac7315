"""The whole rocket, weighed, typed as a part's own measured ``mass`` (a nose cone's): the [[mass]] rule of
test_rsog_findings, asked of a part whose weight is many times what its material gives for its size."""
from __future__ import annotations

import windtunnel
from windtunnel.plausibility import masses

from conftest import EXAMPLES, analyzed

# the Alpha with fins of 27 mm span: 0.78 cal, NO-GO; its 1.5 mm polystyrene nose reads 5.11 g
SMALL = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8").replace("span = 50 ", "span = 27 ", 1)
WEIGHED = '# mass = "4.5 g"'


def test_the_whole_rocket_weighed_and_typed_as_the_nose_cone_s_mass_is_asked_about(run_cli, write_design):
    """The small Alpha weighed whole with its motor, 42.6 g, typed as the nose's mass: the CG came 65 mm forward and
    it read OVERSTABLE 3.49 cal, GO, with no word. Now it is asked about, with the margin of the nose as its
    material's, and ready is INCOMPLETE (one reading GO, the other NO-GO)."""
    assert WEIGHED in SMALL
    plain, _ = analyzed(run_cli, write_design(SMALL, "plain.toml"))
    assert plain["ready"] == "no-go", plain["ready"]
    data, checks = analyzed(run_cli, write_design(SMALL.replace(WEIGHED, 'mass = "42.6 g"'), "whole.toml"))
    assert data["ready"] == "incomplete", data["ready"]
    size = checks["size"]
    assert size["undecided"] is True and size["status"] == "warn"
    assert ("'nose': mass = 42.6 g, 8.33 times what its polystyrene weighs for its size (5.11 g), and what the whole "
            "rocket weighs with it at that (42.6 g with its motor): is it the whole rocket, weighed?"
            ) in size["message"]
    other = f"{next(c for c in plain['checks'] if c['name'] == 'margin_launch')['value']:.2f}"
    assert f"read as its material's 5.11 g, the launch margin is {other} cal, not 3.49" in size["message"]
    # weighed without its motor (20 g, the rest reading 19.5 g): asked about too
    empty = windtunnel.load(write_design(SMALL.replace(WEIGHED, 'mass = "20 g"'), "empty.toml"))
    said = masses._whole_rocket_masses(empty)
    assert [f.status for f in said] == ["warn"] and "(19.5 g without its motor)" in said[0].message


def test_a_nose_heavy_for_its_material_but_not_many_times_it_is_not_asked_about(write_design):
    """Without its 8 g parachute the Alpha weighs 12.4 g with its nose as its material's: a nose weighed 10.6 g (2.1
    times its 5.11 g: a nose weight or a brass tip built in) is within 15 % of the whole, but built so, and not asked
    about; the same nose with a 0.6 mm wall (2.17 g as its material's, so 10.6 g is 4.9 times it; the rocket 9.47 g)
    is."""
    alpha = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")
    start, end = alpha.index("[[mass]]"), alpha.index("[motor]")
    light = alpha[:start] + alpha[end:]
    heavy = windtunnel.load(write_design(light.replace(WEIGHED, 'mass = "10.6 g"'), "heavy.toml"))
    assert masses._whole_rocket_masses(heavy) == []
    thin = light.replace(WEIGHED, 'mass = "10.6 g"').replace("thickness = 1.5 ", "thickness = 0.6 ", 1)
    said = masses._whole_rocket_masses(windtunnel.load(write_design(thin, "thin.toml")))
    assert [f.status for f in said] == ["warn"] and "4.89 times what its polystyrene weighs" in said[0].message
    assert "(9.47 g without its motor): is it the whole rocket, weighed?" in said[0].message
