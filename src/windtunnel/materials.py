"""Built-in material densities, kg/m³.

Bulk densities as used by OpenRocket's material database (OpenRocket 15.03 `Databases.java`) and
typical manufacturers' data for 3D-printing filaments.
"""
from __future__ import annotations

from functools import lru_cache

DENSITY = {
    "balsa": 170.0,
    "basswood": 500.0,
    "birch": 670.0,
    "birch plywood": 630.0,
    "plywood": 630.0,
    "spruce": 450.0,
    "maple": 755.0,
    "cork": 240.0,
    "pine": 530.0,
    "cardboard": 680.0,
    "kraft phenolic": 950.0,
    "paper": 820.0,
    "fibreglass": 1850.0,
    "fiberglass": 1850.0,
    "carbon fibre": 1780.0,
    "carbon fiber": 1780.0,
    "blue tube": 1300.0,
    "pla": 1240.0,
    "abs": 1040.0,
    "petg": 1270.0,
    "nylon": 1150.0,
    "polystyrene": 1050.0,
    "polycarbonate": 1200.0,
    "acrylic": 1190.0,
    "pvc": 1390.0,
    "delrin": 1420.0,   # acetal (POM): OpenRocket's rail-button material
    "styrofoam": 30.0,
    "depron": 40.0,
    "expanded polystyrene": 20.0,    # EPS: OpenRocket's "Styrofoam (generic EPS)"
    "extruded polystyrene": 32.0,    # XPS: OpenRocket's "Styrofoam "Blue foam" (XPS)"
    "aluminium": 2700.0,
    "aluminum": 2700.0,
    "brass": 8600.0,
    "steel": 7850.0,
    "titanium": 4500.0,
}

# Trade and chemical names of a material in the table: G10 and FR4 are glass-fibre epoxy laminates (NEMA LI 1
# grades), the fibreglass fin stock is sold as; Delrin is DuPont's acetal (polyoxymethylene, POM); Lexan SABIC's
# polycarbonate. Then the other names builders write: glass fibre and GFRP/GRP (glass-fibre-reinforced plastic) for
# fibreglass, CFRP for carbon fibre, ply for plywood (aircraft ply is birch), HIPS (high-impact polystyrene, a kit
# nose's) and styrene, Perspex/Plexiglas/PMMA for acrylic, polylactic acid for PLA, card for cardboard.
ALIASES = {"g10": "fibreglass", "fr4": "fibreglass", "acetal": "delrin", "pom": "delrin", "polyoxymethylene": "delrin",
           "lexan": "polycarbonate",
           "glass fibre": "fibreglass", "glass fiber": "fibreglass", "gfrp": "fibreglass", "grp": "fibreglass",
           "glass reinforced plastic": "fibreglass", "fibreglass epoxy": "fibreglass", "cfrp": "carbon fibre",
           "ply": "plywood", "birch ply": "birch plywood", "aircraft ply": "birch plywood",
           "aircraft plywood": "birch plywood", "phenolic": "kraft phenolic", "styrene": "polystyrene",
           "hips": "polystyrene", "perspex": "acrylic", "plexiglas": "acrylic", "plexiglass": "acrylic",
           "pmma": "acrylic", "polylactic acid": "pla", "card": "cardboard", "stainless steel": "steel",
           # foam, never the solid plastic it is blown from (1,050 kg/m³ to its 20–40): a polystyrene foam is
           # OpenRocket's generic EPS, blue foam its XPS
           "eps": "expanded polystyrene", "polystyrene foam": "expanded polystyrene",
           "foam polystyrene": "expanded polystyrene", "styrene foam": "expanded polystyrene",
           "eps foam": "expanded polystyrene", "xps": "extruded polystyrene", "xps foam": "extruded polystyrene",
           "blue foam": "extruded polystyrene"}
# The words after a material's name that say only what kind it is ("ABS plastic", "PLA filament"), dropped as "wood"
# is after balsa's.
KIND_AFTER = ("plastic", "filament")

