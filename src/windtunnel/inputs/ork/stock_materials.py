"""OpenRocket's stock materials and their densities, to tell a stock name read at a density far from its own.

The table is OpenRocket's ``Databases.java`` (core/src/net/sf/openrocket/database/Databases.java, 15.03; and
core/src/main/java/info/openrocket/core/database/Databases.java, 24.12, which adds the 3D-printing plastics and two
braided cords): bulk kg/m³, surface kg/m², line kg/m, as OpenRocket writes them in a file. OpenRocket finds a
material by its name ignoring case (``Databases.findMaterial``); a translated file writes ``[material:Name]``.
"""
from __future__ import annotations

from ...units import DENSITY, MASS

BULK = {"Acrylic": 1190, "Aluminum": 2700, "Balsa": 170, "Basswood": 500, "Birch": 670, "Brass": 8600,
        "Cardboard": 680, "Carbon fiber": 1780, "Cork": 240, "Delrin": 1420, "Depron (XPS)": 40,
        "Fiberglass": 1850, "Kraft phenolic": 950, "Maple": 755, "Nylon": 1150, "Paper (office)": 820, "Pine": 530,
        "Plywood (birch)": 630, "Polycarbonate (Lexan)": 1200, "Polystyrene": 1050, "PVC": 1390, "Spruce": 450,
        "Steel": 7850, "Styrofoam (generic EPS)": 20, 'Styrofoam "Blue foam" (XPS)': 32, "Titanium": 4500,
        "Quantum tubing": 1050, "Blue tube": 1300, "PLA - 100% infill": 1250, "PETG - 100% infill": 1250,
        "ABS - 100% infill": 1050, "ASA - 100% infill": 1050}
SURFACE = {"Ripstop nylon": 0.067, "Mylar": 0.021, "Polyethylene (thin)": 0.015, "Polyethylene (heavy)": 0.040,
           "Silk": 0.060, "Paper (office)": 0.080, "Cellophane": 0.018, "Crêpe paper": 0.025}
LINE = {"Thread (heavy-duty)": 0.0003, "Elastic cord (round 2 mm, 1/16 in)": 0.0018,
        "Elastic cord (flat 6 mm, 1/4 in)": 0.0043, "Elastic cord (flat 12 mm, 1/2 in)": 0.008,
        "Elastic cord (flat 19 mm, 3/4 in)": 0.0012, "Elastic cord (flat 25 mm, 1 in)": 0.0016,
        "Braided nylon (2 mm, 1/16 in)": 0.001, "Braided nylon (3 mm, 1/8 in)": 0.0035,
        "Tubular nylon (11 mm, 7/16 in)": 0.013, "Tubular nylon (14 mm, 9/16 in)": 0.016,
        "Tubular nylon (25 mm, 1 in)": 0.029, "Kevlar thread 138 (0.4 mm, 1/64 in)": 0.00014808,
        "Kevlar thread 207 (0.5 mm, 1/64 in)": 0.00023622, "Kevlar thread 346 (0.7 mm, 1/32 in)": 0.00047243,
        "Kevlar thread 415 (0.8 mm, 1/32 in)": 0.00055117, "Kevlar thread 800 (1.1 mm, 3/64 in)": 0.00099211,
        "Kevlar 12-strand (3.2 mm, 1/8 in)": 0.00967306, "Kevlar 12-strand (4.8 mm, 3/16 in)": 0.01785797,
        "Kevlar 12-strand (6.4 mm, 1/4 in)": 0.02976328, "Kevlar 12-strand (7.9 mm, 5/16 in)": 0.04464491,
        "Kevlar 12-strand (10 mm, 3/8 in)": 0.05952655, "Kevlar 12-strand (11 mm, 7/16 in)": 0.07440819,
        "Kevlar 12-strand (13 mm, 1/2 in)": 0.11607678, "Kevlar 12-strand (14 mm, 9/16 in)": 0.20834293,
        "Kevlar 12-strand (16 mm, 5/8 in)": 0.28721562, "Kevlar 12-strand (19 mm, 3/4 in)": 0.3497185,
        "Kevlar 12-strand (25 mm, 1 in)": 0.45686629, "Nylon flat webbing md. (10 mm, 3/8 in)": 0.00951444,
        "Nylon flat webbing md. (13 mm, 1/2 in)": 0.01334208, "Nylon flat webbing md. (16 mm, 5/8 in)": 0.01618548,
        "Nylon flat webbing lg. (14 mm, 9/16 in)": 0.02723097, "Nylon flat webbing lg. (25 mm, 1 in)": 0.03969816,
        "Paraline small IIIA (6.4 mm, 1.4 in)": 0.00371829, "Elastic rubber band (flat 3.2 mm, 1/8 in)": 0.00297638,
        "Elastic rubber band (flat 6.4 mm, 1/4 in)": 0.00613107,
        "Elastic braided cord (flat 3.2 mm, 1/8 in)": 0.00106, "Elastic braided cord (flat 4 mm, 5/32 in)": 0.002,
        "Elastic braided cord (flat 6.4 mm, 1/4 in)": 0.00254, "Elastic braided cord (round 2 mm, 1/16 in)": 0.0035,
        "Elastic braided cord (round 2.5 mm, 3/32 in)": 0.0038, "Elastic braided cord (flat 10 mm, 3/8 in)": 0.00381,
        "Elastic braided cord (flat 13 mm, 1/2 in)": 0.00551172}

