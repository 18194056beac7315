"""windtunnel batch: one row per file, each what analyze says of it alone; a bad file stops nothing."""
from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest

import windtunnel

from windtunnel.studies.batch import report_names

from conftest import EXAMPLES, ROOT

ORK = Path(__file__).parent / "data" / "ork" / "a-simple-model-rocket.ork"


def test_each_row_is_what_analyze_says_and_bad_files_get_their_error(run_cli, tmp_path, write_design):
    bad = write_design("name = 'x'\n[[component]]\nkind = 'nose'\nlength = -5\n", "bad.toml")
    files = [EXAMPLES / "alpha.toml", ROOT / "meshes" / "alpha.stl", bad, tmp_path / "missing.stl",
             EXAMPLES / "unstable.toml"] + ([ORK] if ORK.exists() else [])
    out = tmp_path / "results.csv"
    # --material: the mesh built as one solid (a mesh option: the design files and .ork are as they are)
    code, _, err = run_cli("batch", *files, "--workers", "1", "--material", "PLA", "-o", out)
    assert code == 0, err
    assert "2 with an error" in err
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert [r["file"] for r in rows] == [str(f) for f in files]
    assert "component[0].length: must be > 0" in rows[2]["error"] and rows[2]["verdict"] == ""
    assert rows[3]["error"].endswith("no such file")
    for row in (r for r in rows if not r["error"]):
        mesh = ("--material", "PLA") if row["file"].endswith(".stl") else ()
        code, out, err = run_cli("analyze", row["file"], *mesh, "--json")
        assert code == 0, err
        said = json.loads(out)
        assert row["name"] == said["name"] and row["verdict"] == said["verdict"]
        assert float(row["launch_margin_cal"]) == said["launch"]["margin_cal"]
        assert float(row["burnout_margin_cal"]) == said["burnout"]["margin_cal"]
        if said["motor"] is not None:   # with a motor, analyze gives the rail exit and the margins in flight
            assert float(row["rail_exit_margin_cal"]) == said["rail_exit"]["margin_cal"]
            assert float(row["at_max_mach_margin_cal"]) == said["at_max_mach"]["margin_cal"]
        assert int(row["warning_count"]) == len(said["warnings"])
        # the go / no-go and the checks that fail: analyze's (issue 15: "its verdict, ready, margins")
        assert row["ready"] == said["ready"]
        assert row["failed_checks"].split() == [c["name"] for c in said["checks"] if c["status"] == "fail"]
    assert rows[4]["verdict"] == "unstable" and rows[4]["ready"] == "no-go"
    assert "margin_launch" in rows[4]["failed_checks"].split()


def test_a_file_analyze_refuses_is_an_error_row_not_a_verdict(run_cli, tmp_path, write_design):
    """A units table with no mass (an 8 kg parachute) and a mesh read in metres: analyze refuses both in one line;
    the batch row was "no-go, overstable" with a margin. Now each row holds analyze's line, and no verdict."""
    slip = write_design((EXAMPLES / "alpha.toml").read_text().replace(', mass = "g"', ""), "slip.toml")
    out = tmp_path / "r.csv"
    for files, options, exit_code in (([slip, EXAMPLES / "alpha.toml"], (), 0),
                                      ([ROOT / "meshes" / "alpha.stl"], ("--units", "m"), 2)):   # (none read: 2)
        code, _, err = run_cli("batch", *files, "--workers", "1", *options, "-o", out)
        assert code == exit_code and "1 with an error" in err, err
        row = next(csv.DictReader(io.StringIO(out.read_text())))
        said = run_cli("analyze", files[0], *options)
        assert said[0] == 2 and row.get("verdict", "") == row.get("ready", "") == "" and row["error"] in said[2], said


