"""Everyday unit slips: a swept bare launch field read row by row, a European thousands point in a height, the
spellings of units people type."""
from __future__ import annotations

from conftest import EXAMPLES
from test_air_findings import INCH

ALPHA = EXAMPLES / "alpha.toml"


def test_a_swept_bare_temperature_or_site_altitude_is_asked_once_before_any_row(run_cli, tmp_path):
    """`--vary launch.temperature=30:90:3` flew its 30 row at 30 °C (a range of °F: −1 °C there) and refused its 60
    and 90 rows in the error column, exit 0; `launch.site_altitude=0:4600:3` in a mm design flew the 0 row and
    refused the others so. The design reader's bare rule now refuses the --vary once, naming the unit to give."""
    code, out, err = run_cli("sweep", ALPHA, "--workers", "1", "--vary", "launch.temperature=30:90:3")
    assert code == 2 and out == "" and "--vary launch.temperature=30:90:3: 60 has no unit" in err and \
        '"30 F:90 F:3"' in err, (out, err)
    code, out, err = run_cli("sweep", ALPHA, "--workers", "1", "--vary", "launch.site_altitude=0:4600:3")
    assert code == 2 and out == "" and "a bare 2300 reads as 2300 mm" in err and '"0 m:4600 m:3"' in err, err
    inch = tmp_path / "inch.toml"
    inch.write_text(INCH)
    code, out, err = run_cli("sweep", inch, "--workers", "1", "--vary", "launch.site_altitude=0,4600")
    assert code == 2 and '"0 ft,4600 ft"' in err, err
    code, out, err = run_cli("sweep", ALPHA, "--workers", "1", "--vary", "launch.temperature=0:30:3")
    assert code == 0 and out.count("go     stable") == 3, (out, err)   # °C below 32: read so, as analyze does