# Words for a kind of material, not a material: each has its own density (PLA 1,240 kg/m³ and polystyrene 1,050 are
# both "plastic"; balsa 170 and birch 670 both "wood"), so the table's of that kind are named to choose from, never
# the nearest string ("plastic" read as "pla").
KINDS = {"plastic": ("polystyrene", "abs", "pla", "petg", "nylon", "polycarbonate", "acrylic", "pvc", "delrin"),
         "filament": ("pla", "abs", "petg", "nylon"),
         "wood": ("balsa", "basswood", "birch", "plywood", "spruce", "maple", "pine"),
         "metal": ("aluminium", "brass", "steel", "titanium"),
         "foam": ("styrofoam", "depron", "expanded polystyrene", "extruded polystyrene"),
         "composite": ("fibreglass", "carbon fibre", "kraft phenolic", "blue tube")}
KIND_WORDS = {"plastics": "plastic", "3d print": "filament", "3d printed": "filament",
              "wooden": "wood", "hardwood": "wood", "metals": "metal", "foam board": "foam", "foamed": "foam",
              "foams": "foam", "woods": "wood", "honeycomb": "honeycomb"}
# The kind a word of a name makes it, ahead of any other word's: a foam of a plastic ("PVC foam", "PLA foam") is a
# foam, and a honeycomb (of aluminium, of paper) none of the table's solids
FORM_KINDS = ("foam", "honeycomb")


# The materials a nose cone or tail cone is moulded, printed, rolled or laid up from as a shell, never solid: kit
# noses are moulded polystyrene, printed ones a few perimeters of filament, high-power ones laid-up glass or carbon,
# a classroom one rolled card. Wood, foam and cork noses are turned or carved solid; metal ones are spun or machined
# (either), Delrin ones machined solid.
SHELLS = frozenset({"polystyrene", "abs", "pla", "petg", "nylon", "polycarbonate", "acrylic", "pvc", "fibreglass",
                    "fiberglass", "carbon fibre", "carbon fiber", "paper", "cardboard"})

# Sheet and tube stock: rolled or wound into walls a millimetre or two thick, never a solid block of it (a mesh
# drawn solid and weighed as one is many times the rocket's mass: mass_model.sheet_note).
SHEETS = frozenset({"cardboard", "paper", "kraft phenolic", "blue tube"})

# kg/m³: a density given with no material that only the shell plastics and laid-up composites have: every one of the
# table's lies in it (ABS 1,040 to fibreglass 1,850), no wood of it (maple 755; kraft phenolic 950, a tube's) nor
# metal (aluminium 2,700). Delrin (1,420) lies in it too, though machined solid: its nose answers with its mass.
# Paper (820) and cardboard (680) lie among the woods: a rolled card cone given by its density alone is not told
# from a turned wooden one, so it is not questioned.
SHELL_DENSITY = (1000.0, 2000.0)


def shell(material: str, density: float) -> bool:
    """Whether a part of ``material`` (the table's, any way written), or of ``density`` alone (kg/m³, where the
    material is none of the table's: a design's `density = 1050`), is made as a shell (SHELLS, SHELL_DENSITY)."""
    found = known(material)
    return found in SHELLS if found is not None else SHELL_DENSITY[0] <= density <= SHELL_DENSITY[1]


def sheet(material: str) -> bool:
    """Whether ``material`` (the table's, any way written) is sheet or tube stock (SHEETS)."""
    return known(material) in SHEETS


def _forms(name: str, loose: bool = False) -> list[str]:
    """The ways a material's name is written, the table's first: in any case, spacing or hyphens ("blue-tube"),
    "bass wood" for basswood, and "balsa wood" or "balsawood" for balsa (with "wood" dropped: 'basswood', the
    spelling nearest "balsa wood", is 500 kg/m³ to balsa's 170, and tripled a pupil's fins); ``loose``: a last word
    like "wood" ("balsa wod") dropped too, for the nearest name."""
    words = " ".join(name.lower().replace("-", " ").replace("_", " ").split())
    forms = [words, words.replace(" ", "")]
    if words.endswith("wood") and words[:-4].strip():
        forms.append(words[:-4].strip())
    *named, after = words.split(" ")
    if named and after in KIND_AFTER:
        forms.append(" ".join(named))
    *first, last = words.split(" ")
    if loose and first:
        import difflib
        if difflib.SequenceMatcher(None, last, "wood").ratio() >= 0.75:
            forms.append(" ".join(first))
    return forms