def test_a_batch_no_file_of_which_is_read_writes_its_table_and_exits_2(run_cli, tmp_path, write_design):
    """Every file refused (a class's designs all with the same slip): the table of their errors is written, and
    the exit status says the batch failed (it was 0, as if all went well); one file read is exit 0."""
    bad = [write_design("name = 'x'\n[[component]]\nkind = 'nose'\nlength = -5\n", f"bad{k}.toml") for k in (1, 2)]
    out = tmp_path / "r.csv"
    code, _, err = run_cli("batch", *bad, "--workers", "1", "-o", out)
    assert code == 2 and "2 with an error" in err, err
    assert err.strip().splitlines()[-1] == "windtunnel: error: none of the 2 files could be analysed: see the error " \
                                           "in the table"
    assert [r["error"] != "" for r in csv.DictReader(io.StringIO(out.read_text()))] == [True, True]
    code, _, err = run_cli("batch", *bad, EXAMPLES / "alpha.toml", "--workers", "1", "-o", out)
    assert code == 0 and "2 with an error" in err, err


def test_every_row_has_the_same_columns_whether_or_not_a_file_was_read(run_cli, tmp_path, write_design):
    """A batch whose files all failed had `file`, `name`, `error` alone in its JSON and CSV: a script reading
    row["ready"] got a KeyError, where a batch with one file read gives `"ready": null` in the failed rows."""
    bad = write_design("name = 'x'\n[[component]]\nkind = 'nose'\nlength = -5\n", "bad.toml")
    out = tmp_path / "r.csv"
    columns = {}
    for files in ((bad,), (bad, EXAMPLES / "alpha.toml")):
        code, shown, err = run_cli("batch", *files, "--workers", "1", "--json", "-o", out)
        document = json.loads(shown)
        assert all(list(row) == document["columns"] for row in document["rows"])
        assert document["rows"][0]["ready"] is None and "rail_exit_speed" in document["columns"]
        header = next(csv.reader(io.StringIO(out.read_text())))
        assert header == document["columns"]
        columns[len(files)] = header
    assert columns[1] == columns[2]


def test_a_mesh_with_file_in_a_batch_is_said_to_be_one(run_cli, write_design):
    """A folder's file of [[mass]], [motor] and [recovery] alone (a mesh's --with file) was refused as "a design
    needs at least a nose cone", with no word of what it is."""
    extras = ROOT / "meshes" / "extras" / "alpha.toml"
    code, out, err = run_cli("batch", extras, "--workers", "1")
    assert code == 2 and "reads as a mesh's --with file" in out and f"--with {extras}" in out, out
    other = write_design("name = 'x'\n[motor]\ndesignation = 'C6-5'\n", "named.toml")   # a design's own key
    code, _, err = run_cli("analyze", other)
    assert code == 2 and "needs at least a nose cone" in err, err


def test_a_folder_and_a_quoted_glob(run_cli, tmp_path):
    code, out, err = run_cli("batch", EXAMPLES, str(ROOT / "meshes" / "a*.stl"), "--workers", "1", "--json")
    assert code == 0, err
    files = [r["file"] for r in json.loads(out)["rows"]]
    designs = sorted(str(p) for p in EXAMPLES.iterdir() if p.suffix == ".toml")
    assert files == designs + [str(ROOT / "meshes" / "alpha.stl")]


@pytest.mark.parametrize("make, words", [(lambda d: d, "the folder holds no design"),
                                          (lambda d: d / "*.stl", "matches no design")])
def test_an_empty_folder_or_glob_is_one_line_and_exit_2(run_cli, tmp_path, make, words):
    (tmp_path / "notes.txt").write_text("x")
    code, _, err = run_cli("batch", make(tmp_path))
    assert code == 2 and words in err and len(err.strip().splitlines()) == 1


def test_an_empty_folder_among_others_is_said_and_the_batch_goes_on(run_cli, tmp_path):
    """One student's folder empty in `batch class/*/`: it stopped the whole class's batch."""
    (tmp_path / "empty").mkdir()
    out_csv = tmp_path / "results.csv"
    code, _, err = run_cli("batch", tmp_path / "empty", EXAMPLES / "alpha.toml", "--workers", "1", "-o", out_csv)
    assert code == 0, err
    assert "nothing to analyse in" in err and "empty" in err
    rows = out_csv.read_text().splitlines()
    assert len(rows) == 2 and "alpha.toml" in rows[1]


