"""The terminal summary of an analysis, in the design's own units."""
from __future__ import annotations

import math

from .. import stability, units
from ..aero.lateral import turns_with_roll
from ..analysis import NOT_ASSESSED, Analysis, assessed, cg_assumed
from ..errors import printable
from ..model import moved_by, moved_by_mass, moved_note
from ..envelope import rail_said
from ..stability import margin_text
from . import spent_stage
from .report_text import area_text


# The flights of analyze's checks are flown in the launch site's air (the design's [launch] site_altitude and
# temperature, or --site-altitude, --temperature), the standard atmosphere at sea level without one; a high or
# hot site's thinner air lands the rocket faster (memo eq. 26: V ∝ 1/√ρ, +12 % at 1,190 m on a 40 °C day) and
# flies it higher, so a sea-level answer says so.
SEA_LEVEL_NOTE = ("flights at sea level, 15 °C: a high or hot site lands faster and flies higher "
                  "(set it in the design's [launch] site_altitude, temperature, or --site-altitude, --temperature)")


def standard_day(site: dict | None) -> bool:
    """Whether extras["site"] (flight.rail.site_dict) is the standard day at sea level (None: it is)."""
    return not site or (site["site_altitude"] == 0.0 and abs(site["ground_temperature_c"] - 15.0) < 1e-9)


def site_words(site: dict | None) -> str:
    """The air the checks' flights flew in (extras["site"], flight.rail.site_dict): "sea level, 15 °C" or
    "site 1190 m, 40 °C"."""
    if standard_day(site):
        return "sea level, 15 °C"
    return f"site {site['site_altitude']:.0f} m, {round(site['ground_temperature_c'], 1):g} °C"


def site_note(site: dict | None) -> str:
    """The terminal's line on the flights' air: the sea-level note, or where they flew."""
    return SEA_LEVEL_NOTE if standard_day(site) else f"flights at {site_words(site)} (the launch site's air)"


def _fmt(value_si: float | None, unit: str, kind: str = "length", digits: int = 1) -> str:
    if value_si is None or (isinstance(value_si, float) and math.isnan(value_si)):
        return "—"
    return f"{units.to(value_si, unit, kind):.{digits}f} {unit}"


def mesh_axis_text(info: dict) -> str:
    """A mesh's reading along its file: "long axis z, nose at the −z end (found)", "(given)" or "(axis given,
    nose end found)": --cg and every position are from the nose tip, so the end taken matters."""
    axis = info["axis"].rstrip("~")
    text = f"long axis {axis}{' (tilted)' if info['axis'].endswith('~') else ''}"
    if "nose" in info:
        text += f", nose at the {info['nose'].replace('-', '−')}{axis} end"
    found = [info.get("axis_inferred", False), "nose" in info and info.get("nose_inferred", False)]
    given = [not found[0], "nose" in info and not found[1]]
    if not any(given):
        return text + " (found; --axis, --nose set them)"
    if not any(found):
        return text + " (given)"
    return text + (" (axis given, nose end found)" if given[0] else " (axis found, nose end given)")


def envelope_line(env, launch: str = "at launch") -> str:
    """The stability envelope in one sentence: the limit angle, where it turns unstable, the crosswind.
    ``launch``: the launch state's name (stability.launch_state: "without a motor" where it is the one state, said
    so as analyze's checks say it)."""
    lim, unst = env.alpha_limit, env.alpha_unstable
    named = launch if env.governing == "launch" else f"at {env.governing}"
    alone = "" if launch == "at launch" else f" {launch}"
    if lim == 0:
        text = f"envelope: the margin is below {env.required:g} cal already at α = 0 ({named})"
    else:
        text = f"envelope: the margin stays ≥ {env.required:g} cal " + (
            f"to 90°{alone}" if lim is None else f"up to α = {math.degrees(lim):.1f}° ({named})")
    text += ("; the CP stays behind the CG to 90°" if unst is None else
             f"; the CP passes ahead of the CG from α = {math.degrees(unst):.1f}°")
    if env.rail_speed is not None:
        w = env.max_crosswind
        mach = getattr(env.model, "mach", None)   # (the CP against α at the rail exit's Mach: checks.assess)
        text += ("; no crosswind limit at rail exit " if not math.isfinite(w) else   # (not "… rail exit any")
                 f"; max crosswind at rail exit {w:.1f} m/s ")
        text += (f"(leaving the rail at {env.rail_speed:.1f} m/s" + ("" if mach is None else f", Mach {mach:.2f}")
                 + (f";{rail_said(env)}" if env.rail_tilt else "")
                 + f"; wind limit {env.wind_limit:.1f} m/s" + (   # (given at its height; the crosswind at the top)
                     "" if abs(env.rail_top_ratio - 1.0) < 1e-3 else
                     f" at {units.height_text(env.wind_height)}, {env.limit_at_rail_top:.1f} m/s at the rail's top")
                 + ")")
    return text


