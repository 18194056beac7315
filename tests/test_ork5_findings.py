"""Findings of the .ork tester "ork5": the reference files as other OpenRocket versions and people save them. The
saved wind written only in OpenRocket 24.12's own <wind model="average"> (no legacy <windaverage>) was read as calm;
a saved wind or rod written but not as a plausible one was passed over in silence: a bare GO of calm air (the rail)
where the file's own launch is NO-GO."""
import re

from conftest import analyzed
from test_ork4_findings import DATA, _ork

PRINTABLE = DATA / "3d-printable-nose-cone-and-fins.ork"   # NO-GO in its saved 2 m/s (0.64 cal), GO in calm air


def test_a_saved_wind_written_only_in_the_newer_element_is_judged(tmp_path, run_cli):
    """<windaverage> and <windturbulence> gone, <wind model="average"><speed>2.0, <standarddeviation>0.2 kept: it
    read GO of calm air with nothing said; now NO-GO in its 2 m/s, turbulence 10 % (0.2 / 2.0), as the file as
    saved."""
    path = _ork(tmp_path, PRINTABLE, "new.ork", lambda t: re.sub(r"<wind(average|turbulence)>[^<]*</wind\1>", "", t))
    saved, checks = analyzed(run_cli, PRINTABLE)
    data, new = analyzed(run_cli, path)
    assert saved["ready"] == data["ready"] == "no-go"
    assert new["saved_wind"]["message"] == checks["saved_wind"]["message"]
    assert "(2 m/s, turbulence 10 %)" in new["saved_wind"]["message"]


def test_a_saved_wind_that_is_no_wind_is_said_not_passed_over(tmp_path, run_cli):
    """Every run's wind 500 m/s (no plausible one): judged in calm air, GO, and now said in a ``saved_wind``
    warning, first in the ready line; --wind given, not said."""
    path = _ork(tmp_path, PRINTABLE, "w.ork", lambda t: re.sub(r"<windaverage>[^<]*</windaverage>",
                                                                "<windaverage>500</windaverage>", t))
    data, checks = analyzed(run_cli, path)
    assert data["ready"] == "go"
    assert checks["saved_wind"]["status"] == "warn", data["checks"]
    assert data["ready_reason"].endswith("of this configuration stores its wind as '500', no wind of 0–30 m/s: "
                                         "judged in calm air, not in its wind; --wind gives the day's."), \
        data["ready_reason"]
    assert "saved_wind" not in analyzed(run_cli, path, "--wind", "2 m/s")[1]


def test_a_saved_rod_that_is_no_rod_is_said(tmp_path, run_cli):
    """The simple rocket's every run from a '0' m rod: judged from the 1 m rail, as before, now with a ``saved_rod``
    warning (it was silent), in the API's assessment too; --rail given, not said."""
    zero = _ork(tmp_path, DATA / "a-simple-model-rocket.ork", "zero.ork",
                lambda t: re.sub(r"<launchrodlength>[^<]*</launchrodlength>", "<launchrodlength>0</launchrodlength>",
                                 t))
    data, checks = analyzed(run_cli, zero)
    assert data["ready"] == "go" and checks["saved_rod"]["status"] == "warn"
    assert "stores its rod as '0', no rod of 0.3–10 m: judged from the 1 m rail, not from its rod; --rail gives " \
           "the day's." in checks["saved_rod"]["message"]
    assert "saved_rod" not in analyzed(run_cli, zero, "--rail", "1 m")[1]
    import windtunnel
    assert [c.status for c in windtunnel.assess(zero).checks if c.name == "saved_rod"] == ["warn"]   # the API's too
