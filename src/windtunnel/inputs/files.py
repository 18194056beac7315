"""Reading an input file safely: only a regular file, no more than a stated size, text only in UTF-8.

Every reader (design, extras, motor, mesh, .ork) opens its file here. The size is checked on the bytes
actually read, never on what ``stat`` or a header claims (``/proc`` files report 0 bytes, a FIFO or a
device has no size), so ``/dev/zero``, a FIFO or a sparse 5 GB file is one clear error, not a hang.
"""
from __future__ import annotations

import os
import stat
from pathlib import Path

from ..errors import InputError

MB = 1024 * 1024
# The largest file of each kind read. Real design and motor files are a few kB (the bundled 884-motor
# database is 1.3 MB); an OpenRocket file with simulations a few MB; a fine CAD mesh ~100 MB (2M triangles).
MAX_BYTES = {"design file": 4 * MB, "extras file": 4 * MB, "motor file": 8 * MB, "mesh file": 256 * MB,
             "OpenRocket file": 64 * MB}
CHUNK = MB


def regular(path: str | Path, what: str) -> Path:
    """``path`` if it names a regular file (through symlinks); else an ``InputError`` saying what it is."""
    path = Path(path)
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise InputError(str(path), "", "no such file") from None
    except OSError as exc:
        raise InputError(str(path), "", f"cannot read {what} ({exc.strerror or exc})") from None
    if not stat.S_ISREG(mode):
        kind = ("a folder" if stat.S_ISDIR(mode) else "a FIFO (named pipe)" if stat.S_ISFIFO(mode)
                else "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else "a socket" if stat.S_ISSOCK(mode)
                else "not a regular file")
        raise InputError(str(path), "", f"is {kind}, not {_a(what)}")
    return path


def _a(what: str) -> str:
    """``what`` with its indefinite article ("an extras file", "a mesh file")."""
    return ("an " if what[:1] in "aeiou" else "a ") + what


def read_bytes(path: str | Path, what: str) -> bytes:
    """The whole file, refused beyond ``MAX_BYTES[what]`` (counted while reading)."""
    path = regular(path, what)
    limit = MAX_BYTES[what]
    parts, total = [], 0
    try:
        with path.open("rb") as fh:
            while chunk := fh.read(CHUNK):
                total += len(chunk)
                if total > limit:
                    raise InputError(str(path), "", f"is larger than {limit // MB} MB, the limit for a {what}; "
                                                    "refused")
                parts.append(chunk)
    except OSError as exc:
        raise InputError(str(path), "", f"cannot read {what} ({exc.strerror or exc})") from None
    return b"".join(parts)


def read_text(path: str | Path, what: str, lenient: bool = False) -> str:
    """The file as text: UTF-8 (a UTF-8 byte-order mark is dropped); UTF-16/32 or binary data are refused,
    and so are other bytes that are not UTF-8 unless ``lenient`` (they become U+FFFD: motor files carry
    Latin-1 comments)."""
    return decode(read_bytes(path, what), str(path), what, lenient)


def decode(data: bytes, file: str, what: str, lenient: bool = False) -> str:
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    if data.startswith((b"\xff\xfe", b"\xfe\xff")) or (len(data) > 1 and (data[0] == 0) != (data[1] == 0)):
        raise InputError(file, "", f"is UTF-16 or UTF-32 text; save the {what} as UTF-8")
    if b"\x00" in data:
        raise InputError(file, "", f"holds NUL bytes: a binary file, not {_a(what)}")
    if lenient:
        return data.decode("utf-8", errors="replace")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise InputError(file, f"line {line}", f"byte 0x{data[exc.start]:02x} is not UTF-8; save the {what} "
                                               "as UTF-8") from None


def read_capped(stream, limit: int, file: str, what: str, cap: int | None = None) -> bytes:
    """Read a (decompressing) stream in chunks, refusing more than ``limit`` bytes: a zip or gzip bomb is
    stopped at the cap however small the archive or whatever its header declares. ``cap`` is the limit
    named in the message when ``limit`` is what is left of it."""
    parts, total = [], 0
    while chunk := stream.read(CHUNK):
        total += len(chunk)
        if total > limit:
            raise InputError(file, what, f"decompresses to more than {(cap or limit) // MB} MB "
                                         "(a zip bomb or not a rocket design); refused")
        parts.append(chunk)
    return b"".join(parts)


def is_number(word: str | bytes) -> bool:
    """Whether a token of a text format (a RASP header or curve point) reads as a number."""
    try:
        float(word)
    except ValueError:
        return False
    return True
