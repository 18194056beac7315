"""What an experiment refuses to run on, one rule each for its command and the Python API: each gives
``(field, what is wrong)`` or None. A command raises ``InputError(file, field, what)``, the API a ValueError
of the same words (``refuse``), so ``windtunnel.fly`` never flies what ``windtunnel fly`` will not."""
from __future__ import annotations

# Why a bare mesh's mass (Rocket.mass_assumed) is no rocket's, and what settles it, in every message that needs it.
MASS_ASSUMED = "the mesh read as solid PLA gives the shape, not the weight"
MASS_REMEDY = ("weigh it (--mass), or say how it is built (--material or --density, or --wall and --infill for a 3D "
               "print)")


def no_body(rocket, what: str) -> tuple[str, str] | None:
    """A mesh that is no body of revolution, for ``what`` (a flight, a pivot test, a demo, a worksheet): each
    is built on the body's profile, and along no one axis there is none (analyze shows what the mesh holds)."""
    if rocket.unrecognised:
        return what, ("not a body of revolution (two bodies side by side, a flat-sided shape?), so there is "
                      "nothing to build it on (analyze shows what the mesh holds)")
    return None


def named_motors(rocket) -> str:
    """The motors named but not found, said under the field "motor" ("Estes Z999-3 in 'MMT' named but not
    found…", never "motor: motor Estes…")."""
    return rocket.no_motor_words.removeprefix("motor ")


def no_flight(rocket) -> tuple[str, str] | None:
    """Why a flight of ``rocket`` would not be the rocket's: no body, no motor (or one named but not found), its
    mass missing (what flew would be its motor alone), a part missing (the parts modelled are another rocket)."""
    if rocket.unrecognised:
        return no_body(rocket, "fly")
    # Each "FIELD: what is wrong, and a flight needs it: why (and what to give)": the field said once.
    from .model import part_alone
    # a mesh of a part (a nose cone alone): that first, as no motor or mass would make it a rocket
    if part_alone(rocket) and not rocket.cp_assessed:
        return _not_whole(rocket)
    if rocket.motor is None:
        if rocket.unlit:   # its motors are there, none lit on the pad: OpenRocket flies nothing either
            return "ignition", rocket.unlit
        if rocket.motors_missing:
            return "motor", f"{named_motors(rocket)}, and a flight needs its thrust curve: give --motor FILE.eng"
        return "motor", (f"none, and a flight needs one: add {rocket.where_a_motor_goes}"
                         + (", or --motor" if rocket.source else ""))   # (built in code: no command to give it to)
    from .mass import unweighed
    if rocket.mass_only:
        return "mass", f"not known, and a flight needs it: {rocket.mass_only[0]}"
    if missing := unweighed(rocket):   # a Rocket built so in code: as analyze says it
        return "mass", f"not known, and a flight needs it: {missing}; give its parts their masses or materials"
    if not rocket.cp_assessed:
        return _not_whole(rocket)
    if rocket.mass_assumed:
        return "mass", f"only assumed, and a flight needs the rocket's own: {MASS_ASSUMED}; {MASS_REMEDY}"
    return None


def _not_whole(rocket) -> tuple[str, str]:
    return "model", f"not of the whole rocket, and a flight needs every part: {'; '.join(rocket.incomplete)}"


def no_swing(mass: float) -> tuple[str, str] | None:
    """A demo's model of no ``mass`` (kg) has no inertia to swing on its pivot with."""
    return ("mass", "none, so the model has no inertia to swing with on its pivot") if mass <= 0 else None


def no_design_file(rocket) -> tuple[str, str] | None:
    """A mesh written as a design file: its mass is the mesh's as one solid, its parts only outlines."""
    if rocket.mesh is None:
        return None
    return "-o", ("a mesh cannot be written as a design file: its parts have no mass or material of their own "
                  "(analyze and report read the mesh itself)")


def refuse(reason: tuple[str, str] | None, file: str = "") -> None:
    """The API's refusal: a ValueError of the command's line, "file: field: what is wrong" (``file``: the
    Rocket's source; a Rocket built in code has none)."""
    if reason is not None:
        from .errors import InputError
        raise ValueError(InputError(file, *reason).line())


def no_design_cg(path, user: str = "fly flies", field: str = "--cg") -> None:
    """``--cg`` refused for a design, as ``user`` (the command's own words: "fly flies", "the worksheet draws");
    ``field``: the option or argument (``windtunnel.fly``'s ``launch_cg``)."""
    from .errors import InputError
    raise InputError(str(path), field, f"places a mesh's own mass so the rocket balances there; {user} a "
                                        "design's CG where its parts put it (analyze and report --cg judge its "
                                        "margins at a measured balance point; a nose weight in [[mass]] moves it)")
