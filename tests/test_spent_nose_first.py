"""A spent stage with no corrective moment of its own climbs nose first in any wind (flight/nose_first.py): its
apogee and landing are continuous in the wind speed, and its apogee is the bound its words give ("at most")."""
import json
from pathlib import Path

import numpy as np
import pytest

from windtunnel.flight import spent, staging
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.flight.tumble import tumble_cds
from windtunnel.flight.wind import Wind
from windtunnel.inputs import design_stages

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "two_stage.toml"


def _booster(speed: float, capture: dict | None = None, monkeypatch=None, path: Path = EXAMPLE):
    """The example's spent booster flown staged in a wind of ``speed`` m/s (10 m, from the west): its Flight and
    SpentDescent; ``capture`` is given its part, launch, drag and separation state."""
    if capture is not None:
        def kept(part, launch, drag, start, landing_only=False):
            capture.update(part=part, launch=launch, drag=drag, start=start)
            return (yield from spent.fly_spent_steps(part, launch, drag, start, landing_only))
        monkeypatch.setattr(staging, "fly_spent_steps", kept)
    from windtunnel.flight import drag as drag_mod
    phases, dropped, events = design_stages.stack(path)
    staged = staging.fly_staged(phases, dropped, events, Launch(wind=Wind(speed=speed)), drag_mod.build)
    return staged.dropped[0][1], staged.descents[0]


def test_the_tumbling_booster_is_continuous_in_the_wind_speed():
    """Between still air and 0.01 m/s its apogee moved 39 m and its landing 21 m (it pitched away from its
    airspeed at the first breath of wind): now its apogee moves by less than a centimetre, and its landing drifts
    in proportion to the wind, as a wind drift does."""
    flights = {w: _booster(w)[0] for w in (0.0, 0.01, 0.1, 1.0)}
    apogee = {w: f.apogee.altitude for w, f in flights.items()}
    assert abs(apogee[0.01] - apogee[0.0]) < 0.01 and abs(apogee[0.1] - apogee[0.0]) < 0.1
    assert apogee[0.0] >= apogee[0.01] >= apogee[0.1] >= apogee[1.0] > apogee[0.0] - 2.0
    distance = {w: f.landing.distance for w, f in flights.items()}
    assert distance[0.0] < 1e-9
    assert distance[0.01] / 0.01 == pytest.approx(distance[0.1] / 0.1, rel=0.01)
    assert distance[0.1] / 0.1 == pytest.approx(distance[1.0] / 1.0, rel=0.05)
    assert abs(flights[0.01].landing.time - flights[0.0].landing.time) < 0.01


def test_in_a_wind_its_apogee_is_the_nose_first_bound_its_words_give(monkeypatch, run_cli):
    """In 6 m/s it is flown nose first (no angle of attack up to its apogee) and peaks above the same stage left
    to its own moments from the same separation, which pitches away from its airspeed at once (to some 20°) and
    peaks lower: "at most" is so."""
    seen: dict = {}
    booster, how = _booster(6.0, seen, monkeypatch)
    assert how.kind == spent.TUMBLES and how.climb == "nose_first"
    climbing = booster.t <= booster.apogee.time
    assert float(np.max(booster.alpha[climbing])) < 1e-6
    free = fly(seen["part"], seen["launch"], drag=seen["drag"], eject="apogee", method="rigid", start=seen["start"],
               descent_cds=tumble_cds(seen["part"]))
    assert float(np.max(free.alpha[free.t <= free.apogee.time])) > np.radians(15)   # it pitches away
    assert booster.apogee.altitude > free.apogee.altitude + 20
    # the words say that flight: fly's line and JSON, and analyze's check
    code, out, err = run_cli("fly", EXAMPLE, "--wind", "6 m/s", "--json")
    assert code == 0, err
    dropped = json.loads(out)["flight"]["dropped"][0]
    assert dropped["climb"] == "nose_first" and dropped["apogee"]["altitude"] == pytest.approx(booster.apogee.altitude)
    code, out, err = run_cli("fly", EXAMPLE, "--wind", "6 m/s")
    assert f"coasts up to {booster.apogee.altitude:.0f} m at most" in out and "flown nose first" in out
    code, out, err = run_cli("analyze", EXAMPLE, "--wind", "6 m/s", "--json")
    check = next(c for c in json.loads(out)["checks"] if c["name"] == "spent_stage_2")
    assert f"{booster.apogee.altitude:.0f} m at most (flown nose first)" in check["message"]


def test_an_unstable_booster_under_its_own_chute_climbs_nose_first_too(write_design):
    """With a parachute opened at its apogee it climbs nose first until then, as its "at most" says: its apogee
    continuous at 0.01 m/s (it fell 39 m there, as the tumbling one's did)."""
    path = write_design(EXAMPLE.read_text() + '\n[stage.recovery]\nkind = "parachute"\ndiameter = 300\n'
                        'deploy = "apogee"\n', "chute.toml")
    (still, how), (breath, _) = _booster(0.0, path=path), _booster(0.01, path=path)
    assert how.kind == spent.RECOVERY and how.climb == "nose_first"
    assert abs(breath.apogee.altitude - still.apogee.altitude) < 0.01 and breath.landing.distance < 2.0


def test_a_nose_first_booster_flown_with_a_sweep_chunks_is_the_one_flown_alone():
    """Flown nose first, the booster had left the chunk's lock-step (a sweep of the two-stage example 30 % slower):
    ``FreeRows`` holds a body's axis along its airspeed as ``NoseFirstBody.free`` does, so the booster's flight
    flown with 30 others is its flight alone, to the bit (a tilted rail: its axis and velocity part)."""
    from windtunnel.flight import drag as drag_mod
    from windtunnel.flight.rigid import drive
    from windtunnel.flight.rigid_lockstep import fly_together
    phases, dropped, events = design_stages.stack(EXAMPLE)
    launches = [Launch(angle=np.radians(a)) for a in np.linspace(0.0, 6.0, 30)]

    def steps(launch):
        return staging.fly_staged_steps(phases, dropped, events, launch, drag_mod.build)
    together = fly_together([steps(launch) for launch in launches])
    assert all(f.descents[0].climb == "nose_first" for f in together)
    for launch, flown in zip(launches[::7], together[::7]):
        alone = drive(steps(launch)).dropped[0][1]
        booster = flown.dropped[0][1]
        assert (booster.apogee.altitude, booster.apogee.time, booster.landing.time, booster.landing.x) == \
            (alone.apogee.altitude, alone.apogee.time, alone.landing.time, alone.landing.x)
