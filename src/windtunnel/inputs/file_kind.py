"""What a file's first bytes say it really is, whatever its name: a compressed file or an archive (each
format's magic number), a web page saved in place of the file it links to, a rich-text document; and the
UTF-8 byte-order mark a Windows editor writes before a text's first character."""
from __future__ import annotations

import re

BOM = b"\xef\xbb\xbf"
# The first bytes of compressed files and archives (each format's magic number): a user's file renamed.
PACKED = tuple((re.compile(re.escape(magic) + rest), kind) for magic, rest, kind in (
    (b"\x1f\x8b", b"", "gzip-compressed file"), (b"PK\x03\x04", b"", "zip archive"),
    (b"BZh", b"[1-9]1AY&SY", "bzip2-compressed file"), (b"\xfd7zXZ\x00", b"", "xz-compressed file"),
    (b"7z\xbc\xaf\x27\x1c", b"", "7-Zip archive"), (b"Rar!\x1a\x07", b"", "RAR archive"),
    (b"\x28\xb5\x2f\xfd", b"", "zstd-compressed file")))


def without_bom(data: bytes) -> bytes:
    """``data`` without a leading UTF-8 byte-order mark (Windows Notepad writes one)."""
    return data.removeprefix(BOM)


def other_kind(data: bytes) -> tuple[str, str] | None:
    """(what ``data`` is, what to do) when it is a compressed file, an archive, a web page or a rich-text
    document (TextEdit's and WordPad's default) under another file's name; else None."""
    for magic, kind in PACKED:
        if magic.match(data):
            return f"a {kind}", "unpack it and give the file inside"
    head = without_bom(data[:512]).lstrip().lower()
    if head.startswith((b"<!doctype html", b"<html")):
        return ("a web page (HTML)", "the browser saved the page instead of the file it links to; download the "
                                     "file itself")
    if head.startswith(b"{\\rtf"):
        return ("a rich-text (RTF) document", "save it as plain text (TextEdit: Format > Make Plain Text; WordPad: "
                                              "Save as > Plain text document)")
    return None
