"""A bare fraction read as a percentage is said in one sentence, wherever a percentage is read."""
import pytest


def test_a_bare_fraction_is_said_in_one_wording_for_every_percentage(capsys):
    """--infill 0.2 said "…, as a bare number below 1 is for every percentage; write 20% (or 20) to say so" where
    --turbulence 0.2 said "…; write 20% or 0.2% to say which" of the same reading: one sentence now (units.
    fraction_said), naming the 0.2 % it may have meant, for --infill, --turbulence and dispersion's spreads."""
    from windtunnel.commands import analyze
    from windtunnel.inputs.design.launch import turbulence_note
    from windtunnel.studies.uncertain import bare_fraction_warning
    infill = next(p for p in analyze.command.params if p.name == "infill").type
    assert infill.convert("0.2", None, None) == pytest.approx(20)
    said = capsys.readouterr().err.strip()
    assert said == "windtunnel: warning: --infill 0.2 is read as the fraction 20 %; write 20% or 0.2% to say which"
    assert "windtunnel: warning: " + turbulence_note("0.2", 0.2, "--infill") == said
    assert bare_fraction_warning("--infill", "0.2") == said.removeprefix("windtunnel: warning: ").replace(
        " 0.2", " ±0.2").replace(" 20", " ±20")