def test_a_mistyped_folder_or_files_none_there_is_one_line_and_exit_2(run_cli, tmp_path):
    """`batch studnets/`: a table of one error row and exit 0 said nothing went wrong."""
    (tmp_path / "Rocket.STL").write_text("x")
    code, out, err = run_cli("batch", tmp_path / "studnets", "-o", tmp_path / "r.csv")
    assert code == 2 and out == "" and not (tmp_path / "r.csv").exists()
    assert err.strip() == f"windtunnel: error: {tmp_path / 'studnets'}: no such file or folder"
    (tmp_path / "students").mkdir()   # beside it, the folder it is a slip of
    code, out, err = run_cli("batch", tmp_path / "studnets", "-o", tmp_path / "r.csv")
    assert code == 2 and err.strip().endswith(f"no such file or folder; did you mean {tmp_path / 'students'}/?")
    code, _, err = run_cli("batch", tmp_path / "rocket.stl", tmp_path / "b.toml", tmp_path / "c.ork")
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "did you mean" in err and "Rocket.STL" in err and "nor any of the 2 others named" in err


def test_a_file_named_twice_is_one_row_and_said(run_cli, tmp_path):
    """A file named and also matched by a glob (`batch alpha.toml 'examples/*.toml'`) is one row: the
    table does not count it twice, and the terminal says so rather than dropping it unseen."""
    import shutil
    shutil.copy(EXAMPLES / "alpha.toml", tmp_path / "alpha.toml")
    out_csv = tmp_path / "results.csv"
    code, _, err = run_cli("batch", tmp_path / "alpha.toml", str(tmp_path / "*.toml"), "--workers", "1",
                           "-o", out_csv)
    assert code == 0, err
    assert len(out_csv.read_text().splitlines()) == 2
    assert "alpha.toml is named 2 times" in err and "one row" in err

def test_one_file_by_two_names_says_both(tmp_path):
    """A folder with ``x.toml`` and ``link.toml -> x.toml`` said "link.toml is named 2 times": x.toml, the file
    itself, in no row and no line. Now both names are said."""
    from windtunnel.studies.batch import expand
    (tmp_path / "x.toml").write_text("x")
    (tmp_path / "link.toml").symlink_to("x.toml")
    files, _, notes = expand([str(tmp_path)])
    assert files == [tmp_path / "link.toml"]
    assert notes == [f"{tmp_path / 'link.toml'} is also named {tmp_path / 'x.toml'} (one file, by a link or another "
                     "path): one row"]


def test_report_dir_writes_each_files_report(run_cli, tmp_path):
    import pypdf
    code, _, err = run_cli("batch", EXAMPLES / "alpha.toml", "--workers", "1", "--report-dir", tmp_path / "reports")
    assert code == 0, err
    pdf = tmp_path / "reports" / "alpha.pdf"
    code, _, err = run_cli("report", EXAMPLES / "alpha.toml", "-o", tmp_path / "single.pdf")
    assert code == 0, err
    batch_pages = [p.extract_text() for p in pypdf.PdfReader(pdf).pages]
    single_pages = [p.extract_text() for p in pypdf.PdfReader(tmp_path / "single.pdf").pages]
    assert len(batch_pages) == len(single_pages) >= 3
    assert "Alpha-like" in batch_pages[0] and "STABLE · GO" in batch_pages[0] and "STABLE · GO" in single_pages[0]


def test_a_report_dir_never_replaces_a_file_windtunnel_did_not_write(run_cli, tmp_path):
    """`batch class --report-dir class` wrote alpha.toml's report over the student's own alpha.pdf beside it (the
    batch chose the name; nothing typed asked for that file). Now it is kept and said, the report named apart;
    a second run replaces its own reports only (is_report)."""
    import shutil
    from windtunnel.present.report import is_report
    shutil.copy(EXAMPLES / "alpha.toml", tmp_path / "alpha.toml")
    own = b"%PDF-1.4 the student's write-up"
    (tmp_path / "alpha.pdf").write_bytes(own)
    code, out, err = run_cli("batch", tmp_path, "--workers", "1", "--report-dir", tmp_path, "--json")
    assert code == 0, err
    assert f"{tmp_path / 'alpha.pdf'} is not a windtunnel report: left as it is" in err
    report = Path(json.loads(out)["rows"][0]["report"])
    assert report == tmp_path / "alpha-toml.pdf" and is_report(report) and not is_report(tmp_path / "alpha.pdf")
    assert (tmp_path / "alpha.pdf").read_bytes() == own
    assert report_names([Path("a/x.toml")], Path("out"), keep={"X.PDF"}) == [Path("out/x-toml.pdf")]


