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
            own = zipped_input(data) if kind == "zip archive" else None
            return (own[0], f"name it {own[1]}") if own else (f"a {kind}", "unpack it and give the file inside")
    head = without_bom(data[:512]).lstrip().lower()
    if head.startswith((b"<!doctype html", b"<html")):
        return ("a web page (HTML)", "the browser saved the page instead of the file it links to; download the "
                                     "file itself")
    if head.startswith(b"{\\rtf"):
        return ("a rich-text (RTF) document", "save it as plain text (TextEdit: Format > Make Plain Text; WordPad: "
                                              "Save as > Plain text document)")
    return None


def zipped_input(data: bytes) -> tuple[str, str] | None:
    """(what, its suffix) of an input windtunnel reads that is a zip: an OpenRocket .ork (rocket.ork inside) or a
    .3mf mesh (3D/3dmodel.model inside); None for any other zip, or one that cannot be listed."""
    import io
    import zipfile
    try:
        names = {n.lower() for n in zipfile.ZipFile(io.BytesIO(data)).namelist()}
    except (zipfile.BadZipFile, OSError, ValueError):
        return None
    if "rocket.ork" in names:
        return "an OpenRocket file (a zip holding rocket.ork)", ".ork"
    if "3d/3dmodel.model" in names:
        return "a 3MF mesh (a zip holding 3D/3dmodel.model)", ".3mf"
    return None


# Text inputs by their first 4 kB, lower-cased: (the pattern, what it is, its suffix)
_TEXT_KINDS = ((re.compile(rb"^solid\b.*?\bfacet\b", re.S), "an ASCII STL mesh", ".stl"),
               (re.compile(rb"^ply\s"), "a PLY mesh", ".ply"),
               (re.compile(rb"(?m)^v[ \t]+[-+.\d][^\n]*\n(?:v[ \t]+[-+.\d][^\n]*\n){2}"), "an OBJ mesh", ".obj"),
               (re.compile(rb"^<\?xml[^>]*>\s*<openrocket\b"), "an OpenRocket file (plain XML)", ".ork"),
               (re.compile(rb"(?m)^[ \t]*\[\[(component|stage)\]\]"), "a design file", ".toml"))
# (each pattern linear in the text: a line at a time, no nested repetition to backtrack over, as an OBJ's first
# 4 kB of vertex lines with no face among them once made it, exponentially)


def misnamed(data: bytes, name: str, size: int | None = None) -> str:
    """ "; it looks like an OBJ mesh: name it .obj" when ``data`` (the file ``name``'s first bytes at least; ``size``:
    the whole file's, default ``len(data)``) is another input windtunnel reads than its name's suffix says (a renamed
    or mis-saved file); "" otherwise."""
    found = looks_like(data, size)
    if found is None or name.lower().endswith(found[1]):   # its own kind: what is wrong is inside it
        return ""
    return f"; it looks like {found[0]}: name it {found[1]}"


def looks_like(data: bytes, size: int | None = None) -> tuple[str, str] | None:
    """(what, its suffix) of the input windtunnel reads that ``data`` (as ``misnamed`` takes it) looks like,
    whatever its name; None: none."""
    size = len(data) if size is None else size
    head = without_bom(data[:4096]).lstrip().lower()
    found = next(((what, suffix) for pattern, what, suffix in _TEXT_KINDS if pattern.search(head)), None)
    if found is None and PACKED[1][0].match(data):
        found = zipped_input(data)
    if found is None and size > 84 and len(data) >= 84 and size == 84 + 50 * int.from_bytes(data[80:84], "little"):
        found = "a binary STL mesh (its size is its header's triangle count's)", ".stl"
    return found