# Beyond this factor either way a stock name's density is no batch's spread (OpenRocket's own preset Birch is
# 680.8 kg/m³ to the stock 670; balsa is sold from 7 lb/ft³, 112 kg/m³, to the stock 170), but a slip.
FAR = 2.0
# A unit the number may have been typed in, as written in SI: (the unit's value in SI, its words), per kind;
# then a decimal point moved. Matched within ``SLIP_TOLERANCE`` of the ratio (a real batch's spread).
SLIPS = {"bulk": ((DENSITY["g/cm3"], "g/cm³ written as kg/m³"), (DENSITY["lb/ft3"], "lb/ft³ written as kg/m³"),
                  (DENSITY["lb/in3"], "lb/in³ written as kg/m³")),
         "surface": ((MASS["g"], "g/m² written as kg/m²"), (MASS["oz"] / 0.9144 ** 2, "oz/yd² written as kg/m²")),
         "line": ((MASS["g"], "g/m written as kg/m"),)}
POWERS = ((10.0, "a decimal point moved one place"), (100.0, "a decimal point moved two places"))
SLIP_TOLERANCE = 0.25
TABLES = {"bulk": BULK, "surface": SURFACE, "line": LINE}


def _key(name: str) -> str:
    name = name.strip()
    if name.startswith("[material:") and name.endswith("]"):   # a translated file's key (Translator's fallback)
        name = name[len("[material:"):-1]
    return " ".join(name.lower().split())   # (15.03 writes "Kevlar thread 138  (0.4 mm…": two spaces)


_STOCK = {kind: {_key(n): (n, float(d)) for n, d in table.items()} for kind, table in TABLES.items()}


def stock(name: str, kind: str) -> tuple[str, float] | None:
    """(OpenRocket's spelling, its stock density) of the ``kind`` material called ``name``; None if not stock."""
    return _STOCK[kind].get(_key(name))


def far_off(name: str, kind: str, density: float) -> tuple[str, float, str] | None:
    """(stock name, stock density, the slip the ratio matches or "") when ``density`` of a stock-named material is
    more than ``FAR`` times off its stock density; None when within, not stock, or 0 (a part made massless)."""
    found = stock(name, kind)
    if found is None or density <= 0:
        return None
    stock_name, stock_density = found
    ratio = density / stock_density
    if 1 / FAR <= ratio <= FAR:
        return None
    near = [words for unit, words in SLIPS[kind] if abs(ratio * unit - 1) <= SLIP_TOLERANCE]
    near += [words for power, words in POWERS if min(abs(ratio * power - 1), abs(ratio / power - 1)) <= SLIP_TOLERANCE]
    slip = near[0] if near else ""
    return stock_name, stock_density, slip
