"""Every report an RSO may sign: the sign-off block is always there, and page 1 never contradicts itself."""
import json
from pathlib import Path

import pypdf
import pytest

from conftest import EXAMPLES
from windtunnel.cli import main

ORK = sorted(Path("/work/shared/reference/openrocket").glob("*.ork"))
DESIGNS = sorted(EXAMPLES.glob("*.toml")) + ORK


def analyze_json(capsys, design) -> dict:
    capsys.readouterr()
    main(["analyze", str(design), "--json"])
    return json.loads(capsys.readouterr().out)


def summary_pdf(design: Path, paper: str, out: Path) -> list[str]:
    """Page 1 (and its continuation) exactly as ``windtunnel report`` lays it out, written as a PDF and read
    back as text; the other pages are left out to keep the test quick."""
    import matplotlib as mpl
    from matplotlib.backends.backend_pdf import PdfPages

    import windtunnel
    from windtunnel.commands.analyze import run
    from windtunnel.present import report
    from windtunnel.present.report_summary import summary_page

    a = run(windtunnel.load(design))
    with mpl.rc_context(report.STYLE):
        pages = report.Pages(paper, a.rocket.name)
        summary_page(pages, a, report.Context(sources=(design,)), report.report_time())
        pages.finish("test")
        with PdfPages(out) as pdf:
            for fig in pages.figures:
                pdf.savefig(fig)
    return [p.extract_text() for p in pypdf.PdfReader(out).pages]


@pytest.mark.parametrize("paper", ["a4", "letter"])
@pytest.mark.parametrize("design", DESIGNS, ids=lambda p: p.stem)
def test_sign_off_block_and_no_contradictions(tmp_path, capsys, design, paper):
    data = analyze_json(capsys, design)
    texts = summary_pdf(design, paper, tmp_path / "r.pdf")
    summary = [t for t in texts if "Stability report · Summary" in t]     # page 1 and its continuation
    assert summary == texts
    joined = " ".join(" ".join(summary).split())
    # The sign-off block, whole, on page 1 or the page after it.
    for words in ("Range safety check (fill in by hand)", "Measured CG, ready to fly with motor",
                  "Swing test or other check", "Checked by", "date"):
        assert words in joined, (words, paper)
    page1 = " ".join(texts[0].split())
    verdict, ready = data["verdict"].upper(), data["ready"].upper()
    banner = verdict if ready == verdict else f"{verdict} · {ready}"
    assert banner in page1
    # No statement that disagrees with the banner.
    assert "FAILS" not in page1 and "(ok)" not in page1
    others = {"GO", "NO-GO", "INCOMPLETE"} - {ready}
    assert not any(f"· {o}" in page1 for o in others)
    statuses = {c["status"] for c in data["checks"]}
    assert (ready == "GO") == ("fail" not in statuses and not data["incomplete"] and data["motor"] is not None)
    if data["incomplete"]:   # no margin verdict, no margin in the states table
        assert "not assessed" in page1
        assert not any(w in page1.split() for w in ("STABLE", "UNSTABLE", "MARGINAL", "OVERSTABLE"))
    else:
        assert f"{data['launch']['margin_cal']:.2f} cal" in page1
    if data["envelope"] and data["envelope"]["max_crosswind"] is not None:
        assert f"max {data['envelope']['max_crosswind']:.1f}" in page1     # the envelope plot's scale


def test_unstable_example_report_is_no_go(tmp_path):
    out = tmp_path / "u.pdf"
    main(["report", str(EXAMPLES / "unstable.toml"), "-o", str(out), "--paper", "letter"])
    texts = [p.extract_text() for p in pypdf.PdfReader(out).pages]
    assert "UNSTABLE · NO-GO" in texts[0]
    assert "Range safety check (fill in by hand)" in " ".join(texts[:2])     # the whole report has it too
