"""A 3MF package (3MF core specification 1.4) checked before it is read: its root model part, the build
items and the objects they name, the transforms, the declared unit, and what is no part of the rocket.

``root_model`` finds the root model part (the one ``_rels/.rels`` names, else the only one, else
``3D/3dmodel.model``); ``checked`` refuses what the specification does not allow, each as one line naming
the part or attribute (a missing or malformed model part, a build item naming no object, a transform not of 12 numbers,
a build of no items), and leaves out the build items of print supports and of objects of type "other"
(§4.1: they are not the printed part), saying so; ``simple`` reads a plain file with numpy; ``unit`` is the
root model's ``unit``. Objects in other model parts (production extension's ``p:path``) are left to trimesh.
"""
from __future__ import annotations

import io
import re
import zipfile

import numpy as np

from ...errors import InputError
from .. import files

# 3MF's model@unit values (core specification §3.4) → our unit names ("um": no display unit, the loader
# reads it in mm); STL, OBJ and PLY declare none.
UNITS = {"micron": "um", "millimeter": "mm", "centimeter": "cm", "inch": "in", "foot": "ft", "meter": "m"}
# Object types (core specification §4.1) whose build items are no part of the printed model, with what they are.
NOT_PRINTED = {"support": "a print support", "solidsupport": "a solid print support",
               "other": "not part of the printed model"}
DEFAULT_ROOT = "3d/3dmodel.model"

_TAG = {name: re.compile(rb"<" + name + rb"\b[^>]*>") for name in (b"object", b"item", b"component")}
_ATTRIBUTE = re.compile(rb'([\w:]+)\s*=\s*(?:"([^"]*)"|\'([^\']*)\')')


def root_model(data: bytes, limit: int) -> tuple[bytes | None, int, str]:
    """(the XML of the root model part or None, how many model parts the package has, the root's name in the
    package as ``_rels/.rels`` or the default names it). Its ``unit`` is the package's (production extension:
    the other parts, where Bambu Studio and Orca put the meshes, are referenced from it)."""
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as z:
            names = {n.lower().lstrip("/"): n for n in z.namelist()}
            models = [n for n in names if n.endswith(".model")]
            named = _named_root(z, names, limit)
            root = named.lower() if named else models[0] if len(models) == 1 else DEFAULT_ROOT
            shown = names.get(root, named or "3D/3dmodel.model")
            if root not in names:
                return None, len(models), shown
            with z.open(names[root]) as member:
                return files.read_capped(member, limit, "", names[root]), len(models), shown
    except (OSError, zipfile.BadZipFile, KeyError):
        return None, 0, "3D/3dmodel.model"


def _named_root(z, names: dict[str, str], limit: int) -> str | None:
    """The model part ``_rels/.rels`` names as the package's 3D model, if it names one."""
    if "_rels/.rels" not in names:
        return None
    with z.open(names["_rels/.rels"]) as member:
        rels = files.read_capped(member, limit, "", "_rels/.rels")
    for tag in re.findall(rb"<Relationship\b[^>]*>", rels):
        target = re.search(rb'Target\s*=\s*["\']([^"\']+)', tag)
        if b"/3dmanufacturing/" in tag and b"/3dmodel" in tag and target:
            return target.group(1).decode("utf-8", "replace").lstrip("/")
    return None


def _attributes(tag: bytes) -> dict[str, str]:
    return {m.group(1).decode("utf-8", "replace"): (m.group(2) if m.group(2) is not None else m.group(3))
            .decode("utf-8", "replace") for m in _ATTRIBUTE.finditer(tag)}


def checked(data: bytes, file: str, limit: int) -> tuple[bytes, list[str], bytes, int]:
    """(the package, without the build items of what is not printed; warnings saying what was left out; its root
    model's XML and how many model parts it has, for ``simple``). Every break of the specification that would
    leave the rocket wrong or unread is an ``InputError``."""
    text, parts, root = root_model(data, limit)
    if text is None:
        if parts == 0:
            raise InputError(file, "", "the 3MF package holds no 3D model part (no .model file): it holds no mesh")
        raise InputError(file, "_rels/.rels", f"names {root} as the 3D model, but the package holds no such part")
    _check_xml(text, file, root)
    found = [(m.start(), _attributes(m.group())) for m in _TAG[b"object"].finditer(text)]
    objects = {attributes.get("id", ""): attributes for _, attributes in found}
    for m in _TAG[b"component"].finditer(text):
        owner = [a.get("id", "?") for start, a in found if start < m.start()][-1:] or ["?"]
        _check_transform(_attributes(m.group()), file, f"object {owner[0]}'s component")
    items = [_attributes(tag) for tag in _TAG[b"item"].findall(text)]
    if not items:
        raise InputError(file, "build", "has no items: the 3MF file places no object to print")
    left_out, warnings = [], []
    for number, item in enumerate(items, 1):
        _check_transform(item, file, f"build item {number}")
        if any(k.endswith(":path") for k in item):
            continue        # an object in another model part (production extension): trimesh resolves it
        wanted = item.get("objectid", "")
        if wanted not in objects:
            held = ", ".join(sorted(objects, key=lambda i: (len(i), i))) or "none"
            raise InputError(file, f"build item {number}", f"names object {wanted!r}, which the 3MF file does "
                                                           f"not define (its objects: {held}): a part of the "
                                                           "model is missing")
        kind = objects[wanted].get("type", "model")
        if kind in NOT_PRINTED:
            name = objects[wanted].get("name") or f"id {wanted}"
            left_out.append(number)
            warnings.append(f"left out object {name!r}: {NOT_PRINTED[kind]} (type=\"{kind}\")")
    if len(left_out) == len(items):
        raise InputError(file, "build", "places only objects that are not the printed model (print supports "
                                        "or type \"other\"): no rocket to read")
    if left_out:
        data, text = _without_items(data, root, text, left_out)
    return data, warnings, text, parts


