"""``windtunnel motors [QUERY]``: the bundled motor catalogue with impulse, burn time, thrust, class and delays."""
from __future__ import annotations

import click

from ..motor_choice import say_left_out
from .common import to_json


def motor_row(m) -> dict:
    return {"designation": m.designation, "manufacturer": m.manufacturer, "class": m.certified_class,
            "total_impulse": m.total_impulse, "burn_time": m.burn_time, "average_thrust": m.average_thrust,
            "peak_thrust": max(m.thrust), "delays": list(m.delays), "diameter": m.diameter, "length": m.length,
            "propellant_mass": m.propellant_mass, "total_mass": m.total_mass, "source": m.source,
            "data_source": m.data_source or None, "mass_tabulated": m.mass_curve is not None,
            "delays_source": m.delays_from or None}


@click.command("motors")
@click.argument("words", nargs=-1, metavar="[QUERY]")
@click.option("--diameter", "diameter_text", metavar="D",
              help='Only motors of this diameter, e.g. "18" (mm) or "29 mm".')
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object: the motors as a list (SI units).")
def command(words, diameter_text, as_json):
    """List the bundled motors matching QUERY: a designation with or without its delay ("D12-5", "C6"),
    a maker ("estes") or a class ("G"); or the motors of a thrust-curve file (QUERY a .eng or .rse file,
    as --motor takes it). Delays in seconds; P = plugged (no ejection charge). Before the delays: where the
    curve flown comes from (thrustcurve.org's data source: cert, mfr or user) and its file."""
    from ..errors import InputError
    from ..inputs import motor_file, motors
    from ..inputs.delays import delays_text, unlisted
    from ..inputs.motor_catalogue import ARCHIVE, CURVE_FROM
    from ..typed_lengths import parse_length

    query = " ".join(words)   # unquoted as typed: motors Estes C6
    diameter = parse_length(diameter_text, "--diameter", "mm")
    if diameter is not None and diameter <= 0:
        raise InputError("", "--diameter", f"must be > 0 (got {diameter_text!r})")
    from_file = bool(query) and motor_file.looks_like_a_file(query)
    if from_file:
        left_out: list = []
        found = [m for m in motor_file.load_all(query, left_out)
                 if diameter is None or abs(m.diameter - diameter) <= 0.0005]
        say_left_out(left_out)
        if not found:
            raise InputError(query, "--diameter", f"no motor in the file is {diameter * 1000:g} mm across")
    else:
        found = motors.search(query, diameter)
    if not found and diameter is not None:
        _none_of_that_diameter(query, diameter, diameter_text, motors.search(query, None))
    if not found:
        try:
            known = motors.find(query)[0] if query else None
        except KeyError as exc:
            raise InputError("", "motors", motors.not_found(exc, query, listing="")) from None
        if known is None or diameter is not None:   # the motor is there, of another diameter
            what = f"{query!r} of {diameter * 1000:g} mm" if query else f"the diameter {diameter * 1000:g} mm"
            raise InputError("", "motors", f"no bundled motor matches {what}")
        found = [known]      # a name --motor takes that the search does not list: the motor it flies
    if as_json:
        click.echo(to_json({"motors": [motor_row(m) for m in found]}))
        return
    files = [m.source.removeprefix("bundled:").removeprefix(f"{ARCHIVE}/") for m in found]
    width = max(len("file"), *map(len, files))
    # the designation whole, never cut: it is what --motor takes ("2377-K711-WH-18A" is 16 characters)
    name = max(15, *(len(m.designation) for m in found)) + 1
    header = (f"{'motor':<{name}}{'maker':<22}{'class':>5}{'impulse':>11}{'burn':>8}{'avg':>8}{'peak':>8}"
              f"{'dia':>6}{'mass':>8}  data  {'file':<{width}}  delays")
    lines = [header, f"{'':<{name + 27}}{'N·s':>11}{'s':>8}{'N':>8}{'N':>8}{'mm':>6}{'g':>8}"]
    for m, file in zip(found, files):
        lines.append(f"{m.designation:<{name}}{m.manufacturer[:21]:<22}{m.certified_class:>5}"
                     f"{m.total_impulse:>11.2f}{m.burn_time:>8.2f}{m.average_thrust:>8.1f}{max(m.thrust):>8.1f}"
                     f"{m.diameter * 1000:>6.0f}{m.total_mass * 1000:>8.1f}  {m.data_source or '-':<4}  "
                     f"{file:<{width}}  {'none listed' if unlisted(m) else delays_text(m.delays)}")
    lines.append(f"{len(found)} motor{'s' if len(found) != 1 else ''}"
                 + (f" in {query}" if from_file else f" matching {query!r}" if query else " in the bundled catalogue")
                 + (f" of {diameter * 1000:g} mm" if diameter else "") + "; P = plugged (no ejection charge)")
    lines.append("data: where the curve flown comes from (thrustcurve.org's index): "
                 + ", ".join(f"{k} = {v}" for k, v in CURVE_FROM.items()) + ", - = not stated")
    lines += [f"delays of the {m.designation}: {m.delays_from}" for m in found if m.delays_from]   # (not its file's)
    if not from_file:   # the curves of an entry its name never flies, by more than 5 % off in impulse
        lines += [f"not flown by the name {m.designation} ({m.manufacturer}): "
                  + ", ".join(f"{f} of {i:.2f} N·s ({s or '-'})" for f, i, s in motors.merged_apart(m))
                  + " (--motor FILE flies one)" for m in found if motors.merged_apart(m)]
        lines.append(f"file: in the bundled {ARCHIVE}, or beside it (the single .eng files, the database)")
        lines.append("delays: those of the entry's own files (one maker, designation, diameter and length); an "
                     "entry whose files list only 0 (RASP's placeholder for none listed) takes those of the "
                     "entries of its maker, designation and diameter")
    click.echo("\n".join(lines))


def _none_of_that_diameter(query: str, diameter: float, text: str, others: list) -> None:
    """The query's motors are there, none of ``diameter`` (m): say their diameters, and the reading in inches
    where a bare number fits one (--diameter 0.71 for a 0.71 in, 18 mm motor)."""
    from ..errors import InputError
    if not others:
        return
    sizes = sorted({round(m.diameter * 1000) for m in others})
    hint = ""
    inches = diameter * 1000 * 25.4   # the bare number read in inches, in mm
    if text.strip().replace(".", "", 1).isdigit() and any(abs(d - inches) <= 0.6 for d in sizes):
        hint = f'; did you mean --diameter "{text.strip()} in" ({inches:.0f} mm)?'
    listed = ", ".join(map(str, sizes[:12])) + (", …" if len(sizes) > 12 else "")
    whose = ("the bundled motors are" if not query else f"the {len(others)} matching {query!r} are"
             if len(others) > 1 else f"the one matching {query!r} is")
    raise InputError("", "--diameter", f"no bundled motor{f' matching {query!r}' if query else ''} is "
                                       f"{diameter * 1000:g} mm across: {whose} {listed} mm{hint}")