def render(a: Analysis) -> str:
    r = a.rocket
    lu = r.length_unit
    ld = 1 if lu in ("mm",) else 3 if lu in ("m", "ft") else 2
    lines = [f"{printable(r.name, 120)}  ({printable(r.source)})"]
    if not r.unrecognised:
        overall = (f" ({_fmt(r.overall_length, lu, digits=ld)} overall)"
                   if r.overall_length > r.length + 1e-6 else "")
        lines.append(f"  length {_fmt(r.length, lu, digits=ld)}{overall}, "
                     f"diameter {_fmt(r.reference_diameter, lu, digits=ld)}, "
                     f"Mach {a.mach:g}")
        if r.mesh is not None and "axis" in r.mesh.info:   # which way it was read: the nose tip is the origin
            lines.append(f"  mesh: {mesh_axis_text(r.mesh.info)}")
    if r.motor:
        m = r.motor.motor
        staged = a.extras.get("staged_flight")
        lines.append(f"  motor {m.manufacturer} {m.designation} ({m.certified_class}, {m.total_impulse:.2f} N·s, "
                     f"burn {m.burn_time:.2f} s{spent_stage.motor_delay(r, staged)})" + r.beside_words
                     + (f"; staged {staged.motors_fired}" if staged is not None else ""))
        lines += [f"  {line}" for line in (spent_stage.lines(staged) if staged is not None else [])]
    if r.configuration_words:
        lines.append(f"  {printable(r.configuration_words, 400)}")
    # The conclusion first, where the reader starts: the tables and the warnings below say how it was reached.
    lines += ["", f"  verdict: {a.verdict.upper()} — {a.reason}"]
    if a.ready:
        from ..ready_line import headline
        said = headline(a, beside_verdict=True)
        lines.append(f"  ready: {a.ready.upper()} — " + ("for the reason above" if said == a.reason else said))
    if r.unrecognised:
        lines += _mesh_only(a)
    else:
        lines += _tables(a)
    if a.warnings:
        lines.append("")
        lines += [f"  warning: {w}" for w in a.warnings]
    return "\n".join(lines)


def _mesh_only(a: Analysis) -> list[str]:
    """What an unrecognised mesh still gives: its own volume, mass and CG along the axis taken."""
    r = a.rocket
    lu, mu = r.length_unit, r.mass_unit
    volume = r.mesh.info.get("volume")
    size = "" if volume is None else f"volume {units.to(volume, lu) * units.to(1, lu) ** 2:.4g} {lu}³, "
    return ["", f"  the mesh: {size}{_fmt(r.length, lu)} along the axis taken, mass "
                f"{_fmt(a.launch.mass, mu, 'mass', 1 if mu == 'g' else 3)}, CG {_fmt(a.launch.cg, lu)} from one end; "
                "no profile, fins or CP: they would be of no one body"]