def test_report_names_never_collide():
    files = [Path("a/alpha.toml"), Path("b/alpha.toml"), Path("alpha.stl"), Path("x.toml")]
    names = report_names(files, Path("out"))
    assert len(set(names)) == len(files)
    assert names[0] == Path("out/alpha.pdf") and names[3] == Path("out/x.pdf")
    assert names[1:3] == [Path("out/b-alpha.pdf"), Path("out/alpha-stl.pdf")]   # (b/alpha.toml was alpha-toml.pdf)


def test_a_bare_rail_length_is_refused_since_each_file_has_its_own_unit(run_cli):
    code, _, err = run_cli("batch", EXAMPLES / "alpha.toml", "--rail", "36", "--workers", "1")
    assert code == 2 and '"36 in"' in err and len(err.strip().splitlines()) == 1


def test_a_folder_says_what_it_left_out_and_why_a_row_is_incomplete(run_cli, tmp_path):
    """A class folder holds a README, photos and a subfolder beside the meshes: they were left out without a
    word (a student's file in a subfolder simply missing from the table). A bare mesh's row said only
    "incomplete": now the reason, with what to give, is under the table and in its row."""
    import shutil
    shutil.copy(EXAMPLES / "alpha.toml", tmp_path / "alpha.toml")
    shutil.copy(ROOT / "meshes" / "alpha.stl", tmp_path / "student.stl")
    (tmp_path / "README.md").write_text("# class of 2026\n")
    (tmp_path / "late").mkdir()
    shutil.copy(ROOT / "meshes" / "alpha.stl", tmp_path / "late" / "late.stl")
    code, out, err = run_cli("batch", tmp_path, "--workers", "1")
    assert code == 0, err
    assert "left out 2" in err and "README.md" in err and f"{tmp_path / 'late'}/" in err
    said = windtunnel.load(ROOT / "meshes" / "alpha.stl").incomplete
    assert f"incomplete: {tmp_path / 'student.stl'}: Cannot assess the stability: {said[0]}" in out
    code, out, _ = run_cli("batch", tmp_path, "--workers", "1", "--json")
    rows = {Path(r["file"]).name: r for r in json.loads(out)["rows"]}
    assert said[0] in rows["student.stl"]["incomplete"] and rows["alpha.toml"]["incomplete"] is None
    # built (--material) but without a motor: ready is incomplete for that reason, as analyze's ready line says
    code, out, _ = run_cli("batch", tmp_path / "student.stl", "--material", "PLA", "--workers", "1")
    code, said, _ = run_cli("analyze", tmp_path / "student.stl", "--material", "PLA")
    ready = next(line for line in said.splitlines() if line.strip().startswith("ready: INCOMPLETE — "))
    assert f"incomplete: {tmp_path / 'student.stl'}: {ready.split(' — ', 1)[1]}" in out


def test_a_glob_says_what_it_matched_and_left_out(tmp_path):
    """`batch 'class/**/*'` (the glob batch advises for a folder of class folders) dropped a student's
    ``zed.toml.txt`` (saved with a hidden .txt) from the table without a word, as a folder says it; 'class/*',
    matching only the class folders, said only "matches no design"."""
    from windtunnel.errors import InputError
    from windtunnel.studies.batch import expand
    for name in ("7A/ann.toml", "7A/zed.toml.txt", "8B/bo.stl", "8B/notes.docx"):
        (tmp_path / name).parent.mkdir(exist_ok=True)
        (tmp_path / name).write_text("x")
    for pattern in ("**/*", "*/*"):
        files, left, _ = expand([str(tmp_path / pattern)])
        assert files == [tmp_path / "7A" / "ann.toml", tmp_path / "8B" / "bo.stl"]
        assert left == [str(tmp_path / "7A" / "zed.toml.txt"), str(tmp_path / "8B" / "notes.docx")]
    with pytest.raises(InputError, match="only folders, not searched: .*7A/, .*8B/"):
        expand([str(tmp_path / "*")])
    files, left, notes = expand([str(tmp_path / "*"), str(tmp_path / "7A" / "ann.toml")])
    assert files == [tmp_path / "7A" / "ann.toml"] and "only folders" in notes[0]


