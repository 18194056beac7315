"""Reading .ork containers (zip, gzip, plain XML) and refusing hostile or broken files with one clear line.

Hostile files are generated here: entity expansion ("billion laughs"), an external entity, a zip bomb,
a truncated zip, XML that is not OpenRocket.
"""
from __future__ import annotations

import gzip
import io
import zipfile
from pathlib import Path

import pytest

from windtunnel import load
from windtunnel.errors import InputError
from windtunnel.inputs.ork import container as ork_container

DATA = Path(__file__).parent / "data" / "ork"
SIMPLE_V12 = DATA / "simplerocket-v1.2.ork"       # gzip container, format 1.2
SIMPLE = DATA / "a-simple-model-rocket.ork"       # zip container, format 1.10

MINIMAL = ("<openrocket version='1.10' creator='test'><rocket><name>Min</name><subcomponents><stage><name>S</name>"
           "<subcomponents><nosecone><name>N</name><material type='bulk' density='1000'>P</material>"
           "<length>0.1</length><thickness>0.002</thickness><shape>conical</shape><aftradius>0.02</aftradius>"
           "</nosecone></subcomponents></stage></subcomponents></rocket></openrocket>")


def v12_xml() -> bytes:
    return gzip.decompress(SIMPLE_V12.read_bytes())


def zipped(path: Path, members: dict[str, bytes]) -> Path:
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in members.items():
            z.writestr(name, data)
    return path


def test_three_containers_give_the_same_rocket(tmp_path):
    xml = v12_xml()
    plain = tmp_path / "plain.ork"
    plain.write_bytes(xml)
    in_zip = zipped(tmp_path / "zipped.ork", {"rocket.ork": xml, "decals/x.png": b"\x89PNG"})
    rockets = [load(p) for p in (SIMPLE_V12, plain, in_zip)]
    assert rockets[0].body == rockets[1].body == rockets[2].body
    assert rockets[0].masses == rockets[1].masses == rockets[2].masses
    assert rockets[0].fins == rockets[2].fins
    assert rockets[0].motor.motor.designation == "A8"       # the default configuration's motor


def test_zip_from_openrocket_24(tmp_path):
    rocket = load(SIMPLE)
    assert rocket.name == "A simple model rocket"
    assert [s.kind for s in rocket.body] == ["nose", "body"]
    assert rocket.length == pytest.approx(0.4)


def hostile_error(tmp_path, data: bytes, name="hostile.ork") -> str:
    path = tmp_path / name
    path.write_bytes(data)
    with pytest.raises(InputError) as info:
        load(path)
    line = info.value.line()
    assert "\n" not in line and str(path) in line
    return line


def test_entity_expansion_is_refused(tmp_path):
    laughs = ("<?xml version='1.0'?><!DOCTYPE openrocket [<!ENTITY lol 'lol'>"
              + "".join(f"<!ENTITY lol{i} '{('&lol' + str(i - 1) + ';') * 10 if i else '&lol;' * 10}'>"
                        for i in range(9))
              + "]><openrocket version='1.10'><rocket><name>&lol8;</name></rocket></openrocket>")
    line = hostile_error(tmp_path, laughs.encode())
    assert "DTD" in line or "entit" in line
    # Also inside a zip container.
    archive = zipped(tmp_path / "laughs.ork", {"rocket.ork": laughs.encode()})
    with pytest.raises(InputError, match="DTD|entit"):
        load(archive)