def _tables(a: Analysis) -> list[str]:
    """The components, the CP, the margins, the envelope and the checks."""
    r = a.rocket
    lu, mu = r.length_unit, r.mass_unit
    ld = 1 if lu in ("mm",) else 3 if lu in ("m", "ft") else 2
    md = 1 if mu == "g" else 3
    pairs = [(p, c) for p, c in a.component_pairs() if p is not None]
    # the names' column as wide as they need (a stack's "3 trapezoidal fins (sustainer)"), 28 to 44 characters
    width = min(max([27] + [len(p.name) for p, _ in pairs]), 43) + 1
    lines = ["", f"  {'component':<{width}}{'mass':>10}{'CG':>12}{'CNα':>8}{'CP':>12}"]
    movers = [moved_by(p.source) for p, _ in pairs if moved_by(p.source)]
    for p, c in pairs:
        massive = p.mass > 0   # not a geometry-only part (a mesh's recognised profile)
        lines.append(f"  {printable(p.name, width - 1):<{width}}{_fmt(p.mass, mu, 'mass', md) if massive else '—':>10}"
                     f"{'not known' if cg_assumed(r, p) else _fmt(p.cg, lu, digits=ld) if massive else '—':>12}"
                     f"{(f'{c.cn_alpha:.2f}' if c else ''):>8}{(_fmt(c.cp, lu, digits=ld) if c else ''):>12}"
                     + ("  *" if moved_by(p.source) else ""))
    if movers:   # an .ork's override moved these parts' CGs alike: one may read past its own part's ends
        by_mass = {moved_by(p.source) for p, _ in pairs if moved_by_mass(p.source)}
        lines.append(f"  * {printable(moved_note(movers, by_mass), 600)}")
    lines += _spans(r, ld) + _weightless_recovery(r)
    lines.append("")
    if r.cp_assessed:   # the aerodynamics is whole (complete, or incomplete in its mass alone)
        lines += [f"  CP (Barrowman)          {_fmt(a.aero.cp, lu, digits=ld):>12}   CNα {a.aero.cn_alpha:.2f} /rad",
                  f"  centre of lateral area  {_fmt(a.lateral.centroid, lu, digits=ld):>12}   "
                  + (f"at roll {math.degrees(a.lateral.roll_angle):.0f}°, " if turns_with_roll(r) else "")
                  + f"area {area_text(a.lateral.area, lu)}"]   # 11,250 mm², not 1.125e+04
        if "cp_high_alpha" in a.extras:
            lines.append(f"  {'CP at 90° (high α)':<24}{_fmt(a.extras['cp_high_alpha'], lu, digits=ld):>12}")
        if "cp_at_alpha" in a.extras:
            e = a.extras["cp_at_alpha"]
            label = f"CP at {e['alpha_deg']:.4g}°"
            lines.append(f"  {label:<24}{_fmt(e['cp'], lu, digits=ld):>12}   CN {e['cn']:.3f}")
    else:   # the parts' own CPs above are theirs; a whole of what is not all there would read as the rocket's
        lines.append(f"  CP, centre of lateral area: {NOT_ASSESSED} (the model is not of a whole rocket: see the "
                     "verdict)")
    # without a motor launch and burnout are one state, named so (stability.launch_state), as the report shows it
    alone = stability.launch_state(r) if stability.launch_state(r) != "at launch" else ""
    states = [("launch", a.launch, a.launch_margin)] + ([] if alone else [("burnout", a.burnout, a.burnout_margin)])
    width = max(10, len(alone) + 2)
    lines += ["",
              f"  {'':<{width}}{'mass':>13}{'CG':>12}{'margin':>14}{'% length':>10}"]
    for label, props, m in states:
        # Its mass missing (a motor not found, an airframe of no mass): no mass, nor a CG but one measured (--cg);
        # an assumed build's CG: the reason gives its readings. In the report's words (report_summary._states).
        mass = _fmt(props.mass, mu, 'mass', md) if assessed(r, f"{label}.mass") else NOT_ASSESSED
        cg = _fmt(props.cg, lu, digits=ld) if assessed(r, f"{label}.cg") else "not known"
        lines.append(f"  {alone or label:<{width}}{mass:>13}{cg:>12}"
                     + (f"{margin_text(m.calibers, a.thresholds):>9} cal{m.percent:>9.1f}%"
                        if assessed(r, f"{label}.margin_cal")
                        else f"{NOT_ASSESSED:>14}"))
    if assessed(r, "launch.inertia"):
        lines.append(f"  pitch inertia about the CG: {a.launch.inertia:.4g} kg·m² " + (alone or (
                     f"at launch, {a.burnout.inertia:.4g} kg·m² at burnout")))
    for line in a.extras.get("summary_lines", []):
        lines.append(f"  {line}")
    if a.extras.get("rail_exit") is not None:
        lines.append(f"  {site_note(a.extras.get('site'))}")
    if a.extras.get("openrocket_lines"):     # analyze --compare
        lines += [""] + [f"  {line}" for line in a.extras["openrocket_lines"]]
    if a.envelope is not None:
        lines += ["", "  " + envelope_line(a.envelope, stability.launch_state(r))]
    if a.checks:
        width = max(len(c.limit) for c in a.checks) + 2   # a long limit never runs into its sentence
        lines += ["", f"  {'check':<18}{'status':<8}{'value':>11}  {'limit':<{width}}"]
        for c in a.checks:
            lines.append(f"  {c.name:<18}{c.status.upper() if c.status == 'fail' else c.status:<8}{c.value:>11}  "
                         f"{c.limit:<{width}}{c.message}")
    return lines


