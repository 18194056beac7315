"""The one sentence beside go / no-go (analyze's ready line, a study row's ``incomplete``, the JSON's
``ready_reason``): of an assessed Analysis, from its checks alone; no imports, so the Analysis itself can say it."""
from __future__ import annotations

# warnings that say in what wind it may fly, the saved wind's first: an .ork no-go in its own saved simulation's wind
# (saved_wind.py) or from its saved rod (saved_rod.py), the envelope's limit, the stated wind's margin
WIND_LIMITS = ("saved_wind", "saved_rod", "envelope", "margin_in_wind")
# (check, value) of what was not flown: the motor, its charge not timed, a staged flight not flown (its recovery)
NOT_FLOWN = {("motor", "not flown"), ("ejection_delay", "not assessed"), ("recovery", "not assessed")}
# A charge fired far from apogee (a booster's C6-0 at burnout) fails the opening it makes too: the charge's timing,
# the cause and its remedy ("fly a C6-5"), leads those openings' "slow it first"
CHARGES, OPENINGS = ("ejection_delay", "motor_charge"), ("deployment_speed", "main_opening")


# The warning a verdict's own reason already gives: an overstable verdict says "more than it needs, and it swings into
# each gust at once", and so does the overstable check's message after its head "Overstable at burnout (4.16 cal)".
SAID_BY_VERDICT = {"overstable": "overstable"}


def headline(analysis, beside_verdict: bool = False) -> str:
    """The one sentence beside go / no-go: the first failure, else how many warnings and the first (the wind it
    may fly in first), else all clear. A warning one of whose readings is NO-GO leads an incomplete one.
    ``beside_verdict``: the sentence follows the verdict's reason (the banner, analyze's ready line), so a warning
    that reason already explains is named by its head alone (up to its first colon), not said twice."""
    # A failure that makes it no-go before the model's coverage (which only makes it incomplete)
    fails = [c for c in analysis.checks if c.status == "fail"]
    charged = any(c.name in CHARGES for c in fails)
    fails.sort(key=lambda c: (c.name == "coverage", charged and c.name in OPENINGS))
    if fails:
        return fails[0].message
    missing = [c for c in analysis.checks if c.name == "motor"]
    if analysis.ready == "incomplete" and missing:
        return missing[0].message
    if analysis.ready == "incomplete" and analysis.verdict == "incomplete":   # an upper stage not assessed
        return analysis.reason
    unflown = [c for c in analysis.checks if (c.name, vars(c).get("value")) in NOT_FLOWN]   # (words not made)
    if analysis.ready == "incomplete" and unflown:
        return unflown[0].message
    undecided = [c for c in analysis.checks if getattr(c, "undecided", False)]
    if analysis.ready == "incomplete" and undecided:   # one reading GO, the other NO-GO (checks._reading_flips)
        return undecided[0].message
    # The wind it may fly in first: the condition an RSO signs for (a stable sort keeps the others' order)
    warns = sorted((c for c in analysis.checks if c.status == "warn"),
                   key=lambda c: (c.name not in WIND_LIMITS[:2], c.name not in WIND_LIMITS))
    if warns:
        first = warns[0].message
        if beside_verdict and SAID_BY_VERDICT.get(analysis.verdict) == warns[0].name:
            first = first.split(": ", 1)[0] + "."
        return f"{len(warns)} warning{'s' if len(warns) > 1 else ''}, the first: {first}"
    return "Every check passes."
