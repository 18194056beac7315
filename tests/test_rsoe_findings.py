"""A range-safety officer's findings (e): a staged design whose upper stage is unstable as it lights gets no recovery
judged on the flight it would not fly; a batch's report of a file is the one `report` writes; the summary picture's
margin line names whose margins it gives; the pitch inertia --cg prints is the one the flights use."""
from __future__ import annotations

from pathlib import Path

import pytest

import windtunnel

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
RECOVERY = {"descent_rate", "deployment_speed", "opening_height", "ejection_delay"}


@pytest.fixture(scope="module")
def ts_weak(tmp_path_factory) -> Path:
    """The tester's ts_weak.toml: examples/two_stage.toml, the sustainer's fins cut to 20/10 mm chords, 10 mm span,
    8 mm sweep: the stack 2.53 cal at launch, the sustainer alone −2.77 cal as it lights."""
    text = (EXAMPLES / "two_stage.toml").read_text()
    cut = text.replace("root_chord = 55\ntip_chord = 28\nspan = 42\nsweep = 25",
                       "root_chord = 20\ntip_chord = 10\nspan = 10\nsweep = 8")
    assert cut != text
    path = tmp_path_factory.mktemp("ts_weak") / "ts_weak.toml"
    path.write_text(cut, encoding="utf-8")
    return path


def test_an_upper_stage_unstable_as_it_lights_has_no_recovery_judged(ts_weak, run_cli):
    """The stack stable, its sustainer −2.77 cal after separation: UNSTABLE · NO-GO, yet analyze and report page 1
    passed "descent 3.1 m/s", "deploys at 5.1 m/s", "ejection 0.5 s after apogee" on a flight that tumbles as the
    sustainer lights (fly: "UNSTABLE at the start (separation)"). As a single stage unstable at rail exit: no
    recovery rows, no flight facts; the separation's own rows (staging, the spent booster) stay."""
    a = windtunnel.assess(ts_weak)
    names = {c.name for c in a.checks}
    assert a.verdict == "unstable" and a.ready == "no-go"
    assert not names & RECOVERY
    assert a.extras.get("flight_facts") is None
    assert {"staging_2", "spent_stage_2", "margin_stage_1"} <= names
    from windtunnel.present.report_summary import _flight_facts
    assert not [line for line in _flight_facts(a) if line.startswith("Flight with drag")]
    code, out, _ = run_cli("analyze", ts_weak)
    assert "deploys at" not in out and "descent_rate" not in out
    # the stable original keeps its staged flight's recovery (its sustainer 1.4 cal as it lights)
    ok = windtunnel.assess(EXAMPLES / "two_stage.toml")
    assert RECOVERY - {"opening_height"} <= {c.name for c in ok.checks}
    assert ok.extras["flight_facts"]["method"].startswith("staged")
    assert [line for line in _flight_facts(ok) if line.startswith("Flight with drag (staged")]


def test_fly_still_warns_of_the_unstable_sustainer(ts_weak, run_cli):
    """fly's words of an upper stage's margin as it lights (now from flight.lighting.ignition_margins, analyze's)."""
    code, out, err = run_cli("fly", ts_weak)
    assert "UNSTABLE at the start (separation)" in out + err


def _pages(pdf: Path) -> list[str]:
    """The report's pages' text, the time it was made left out (two reports are never made in the same minute)."""
    import re

    import pypdf
    return [re.sub(r"\d{4}-\d\d-\d\d \d\d:\d\d UTC", "", page.extract_text()) for page in pypdf.PdfReader(pdf).pages]


def test_a_batch_report_is_the_report_command_s(run_cli, tmp_path):
    """batch --report-dir wrote a thinner report than `report FILE`: a two-stage design's lacked the page of its
    stage 1 after separation (8 pages for 9), an .ork's its page-1 note of the stored simulation's rod, its
    "OpenRocket's stored simulation beside this analysis" section and "Made with:" (report.Context had its path
    alone). Now the batch builds it as report does, with the batch's options, and records that report command."""
    import shutil
    ork = Path(__file__).resolve().parent / "data" / "ork" / "a-simple-model-rocket.ork"
    for f in (EXAMPLES / "two_stage.toml", ork):
        shutil.copy(f, tmp_path / f.name)
    code, _, err = run_cli("batch", tmp_path / "two_stage.toml", tmp_path / ork.name, "--rail", "1.5 m",
                           "--workers", "1", "--report-dir", tmp_path / "reports")
    assert code == 0, err
    for name in ("two_stage", ork.stem):
        design = tmp_path / f"{name}{'.toml' if name == 'two_stage' else '.ork'}"
        batch_pdf, single_pdf = tmp_path / "reports" / f"{name}.pdf", tmp_path / f"{name}-single.pdf"
        code, _, err = run_cli("report", design, "--rail", "1.5 m", "-o", single_pdf)
        assert code == 0, err
        batch, single = _pages(batch_pdf), _pages(single_pdf)
        made = f"• Made with: windtunnel report {design} -o {batch_pdf} --rail '1.5 m' "
        words = lambda text: " ".join(text.split()) + " "   # (the line wraps on the page)
        assert made in words("\n".join(batch))
        assert len(batch) == len(single)
        # the same pages, but for the record of how each was made (a command run by run_cli records none)
        assert [words(page).replace(made, "") for page in batch] == list(map(words, single))
    text = "\n".join(_pages(tmp_path / "reports" / "two_stage.pdf"))
    assert "Flight configuration 2: stage 1 after separation" in text
    text = "\n".join(_pages(tmp_path / "reports" / f"{ork.stem}.pdf"))
    assert "OpenRocket's stored simulation beside this analysis" in text and "OpenRocket comparison:" in text


def test_the_picture_and_the_terminal_say_whose_margin_they_give(ts_weak):
    """`report ts_weak.toml --png`: the banner UNSTABLE · NO-GO (stage 1 after separation, -2.77 cal), the line
    under it "Static margin 2.53 cal at launch · 2.59 cal at rail exit · 3.17 cal at burnout", the full stack's
    unnamed, and the terminal "unstable, no-go, margin 2.53 cal at launch". Both now give the stage's margin the
    verdict is, then name the stack's; a design whose own margins the verdict is keeps its line."""
    from windtunnel.commands.report import outcome
    from windtunnel.present.report_png import forum_figure
    a = windtunnel.assess(ts_weak)
    stage = next(c for c in a.checks if c.name == "margin_stage_1").number
    stack = a.launch_margin.calibers
    assert stage < 0 < stack
    assert outcome(a) == (f"unstable, no-go, stage 1 after separation: {stage:.2f} cal at ignition; the full stack "
                          f"{stack:.2f} cal at launch")
    texts = [t.get_text() for t in forum_figure(a).texts]
    assert f"Stage 1 after separation: {stage:.2f} cal at ignition" in texts
    assert any(t.startswith(f"The full stack's static margin {stack:.2f} cal at launch · ") for t in texts)
    assert not any(t.startswith("Static margin") for t in texts)
    ok = windtunnel.assess(EXAMPLES / "two_stage.toml")   # its verdict the stack's: as before
    assert outcome(ok) == f"stable, go, margin {ok.launch_margin.calibers:.2f} cal at launch"
    assert any(t.startswith("Static margin ") for t in (t.get_text() for t in forum_figure(ok).texts))
