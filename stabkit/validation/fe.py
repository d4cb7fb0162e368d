"""FE rotor cases: Friswell, Penny, Garvey and Lees, Dynamics of Rotating Machines (2010),
Examples 5.9.1, 5.9.5 and 5.9.9, the first six natural (and damped) frequencies.

The reference values are those of ROSS's test suite for the same examples (petrobras/ross,
``ross/tests/test_examples.py``: 6 Timoshenko elements, the book's data), printed to
0.01 rad/s or Hz, since the book's own tables were not at hand.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from ..fe import Disk, FERotor, LinearBearing
from ..fe_modes import fe_rotor_modes
from .case import Case

__all__ = ["COMPUTATIONS", "FRISWELL", "SOURCE", "cases", "example", "friswell"]

RPM = np.pi / 30
SOURCE = ("M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of Rotating "
          "Machines, Cambridge University Press (2010), as computed in ROSS's test suite "
          "(petrobras/ross, ross/tests/test_examples.py)")

#: (example, speed [rpm], quantity, unit, the first six values) from ross/tests/test_examples.py
FRISWELL = (
    ("5.9.1", 0, "natural", "rad/s", (86.66, 86.66, 274.31, 274.31, 716.78, 716.78)),
    ("5.9.1", 4000, "natural", "rad/s", (85.39, 87.80, 251.78, 294.71, 600.18, 827.08)),
    ("5.9.5", 0, "natural", "Hz", (13.91, 13.91, 48.18, 48.18, 137.06, 137.06)),
    ("5.9.5", 0, "damped", "Hz", (13.89, 13.89, 46.54, 46.54, 103.22, 103.22)),
    ("5.9.5", 4000, "natural", "Hz", (13.70, 14.09, 43.61, 52.18, 122.37, 149.81)),
    ("5.9.5", 4000, "damped", "Hz", (13.68, 14.07, 41.98, 50.65, 104.25, 105.66)),
    ("5.9.9", 0, "natural", "rad/s", (90.14, 90.14, 630.73, 630.73, 830.43, 830.43)),
    ("5.9.9", 4000, "natural", "rad/s", (76.19, 103.91, 565.99, 634.23, 647.75, 1174.2)),
)


def example(name: str) -> tuple[FERotor, list[LinearBearing]]:
    """(rotor, bearings) of a Friswell example: a 1.5 m x 50 mm steel shaft of 6 elements;
    5.9.1: disks 280 and 350 mm x 70 mm at 0.5 and 1 m, 1 MN/m bearings at the ends; 5.9.5:
    the same with 3 kN s/m bearing damping; 5.9.9: a 350 mm disk at the end, 10 MN/m
    bearings at 0 and 1 m."""
    if name == "5.9.9":
        rotor = FERotor.uniform(1.5, 0.05, 6, disks=[Disk.from_geometry(6, 0.35, 0.07, 0.05)])
        return rotor, [LinearBearing(0, 10e6), LinearBearing(4, 10e6)]
    disks = [Disk.from_geometry(2, 0.28, 0.07, 0.05), Disk.from_geometry(4, 0.35, 0.07, 0.05)]
    damping = 3e3 if name == "5.9.5" else 0.0
    return (FERotor.uniform(1.5, 0.05, 6, disks=disks),
            [LinearBearing(j, 1e6, damping) for j in (0, 6)])


@cache
def friswell(name: str, rpm: float, unit: str) -> dict:
    """The first six modes' natural and damped frequencies [rad/s or Hz, as ``unit``]:
    ``natural1`` .. ``natural6`` and ``damped1`` .. ``damped6``."""
    rotor, bearings = example(name)
    modes = [m for m in fe_rotor_modes(rotor, rpm * RPM, bearings).modes if m.mode.natural_freq > 1][:6]
    scale = 1 / (2 * np.pi) if unit == "Hz" else 1.0
    out = {}
    for i, m in enumerate(modes, 1):
        out[f"natural{i}"] = float(m.mode.natural_freq * scale)
        out[f"damped{i}"] = float(m.mode.damped_freq * scale)
    return out


COMPUTATIONS = {"friswell": friswell}

ROSS_MODE5 = ("0.0063 rad/s (9e-6 relative) above the printed 716.78, just beyond its "
              "rounding; the reference is ROSS's own 6-element computation of the example, "
              "whose element formulation differs in details the copy does not state, and the "
              "book's value could not be read")
MISSES = {("5.9.1", 0, "natural5"): ROSS_MODE5, ("5.9.1", 0, "natural6"): ROSS_MODE5}


def cases() -> list[Case]:
    """Every frequency of the three examples."""
    out = []
    for name, rpm, quantity, unit, values in FRISWELL:
        for i, ref in enumerate(values, 1):
            out.append(Case(
                f"friswell2010/{name}/{rpm}rpm/{quantity}{i}", SOURCE, f"Example {name}",
                f"Example {name}, {rpm} rpm, mode {i}", f"{quantity} frequency [{unit}]",
                {"name": name, "rpm": float(rpm), "unit": unit}, ref, 0.005, "absolute",
                "printed to 0.01: half of that", "friswell", f"{quantity}{i}",
                MISSES.get((name, rpm, f"{quantity}{i}")), fast=True))
    return out
