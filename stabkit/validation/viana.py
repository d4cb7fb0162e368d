"""Cases of the seed paper 001 (Viana, Alves and Machado 2022): the backward and forward 1x
peaks of the full spectrum of the linear model's orbit at bearing 1, Tables 1 to 4, against
the settled unbalance response of the linear model of :mod:`stabkit.examples.viana2022`.

The linear model's orbit settles on its steady harmonic response, whose -1x and +1x
amplitudes are what the DFT of a settled orbit shows (docs/validation.md compares the two);
the nonlinear rows need the transient runs and are compared on that page only.
"""

from __future__ import annotations

import csv
from functools import cache

from ..examples import viana2022
from .case import Case
from .film import DATA

__all__ = ["COMPUTATIONS", "SOURCE", "cases", "forward_1x", "linear_1x"]

SOURCE = ("C. A. A. Viana, D. S. Alves, T. H. Machado, \"Linear and nonlinear performance "
          "analysis of hydrodynamic journal bearings with different geometries\", Appl. Sci. "
          "12 (2022) 3215 (seed 001; data/viana2022_full_spectrum.csv)")
OPEN_CHOICES = (
    "the paper leaves the node spacing, the journal sleeves and the disk density open "
    "(stabkit.examples.viana2022 documents the choices): stabkit's first forward critical "
    "speed is 35.0 Hz against the paper's \"about 37 Hz\", which moves every unbalance "
    "amplitude (0.4 to 1.5 times the paper's away from 35 Hz)")
RESONANCE = ("35 Hz is stabkit's first critical speed (the paper's is about 37 Hz), where the "
             "lightly damped mode makes the response 2.4 to 3.7 times the paper's; "
             + OPEN_CHOICES)


def forward_1x(model) -> tuple[float, float]:
    """(-1x, +1x) amplitudes [m] of the settled linear orbit at bearing 1 of a
    :class:`~stabkit.transient.TransientModel`: x + i y = X_+ e^{i w t} + X_- e^{-i w t}
    with x = Re(X e^{i w t}), y = Re(Y e^{i w t})."""
    X, Y = model.harmonic_response()[viana2022.BEARING_NODES[0], :2]
    return abs(X - 1j * Y) / 2, abs(X + 1j * Y) / 2


@cache
def linear_1x(kind: str, preload: float, speed_hz: float) -> dict:
    """Backward (``m1x``) and forward (``p1x``) 1x amplitudes [um] of the linear model."""
    backward, forward = forward_1x(viana2022.model(kind, preload, speed_hz=speed_hz))
    return {"m1x": float(backward * 1e6), "p1x": float(forward * 1e6)}


COMPUTATIONS = {"viana_linear_1x": linear_1x}


def _printed_tolerance(text: str) -> float:
    """Half a unit of the last printed digit of ``text`` (e.g. '1.27e-7'), relative."""
    mantissa, exponent = text.lower().split("e")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return 0.5 * 10.0 ** (int(exponent) - decimals) / float(text)


def cases() -> list[Case]:
    """The linear rows of Tables 1 to 4, -1x and +1x."""
    out = []
    with open(DATA / "viana2022_full_spectrum.csv", newline="") as fh:
        rows = [r for r in csv.reader(line for line in fh if not line.startswith("#"))]
    for table, kind, preload, speed, model, *peaks in rows:
        if model != "linear":
            continue
        for key, text, name in (("m1x", peaks[2], "backward"), ("p1x", peaks[3], "forward")):
            out.append(Case(
                f"viana2022/table{table}/{kind}{preload}/{speed}Hz/{key}", SOURCE,
                f"Table {table}: {kind.replace('_', '-')} bearing, preload {preload}",
                f"Table {table}, {speed} Hz", f"{name} 1x amplitude at bearing 1 [um]",
                {"kind": kind, "preload": float(preload), "speed_hz": float(speed)},
                float(text) * 1e6, _printed_tolerance(text), "relative",
                "printed to three significant figures: half a unit of the last",
                "viana_linear_1x", key, RESONANCE if speed == "35" else OPEN_CHOICES))
    return out