def test_a_file_of_no_known_type_names_every_type_read(run_cli, tmp_path):
    """It said "expected .toml, .stl or .ork" to a class whose meshes are .obj, .ply and .3mf too."""
    from windtunnel.inputs import MESH_SUFFIXES
    notes = tmp_path / "notes.md"
    notes.write_text("# notes\n")
    code, out, _ = run_cli("batch", notes, EXAMPLES / "alpha.toml", "--workers", "1", "--json")
    assert code == 0
    error = json.loads(out)["rows"][0]["error"]
    assert "unknown file type '.md'" in error and all(s in error for s in (".toml", ".ork", *MESH_SUFFIXES))


def test_a_designs_own_launch_wind_is_flown_as_analyze_flies_it(run_cli, tmp_path, write_design):
    """batch checked a [launch] wind against the safety code but flew in still air: no margin in the wind, where
    analyze gives one. The row now holds analyze's checks and that margin."""
    path = write_design((EXAMPLES / "alpha.toml").read_text() + '\n[launch]\nwind = "7 m/s"\n', "windy.toml")
    code, out, err = run_cli("batch", path, "--workers", "1", "--json")
    assert code == 0, err
    row = json.loads(out)["rows"][0]
    code, said, err = run_cli("analyze", path, "--json")
    checks = json.loads(said)["checks"]
    assert row["wind_margin_cal"] == next(c["value"] for c in checks if c["name"] == "margin_in_wind")
    assert row["warned_checks"].split() == [c["name"] for c in checks if c["status"] == "warn"]


def test_an_error_of_ours_in_a_row_is_marked_a_bug_and_the_batch_exits_1(run_cli, monkeypatch):
    """A ValueError raised inside the analysis (a bug: analyze would show its traceback) read as an ordinary row,
    as if the file were at fault, and the batch exited 0."""
    import windtunnel.studies.assess as studies_assess

    def broken(*args, **kwargs):
        raise ValueError("operands could not be broadcast together")
    monkeypatch.setattr(studies_assess, "assess", broken)
    code, out, err = run_cli("batch", EXAMPLES / "alpha.toml", "--workers", "1", "--json")
    assert code == 3 and "internal error" in err
    assert json.loads(out)["rows"][0]["error"].startswith("internal error (a bug, please report it): ValueError")


def test_an_ork_of_several_configurations_names_the_one_its_row_judged(run_cli, tmp_path):
    """A teacher batching a class's .ork files could not tell which of each file's motor configurations was judged
    (analyze names it; the rows did not)."""
    out = tmp_path / "b.csv"
    code, shown, err = run_cli("batch", ORK, EXAMPLES / "alpha.toml", "-o", out, "--workers", "1")
    assert code == 0, err
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert [r["motor_configuration"] for r in rows] == ["configuration 4 of 5, [C6-5]", ""]
    assert "configuration 4 of 5, [C6-5]" in shown


def test_the_terminal_table_shows_the_checks_that_warn(run_cli, tmp_path, write_design):
    """A parachute of 0.008 (kg in a g file) read `go stable` and nothing more on the terminal, where analyze
    says "GO — 2 warnings"; the CSV's warning_count said 0 (it counts the warning lines, not the checks)."""
    text = (EXAMPLES / "alpha.toml").read_text()
    assert "mass = 8\n" in text
    path = write_design(text.replace("mass = 8\n", "mass = 0.008\n", 1).replace('file = "Estes_C6.eng"',
                                                                              'designation = "C6"'))
    code, out, err = run_cli("batch", path, "-o", tmp_path / "b.csv", "--workers", "1")
    assert code == 0, err
    header, row = out.splitlines()[:2]
    assert "warned_checks" in header.split() and "size" in row.split() and row.split()[2] == "go", out


