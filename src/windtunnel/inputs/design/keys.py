"""The design file's keys: the ones each table takes (by its kind, where kinds differ), the words a bare
number of each is read in, and the hint for an unknown key (the nearest one, or the table it belongs in).
"""
from __future__ import annotations

import difflib


TOP_KEYS = {"name", "units", "component", "fins", "mass", "motor", "recovery", "lug", "finish", "fin_section",
            "tube_fins", "pod", "incomplete", "launch", "stage"}
FINISHES = ["rough", "unfinished", "regular", "smooth", "polished"]   # flight/drag.py roughness heights
FIN_SECTIONS = ["square", "rounded", "airfoil", "wedge"]   # drag.FIN_SECTIONS (imported lazily there)
# other names a flyer gives a sharp section: answered with "did you mean 'wedge'?"
SECTION_SPELLINGS = {name: "wedge" for name in ("diamond", "double wedge", "double-wedge", "sharp", "sharpened",
                                                 "bevelled", "beveled", "bevel", "chamfered", "hexagonal")}
COMPONENT_KEYS = {"kind", "name", "shape", "length", "diameter", "fore_diameter", "aft_diameter", "parameter",
                  "thickness", "solid", "material", "density", "mass", "cg", "finish"}
FIN_KEYS = {"kind", "name", "count", "root_chord", "tip_chord", "span", "sweep", "thickness", "material",
            "density", "position", "points", "mass", "cg", "roll", "cant", "finish", "fin_section", "bevel"}
MASS_KEYS = {"name", "mass", "position", "inertia"}
MOTOR_KEYS = {"file", "designation", "manufacturer", "position", "delay", "digest", "mount_diameter", "mount_length"}
RECOVERY_KEYS = {"kind", "diameter", "cd", "length", "width", "deploy", "deploy_altitude", "deploy_delay"}
LAUNCH_KEYS = {"rail_length", "rail_angle", "rail_bearing", "wind", "wind_from", "wind_profile", "wind_height",
               "turbulence", "seed", "site_altitude", "temperature"}
TUBE_FIN_KEYS = {"name", "count", "length", "diameter", "thickness", "position", "roll", "material", "density",
                 "mass", "cg", "finish"}
POD_KEYS = {"name", "count", "offset", "roll", "position", "component", "fins"}
LUG_KEYS = {"name", "length", "diameter", "inner_diameter", "position", "material", "density", "mass", "cg",
            "finish", "kind", "height", "side_area"}
# Keys that belong to some kinds of a table only. Written for another kind they would be ignored silently (a
# freeform fin's span, a body tube's shape: a sweep over one gave the same row many times), so they are
# refused. A kind left out is the reader's default (DEFAULT_KIND).
KIND_KEYS = {
    "component": {"diameter": {"nose", "body"}, "fore_diameter": {"transition"}, "aft_diameter": {"transition"},
                  "shape": {"nose", "transition"}, "parameter": {"nose", "transition"}},
    "fins": {"root_chord": {"trapezoidal", "elliptical"}, "span": {"trapezoidal", "elliptical"},
             "tip_chord": {"trapezoidal"}, "sweep": {"trapezoidal"}, "points": {"freeform"}},
    "recovery": {"diameter": {"parachute"}, "length": {"streamer"}, "width": {"streamer"}},
    "lug": {"length": {"lug"}, "inner_diameter": {"lug"}, "height": {"button"}, "side_area": {"button"}},
}
DEFAULT_KIND = {"fins": "trapezoidal", "recovery": "parachute", "lug": "lug"}
# Other names of a component's kind (OpenRocket's part names among them), answered with the kind meant: "tube" was
# answered with no suggestion, "body tube" with 'body'
KIND_SPELLINGS = {"component": {"tube": "body", "body tube": "body", "nose cone": "nose", "tail cone": "transition",
                                "boat tail": "transition", "boattail": "transition", "reducer": "transition"}}