def _check_xml(text: bytes, file: str, part: str) -> None:
    """The model part is well-formed XML (expat: the checks below read its tags, trimesh its tree)."""
    from xml.parsers import expat

    try:
        expat.ParserCreate().Parse(text, True)
    except expat.ExpatError as exc:
        raise InputError(file, part, f"is not well-formed XML ({exc}): a damaged or truncated 3MF") from None


def _check_transform(attributes: dict[str, str], file: str, what: str) -> None:
    """A 3MF transform is 12 numbers (core specification §3.3: a 4×3 matrix, its last column implied)."""
    if "transform" not in attributes:
        return
    words = attributes["transform"].split()
    try:
        numbers = np.array(words, dtype=np.float64)
    except ValueError:
        raise InputError(file, f"{what}'s transform", f"{attributes['transform']!r} holds a word that is not a "
                                                      "number; a 3MF transform is 12 numbers") from None
    if len(words) != 12:
        raise InputError(file, f"{what}'s transform", f"has {len(words)} numbers, a 3MF transform has 12")
    if not np.isfinite(numbers).all():
        raise InputError(file, f"{what}'s transform", "has a NaN or infinite number")


def _without_items(data: bytes, root: str, text: bytes, numbers: list[int]) -> tuple[bytes, bytes]:
    """(the package, its root model's XML) with the root model's build items ``numbers`` (1-based) taken out."""
    found = list(re.finditer(rb"<item\b[^>]*?(?:/>|>.*?</item\s*>)", text, re.S))
    kept = bytearray()
    end = 0
    for number in numbers:
        match = found[number - 1]
        kept += text[end:match.start()]
        end = match.end()
    kept += text[end:]
    out = io.BytesIO()
    with zipfile.ZipFile(io.BytesIO(data)) as source, zipfile.ZipFile(out, "w", zipfile.ZIP_STORED) as target:
        for info in source.infolist():
            target.writestr(info.filename, bytes(kept) if info.filename.lower().lstrip("/") == root.lower()
                            .lstrip("/") else source.read(info))
    return out.getvalue(), bytes(kept)


_XML_NUMBER = rb'"\s*([-+0-9.eE]+)\s*"'
_VERTEX = re.compile(rb"<vertex\s+x=" + _XML_NUMBER + rb"\s+y=" + _XML_NUMBER + rb"\s+z=" + _XML_NUMBER)
_TRIANGLE = re.compile(rb"<triangle\s+v1=" + _XML_NUMBER + rb"\s+v2=" + _XML_NUMBER + rb"\s+v3=" + _XML_NUMBER)


def simple(text: bytes, parts: int) -> np.ndarray | None:
    """A 3MF file of one mesh object placed without a transform (what OpenSCAD writes), read with numpy from its
    root model's XML ``text`` (``checked``'s, of a package of ``parts`` model parts); None for anything else
    (components, transforms, several objects or model parts), which trimesh reads."""
    if parts != 1 or text.count(b"<object") != 1 or b"<components" in text or b"transform=" in text:
        return None
    try:
        vertices = np.array(_VERTEX.findall(text), dtype=np.float64)
        faces = np.array(_TRIANGLE.findall(text), dtype=np.int64)
    except ValueError:
        return None
    if len(faces) == 0 or len(vertices) == 0 or faces.min() < 0 or faces.max() >= len(vertices) or \
            len(faces) != len(re.findall(rb"<triangle[\s/>]", text)) or \
            len(vertices) != len(re.findall(rb"<vertex[\s/>]", text)):      # every element read, or trimesh
        return None
    return vertices[faces].astype(np.float32)


def unit(data: bytes, file: str, limit: int) -> str | None:
    """The ``unit`` attribute of a 3MF file's root model (default millimetre, as the specification says);
    one the specification does not list is an ``InputError`` (guessing past it would hide a broken writer)."""
    text, _, _ = root_model(data, limit)
    if text is None:
        return None
    m = re.search(rb"<model[^>]*\bunit\s*=\s*[\"']([^\"']*)[\"']", text[:4096], re.I)
    given = m.group(1).decode("utf-8", "replace") if m else "millimeter"
    if given.lower() not in UNITS:
        raise InputError(file, "unit", f"{given!r} is not a 3MF unit (the specification's: {', '.join(UNITS)}); "
                                       "give --units for the unit the model was drawn in")
    return UNITS[given.lower()]