def test_a_folder_named_as_well_as_the_folder_around_it_is_not_said_left_out(tmp_path):
    """`batch club/ club/juniors/` said "left out 1 (… a folder inside is not searched: name it …): club/juniors/"
    and then analysed juniors/'s files, as named: the note was wrong. A folder inside that is not named still is."""
    from windtunnel.studies.batch import expand
    import shutil
    for folder in ("juniors", "old"):
        (tmp_path / folder).mkdir()
        shutil.copy(EXAMPLES / "alpha.toml", tmp_path / folder / "alpha.toml")
    files, left, _ = expand([str(tmp_path), str(tmp_path / "juniors")])
    assert tmp_path / "juniors" / "alpha.toml" in files
    assert left == [f"{tmp_path / 'old'}/"]


def test_a_link_to_a_folder_is_said_left_out_not_followed(tmp_path):
    """A batch folder's links to folders (`loop -> .`, `loop2.toml -> ../club`) were neither rows nor in the "left
    out" line (they lead to a folder named, so read as named themselves): now named, and not followed."""
    from windtunnel.studies.batch import expand
    import shutil
    club = tmp_path / "club"
    (club / "sub").mkdir(parents=True)
    shutil.copy(EXAMPLES / "alpha.toml", club / "alpha.toml")
    (club / "loop").symlink_to(".")
    (club / "loop2.toml").symlink_to("../club")
    files, left, _ = expand([str(club)])
    assert files == [club / "alpha.toml"]
    assert left == [f"{club / 'loop'}/ (a link to a folder, not followed)",
                    f"{club / 'loop2.toml'}/ (a link to a folder, not followed)", f"{club / 'sub'}/"]
    files, left, _ = expand([str(club), str(club / "loop")])   # named itself: searched, not left out
    assert files == [club / "alpha.toml"] and f"{club / 'loop'}/ (a link to a folder, not followed)" not in left


def test_an_ork_whose_other_configurations_are_no_go_says_so_in_its_row_and_report(run_cli, tmp_path):
    """The 3D-printable rocket's row and report read `go` for its default B6-4 alone, where analyze --all-configs
    judges its three C6 configurations NO-GO at 0.86 cal: a signed page that read go for every motor it names.
    (Its saved runs' 2 m/s made calm here: in that wind, judged as no --wind is given, the B6 is no-go too.)"""
    import zipfile
    with zipfile.ZipFile(ORK.parent / "3d-printable-nose-cone-and-fins.ork") as z:
        text = z.read(next(n for n in z.namelist() if n.endswith(".ork"))).decode("utf-8")
    printable = tmp_path / "3d-printable-nose-cone-and-fins.ork"
    printable.write_text(text.replace("<windaverage>2.0</windaverage>", "<windaverage>0.0</windaverage>"), "utf-8")
    code, out, err = run_cli("analyze", printable, "--all-configs", "--json")
    assert code == 0, err
    judged = json.loads(out)["motor_configurations"]
    default = next(r for r in judged if r["default"])
    differ = [f"{r['config']} {r['name']}" for r in judged if r["ready"] != default["ready"]]
    assert differ   # (the file's point: its C6 configurations are no-go)
    table, reports = tmp_path / "b.csv", tmp_path / "r"
    code, shown, err = run_cli("batch", printable, "-o", table, "--report-dir", reports, "--workers", "1")
    assert code == 0, err
    row = next(csv.DictReader(io.StringIO(table.read_text())))
    assert row["ready"] == default["ready"] and row["warning_count"] != "0"
    others = row["other_configurations"]
    assert all(name in others for name in differ) and "--all-configs" in others
    assert row["other_configurations"] in shown
    import pypdf
    page1 = " ".join(pypdf.PdfReader(reports / "3d-printable-nose-cone-and-fins.pdf").pages[0].extract_text().split())
    assert "Other motor configurations" in page1 and all(name in page1 for name in differ), page1


def test_an_ork_of_one_configuration_judges_no_other(run_cli, tmp_path, monkeypatch):
    """Only a file of several configurations has others to judge: batch of the rest does no extra work."""
    from windtunnel.judging import configs

    def judged_rows(*args, **kwargs):
        raise AssertionError("judged another configuration")
    monkeypatch.setattr(configs, "judged_rows", judged_rows)
    code, out, err = run_cli("batch", ORK.parent / "tube-fin-rocket.ork", EXAMPLES / "alpha.toml", "--workers", "1",
                             "--json")
    assert code == 0, err
    assert [r["error"] for r in json.loads(out)["rows"]] == [None, None]