# The quantity a bare number of each field is read as (the _Table reader it goes through): a length or a mass
# in the file's [units], an angle in degrees, the [launch] wind in m/s. Whoever writes or varies a field
# (sweep --vary) says the unit its bare numbers are in by this.
BARE_KIND = {**dict.fromkeys(("length", "diameter", "fore_diameter", "aft_diameter", "thickness", "cg", "root_chord",
                              "tip_chord", "span", "sweep", "position", "offset", "inner_diameter", "height", "width",
                              "mount_diameter", "mount_length", "deploy_altitude", "rail_length", "wind_height",
                              "site_altitude", "bevel"),
                             "length"),
             "mass": "mass", **dict.fromkeys(("roll", "cant", "rail_angle", "rail_bearing", "wind_from"), "angle"),
             "wind": "speed"}
# Fields a quantity of a second kind sets too (``_sweep``: a trapezoidal fin's sweep as a length or its angle)
ALSO_KIND = {"sweep": "angle", "site_altitude": "height", "deploy_altitude": "height"}   # (heights: "1.5 km" too)


def kind_keys(section: str, allowed: set[str], kind: str | None) -> set[str]:
    """The keys of ``allowed`` (a ``section``'s) that a table of ``kind`` uses."""
    only = KIND_KEYS.get(section, {})
    return {k for k in allowed if k not in only or kind in only[k]}


# The tables whose keys depend on their kind (KIND_KEYS), by the keys they allow
KIND_TABLES = {"component": COMPONENT_KEYS, "fins": FIN_KEYS, "recovery": RECOVERY_KEYS, "lug": LUG_KEYS}


def _keys_of_its_kind(data: dict, allowed: set[str]) -> set[str]:
    """The keys of ``allowed`` that the table ``data``'s kind takes, where its kind is one (a misspelt kind is
    refused when it is read); else all of ``allowed``."""
    for section, keys in KIND_TABLES.items():
        kind = data.get("kind", DEFAULT_KIND.get(section))
        if keys == allowed and isinstance(kind, str):
            kind = kind.strip().casefold()   # as _Table.text reads it: "Transition"
            if kind in set().union(*KIND_KEYS[section].values()):
                return kind_keys(section, allowed, kind)
    return allowed


# The tables a design's keys belong in, by their keys: an unknown key that is another table's is said to be its
# (`delay` in [recovery] was "did you mean 'deploy'?", where it is the motor's)
SECTION_KEYS = {"[motor]": MOTOR_KEYS, "[recovery]": RECOVERY_KEYS, "[launch]": LAUNCH_KEYS, "[[fins]]": FIN_KEYS,
                "[[component]]": COMPONENT_KEYS, "[[mass]]": MASS_KEYS, "[[lug]]": LUG_KEYS,
                "[[tube_fins]]": TUBE_FIN_KEYS, "[[pod]]": POD_KEYS, "the top level": TOP_KEYS}
# A tube's inside given as a diameter: its wall is what a design takes (the keys of a lug's, a motor mount's)
INSIDE_KEYS = {"inner_diameter", "inside_diameter", "id", "bore"}


# Other words for a table's own key, by the table: a [[mass]] item's CG is its position (its `cg` is a part's, where
# the part's position is its fore end); the recovery table by what it holds
MEANT = {"[[mass]]": {"cg": "position"},
         # (`fins = 4` in a fin set: its count, not the [[pod]]'s or the top level's fins table)
         "[[fins]]": {"fins": "count"}, "[[tube_fins]]": {"tubes": "count", "tube_fins": "count"},
         "the top level": {"parachute": "recovery", "chute": "recovery", "streamer": "recovery", "engine": "motor",
                           "engines": "motor", "rocket_motor": "motor"}}
# Other words for a key of any table that has it: a fin set's number of fins ("number" was "did you mean 'name'?")
ANY_MEANT = dict.fromkeys(("number", "n", "num", "num_fins", "fin_count", "number_of_fins", "nfins", "n_fins",
                           "fins_count", "quantity", "qty", "how_many"), "count")
