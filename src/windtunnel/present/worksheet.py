"""The classroom worksheet PDF: the memo's hands-on method for one design, with the answers apart.

(a) the side outline at 1:1 to glue on cardboard and cut out (``worksheet_outline``); (b) the balance
point (CG); (c) the pivot test's recording table, for a wind tunnel or a fan; (d) the memo's hand
trajectory (eqs. 5–27) step by step with the rocket's own numbers and blanks; (e) what each number
means, in plain words for 12- to 16-year-olds; then an answer page for the teacher (the centre of
lateral area, the CG, what the pivot test should show, the hand method's results). Every length is in the
design's unit, as analyze shows it (an inch design's in inches; a metre design's in millimetres, which a ruler reads).

The numbers come from the tool's own analyses, as the other commands give them: ``analyze`` (CG, CP,
centre of lateral area), ``pivot.simulate`` (the predicted pivot-test outcomes) and, as ``fly`` does,
the memo's hand method with the ejection delay ``fly`` flies.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..aero.lateral import turns_with_roll
from ..errors import printable
from ..sentences import capitalised
from .pin_roll import pin_roll
from .report_layout import GREY, STATUS_COLORS, STYLE, Column, Pages

FAN_SPEED = 5.0                 # m/s: a desk fan at about a metre, or a slow classroom tunnel
RELEASES = (15.0, 90.0)         # degrees: the memo's low-α and high-α displacements
PIVOT_ROWS = 7
WORDS = {   # the plain-words page: what each number means, for 12- to 16-year-olds
    "CG (centre of gravity)": "the balance point. Hang the rocket from a string there and it stays level. "
                              "Gravity acts as if all the rocket's weight were at this one point.",
    "CP (centre of pressure)": "the point where the air pushes on the rocket when it flies a little sideways. "
                               "It is like the CG, but for the push of the air instead of weight.",
    "centre of lateral area": "the balance point of the cardboard cutout. The memo's cautious rule of "
                              "thumb: if the CG is at least one body diameter ahead of it, the rocket is stable.",
    "stable": "a rocket that, when a gust turns it, turns back into the wind and flies straight. It needs the "
              "CG ahead of (nearer the nose than) the CP.",
    "margin, in calibers": "how far the CP is behind the CG, counted in body diameters. At least 1 caliber is "
                           "the rule and 1 to 2 the usual aim; up to 3 still counts as stable here, far above "
                           "it the rocket turns into every crosswind; below 1 it may wobble; below 0 it tumbles.",
    "angle of attack α": "the angle between the rocket's nose and the wind it meets. 0° is nose straight "
                         "into the wind; 90° is side-on.",
    "pivot test": "the rocket on a pin in a wind. If the pin is ahead of the CP, the wind turns the nose "
                  "back into the wind (it returns). Behind the CP it turns away.",
    "thrust T, newtons": "how hard the motor pushes. 1 N is about the weight of an apple (100 g).",
    "burn time t_b": "how long the motor pushes, in seconds.",
    "acceleration A": "how fast the speed grows, in metres per second, every second. Gravity alone "
                      "gives 9.8 m/s².",
    "apogee": "the highest point of the flight.",
    "terminal speed V_p": "the steady speed at which the rocket comes down under its parachute, when the "
                          "air's drag equals the weight.",
    "drag": "the air pushing back against the motion. The hand method leaves it out, so its apogee is "
            "higher than a real flight's.",
}


@dataclass(frozen=True)
class Answer:
    eq: str            # the memo's equation number ("" for a given or a definition)
    label: str
    value: float
    unit: str
    text: str          # as printed on the answer page


@dataclass(frozen=True)
class DragFlight:
    """``fly``'s own flight (with drag) beside the memo's drag-free hand answer, as the answer page compares them."""
    method: str           # fly's default, "rigid"
    apogee: float         # m above the site
    apogee_time: float    # s
    hand_apogee: float    # m, the hand method's eq. 18
    tumbled: str | None = None   # why fly's flight is not one it would fly (an unstable rocket), as fly says it


@dataclass(frozen=True)
class Worksheet:
    """What the worksheet prints as answers, as numbers (SI unless the unit says otherwise)."""
    name: str
    paper: str
    sheets: int                                   # cutout sheets at 1:1
    pages: int
    lateral_centroid: float                       # m from the nose tip
    cg: float | None                              # launch CG, m; None: not known (as the answer page gives none)
    barrowman_cp: float | None                    # None: of no whole rocket (a part alone)
    hand_method: tuple[Answer, ...] = ()          # the steps, as the answer page prints them
    hand_givens: tuple[Answer, ...] = ()          # the numbers the steps start from
    hand_method_missing: str = ""                 # why there is no hand trajectory (no motor …)
    flight: DragFlight | None = None              # fly's flight with drag (None: no hand method, or fly flies none)
    pivot_predictions: tuple[dict, ...] = ()
    figures: list = field(default_factory=list, repr=False, compare=False)
    # analyze's no-go findings that the file describes another rocket than meant, or one that cannot be built (a
    # [motor] position read as its front, a mass with no room where it is placed): the answers are of the file's
    slips: tuple[str, ...] = ()
    hand_method_note: str = ""       # the drag-free path still climbing at the ejection (``memo.still_climbing``)
    no_go: str = ""                  # analyze's reason where it judges the rocket no-go ("" otherwise, or not asked)
    incomplete: str = ""             # likewise where it judges it incomplete and the model is not (no motor …)

    def __repr__(self) -> str:   # one line in a notebook, not every array (summaries.py)
        from ..summaries import worksheet
        return worksheet(self)

    def to_dict(self) -> dict:
        return {"name": self.name, "paper": self.paper, "cutout_sheets": self.sheets, "pages": self.pages,
                "lateral_area": {"centroid": float(self.lateral_centroid)}, "launch": {"cg": _known(self.cg)},
                "cp": _known(self.barrowman_cp),
                "hand_method": {"steps": [_answer(a) for a in self.hand_method],    # as in fly's hand_method
                                "givens": [_answer(a) for a in self.hand_givens],
                                "missing": self.hand_method_missing or None,
                                "note": self.hand_method_note or None},
                "flight": None if self.flight is None else {    # as in fly's flight
                    "method": self.flight.method,
                    "apogee": {"time": float(self.flight.apogee_time), "altitude": float(self.flight.apogee)}},
                "pivot_predictions": list(self.pivot_predictions)}


def _known(value: float | None) -> float | None:
    return None if value is None else float(value)


def _answer(a: Answer) -> dict:
    return {"eq": a.eq, "label": a.label, "value": float(a.value), "unit": a.unit}


def number(value: float) -> str:
    """Four significant figures, and a plain 0 for round-off (a vertical flight's range is 1e-14 m)."""
    if not math.isfinite(value):
        return "—"
    if abs(value) < 1e-9:
        return "0"
    return f"{value:.4g}".replace("-", "−")


# The unit the worksheet measures in, by the design's (``sheet_unit``), with the digits a ruler reads in it and the
# step the pins are placed on (5 mm; a quarter inch).
SHEET_UNITS = {"mm": ("mm", 0), "m": ("mm", 0), "cm": ("cm", 1), "in": ("in", 2), "ft": ("ft", 3)}
PIN_STEPS = {"in": 0.00635, "ft": 0.00635}   # m; else 5 mm


def sheet_unit(rocket) -> str:
    """The worksheet's length unit: the design's, as analyze shows it, but a metre design's in mm (a ruler's)."""
    return SHEET_UNITS.get(rocket.length_unit, ("mm", 0))[0]


def length(value_m: float, unit: str = "mm", finer: int = 0) -> str:
    """A length in ``unit`` with a ruler's digits ("184 mm", "7.25 in"), ``finer`` more."""
    from .. import units
    digits = dict(SHEET_UNITS.values()).get(unit, 0) + finer
    return f"{units.to(value_m, unit):.{digits}f} {unit}" if math.isfinite(value_m) else "—"


def _pin_step(rocket) -> float:
    """The step, m, the pins are placed on: 5 mm, or a quarter inch in an inch or foot design."""
    return PIN_STEPS.get(rocket.length_unit, 0.005)


def build(rocket, paper: str = "a4", launch=None, no_go: str = "", incomplete: str = "") -> Worksheet:
    """The worksheet's pages (matplotlib figures) and its answers, for ``rocket`` flown from ``launch`` (default:
    ``Launch()``; the command gives the design's, as ``fly`` takes it). ``no_go``: analyze's reason where it
    judges the rocket no-go (the command's), said first on the answer page; ``incomplete`` likewise where it judges
    it incomplete."""
    import matplotlib as mpl

    from ..analysis import analyze, assessed
    from .report_layout import PAPERS
    from .worksheet_outline import outline_pages

    if paper not in PAPERS:
        raise ValueError(f"unknown paper {paper!r} (known: {', '.join(PAPERS)})")
    a = analyze(rocket)
    slips = no_go_slips(rocket)
    givens, hand, missing, flown, climbing = _hand_method(rocket, launch)
    predictions, exp = _pivot_predictions(rocket, a)
    name = rocket.name or "unnamed design"
    with mpl.rc_context({**STYLE, "path.simplify": False}):
        pages = Pages(paper, name, document="Classroom worksheet")
        _intro_page(pages, a)
        sheets = Pages(paper, name, margin=12.0, document="Classroom worksheet", landscape=True)
        unit = sheet_unit(rocket)
        note = "" if rocket.length_unit == unit else f" (the design is in {rocket.length_unit})"
        tip = "nose tip" if rocket.body and rocket.body[0].kind == "nose" else "fore end"   # a fin can alone has none
        count = outline_pages(sheets, a.lateral.outline, rocket.overall_length, note,
                              " ".join(w for w in (size_doubt(rocket), _roll_words(rocket, a.lateral)) if w), unit,
                              tip)
        pages.figures[1:1] = sheets.figures
        _balance_and_pivot(pages, a, predictions)
        _hand_page(pages, givens, hand, missing, blanks=True, flown=flown, device=device_word(rocket))
        _words_page(pages)
        _answer_page(pages, a, givens, hand, missing, flown, predictions, exp.readings, slips, climbing, no_go,
                     incomplete, model=exp.model)
        pages.finish("windtunnel worksheet · print at 100 % (actual size)")
    r = a.rocket   # the rocket's CG and CP only where analyze gives them (an incomplete model: not its)
    return Worksheet(name, paper, count, len(pages.figures), a.lateral.centroid,
                     a.launch.cg if assessed(r, "launch.cg") else None, a.aero.cp if r.cp_assessed else None,
                     tuple(hand), tuple(givens), missing, flown, tuple(predictions), pages.figures, slips,
                     climbing, no_go, incomplete)


def size_doubt(rocket) -> str:
    """What every cutout sheet says where the mesh's units are only guessed (inputs/mesh/scale.py): its 1:1 is of
    the size read in the guessed unit, 2.54× off for a cm mesh read in inches; "" otherwise."""
    from ..inputs.mesh.scale import UNITS_GUESSED
    guess = next((r for r in rocket.incomplete if r.startswith(UNITS_GUESSED)), None)
    named = {"mm": "millimetres", "cm": "centimetres", "m": "metres", "in": "inches", "ft": "feet"}
    return "" if guess is None else (f"Not the true size unless the file's numbers are "
                                     f"{named.get(rocket.length_unit, rocket.length_unit)}: "
                                     f"{guess.split(', and the mass')[0]}.")


def no_go_slips(rocket) -> tuple[str, ...]:
    """The sentences of analyze's no-go findings about the rocket itself (``plausibility.review``'s fails): the file
    describes another rocket than meant, or one that cannot be built, so the worksheet's answers are not a flight's
    to trust."""
    from ..plausibility import review
    from ..sentences import capitalised
    return tuple(capitalised(f.message.rstrip(".")) + "." for f in review(rocket) if f.status == "fail")


def write(rocket, target, paper: str = "a4", launch=None, no_go: str = "", incomplete: str = "") -> Worksheet:
    """Write the worksheet PDF atomically; returns what it printed."""
    import matplotlib as mpl
    from matplotlib.backends.backend_pdf import PdfPages

    from ..outputs import atomic_path
    from .report_text import version

    sheet = build(rocket, paper, launch, no_go, incomplete)
    metadata = {"Title": f"{printable(sheet.name)}: classroom worksheet", "Author": "windtunnel",
                "Subject": "the side-outline cutout at 1:1, the balance point, the pivot test and the hand "
                           "trajectory", "Creator": f"windtunnel {version()}"}
    with mpl.rc_context({**STYLE, "path.simplify": False}), atomic_path(target) as tmp:
        with PdfPages(tmp, metadata=metadata) as pdf:
            for fig in sheet.figures:
                pdf.savefig(fig)
    return sheet


# --- the numbers ---------------------------------------------------------------------------------------

def _hand_method(rocket, launch=None) -> tuple[list[Answer], list[Answer], str, DragFlight | None, str]:
    """The memo's hand method as ``fly`` prints it (fly's launch, the delay fly flies), fly's own flight with
    drag beside it and fly's line on a drag-free path still climbing at the ejection ("" if not); none of them,
    only why, where fly flies none (a mass only assumed, a part alone, no motor, a staged stack)."""
    if rocket.motor is None:
        if rocket.motors_missing:
            words = rocket.no_motor_words
            return [], [], f"{capitalised(words)}, so there is no hand trajectory to work out.", None, ""
        return [], [], "The design has no motor, so there is no hand trajectory to work out.", None, ""
    if rocket.upper_motors:   # the booster's burnout lights the next stage: not the memo's one-motor flight
        return [], [], ("The rocket flies staged, its booster lighting the next stage: the memo's hand method is for "
                        "one motor, so there is no hand trajectory to work out (windtunnel fly flies it staged)."), \
            None, ""
    from ..flight import drag as drag_mod
    from ..flight.ejection import as_flown
    from ..flight.memo import hand_method, still_climbing
    from ..flight.trajectory import Launch, fly
    from ..refusals import no_flight

    # What fly refuses to fly (a mesh's mass only assumed, a part alone) has no masses for the memo's steps either:
    # solid PLA's 180 g Alpha mesh was worked to an 84 m apogee where the rocket with its C6 weighs 44 g.
    if refused := no_flight(rocket):
        field, what = refused
        return [], [], (f"There is no hand trajectory to work out, as windtunnel fly flies none: the {field} is "
                        f"{what}."), None, ""
    launch = launch or Launch()
    method = "rigid"      # fly's default
    try:
        flight = fly(rocket, launch, drag=drag_mod.build(rocket), method=method)
        hand = hand_method(as_flown(rocket, flight), launch, flight.delay)
    except ValueError as exc:
        return [], [], f"The flight could not be worked out: {exc}.", None, ""
    givens = [Answer(g.eq, g.label, g.value, g.unit, "") for g in hand.givens]
    steps = [Answer(s.eq, s.label, s.value, s.unit, number(s.value)) for s in hand.steps]
    tumbled = flight.dynamics.tumbled if flight.dynamics is not None else None
    flown = DragFlight(method, flight.apogee.altitude, flight.apogee.time, hand.apogee, tumbled)
    return givens, steps, "", flown, still_climbing(hand)


def last_pin(rocket) -> float:
    """The most rearward place a pin can go through the airframe (m from the nose tip): half a body diameter
    of wall ahead of the tail's end, on the step the pins are placed on (5 mm; a quarter inch in an inch design).
    The motor is out for the pivot test (memo fig. 9-16: where the rocket ends is the air's doing; an upright pin
    takes the weight), so a pin may go through its empty tube, and reach a CP there and the pins behind both CPs
    (fig. 9-16(c))."""
    step = _pin_step(rocket)
    return math.floor((rocket.length - rocket.reference_diameter / 2) / step + 1e-9) * step


def _off_the_readings(x: float, readings, d: float, step: float, last: float) -> float:
    """A pin ``x`` moved to the nearer step at least 0.1 caliber off a reading it lies closer to (the Alpha's 215 mm
    pin sat on its 214.98 mm low-α CP: the key said "turns away and trims at 139°" where a class sees it hold, its
    moment all but none); ahead of it where behind would pass the last pin."""
    for r in readings:
        if math.isfinite(r.cp) and abs(x - r.cp) < 0.1 * d:
            ahead = math.floor((r.cp - 0.1 * d) / step + 1e-9) * step
            behind = math.ceil((r.cp + 0.1 * d) / step - 1e-9) * step
            x = ahead if behind > last + 1e-9 or x - ahead < behind - x else behind
    return float(x)


def _pivot_predictions(rocket, a) -> tuple[list[dict], object]:
    """Suggested pin positions (every 5 mm, from two calibers ahead of the CG, or a caliber ahead of the CPs and
    of the last pin it returns from where those lie further forward, to the last place a pin can go through the
    airframe) and what the tool's
    pivot dynamics predict for each, released at 15° and at 90° in a fan's wind; and the experiment they are of."""
    import numpy as np

    from .. import pivot

    exp = pivot.experiment(rocket, mach=0.03, displacements=RELEASES)
    if exp.mass <= 0:
        return [], exp
    d = rocket.reference_diameter
    last = last_pin(rocket)
    # an unstable rocket's CPs lie ahead of its CG: the pins start a caliber ahead of them and of the pins it still
    # returns from, so a class brackets what the answers give
    ahead = min([exp.cg - 2 * d] + [x - d for r in exp.readings for x in (r.model_cp, r.returns_limit)
                                    if math.isfinite(x)])
    step = _pin_step(rocket)
    first = min(math.ceil(max(ahead, 0.1 * rocket.length) / step - 1e-9) * step, last)
    picks = np.round(np.linspace(first, last, PIVOT_ROWS) / step) * step   # to a step, as a pin is placed
    picks = np.unique([_off_the_readings(x, exp.readings, d, step, last) for x in picks])
    out = []
    for release in RELEASES:
        motion = pivot.simulate(exp.model, picks, math.radians(release), FAN_SPEED, exp.inertia, exp.mass,
                                exp.cg, duration=0.05, fps=20)
        for x, outcome, end in zip(picks, motion.outcome, motion.final_angle):
            out.append({"pivot": float(x), "release_deg": release, "outcome": outcome,
                        "final_angle_deg": float(math.degrees(end))})
    return out, exp


def _roll_words(rocket, lateral) -> str:
    """The cutout's fin roll, said on the cutout sheet itself (a 4-fin rocket's fins drawn at 45° look shorter
    than the real ones): the roll whose side view puts the centre of lateral area furthest forward, which the
    answers use (aero/lateral.py); "" without fins, where the roll changes nothing."""
    if not turns_with_roll(rocket):
        return ""
    deg = math.degrees(lateral.roll_angle)
    tips = ""
    if rocket.fins:
        real = max(f.body_radius + f.span for f in rocket.fins)
        _, z0, _, z1 = lateral.outline.bounds
        drawn = max(abs(z0), abs(z1))
        if real - drawn > 5e-4:
            u = sheet_unit(rocket)
            tips = f" (tips {length(drawn, u)} from the centre line, {length(real, u, finer=1)} on the rocket)"
    return (f"Fins drawn at a {deg:.0f}° roll" + (" (the first straight up)" if round(deg) == 0 else "") + tips
            + ": the side view with the centre of lateral area furthest forward, as the answers use it.")


def _said(outcome: str, end_deg: float, release_deg: float) -> str:
    """What the model does from its release to where it comes to rest, in ``pivot``'s words (returns to 0°,
    holds, turns away from 0°, trims at): a trim between 0° and the release is a swing back towards 0°."""
    if outcome == "returns":
        return "returns to 0°"
    if outcome == "holds":
        return "holds where released"
    if outcome == "points downstream":
        return "turns away from 0° to point downstream (tail first, 180°)"
    way = "turns back towards 0°" if end_deg < release_deg else "turns away from 0°"
    return f"{way} and trims at {end_deg:.0f}°"


def without_motor(rocket) -> bool:
    """A design with no motor at all (none named, no CG measured with one in): its CG, the answers' (b), is the
    rocket's without a motor (stability.launch_state), so the class balances it so. A motor named but not found
    leaves the answers no CG (the rocket is incomplete): the class balances it with its motor, as it will fly."""
    return rocket.motor is None and not rocket.motors_missing and not rocket.cg_measured


# --- the pages -----------------------------------------------------------------------------------------

def _intro_page(pages: Pages, a) -> None:
    r = a.rocket
    pages.new_page("What you will do")
    method = ("cut out its side shape from cardboard and balance it, find the real rocket's balance point, put it "
              "on a pin in the wind, and work out its flight with a pencil." if r.cp_assessed else
              "cut out its side shape from cardboard and balance it, find the balance point of the model you hold, "
              "and put it on a pin in the wind.")
    if r.cp_assessed:
        pages.text(f"Is your rocket, {r.name}, stable? In this worksheet you test it the way the rocketry memo does "
                   f"it by hand: {method}", size=10, after=3)
        if r.incomplete:   # (a mesh's build or its units only assumed: said first, not only in the answers)
            pages.text(f"Not known from the file: {'; '.join(r.incomplete)}. The answers give no margin.", size=10,
                       weight="bold", color=STATUS_COLORS["warn"], after=3)
    else:   # a part alone (a nose cone), or parts missing: said before the pages ask anything, not only in answers
        pages.text(f"Your model, {r.name}, is not a whole rocket: {'; '.join(r.incomplete)}. In this worksheet you "
                   f"try the rocketry memo's hands-on method on it as it is: {method} A part has no margin to find, "
                   "so the answers give it no verdict of stability.", size=10, after=3)
    u = sheet_unit(r)
    pages.text(f"You need: the printed cutout sheet(s), thin cardboard, glue, scissors, a ruler ({u}), a "
               "pencil, a pin or straight wire, a desk fan (or a wind tunnel), a calculator.", size=10, after=3)
    pages.heading("Printing: scale 1:1")
    pages.text("Print this file at 100 % (\"actual size\"; switch off \"fit to page\"). Every cutout sheet "
               "has a 10 cm check bar: measure it with your ruler. If it is not exactly 10 cm, the cutout is "
               "not the rocket's true size; print again. The cutout sheets are landscape.", size=9.5)
    pages.heading("The parts")
    pages.bullets([
        "(a) The cutout: glue the outline on cardboard and cut it out. Balance it across a ruler's edge: the "
        "balance line is the centre of lateral area. Mark it and write its distance from the nose tip here: "
        f"__________ {u}",
        ("(b) The balance point: the CG of the real rocket, ready to fly." if not without_motor(r) else
         "(b) The balance point: the CG of the real rocket without a motor (the design has none).")
        if r.cp_assessed else "(b) The balance point: the CG of the model as you hold it.",
        "(c) The pivot test: the rocket on a pin in the wind of a fan or a tunnel.",
        "(d) The hand trajectory: how high it goes, step by step (the memo's eqs. 5–27).",
        "(e) What the numbers mean, in plain words.",
        "The answers are on the last page: for the teacher, or to check yourself after you have tried.",
    ], size=9.5)
    pages.text(f"{'Rocket' if r.cp_assessed else 'Model'}: {r.name}, {length(r.length, u)} long"
               f"{f' ({length(r.overall_length, u)} overall)' if r.overall_length > r.length + 1e-6 else ''}, body "
               f"{length(r.reference_diameter, u)} across.",
               size=9.5, color=GREY)


def _balance_and_pivot(pages: Pages, a, predictions) -> None:
    pages.new_page("(b) The balance point, and (c) the pivot test")
    gear = device_word(a.rocket) if a.rocket.recovery is not None else ""    # (none: nothing to pack)
    ready = (f"Put the motor in (or a used one with the same mass){' and ' + gear if gear else ''}, as it will fly. "
             "Balance the rocket" if not without_motor(a.rocket) else
             "The design has no motor, so the answers are of the rocket without one: "
             + (f"put {gear} in, as it will fly, but no motor" if gear else "no motor")
             + " (leave the motor tube empty). Balance the rocket")
    pages.text((ready if a.rocket.cp_assessed else "Balance the model as it is") +
               " across a ruler's edge or a pencil, or hang it from a loop of string, and slide it until it stays "
               "level. That point is the CG.", size=9.5)
    u = sheet_unit(a.rocket)
    pages.text(f"CG from the nose tip: __________ {u}.", size=9.5, after=1.0)    # each blank with its unit
    pages.text(f"The cutout's centre of lateral area (a): __________ {u}.", size=9.5, after=1.5)
    pages.text("Is the CG nearer the nose than the centre of lateral area? ______  By how much? "
               f"__________ {u}", size=9.5, after=3)
    pages.heading("(c) The pivot test, with a tunnel or a fan")
    turn = pin_roll(a.rocket, a.lateral.roll_angle)     # the roll the answers use (pivot.run's default)
    turn = f" {capitalised(turn)}: the answers are for that roll." if turn else ""
    pages.text("Push a pin (or a straight wire) through the rocket's body at one of the positions below, "
               "measured from the nose tip, so that the rocket can turn freely on it, level (the pin "
               f"upright).{turn} Hold it in the wind of the tunnel or of a desk fan about a metre away "
               f"(about {FAN_SPEED:g} m/s), turned 15° from the wind, and let go. Does it return to point "
               "into the wind, hold where you let it go, or turn away? Then try again from 90° (side-on).",
               size=9.5, after=1.0 if a.rocket.motor is None else 2)
    if a.rocket.motor is not None:
        pages.text("Take the motor out for this test (it is in for (b)): the pin is upright, so the weight does "
                   "not turn the rocket; without the motor it swings faster but ends the same, and the pin can go "
                   "through the empty motor tube.", size=9.5, after=2)
    positions = sorted({p["pivot"] for p in predictions})
    rows = [[length(x, u).split()[0], "", "", ""] for x in positions] + [["", "", "", ""]] * 3
    w = pages.text_width
    pages.table([Column(f"pin ({u} from nose)", w * 0.22), Column("released at 15°: it …", w * 0.3),
                 Column("released at 90°: it …", w * 0.3), Column("notes", w * 0.18)], rows, size=9)
    pages.text("The memo's readings: the pin position at which the rocket, released at 15°, stops returning "
               f"is its low-α CP; released at 90°, its high-α CP. Mine: low-α CP __________ {u}, high-α CP "
               f"__________ {u}.", size=9.5)


def device_word(rocket) -> str:
    """The recovery device as the sheet names it: "the parachute", "the streamer", or "the fall" with none."""
    return "the fall" if rocket.recovery is None else f"the {rocket.recovery.kind}"


def _hand_page(pages: Pages, givens, steps, missing: str, blanks: bool, flown=None,
               device: str = "the parachute") -> None:
    if blanks:
        pages.new_page("(d) The hand trajectory")
    if missing:
        pages.text(missing, size=9.5)
        return
    if flown is not None and flown.tumbled:   # fly's own warning: no such flight to expect of this rocket
        pages.text("This rocket is not stable, so it would not fly this path nose first: the steps below are the "
                   "memo's method as an exercise, not a flight to expect (windtunnel fly: "
                   f"{flown.tumbled.split(':')[0]}).", size=9.5, weight="bold", after=2)
    if blanks:
        pages.text("The memo works out a flight with a pencil: the motor's average push, no air drag, then "
                   f"{device}. Start from these numbers of your rocket (W = m g is a weight in newtons), and "
                   "work down the steps; each uses the ones above it.", size=9.5, after=2)
    pages.text("Given:  " + ";  ".join(given_text(g) for g in givens), size=9, after=2)
    w = pages.text_width
    rows = []
    for i, s in enumerate(steps, 1):
        rows.append([f"{i}", s.eq, s.label, "________" if blanks else s.text, s.unit])
    pages.table([Column("step", w * 0.07), Column("eq.", w * 0.07), Column("what to work out", w * 0.58),
                 Column("answer" if not blanks else "your answer", w * 0.16, "right"), Column("unit", w * 0.12)],
                rows, size=9)
    if blanks:
        pages.text("θ is the path's angle from the horizontal (90°: straight up, so sin θ = 1 and cos θ = 0). "
                   "\"eq.\" is the equation's number in the memo; steps without one put two of its results "
                   "together.", size=8, color=GREY)


def given_text(g: Answer) -> str:
    """A given as the sheet prints it, a note in its label after the value: "launch mass m1 = 0.04351 kg (W1 = m1 g)"
    ("m1 (W1 = m1 g) = 0.04351 kg" read as if the weight W1 were in kg)."""
    label, note = g.label, ""
    if label.endswith(")") and " (" in label:
        label, note = label[:-1].split(" (", 1)
        note = f" ({note})"
    return f"{label} = {number(g.value)} {g.unit}{note}"


def _words_page(pages: Pages) -> None:
    pages.new_page("(e) What the numbers mean")
    for term, words in WORDS.items():
        pages.text(f"{term}: {words}", size=10, after=2.2)


def _answer_page(pages: Pages, a, givens, hand, missing: str, flown, predictions, readings, slips=(),
                 climbing: str = "", no_go: str = "", incomplete: str = "", model=None) -> None:
    pages.new_page("Answers (for the teacher)")
    for said in slips:   # first: every answer below is of the rocket as the file describes it
        pages.text(f"Check the design first — analyze finds it no-go: {said} The answers below are of the rocket "
                   "as the file describes it.", size=9.5, weight="bold", after=2)
    if no_go and not slips:   # (b)'s verdict is the margin's alone: no clearance to fly
        pages.text(f"Not to be flown as it is — analyze finds it no-go: {no_go} The answers below are the "
                   "exercise's, the verdict in (b) the margin's alone.", size=9.5, weight="bold", after=2)
    elif incomplete and not slips:   # (no motor: "verdict: overstable" is the margin's without one, no judgement)
        pages.text(f"Not cleared to fly — analyze finds it incomplete: {incomplete} The answers below are the "
                   "exercise's, the verdict in (b) the margin's alone.", size=9.5, weight="bold", after=2)
    r = a.rocket
    d = r.reference_diameter
    cla, cg, cp = a.lateral.centroid, a.launch.cg, a.aero.cp
    u = sheet_unit(r)

    def at(value_m: float) -> str:   # a length in the sheet's unit
        return length(value_m, u)
    roll = f", outline at a fin roll of {math.degrees(a.lateral.roll_angle):.0f}°" if turns_with_roll(r) else ""
    pages.text(f"(a) The cutout balances {at(cla)} from the nose tip (the centre of lateral area{roll}).", size=9.5)
    if r.incomplete:   # no CG ready to fly to compare, so no margin (a part; a mesh's build only assumed)
        pages.text(f"(b) The model gives no CG of the rocket ready to fly, so no margin: {'; '.join(r.incomplete)}. "
                   f"Measure it as (b) says. The CP by Barrowman's method is {at(cp)} (verdict: {a.verdict}).",
                   size=9.5, after=2)
    else:
        from ..analysis import assessed   # (an assumed build measured with --cg: its burnout CG is not known)
        from ..stability import launch_state
        burnt = (f" ({at(a.burnout.cg)} once the motor has burnt out)" if assessed(r, "burnout.cg")
                 else " (not known once the motor has burnt out: the build is only assumed)")
        burnt = burnt if r.motor is not None else ""
        state = "ready to fly" if not without_motor(r) else launch_state(r)   # analyze's words: "without a motor"
        # a --cg measured with no motor in the design: whether a motor was in when it was balanced is not known (a
        # mesh with --cg 300 mm and no motor answered "The CG ready to fly is 300 mm")
        unsure = r.motor is None and r.cg_measured and not r.motors_missing
        state = "as measured" if unsure else state
        burnt = (" (no motor in the design: it is the CG ready to fly only if the rocket was balanced with its motor "
                 "in)") if unsure else burnt
        pages.text(f"(b) The CG {'measured' if unsure else state} is {at(cg)} from the nose tip{burnt}. "
                   f"It is {at(abs(cla - cg))} {'ahead of' if cg < cla else 'behind'} the "
                   "centre of lateral area" + ("; the memo's rule of thumb (at least one body diameter ahead) "
                                               "says stable." if a.memo_rule_ok else
                                               "; the memo's rule of thumb (at least one body diameter ahead) is "
                                               "not met (the rule is cautious; the CP is the better guide).") +
                   f" The CP by Barrowman's method is {at(cp)}: a margin of {(cp - cg) / d:.2f} calibers"
                   f"{'' if state == 'ready to fly' else ' ' + state} (verdict: {a.verdict}).", size=9.5, after=2)
    turned = f" with the fins at a {math.degrees(a.lateral.roll_angle):.0f}° roll, as (c) says to turn them" \
        if turns_with_roll(r) else ""
    pages.text(f"(c) What the tool's pivot dynamics predict in a {FAN_SPEED:g} m/s wind{turned}; a real pin has "
               "friction, so a model near its balance may stay put:", size=9.5)
    w = pages.text_width
    by = {}
    for p in predictions:
        by.setdefault(p["pivot"], {})[p["release_deg"]] = _said(p["outcome"], p["final_angle_deg"], p["release_deg"])
    rows = [[at(x).split()[0]] + [v.get(rel, "") for rel in RELEASES] for x, v in sorted(by.items())]
    pages.table([Column(f"pin ({u} from nose)", w * 0.24), Column("released at 15°", w * 0.38),
                 Column("released at 90°", w * 0.38)], rows, size=9)
    low, high = readings[0].cp, readings[-1].cp
    pin = max(by, default=math.inf)
    behind = [name for name, x in (("low-α CP", low), ("high-α CP", high)) if x > pin]
    from ..pivot import high_behind_low, high_behind_low_note
    exception = high_behind_low(readings, d)
    pages.text(f"The memo's readings from the tool's model: low-α CP (15°) {at(low)}, high-α CP (90°) {at(high)}."
               + (f" {high_behind_low_note(r, model)}" if exception else ""), size=9.5, after=0.5 if behind else 2)
    if behind:   # the pins stop ahead of the tail's end: what lies behind them no pin can find
        pages.text(f"The {' and the '.join(behind)} {'is' if len(behind) == 1 else 'are'} behind the last pin "
                   f"({at(pin)}): no pin finds {'it' if len(behind) == 1 else 'them'}.", size=9.5, after=2)
    pages.text("(d) The hand trajectory, step by step:", size=9.5, weight="bold")
    _hand_page(pages, givens, hand, missing, blanks=False, flown=flown, device=device_word(r))
    if climbing:   # fly's line beside the ejection: the charge timed from burnout fires before the drag-free peak
        pages.text(capitalised(climbing) + ".", size=9, after=1)
    if flown is not None:
        why = ("the hand method leaves out drag, the air pushing back on the rocket, hardest when it is fastest."
               if flown.hand_apogee >= flown.apogee else
               "the hand method's is the lower here, its average thrust (fig. 9-5) missing this motor's early peak.")
        path = ", on a path this unstable rocket would not fly" if flown.tumbled else ""
        pages.text(f"With drag, windtunnel fly gives an apogee of {flown.apogee:.0f} m, not {flown.hand_apogee:.0f} "
                   f"m (eq. 18){path}: {why}", size=9, after=1)
