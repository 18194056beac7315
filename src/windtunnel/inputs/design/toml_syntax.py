"""A design file's TOML read, and what a line TOML refuses most likely meant (a value without its quotes, a
decimal comma, a table given twice, a Windows path, another format saved as .toml).
"""
from __future__ import annotations

import re
import tomllib
from pathlib import Path

from ... import units
from ...errors import InputError
from .. import files


ARRAY_TABLES = {"component", "fins", "mass", "lug", "tube_fins", "pod", "stage"}   # the [[name]] tables


def _read_toml(path: Path, what: str) -> dict:
    return read_toml_text(path, what)[1]


def read_toml_text(path: Path, what: str) -> tuple[str, dict]:
    """(the file's text as decoded, its TOML data), read through ``files`` as every input file is."""
    text = files.read_text(path, what)
    try:
        return text, tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        # (an ASCII STL given to --with is a mesh, not a TOML file with a slip at its line 1)
        raise files.another_input(text[:4096].encode(), str(path), what) or \
            InputError(str(path), "", f"TOML syntax error: {exc}"
                                      f"{_unquoted_hint(text, str(exc)) or _other_format(text)}") from None
    except RecursionError:   # tomllib parses nested arrays and inline tables recursively
        raise InputError(str(path), "", "arrays or tables nested too deeply (hundreds of levels): "
                                        "not a design file") from None


def _other_format(text: str) -> str:
    """For a file TOML refuses that is another text format saved as .toml (JSON, YAML, CSV, XML), which it looks
    like: a design file is TOML, whose every line is a `key = value` or a [table] header."""
    lines = [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        return ""
    first = lines[0]
    if first.startswith("{") or (first.startswith("[") and _json(text)):
        kind = "JSON"
    elif first.startswith("<"):
        kind = "XML"
    elif first == "---" or re.match(r"[\w\s\"'-]+:(\s|$)", first) and "=" not in first:
        kind = "YAML"
    elif "," in first and "=" not in first and all(ln.count(",") == first.count(",") for ln in lines[1:4]):
        kind = "CSV"
    else:
        return ""
    return (f"; it looks like {kind}, not TOML: a design file is TOML (key = value lines and [table] headers, as "
            f"examples/alpha.toml)")


def _json(text: str) -> bool:
    import json
    try:
        json.loads(text)
    except ValueError:
        return False
    return True


def _unquoted_hint(text: str, error: str) -> str:
    """For ``name = Alpha`` or ``length = 70 mm`` (TOML refuses both at that line): the value needs quotes."""
    at = re.search(r"\(at line (\d+)", error)
    lines = text.splitlines()
    if not at or not 0 < int(at.group(1)) <= len(lines):
        return ""
    here = lines[int(at.group(1)) - 1]
    curly = next((q for q in "“”‘’„″" if q in here), None)
    if curly is not None:   # a word processor's quotes: TOML reads only straight ones
        return f"; {curly} is a curly quote (a word processor's): use straight quotes, \" or '"
    header = re.match(r"\s*(\[\[?)\s*([\w.\"-]+)\s*\]", here)
    if header and error.startswith("Cannot declare"):   # tomllib's words for a [table] given twice
        name = header.group(2)
        if header.group(1) == "[" and name in ARRAY_TABLES:
            return f"; [{name}] is a single table: for several, write each as [[{name}]] (double brackets)"
        return f"; [{name}] is given twice: keep one" + (" (a design holds one motor)" if name == "motor" else "")
    if header and error.startswith("Cannot overwrite a value"):   # a key above of the table's name
        name = header.group(2)
        return f"; {name} is both a key above ({name} = …) and this table's name: keep the [{header.group(1)[1:]}" \
               f"{name}]{']' if header.group(1) == '[[' else ''} table" + (
                   " (each mass item is a [[mass]] table with its own name, mass and position)" if name == "mass"
                   else "")
    keyed = re.match(r"\s*([\w.\[\]\"-]+)\s*=", here)
    if keyed and error.startswith("Cannot overwrite a value"):   # tomllib's words for a key given twice in one table
        return f"; {keyed.group(1)[:40]} is given twice in its table: keep one"
    backslashed = re.match(r"\s*([\w.\[\]\"-]+)\s*=\s*\"([^\"]*\\[^\"]*)\"", here)
    if backslashed and error.startswith(("Unescaped", "Invalid hex value")):   # tomllib's words for a bad escape
        return _backslash_hint(*backslashed.groups())
    line = re.match(r"\s*([\w.\[\]\"-]+)\s*=\s*([^\s#\"'\[{][^#]*?)\s*(#.*)?$", here)
    if not line:
        return ""
    key, value = line.groups()[:2]
    # "length = 200," as in a list or a JSON file: the comma is the slip (a unit or a quote aside)
    if value.endswith(",") and value[:-1].strip() and "," not in value[:-1]:
        bare = value[:-1].rstrip()
        fixed = bare if re.fullmatch(r"[-+]?[\d.]+(e[-+]?\d+)?", bare, re.I) else f'"{bare[:60]}"'
        return (f"; the comma after the value is the slip: each line holds one key = value, with no comma at its "
                f"end ({key[:40]} = {fixed})")
    shown = value if len(value) <= 60 else value[:57] + "…"   # shortened inside its quotes, which stay
    comma = units.comma_number(shown)   # the whole number: "1,000.5", not its "1,000"
    if comma and units.typed_decimal(comma) is None:   # "1,000": a thousand, or one? asked; "12,345,678" named
        return f"; {key[:40]} = {shown}: {units.comma_advice(comma)}"
    if comma:       # 70,5 or 2,5 cm: a decimal comma, which TOML reads as the end of the value
        number = units.with_decimal_point(comma)
        fixed = shown.replace(comma, number, 1)
        written = fixed if fixed == number else f'"{fixed}"'
        return f"; a number is written with a decimal point, not a comma: {key[:40]} = {written}"
    if re.fullmatch(r"[-+]?[\d.]+(e[-+]?\d+)?\s*[^\d\s.].*", value, re.I):   # (0.9 is no number with a unit)
        return f"; a number with its unit goes in quotes: {key[:40]} = \"{shown}\""
    if re.fullmatch(r"[A-Za-z].*", value) and value.split()[0] not in ("true", "false", "inf", "nan"):
        return f"; text goes in quotes: {key[:40]} = \"{shown}\""
    return ""


def _backslash_hint(key: str, path: str) -> str:
    """For a Windows path in a "…" string (``file = "motors\\C6.eng"``): TOML reads a backslash there as
    the start of an escape (TOML 1.0 §String)."""
    return (f"; in a \"…\" string a backslash starts an escape: write the path with / ({key[:40]} = "
            f"\"{path[:60].replace(chr(92), '/')}\") or in single quotes ({key[:40]} = '{path[:60]}')")