# A [motor]'s key for a cluster's size, which a design does not hold ("count" was sent to [[fins]])
CLUSTER_WORDS = {"count", "cluster", "clustered", "cluster_count", "motors", "motor_count", "number_of_motors"}
# Keys a [[component]] is placed by, which it has none of: the stack's order places it
PLACE_WORDS = {"position", "pos", "location", "station", "x", "start", "front"}


def unknown_key_hint(key: str, data: dict, own: set[str], allowed: set[str], where: str) -> str:
    """The words after "unknown key" for ``key`` in the table ``data`` (at ``where``) whose keys are ``allowed``
    (``own``: its kind's): a tube's inside diameter as its wall thickness, (OD − ID)/2; an angle for a key that
    is a length unless written with its unit (sweep_angle = 40: sweep = "40 deg"); the table a key of another
    belongs in; else the nearest key, or the known ones."""
    if key.casefold() in INSIDE_KEYS and "thickness" in own and "diameter" in own:
        od, inner = data.get("diameter"), data[key]
        numbers = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (od, inner))
        said = f": thickness = {(od - inner) / 2:g}" if numbers and od > inner else ""
        return f"a tube's wall is given as its thickness, (OD − ID)/2 with OD its diameter{said}"
    mine = next((name for name, keys in SECTION_KEYS.items() if keys is allowed), "this table")
    meant = MEANT.get(mine, {}).get(key.casefold()) or ANY_MEANT.get(key.casefold())
    if mine == "[[component]]" and key.casefold() in PLACE_WORDS:
        stack = "the [[pod]]'s position places its stack" if where.startswith("pod[") else "from the nose tip"
        return (f"components have no '{key}': they stack aft in the order listed, {stack}; move this "
                "[[component]] table to where the part sits in that order; a part inside or on the body takes a "
                "position: a [[mass]], [[fins]], [[lug]] or the [motor]")
    if meant in own:
        return f"did you mean '{meant}'?"
    if mine == "[motor]" and (meant == "count" or key.casefold() in CLUSTER_WORDS):   # not a fin set's count
        return ("a design holds one motor, its [motor] one motor's: a cluster comes from an .ork (an inner tube's "
                "cluster configuration in OpenRocket); the motor fit, thrust and mass here are of one motor")
    near = nearest_key(key, own)
    if near is not None and ALSO_KIND.get(near) == "angle" and "angle" in key.casefold().split("_"):
        value = data[key]
        typed = f"{value:g}" if isinstance(value, (int, float)) and not isinstance(value, bool) else "40"
        return (f"did you mean '{near}'? An angle needs its unit, {near} = \"{typed} deg\": a bare {near} is a "
                "length in the file's unit")
    others = [name for name, keys in SECTION_KEYS.items() if key in keys and keys is not allowed]
    if others:
        part = [k for k in sorted(own) if key.casefold() in k.split("_")]   # delay: deploy_delay, its own
        also = f"; or did you mean '{part[0]}'?" if len(part) == 1 else ""
        return f"'{key}' is a key of {' and '.join(others[:3])}, not of {mine}: write it there{also}"
    return f"did you mean '{near}'?" if near else f"known: {', '.join(sorted(own))}"


def nearest_key(key: str, keys: set[str]) -> str | None:
    """The key of ``keys`` meant by an unknown ``key``: the same words in another order (``diameter_fore``,
    which difflib reads nearer ``aft_diameter``), else difflib's nearest."""
    words = sorted(key.casefold().split("_"))
    same = [k for k in sorted(keys) if sorted(k.split("_")) == words]
    # of keys that are each a word of it, the last, its head noun: [[launch_lug]] is a lug, not the [launch] table
    named = [w for w in key.casefold().split("_") if w in keys][-1:] if len(set(words) & keys) > 1 else []
    near = same or named or difflib.get_close_matches(key, sorted(keys), n=1)
    return near[0] if near else None