@lru_cache(maxsize=256)   # a pure function of the name (the tables are constants): a sweep's every variant asks
def known(name: str) -> str | None:   # its parts' few materials again, a row several times
    """The table's name of the material ``name`` (``_forms``), else None."""
    return next((ALIASES.get(form, form) for form in _forms(name) if ALIASES.get(form, form) in DENSITY), None)


def density(name: str) -> float:
    """Density of a named material (written any way ``_forms`` reads); KeyError if unknown."""
    found = known(name)
    if found is None:
        raise KeyError(name)
    return DENSITY[found]


def nearest(name: str, among=None) -> str | None:
    """The table's name (of ``among``: default all) nearest an unknown ``name`` in any of its forms (difflib's
    ratio, its 0.6 cutoff), else None: "balsa wod" is balsa."""
    import difflib

    def likeness(key: str) -> float:
        return max(difflib.SequenceMatcher(None, form, key).ratio() for form in _forms(name, loose=True))
    best = max(sorted(DENSITY if among is None else among), key=likeness, default=None)
    return best if best is not None and likeness(best) >= 0.6 else None


def _kind_said(words: str) -> tuple[str, tuple[str, ...]] | None:
    """(the kind, the table's materials of it) a word of ``words`` confines a suggestion to, so that no word the
    nearest name drops changes the material's class: a kind's word (FORM_KINDS' first: "polystyrene foam" was "did
    you mean 'polystyrene'?", 1,050 kg/m³ for a 20 kg/m³ foam), else a material's own ("carbon steel" a metal, not
    'carbon fiber'); None: no word says."""
    split = [KIND_WORDS.get(w, w) for w in words.split()]
    for kind in (*FORM_KINDS, *reversed(split)):   # (the last word names the thing: "wood filament" is a filament)
        if kind in split and (kind in KINDS or kind in FORM_KINDS):
            return kind, KINDS.get(kind, ())
    for word in words.split():
        found = known(word)
        if found is not None:
            return found, next((group for group in KINDS.values() if found in group), (found,))
    return None


def _named_in(words: str) -> str | None:
    """The table's material a run of whole words of ``words`` names, the longest run first: "balsa wood 3/32" is
    balsa (the nearest whole string was 'basswood', three times as dense)."""
    split = words.split()
    for size in range(len(split) - 1, 0, -1):   # (the whole string is not the table's: it is unknown)
        for start in range(len(split) - size + 1):
            found = known(" ".join(split[start:start + size]))
            if found is not None:
                return found
    return None


def unknown_hint(name: str) -> str:
    """What to say of an unknown material ``name``: the table's materials of its kind (" (which plastic? the table
    has polystyrene, abs, …)"), else the nearest name of the kind a word of it says (``_kind_said``; " (did you
    mean 'balsa'?)"), else the kind's to choose from, else ""."""
    words = " ".join(name.lower().replace("-", " ").replace("_", " ").split())
    kind = KIND_WORDS.get(words, words)
    if kind in KINDS:
        return f" (which {kind}? the table has {', '.join(KINDS[kind])})"
    said = _kind_said(words)
    inside = _named_in(words)
    # (a kind's word confines it: never the plastic of "PVC foam")
    if inside is not None and (said is None or said[0] not in (*KINDS, *FORM_KINDS) or inside in said[1]):
        rest = [w for w in words.split() if any(c.isdigit() for c in w)]
        size = f" Name the material alone: a size ('{rest[0]}') goes in its own field, such as thickness" if rest \
            else ""
        return f" (did you mean '{inside}'?{size})"
    near = nearest(name, said[1] if said else None)
    if near:
        return f" (did you mean '{near}'?)"
    if said and said[1]:
        return f" (which {said[0]}? the table has {', '.join(said[1])})"
    return f" (the table has no {said[0]})" if said else ""
