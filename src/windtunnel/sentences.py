"""A phrase made a sentence: its first letter capitalised, unless its first word is a path or a file name
("m/nonincr.eng: the thrust curve's times go back …" names a file that "M/nonincr.eng" is not, on Linux)."""
from __future__ import annotations

# The files windtunnel reads and writes, by suffix: a first word ending in one is a file's name.
FILE_SUFFIXES = (".eng", ".rse", ".toml", ".ork", ".rkt", ".stl", ".obj", ".ply", ".3mf", ".off", ".glb", ".gltf",
                 ".step", ".stp", ".csv", ".json", ".png", ".svg", ".pdf", ".html", ".txt", ".zip")


def names_a_file(word: str) -> bool:
    """Whether ``word`` (a sentence's first) is a path or a file name: it holds a "/" or "\\", or ends in a
    suffix of ``FILE_SUFFIXES`` (its trailing punctuation aside)."""
    word = word.rstrip(":;,.)")
    return "/" in word or "\\" in word or word.lower().endswith(FILE_SUFFIXES)


def capitalised(text: str) -> str:
    """``text`` with its first letter upper case, a first word that names a file left as it is."""
    first = text.split(maxsplit=1)[0] if text.strip() else ""
    return text if names_a_file(first) else text[:1].upper() + text[1:]


def article(number: str) -> str:
    """"a" or "an" before ``number`` as it is read aloud: an 8…, an 11 or 18 (eleven, eighteen, and their
    thousands); before a motor's letter as it is spelt: an F15, an H128W, a J350W."""
    if number[:1].isalpha():
        return "an" if number[0].upper() in "AEFHILMNORSX" else "a"
    whole = number.split(".")[0]
    return "an" if whole.startswith("8") or (whole[:2] in ("11", "18") and len(whole) in (2, 5)) else "a"