def _weightless_recovery(r) -> list[str]:
    """The mass budget's word on a recovery device that weighs nothing: a design file's [recovery] has no mass of its
    own (an .ork weighs its canopy from its material), so with no [[mass]] at all the parachute is flown weightless
    (the Alpha's 8 g left out: 2.6 m/s for 3.04, its margin 1.03 cal). With any [[mass]] it may be among them:
    nothing is said (which one is not told by its name)."""
    devices = [d for d in (r.recovery, r.drogue) if d is not None]
    if not devices or r.masses or r.source.lower().endswith(".ork"):
        return []
    kinds = " and ".join(dict.fromkeys(d.kind for d in devices))
    return [f"  warning: no [[mass]] is given and a design file's [recovery] weighs nothing of its own: its {kinds} "
            "is flown weightless (give it as a [[mass]] with its position)"]


def _spans(r, digits: int) -> list[str]:
    """Each fin set's span as read, "from the body's surface to the tip", with its body diameters and the tips'
    circle: a span typed as the fins' width tip to tip, or from the axis, shows here (11 in on a 4 in tube)."""
    lines = []
    for f in [*r.fins, *(g for pod in r.pods for g in pod.fins)]:
        d = 2.0 * f.body_radius
        across = _fmt(d + 2.0 * f.span, r.length_unit, digits=digits)
        out = f"the tips {across} across" if (f.of_set or f.count) > 1 else \
            f"the tip {_fmt(f.body_radius + f.span, r.length_unit, digits=digits)} from the axis"   # one fin: no pair
        tips = f" ({f.span / d:.2f} body diameters; {out})" if d > 0 else ""
        lines.append(f"  {printable(f.name, 60)}: span {_fmt(f.span, r.length_unit, digits=digits)}, the body's "
                     f"surface to the tip{tips}")
    return lines


def render_mach_sweep(a: Analysis, sweep, step: float = 0.1) -> str:
    """CNα, CP and the launch and burnout margins against Mach (aero/mach_sweep.py), every ``step`` (``sweep``
    None: the CP is not assessed)."""
    import numpy as np
    r = a.rocket
    if not r.cp_assessed:   # of no whole rocket (the verdict says why): nothing against Mach either
        return f"  CNα and CP against Mach: {NOT_ASSESSED} (the model is not of a whole rocket: see the verdict)"
    lu = r.length_unit
    ld = 1 if lu in ("mm",) else 3 if lu in ("m", "ft") else 2
    d = r.reference_diameter
    # a stack's own (its upper stages unlit), not the upper stage that flies on alone, often the faster: said
    whose = ", the full stack's (stages 1…K alone after separation: --stage K --mach-sweep)" if r.upper_motors else ""
    # tube fins keep their subsonic ring-wing slope (analysis: no transonic or supersonic method for them), as the
    # report's Mach page says
    tubes = "; the tube fins' subsonic slope at every Mach" if r.tube_fins else ""
    lines = [f"  CNα and CP against Mach{whose} (the fins' lift slope and CP by Mach; the body terms do not "
             f"change{tubes})",
             f"  {'Mach':>6}{'CNα /rad':>10}{'CP':>12}{'launch':>10}{'burnout':>10}"]
    rows = np.round(np.arange(0.0, float(sweep.mach[-1]) + 1e-9, step), 2)
    cna = np.interp(rows, sweep.mach, sweep.cn_alpha)
    cp = sweep.cp_at(rows)
    for m, c, x in zip(rows, cna, cp):
        regime = "  transonic" if 0.9 < m < 1.5 else ""
        margins = (f"{NOT_ASSESSED:>20}" if r.incomplete else "".join(   # an assumed build's burnout: none
            f"{(x - cg) / d:>6.2f} cal" if assessed(r, f"{state}.margin_cal") else f"{NOT_ASSESSED:>14}"
            for state, cg in (("launch", a.launch.cg), ("burnout", a.burnout.cg))))
        lines.append(f"  {m:>6.1f}{c:>10.2f}{_fmt(float(x), lu, digits=ld):>12}{margins}{regime}")
    return "\n".join(lines)
