"""A study's table on the terminal (commands/common.study_table): whole, unless the whole went to a file (-o) and it
is long; then its first and last rows and those on either side of each change of go / no-go, with the rows left
out counted."""
import re

from windtunnel.commands.common import SHOWN_ROWS, study_table, wrote_line

NAMES = ["variant", "span_mm", "ready", "verdict", "min_margin_cal", "error", "incomplete"]


def rows_of(readies):
    return [{"variant": i, "span_mm": 20.0 + i, "ready": r, "verdict": "stable" if r == "go" else "marginal",
             "min_margin_cal": 0.5 + 0.01 * i} for i, r in enumerate(readies)]


def shown_spans(text: str) -> list[int]:
    return [int(float(line.split()[0])) - 20 for line in text.splitlines()[1:] if re.match(r"\d", line)]


def skipped(text: str) -> int:
    return sum(int(m) for m in re.findall(r"… (\d+) rows? more in", text))


def test_a_long_table_written_to_a_file_shows_where_it_turns_go():
    rows = rows_of(["no-go"] * 37 + ["go"] * 63)
    text = study_table(rows, NAMES, ["span_mm"], "sweep.csv")
    spans = shown_spans(text)
    assert 36 in spans and 37 in spans   # the last no-go and the first go
    assert spans[:5] == [0, 1, 2, 3, 4] and spans[-5:] == [95, 96, 97, 98, 99]
    assert len(spans) <= SHOWN_ROWS and len(spans) + skipped(text) == 100
    assert "sweep.csv" in text


def test_a_short_table_or_one_not_written_is_shown_whole():
    for rows, written in ((rows_of(["go"] * SHOWN_ROWS), "sweep.csv"), (rows_of(["no-go", "go"] * 60), None)):
        text = study_table(rows, NAMES, ["span_mm"], written)
        assert shown_spans(text) == list(range(len(rows))) and "more in" not in text


def test_too_many_changes_show_the_first_and_last_rows():
    rows = rows_of(["no-go", "go"] * 60)
    text = study_table(rows, NAMES, ["span_mm"], "sweep.csv")
    spans = shown_spans(text)
    assert spans == list(range(SHOWN_ROWS // 2)) + list(range(120 - SHOWN_ROWS // 2, 120))
    assert skipped(text) == 120 - SHOWN_ROWS


def test_the_reasons_of_incompleteness_name_a_few_rows_of_a_long_table():
    rows = [{**row, "ready": "incomplete", "incomplete": "a nose cone alone"} for row in rows_of(["x"] * 50)]
    line = study_table(rows, NAMES, ["span_mm"], "sweep.csv").splitlines()[-1]
    assert line == "incomplete: variant 0, variant 1, variant 2, variant 3, variant 4, 45 more: a nose cone alone"
    assert wrote_line("s.csv", rows, "variants") == "wrote s.csv: 50 variants (50 incomplete), 0 with an error"
    assert wrote_line("b.csv", rows_of(["go", "no-go", "go"]) + [{"error": "x: no such file"}], "files") == \
        "wrote b.csv: 4 files (2 go, 1 no-go), 1 with an error"
    assert wrote_line("b.csv", [{"error": "x: no such file"}], "files") == "wrote b.csv: 1 file, 1 with an error"
    # a judged row whose report failed is not counted again among the rows with no verdict (1 + 1 + 2 was 3 files)
    assert wrote_line("b.csv", [{"ready": "go", "error": "report: read-only"}, {"ready": "no-go"},
                                {"error": "x: no such file"}], "files") == \
        "wrote b.csv: 3 files (1 go, 1 no-go), 1 with an error; 1 judged with an error too (see its error column)"


def test_a_long_table_names_a_few_reasons_of_incompleteness_each_its_own():
    # a reason with its variant's own numbers (a span read tip to tip: its margin) is one line per variant
    rows = [{**row, "ready": "incomplete", "incomplete": f"read so, the margin is {row['min_margin_cal']:.2f} cal"}
            for row in rows_of(["x"] * 50)]
    text = study_table(rows, NAMES, ["span_mm"], "sweep.csv")
    why = [line for line in text.splitlines() if line.startswith("incomplete: ")]
    assert len(why) == 5 and text.splitlines()[-1] == "… 45 more reasons of incompleteness in sweep.csv …"
    assert len([line for line in study_table(rows, NAMES, ["span_mm"]).splitlines()
                if line.startswith("incomplete: ")]) == 50   # not written to a file: every reason


def test_a_long_batch_written_to_a_file_shows_every_file_not_go():
    readies = ["go"] * 80
    for i in (7, 20, 21, 33, 50, 51, 52, 60, 61, 62, 63, 64, 65, 66):
        readies[i] = "no-go" if i % 2 else "incomplete"
    text = study_table(rows_of(readies), NAMES, ["span_mm"], "class.csv", files=True)
    spans = shown_spans(text)
    assert {i for i, r in enumerate(readies) if r != "go"} <= set(spans)
    assert spans[:5] == [0, 1, 2, 3, 4] and spans[-5:] == [75, 76, 77, 78, 79]
    assert len(spans) + skipped(text) == 80


def test_a_change_of_verdict_alone_is_shown_too():
    rows = rows_of(["go"] * 100)
    for row in rows[70:]:
        row["verdict"] = "overstable"   # still go: too much margin warns
    spans = shown_spans(study_table(rows, NAMES, ["span_mm"], "sweep.csv"))
    assert 69 in spans and 70 in spans and len(spans) == 12


def test_margins_are_shown_as_analyze_shows_them_on_their_side_of_0_and_the_required():
    """The README's sweep printed margins to four figures ("0.0001834", "-0.004968") beside analyze's two decimals:
    now two decimals, and the more a margin needs to stay on its side of 0 or of --min-margin (sided.nearest)."""
    margins = [0.0001834, -0.004968, 0.8312, 1.49996, 1.5, 2.0]
    rows = [{"variant": i, "span_mm": 20.0 + i, "ready": "no-go", "verdict": "marginal", "min_margin_cal": m}
            for i, m in enumerate(margins)]
    text = study_table(rows, NAMES, ["span_mm"], required=1.5)
    shown = [line.split()[3] for line in text.splitlines()[1:]]
    assert shown == ["0.0002", "-0.005", "0.83", "1.49996", "1.50", "2.00"]
    assert [float(s) > 0 for s in shown[:2]] == [m > 0 for m in margins[:2]]
