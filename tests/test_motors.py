"""The bundled motor library and ``windtunnel motors``: impulse, burn time, average thrust, class letter."""
import json
import math

import pytest

from windtunnel.inputs import motors


def test_every_bundled_motor_is_in_its_class_range():
    # NFPA 1122 / NAR: class A is 1.25–2.5 N·s and each letter doubles; ¼A, ½A below.
    lib = motors.library()
    assert len(lib) > 800                         # the 884-motor database plus the single files
    for m in lib:
        assert m.total_impulse > 0 and m.burn_time > 0
        assert m.average_thrust == pytest.approx(m.total_impulse / m.burn_time)
        cls = m.impulse_class
        if cls.startswith("1/"):
            upper = 2.5 / int(cls[2:-1])          # ½A: 0.625–1.25 N·s, ¼A: 0.3125–0.625 N·s
        else:
            upper = 1.25 * 2 ** (ord(cls) - ord("A") + 1)
        assert upper / 2 < m.total_impulse <= upper * (1 + 1e-12), (m.designation, cls, m.total_impulse)


def test_estes_c6_from_its_published_figures():
    # Estes C6: about 10 N·s nominal (8.8 N·s in the bundled RASP curve), 1.86 s, 14 N peak, 18 mm × 70 mm
    m = next(m for m in motors.search("C6") if m.manufacturer == "Estes")
    assert m.impulse_class == "C"
    assert m.total_impulse == pytest.approx(8.82, abs=0.01)
    assert m.burn_time == pytest.approx(1.86)
    assert max(m.thrust) == pytest.approx(14.1, abs=0.1)
    assert (m.diameter, m.length) == pytest.approx((0.018, 0.070))
    # the RockSim file says auto-calc-mass="1": as in OpenRocket its m column is not read, and the mass falls
    # with impulse delivered: at each curve point, burned / propellant = impulse so far / total
    assert m.mass_curve is None and m.cg_curve is None and m.source.endswith(".rse")
    cumulative = m._cumulative_impulse()
    for k in (3, len(m.time) // 2, len(m.time) - 3):
        burned = m.total_mass - float(m.mass_at(m.time[k]))
        assert burned / m.propellant_mass == pytest.approx(cumulative[k] / m.total_impulse, abs=2e-3)


def test_search_by_class_maker_and_designation():
    # by the class each is certified in: its designation's letter, its curve within 5 % of it (the I600R's 640.14)
    assert {m.certified_class for m in motors.search("G")} == {"G"}
    assert any(m.designation == "I600R" for m in motors.search("I"))
    assert all(m.manufacturer == "Estes" for m in motors.search("estes"))
    assert any(m.designation == "D12" for m in motors.search("d12"))
    # every catalogue motor once: the files that describe one motor are merged when the catalogue is built (but a
    # file named for one delay whose data is that delay's own, the booster "B6-0" beside the B6's .rse: ork16)
    from windtunnel.inputs.motor_catalogue import identity
    listed = motors.search("")
    assert len(listed) == len(motors.library())
    assert len({(identity(m), round(m.length * 1000), m.designation) for m in listed}) == len(listed)


def test_motors_command_lists_the_figures(run_cli):
    code, out, _ = run_cli("motors", "C6")
    assert code == 0
    row = next(line for line in out.splitlines() if line.startswith("C6") and "Estes" in line)
    fields = row.split()
    assert fields[2] == "C" and float(fields[3]) == pytest.approx(8.82, abs=0.01)
    assert float(fields[4]) == pytest.approx(1.86) and float(fields[5]) == pytest.approx(4.7, abs=0.05)
    assert "matching 'C6'" in out


def test_a_query_of_several_words_unquoted_is_the_quoted_one(run_cli):
    """`windtunnel motors Estes C6` was "Got unexpected extra argument (C6)"."""
    code, out, err = run_cli("motors", "Estes", "C6")
    assert code == 0, err
    assert out == run_cli("motors", "Estes C6")[1] and "matching 'Estes C6'" in out


def test_motors_command_json_and_no_match(run_cli):
    code, out, _ = run_cli("motors", "D12", "--json")
    rows = json.loads(out)["motors"]
    assert code == 0 and rows and all("total_impulse" in r and "class" in r for r in rows)
    d12 = next(r for r in rows if r["manufacturer"] == "Estes")
    assert d12["class"] == "D" and math.isclose(d12["average_thrust"], d12["total_impulse"] / d12["burn_time"])
    code, _, err = run_cli("motors", "no-such-motor")
    assert code == 2 and "no motor 'no-such-motor' in the bundled library" in err
    code, _, err = run_cli("motors", "D12", "--diameter", "13")
    assert code == 2 and "no bundled motor matching 'D12' is 13 mm across: the one matching 'D12' is 24 mm" in err
    # a maker's motors in inches typed bare: "matches no motor 'estes'" blamed the maker
    code, _, err = run_cli("motors", "estes", "--diameter", "0.71")
    assert code == 2 and "are 13, 18, 24, 29 mm; did you mean --diameter \"0.71 in\" (18 mm)?" in err


def test_catalogue_cache_is_json_round_trip_and_survives_corruption(tmp_path, monkeypatch):
    """The cached catalogue equals a fresh parse; a corrupt or stale cache file is rebuilt, not trusted."""
    from windtunnel.inputs import motor_catalogue as mc
    monkeypatch.setenv("WINDTUNNEL_CACHE", str(tmp_path))
    fresh = mc.load()                      # builds and writes the cache
    files = sorted(p.name for p in tmp_path.iterdir())
    assert [f.split("-")[0] for f in files] == ["digests", "index", "motors", "refused"], files
    assert all(f.endswith(".json") for f in files)
    assert mc.load() == fresh              # read back from JSON
    (tmp_path / files[2]).write_text("{not json", encoding="utf-8")   # motors-….json
    (tmp_path / "motors-0000000000000000.json").write_text("[]", encoding="utf-8")
    assert mc.load() == fresh
    assert not (tmp_path / "motors-0000000000000000.json").exists()    # an old version's cache is removed


def test_the_listing_names_a_product_not_its_files_one_delay(run_cli):
    """`motors B6` listed thrustcurve.org's Estes B6 as "B6-0" (its file's designation) beside "0, 2, 4, 6 s": the
    booster's name for a product offered with four delays. It is named as --motor B6-4 flies it, "B6"; the booster
    file's own data (15.6 g, not the B6's 18.22 g) is the B6-0, listed apart with its one delay (ork16)."""
    code, out, _ = run_cli("motors", "B6")
    estes = [line for line in out.splitlines() if "Estes" in line]
    assert code == 0 and estes[0].split()[0] == "B6" and estes[0].endswith("2, 4, 6 s") and "18.2" in estes[0]
    assert estes[1].split()[0] == "B6-0" and estes[1].endswith("0 s") and "15.6" in estes[1]
    assert "B6-0" not in json.loads(run_cli("motors", "B6", "--json")[1])["motors"][0]["designation"]