def test_external_entity_is_refused_and_not_read(tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("TOP-SECRET-CONTENT")
    xxe = (f"<?xml version='1.0'?><!DOCTYPE openrocket [<!ENTITY x SYSTEM 'file://{secret}'>]>"
           "<openrocket version='1.10'><rocket><name>&x;</name></rocket></openrocket>")
    line = hostile_error(tmp_path, xxe.encode())
    assert "TOP-SECRET" not in line
    assert "DTD" in line or "entit" in line


def test_zip_bomb_is_refused_before_it_is_inflated(tmp_path):
    path = tmp_path / "bomb.ork"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        with z.open("rocket.ork", "w", force_zip64=True) as member:
            zeros = b"\0" * (1 << 20)
            for _ in range(ork_container.MAX_XML_BYTES // len(zeros) + 2):
                member.write(zeros)
    assert path.stat().st_size < 2_000_000          # a small file …
    with pytest.raises(InputError, match="MB limit|more than"):   # … that would inflate beyond the cap
        load(path)


def test_gzip_bomb_is_stopped_at_the_cap(tmp_path, monkeypatch):
    """gzip declares no size: the streaming reader stops at the cap (set low here to keep the test fast)."""
    monkeypatch.setattr(ork_container, "MAX_XML_BYTES", 1 << 20)
    path = tmp_path / "bomb.ork"
    path.write_bytes(gzip.compress(b" " * (3 << 20)))
    with pytest.raises(InputError, match="decompresses to more than 1 MB"):
        load(path)


def test_truncated_and_corrupt_archives(tmp_path):
    data = SIMPLE.read_bytes()
    line = hostile_error(tmp_path, data[: len(data) // 2], "truncated.ork")
    assert "corrupt or truncated zip" in line
    line = hostile_error(tmp_path, SIMPLE_V12.read_bytes()[:500], "truncated-gz.ork")
    assert "corrupt or truncated gzip" in line
    # A zip whose member data is damaged (CRC or inflate error), central directory intact.
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("rocket.ork", v12_xml())
    raw = bytearray(buf.getvalue())
    for i in range(60, 400):
        raw[i] ^= 0x5A
    line = hostile_error(tmp_path, bytes(raw), "damaged.ork")
    assert "corrupt or truncated zip" in line


def test_zip_without_rocket_ork(tmp_path):
    # one .xml alone is read as the design (test_real_files); two, or none, name no design
    path = zipped(tmp_path / "other.ork", {"design.xml": MINIMAL.encode(), "notes.xml": b"<notes/>"})
    with pytest.raises(InputError, match="no rocket.ork"):
        load(path)


@pytest.mark.parametrize("text,message", [
    ("<svg><g>not a rocket</g></svg>", "not <openrocket>"),   # an HTML page: test_real_files
    ("<RockSimDocument><FileVersion>4</FileVersion></RockSimDocument>", "a RockSim design"),
    ("<openrocket version='1.10'><rocket><name>x", "not well-formed"),
    (MINIMAL.replace("1.10", "2.5"), "unknown file version '2.5'"),
    ("<openrocket version='1.10'></openrocket>", "no <rocket>"),
    ("", "is empty (0 bytes)"),
])
def test_not_openrocket_xml(tmp_path, text, message):
    line = hostile_error(tmp_path, text.encode())
    assert message in line



def test_a_rocksim_rkt_file_is_sent_to_openrocket(tmp_path):
    """A RockSim .rkt given as it is said "unknown file type '.rkt'", where the same file renamed .ork got the
    advice that helps (open it in OpenRocket, which imports RockSim designs, and save it as .ork)."""
    line = hostile_error(tmp_path, b"<RockSimDocument><FileVersion>4</FileVersion></RockSimDocument>", "design.rkt")
    assert "is a RockSim design (.rkt)" in line and "open it in OpenRocket and save it as .ork" in line

@pytest.mark.parametrize("version", [f"1.{m}" for m in range(11)])
def test_every_known_version_is_read(tmp_path, version):
    path = tmp_path / "v.ork"
    path.write_text(MINIMAL.replace("1.10", version))
    assert load(path).body[0].kind == "nose"


def test_cli_prints_one_line_and_exits_2(tmp_path, run_cli):
    path = tmp_path / "bad.ork"
    path.write_bytes(SIMPLE.read_bytes()[:1000])
    code, out, err = run_cli("analyze", path)
    assert code == 2
    assert "corrupt or truncated zip" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