@pytest.mark.parametrize("width", [100, 80])
def test_the_terminal_table_fits_the_terminal_and_the_csv_keeps_every_column(run_cli, tmp_path, monkeypatch, width):
    """The table was one line a row, as wide as its widest cells (509 characters over the reference files): on a
    terminal it wrapped into a jumble. It now fits, its long cells wrapped in their columns; -o keeps every column."""
    folder = tmp_path / "a class's rockets, handed in on the last day of term"
    folder.mkdir()
    files = [folder / "alpha.toml", folder / "unstable.toml", folder / "a-simple-model-rocket.ork"]
    for f in files[:2]:
        f.write_text((EXAMPLES / f.name).read_text())
    files[2].write_bytes(ORK.read_bytes())
    out = tmp_path / "b.csv"
    monkeypatch.setenv("COLUMNS", str(width))
    code, shown, err = run_cli("batch", *files, "-o", out, "--workers", "1")
    assert code == 0, err
    assert max(len(line) for line in shown.splitlines()) <= width, shown
    assert "error" not in shown.splitlines()[0], shown
    lines = shown.splitlines()
    assert lines[0].split()[:2] == ["file", "name"] if width == 100 else lines[0].split()[0] == "file"
    assert {"ready", "verdict"} <= set(lines[0].split()) and "no-go" in shown and "unstable" in shown
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert [r["file"] for r in rows] == [str(f) for f in files]
    assert {"name", "motor_configuration", "launch_margin_cal", "burnout_margin_cal"} <= set(rows[0])
    assert rows[2]["motor_configuration"] == "configuration 4 of 5, [C6-5]"
    if "motor_configuration" not in lines[0]:
        assert "left out to fit the terminal's" in " ".join(shown.split()), shown


def test_a_table_to_a_pipe_keeps_one_line_a_row(run_cli, monkeypatch):
    monkeypatch.delenv("COLUMNS", raising=False)
    code, shown, err = run_cli("batch", EXAMPLES / "alpha.toml", EXAMPLES / "unstable.toml", "--workers", "1")
    assert code == 0, err
    assert len(shown.splitlines()) == 3 and len(shown.splitlines()[2]) > 100


REAL_MESH = ROOT.parent / "shared" / "reference" / "realmesh" / "epr1_sestava.stl"   # a student's C6-3 rocket


def test_batch_motor_flies_every_file_as_analyze_motor_does(run_cli, tmp_path):
    """`batch` had no --motor: a class's bare meshes were each INCOMPLETE "no motor". Now each row is analyze FILE
    --motor M's (the mesh gets its rail exit and flight), and a design's own motor is said to be replaced."""
    files = [REAL_MESH if REAL_MESH.exists() else ROOT / "meshes" / "alpha.stl", EXAMPLES / "alpha.toml"]
    out = tmp_path / "r.json"
    code, _, err = run_cli("batch", *files, "--motor", "C6-3", "--material", "PLA", "--workers", "1", "-o", out)
    assert code == 0, err
    rows = json.loads(out.read_text())["rows"]
    for row, path in zip(rows, files):
        mesh = ("--material", "PLA") if path.suffix == ".stl" else ()
        code, said, err = run_cli("analyze", path, "--motor", "C6-3", *mesh, "--json")
        assert code == 0, err
        said = json.loads(said)
        assert row["ready"] == said["ready"] != "incomplete" and row["verdict"] == said["verdict"]
        assert row["failed_checks"].split() == [c["name"] for c in said["checks"] if c["status"] == "fail"]
        assert row["warning_count"] == len(said["warnings"])
        for key in ("launch", "burnout", "rail_exit", "at_max_mach"):
            assert row[f"{key}_margin_cal"] == said[key]["margin_cal"], key
        assert row["rail_exit_speed"] == said["rail_exit"]["speed"]
    assert rows[0]["motor"] == "C6-3" and rows[1]["motor"] == "C6-3, in place of the file's C6"
    code, _, err = run_cli("batch", *files, "--motor", "C7-3", "--workers", "1")
    assert code == 2 and err.count("\n") == 1 and "--motor" in err and "C7-3" in err, err
