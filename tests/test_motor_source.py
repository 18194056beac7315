"""Which of a motor's published curves the catalogue flies: thrustcurve.org's "Data Source" for each file
(00INDEX.txt in the bundled archive) ranks a certification test's curve before the maker's, the maker's
before a user's digitisation; ``windtunnel motors`` names the file and its source."""
import json
import zipfile

import pytest

from windtunnel.inputs import motor_catalogue, motors

ARCHIVE = motor_catalogue._folder() / motor_catalogue.ARCHIVE


def _archive_text(name: str) -> str:
    with zipfile.ZipFile(ARCHIVE) as z:
        return z.read(name).decode("utf-8", errors="replace")


def _eng_impulse(name: str) -> float:
    """The trapezoidal sum of a RASP file's own points, from (0 s, 0 N): read here, not by the catalogue."""
    points = [(0.0, 0.0)]
    lines = [ln.split(";")[0].split() for ln in _archive_text(name).splitlines()]
    rows = [ln for ln in lines if ln]
    for row in rows[1:]:                     # the first line that is not a comment is the header
        points.append((float(row[0]), float(row[1])))
    return sum(0.5 * (f0 + f1) * (t1 - t0) for (t0, f0), (t1, f1) in zip(points, points[1:]))


def test_the_index_gives_every_listed_file_its_source():
    text = _archive_text(motor_catalogue.INDEX)
    stated = motor_catalogue.data_sources(text)
    for source in ("cert", "mfr", "user"):       # as many as the index's own "Data Source:" lines say
        assert sum(v == source for v in stated.values()) == text.count(f"Data Source:  {source}")
    assert len(stated) == text.count("Data Source:") == 1656   # the index's header: "contains 1656 … files"
    assert (stated["AeroTech_L1500.eng"], stated["AeroTech_L1500.rse"]) == ("cert", "user")


def test_l1500t_flies_its_certification_curve():
    m, _ = motors.find("L1500T")
    assert m.source.endswith("/AeroTech_L1500.eng") and m.data_source == "cert"
    assert m.total_impulse == pytest.approx(_eng_impulse("AeroTech_L1500.eng"), rel=0.01)
    # The user's .rse (665 mm: another entry) is the only file that says "P"; the certification .eng's "0" is
    # RASP's placeholder. The delays are the motor's: L1500T-P is the certification curve, plugged.
    plugged, _ = motors.find("L1500T-P")
    assert plugged.source.endswith("/AeroTech_L1500.eng") and plugged.delays == ("P",)


def test_a_certification_curve_before_a_users_rse_of_the_same_motor_and_its_delays_kept():
    # AeroTech H123W: the user's .rse says 211 N·s (and delays 6, 10, 14); the certification .eng 235 N·s
    rse = next(m for _, label, found in motor_catalogue._sources(motor_catalogue._folder(), [])
               if label.endswith("/AeroTech_H123.rse") for m in found)
    m, _ = motors.find("H123W")
    assert m.source.endswith("/AeroTech_H123.eng") and m.data_source == "cert"
    assert m.total_impulse == pytest.approx(_eng_impulse("AeroTech_H123.eng"), rel=0.01)
    assert abs(rse.total_impulse / m.total_impulse - 1) > 0.05            # the curves do differ
    assert set(m.delays) >= set(rse.delays) - {"P"}


def test_a_motor_with_only_users_files_still_flies_its_rse():
    # every Estes C6 file in the index is a user's: the .rse, with every delay, is flown
    assert all(v == "user" for k, v in motor_catalogue.data_sources(_archive_text("00INDEX.txt")).items()
               if k.startswith("Estes_C6"))
    m, _ = motors.find("Estes C6-5")
    assert m.source.endswith("/Estes_C6.rse") and m.data_source == "user"


def test_a_file_with_the_points_of_a_certification_file_counts_as_it():
    # the single Estes_E9-0.eng is the archive's certification Estes_E9.eng point for point; the user's
    # Estes_E9.rse is another digitisation (27.9 N·s): the certification points fly, named by the single file
    m, _ = motors.find("E9-0")
    assert m.source == "bundled:Estes_E9-0.eng" and m.data_source == "cert"
    assert m.total_impulse == pytest.approx(_eng_impulse("Estes_E9.eng"), rel=1e-9)
    a8, _ = motors.find("A8-3")              # the user's A8 .rse holds the certification points
    assert a8.source.endswith("/Estes_A8.rse") and a8.data_source == "cert"


