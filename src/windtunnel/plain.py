"""Plain Python data from results: numpy scalars and arrays become floats, ints, bools and lists.

Every result's ``to_dict()`` passes through ``plain`` so a caller gets ``float``, never ``np.float64``
(which ``json`` refuses and which prints as ``np.float64(0.18)``). NaN stays a float here; ``to_json``, the one
``--json`` writer of the commands and of ``windtunnel.to_json``, turns it into null.
"""
from __future__ import annotations

import json
import math


def plain(value):
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):     # numpy scalar or array
        return plain(value.tolist())
    return value


SCHEMA_VERSION = 2   # of every --json document (docs/json.md); a renamed or removed key raises it


def to_json(data: dict) -> str:
    """One ``--json`` document: an object led by ``schema_version``, NaN/inf as null (strict JSON has no NaN),
    numpy scalars as numbers."""
    def clean(v):
        if isinstance(v, dict):
            return {k: clean(x) for k, x in v.items()}
        if isinstance(v, list):
            return [clean(x) for x in v]
        if isinstance(v, float) and not math.isfinite(v):
            return None
        return v
    return json.dumps(clean(plain({"schema_version": SCHEMA_VERSION, **data})), indent=2, ensure_ascii=False)
