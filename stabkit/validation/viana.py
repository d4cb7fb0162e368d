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

import numpy as np
from scipy.optimize import brentq

from ..examples import viana2022
from ..fe_modes import fe_rotor_modes
from .case import Case
from .film import DATA

__all__ = ["COMPUTATIONS", "SOURCE", "cases", "critical_speed", "first_critical",
           "forward_1x", "forward_modes", "linear_1x", "sommerfeld"]

SOURCE = ("C. A. A. Viana, D. S. Alves, T. H. Machado, \"Linear and nonlinear performance "
          "analysis of hydrodynamic journal bearings with different geometries\", Appl. Sci. "
          "12 (2022) 3215 (seed 001; data/viana2022_full_spectrum.csv)")
OPEN_CHOICES = (
    "the paper leaves the node spacing, the journal sleeves and the disk density open "
    "(stabkit.examples.viana2022 documents the choices): stabkit's first forward critical "
    "speed is 35.0 Hz against the paper's \"about 37 Hz\", which moves every unbalance "
    "amplitude (0.4 to 1.5 times the paper's away from 35 Hz)")
CRITICAL = ("the paper leaves the node spacing, the journal sleeves and the disk density open "
            "(stabkit.examples.viana2022 documents the choices): with them the first forward "
            "critical speed is 35.0 Hz; docs/validation.md shows how the alternatives move "
            "it")
RESONANCE = ("35 Hz is stabkit's first critical speed (the paper's is about 37 Hz), where the "
             "lightly damped mode makes the response 2.4 to 3.7 times the paper's; "
             + OPEN_CHOICES)


def forward_modes(model) -> np.ndarray:
    """(frequency [Hz], damping ratio [-]) of the lightly damped forward whirl modes of a
    :class:`~stabkit.transient.TransientModel`, by frequency, with the films' eight
    coefficients at the static equilibrium (the strongly damped forward modes, damping
    ratios above 0.6 here, are the journals' rigid-body motions in their films)."""
    modes = fe_rotor_modes(model.rotor, model.speed, bearings=model.linear_bearings())
    forward = np.array([(m.mode.damped_freq / (2 * np.pi), m.mode.damping_ratio)
                        for m in modes.modes
                        if m.mode.whirl == "forward" and m.mode.damping_ratio < 0.3])
    return forward[np.argsort(forward[:, 0])]


def first_critical(model_at) -> float:
    """First forward critical speed [Hz] of the models ``model_at(speed_hz)``: the first
    lightly damped forward whirl frequency (:func:`forward_modes`, coefficients at each
    speed's equilibrium) equal to the speed, by Brent's method between 15 and 60 Hz."""
    return brentq(lambda f: forward_modes(model_at(f))[0, 0] - f, 15.0, 60.0, xtol=1e-3)


@cache
def sommerfeld(speed_hz: float) -> dict:
    """``{"S": Sommerfeld number}`` of bearing 1 of the rotor on its elliptical bearings
    (preload 0.25) at ``speed_hz`` [Hz], under its static reaction."""
    model = viana2022.model("elliptical", 0.25, speed_hz=speed_hz)
    load = float(np.hypot(*model.equilibrium().force[viana2022.BEARING_NODES[0]]))
    return {"S": float(viana2022.bearing("elliptical", 0.25).sommerfeld(load, model.speed))}


@cache
def critical_speed(kind: str, preload: float) -> dict:
    """``{"critical": first forward critical speed [Hz]}`` of the rotor on two bearings."""
    return {"critical": first_critical(lambda f: viana2022.model(kind, preload, speed_hz=f))}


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


COMPUTATIONS = {"viana_linear_1x": linear_1x, "viana_critical": critical_speed,
                "viana_sommerfeld": sommerfeld}


def _printed_tolerance(text: str) -> float:
    """Half a unit of the last printed digit of ``text`` (e.g. '1.27e-7'), relative."""
    mantissa, exponent = text.lower().split("e")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return 0.5 * 10.0 ** (int(exponent) - decimals) / float(text)


def cases() -> list[Case]:
    """The first critical speed, and the linear rows of Tables 1 to 4, -1x and +1x."""
    load = ("the paper does not give the load on bearing 1: the static reaction of the rotor "
            "of stabkit.examples.viana2022 (the disk at the shaft's density, the 200 N "
            "downwards, the journal sleeves) gives S = 0.0499, which the paper may have cut "
            "to 0.049")
    out = [Case("viana2022/critical_speed", SOURCE, "section 3.1",
                "elliptical bearings, preload 0.25", "first forward critical speed [Hz]",
                {"kind": "elliptical", "preload": 0.25}, 37.0, 0.5, "absolute",
                "\"about 37 Hz\", printed to the hertz: half of that", "viana_critical",
                "critical", CRITICAL),
           Case("viana2022/sommerfeld/15Hz", SOURCE, "section 3.1",
                "bearing 1, elliptical, preload 0.25, 15 Hz", "Sommerfeld number S [-]",
                {"speed_hz": 15.0}, 0.049, 0.0005, "absolute",
                "\"from 0.049\": half a unit of the last digit", "viana_sommerfeld", "S",
                load),
           Case("viana2022/sommerfeld/60Hz", SOURCE, "section 3.1",
                "bearing 1, elliptical, preload 0.25, 60 Hz", "Sommerfeld number S [-]",
                {"speed_hz": 60.0}, 0.2, 0.05, "absolute",
                "\"to 0.2\": half a unit of the last digit", "viana_sommerfeld", "S")]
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