def _h123_archive(folder, eng: str):
    """A bundled folder of the real AeroTech H123 files (``eng`` for the .eng) and an index of their sources."""
    folder.mkdir()
    with zipfile.ZipFile(folder / motor_catalogue.ARCHIVE, "w") as z:
        z.writestr(motor_catalogue.INDEX, "AeroTech_H123.eng\n    Data Source:  cert\n\n"
                                          "AeroTech_H123.rse\n    Data Source:  user\n")
        z.writestr("AeroTech_H123.eng", eng)
        z.writestr("AeroTech_H123.rse", _archive_text("AeroTech_H123.rse"))
    return folder


def test_a_refused_certification_file_gives_way_to_the_next(tmp_path):
    eng = _archive_text("AeroTech_H123.eng")
    (m,) = motor_catalogue.build(_h123_archive(tmp_path / "as-published", eng))
    assert m.source.endswith("/AeroTech_H123.eng") and m.data_source == "cert"
    lines = eng.splitlines()     # the certification file given a mass no motor has: 45 kg in a 29 mm motor
    k = next(i for i, ln in enumerate(lines) if ln.strip() and not ln.startswith(";"))
    header = lines[k].split()
    header[5] = "45.4"                                     # RASP header: name dia len delays prop total maker
    lines[k] = " ".join(header)
    (m,) = motor_catalogue.build(_h123_archive(tmp_path / "refused", "\n".join(lines)))
    assert m.source.endswith("/AeroTech_H123.rse") and m.data_source == "user"


def test_motors_shows_the_file_and_its_source(run_cli):
    code, out, _ = run_cli("motors", "L1500T")
    assert code == 0
    row = next(ln for ln in out.splitlines() if ln.startswith("L1500T") and "5056" in ln)
    assert row.split()[-4:-2] == ["cert", "AeroTech_L1500.eng"]     # before its delays, "0 s"
    assert "cert = a NAR, TRA or CAR certification test" in out
    code, out, _ = run_cli("motors", "H123W", "--json")
    (row,) = json.loads(out)["motors"]
    assert (row["data_source"], row["source"].rsplit("/", 1)[-1]) == ("cert", "AeroTech_H123.eng")
    code, out, _ = run_cli("motors", "WECO", "--json")      # OpenRocket's hand-added files state no source
    assert code == 0 and {r["data_source"] for r in json.loads(out)["motors"]} == {None}


def _archive_of(folder, files: dict):
    folder.mkdir()
    with zipfile.ZipFile(folder / motor_catalogue.ARCHIVE, "w") as z:
        for name, text in files.items():
            z.writestr(name, text)
    return folder


def test_a_designation_with_its_diameter_after_it_is_one_motor(tmp_path):
    """thrustcurve.org's Contrail_J242.eng ("J242") and Contrail_J242.rse ("J242 (38)", 38 mm: the same curve, maker
    and size) were listed as two motors. A trailing "(NN)" that is the motor's diameter in mm is its name no more:
    one entry, the .rse's curve with its mass and plugged delay; "J242 (38)" still finds it. A "(NN)" that is not
    its diameter names another motor."""
    eng, rse = _archive_text("Contrail_J242.eng"), _archive_text("Contrail_J242.rse")
    (m,) = motor_catalogue.build(_archive_of(tmp_path / "both", {"Contrail_J242.eng": eng, "Contrail_J242.rse": rse}))
    assert (m.designation, m.delays, round(m.diameter * 1000)) == ("J242", ("P",), 38)
    assert m.source.endswith("/Contrail_J242.rse")
    other = rse.replace('code="J242 (38)"', 'code="J242 (54)"')
    built = motor_catalogue.build(_archive_of(tmp_path / "apart", {"Contrail_J242.eng": eng, "J242_54.rse": other}))
    assert sorted(b.designation for b in built) == ["J242", "J242 (54)"]
    for name in ("J242", "J242 (38)", "Contrail J242(38)"):   # the bundled catalogue: listed once, found by either
        assert motors.find(name)[0].source.endswith("/Contrail_J242.rse")
    assert [m.designation for m in motors.search("J242")] == ["J242"]
