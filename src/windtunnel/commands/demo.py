"""``windtunnel demo``: animate the pivot test for a classroom (memo fig. 9-16)."""
from __future__ import annotations

import dataclasses
import math

import click

from ..option_rules import SPANS
from ..typed_lengths import balance_point
from ..units import split as split_unit
from .common import (AngleNotRadians, Finite, as_it_is, check_outputs, input_files, input_options, mach_option,
                     needs_a_body)
from ..judging.load import load_input, parse_speed, refused
from .pivot import coefficient_options, coefficients_from


@click.command("demo")
@click.argument("design", required=False, type=click.Path(dir_okay=False))
@click.option("-o", "--output", default="pivot.gif", show_default=True, type=click.Path(dir_okay=False),
              help="The animation: .gif (Pillow) or .mp4 (needs ffmpeg).")
@click.option("--pivot", "pivots", multiple=True, metavar="X",
              help='A pivot position from the nose tip, e.g. "180 mm" (repeat for more tunnels) '
                   "[default: the memo's three: ahead of both CPs, at the low-α CP, behind both].")
@click.option("--from", "start", type=AngleNotRadians(**SPANS["release"].click), default=15.0,
              show_default=True, metavar="DEG", help="Displacement at release, degrees.")
@click.option("--speed", "speed_text", metavar="SPEED", default="10 m/s", show_default=True,
              help='Airspeed, e.g. "10 m/s", "20 mph", "36 km/h" (a bare number is m/s; 0.1–100 m/s).')
@click.option("--duration", type=Finite(**SPANS["demo_duration"].click), default=8.0, show_default=True,
              help="Length of the animation, s.")
@click.option("--fps", type=Finite(**SPANS["demo_fps"].click), default=15.0, show_default=True,
              help="Frames per second.")
@click.option("--dpi", type=click.IntRange(**SPANS["demo_dpi"].click), default=100, show_default=True,
              help="Resolution (three tunnels at 100 dpi are 1280 × 580 pixels, text 19 px high).")
@click.option("--free-flight", is_flag=True,
              help="Add a fourth tunnel with the pivot at the CG: how the rocket turns in free flight.")
@click.option("--cg", "cg_text", metavar="X", help='Measured balance point from the nose tip, e.g. "221 mm" (a bare '
              "number is in the design's length unit; a mesh's own mass is placed so the rocket balances there): "
              "the CG drawn and the free-flight pivot.")
@mach_option(None, "Mach number for the fin lift slope and CP (0–3) [default: the airstream's, --speed at sea level "
                   "and 15 °C to 2 decimals: 0.03 at 10 m/s].")
@coefficient_options
@input_options
def command(design, output, pivots, start, speed_text, duration, fps, dpi, free_flight, cg_text, mach, cdc, eta,
            fin_cn90, roll, units, axis, nose, material, density, wall, infill, mass_text, extras, stage, config):
    """Animate DESIGN on its pivot in the airstream (.toml, .stl or .ork; default: the bundled Alpha-like example)."""
    from ..errors import InputError
    from ..pivot import experiment as run
    from ..present import animate

    speed = parse_speed(speed_text, "--speed", "tunnel_speed")   # as fly's --wind: "20 mph" (bare: m/s)
    number, unit = split_unit(speed_text, "m/s")   # (``units`` is --units here)
    speed_said = "" if unit == "m/s" else f"{number:g} {unit}"   # titled as given, with its m/s
    path, rocket = load_input(design, units, axis, nose, material, density, wall, infill, mass_text, extras, stage,
                              config)
    needs_a_body(path, rocket, "demo")
    check_outputs(input_files(path, rocket, extras), o=output)
    cg = balance_point(cg_text, "--cg", rocket)
    if cg is not None:    # measured, as analyze takes it: a mesh's own mass placed so it balances there (its swing too)
        from ..inputs.mesh.construction import measured
        rocket = measured(rocket, cg, str(path))
    if mach is None:   # the airstream drawn: --speed 100 was labelled "Mach 0.03", the old default, not its 0.29
        from ..flight.atmosphere import Atmosphere
        mach = round(speed / Atmosphere().state(0.0).speed_of_sound, 2)
    try:
        exp = run(rocket, displacements=(start, 90.0), mach=mach,
                  coefficients=coefficients_from(cdc, eta, fin_cn90, roll))
    except ValueError as exc:
        raise InputError(str(path), "demo", str(exc)) from None
    if cg is not None:    # a design's parts keep their places: the measured point is the CG drawn and swung about
        exp = dataclasses.replace(exp, cg=cg)
    from ..refusals import no_swing
    refused(path, no_swing(exp.mass))
    displacement = math.radians(start)
    if pivots:
        from ..present.report_text import length_text
        tunnels = []
        for text in pivots:
            x = _pivot_at(text, rocket)
            tunnels.append(animate.Tunnel(x, f"pivot at {length_text(x, rocket.length_unit)}"))   # (its unit said)
        if free_flight and not rocket.mass_only:
            tunnels.append(animate.free_flight_tunnel(exp))
    else:
        tunnels = animate.memo_tunnels(exp, displacement, free_flight)
    demo = animate.render(exp, tunnels, output, displacement=displacement, speed=speed, speed_said=speed_said,
                          duration=duration, fps=fps, dpi=dpi)
    if rocket.incomplete:     # as pivot and fly say it: the model as it is (its free-flight CG assumed, say)
        from ..errors import printable
        click.echo(f"incomplete — the demo of this model {as_it_is(rocket)}: "
                   f"{printable('; '.join(rocket.incomplete), 400)}")
    if free_flight and rocket.mass_only:   # as pivot says it: no CG, so no tunnel pivoting there
        click.echo("no free-flight tunnel: the CG is not known (the model's mass is missing)")
    click.echo(f"wrote {output}: {demo.frames} frames at {fps:g} fps")
    for tunnel, caption in zip(demo.tunnels, demo.captions):   # as the frames' titles say it
        click.echo(f"  {tunnel.label}: {caption}" + (f" — {tunnel.note}" if tunnel.note else ""))
    moving = [t.label.split(" ")[0] if t.label.startswith("(") else t.label
              for t, settled in zip(demo.tunnels, demo.settled) if not settled]
    if moving:
        click.echo(f"  still turning at the end of the {duration:g} s shown: {', '.join(moving)} (a longer --duration "
                   "shows where it comes to rest)")



BARE_PIVOT = 0.01   # of the length: a bare number nearer the nose tip (0.18, metres meant, is 0.18 mm) is asked


def _pivot_at(text: str, rocket) -> float:
    """A --pivot position from the nose tip, inside the rocket (one range said for every pivot: it said 0–270 mm for
    300, then refused 0 as outside 2.7–270 mm). A bare number nearer the tip than BARE_PIVOT of the length is asked
    for its unit, naming the reading that fits: a bare 0.18 (metres meant) is 0.18 mm, on the tip."""
    from .. import units
    from ..errors import InputError
    from ..limits import fitting_unit
    x = balance_point(text, "--pivot", rocket, fore=0.0)
    length = rocket.length
    if units.split(text, "")[1] or x >= BARE_PIVOT * length:
        return x
    number, unit = units.split(text, rocket.length_unit)
    alt = fitting_unit(number, BARE_PIVOT * length, length, exclude=unit, prefer=0.6 * length)
    give = f'give its unit to pivot there ("{number:g} {unit}")'
    said = f'did you mean "{number:g} {alt}"? Or {give}' if alt else give
    raise InputError("", "--pivot", f"a bare {number:g} is {number:g} {unit}, on the nose tip (within "
                                    f"{BARE_PIVOT:.0%} of the length): {said}")
