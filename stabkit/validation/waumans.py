"""Cases of the seed paper 002 (Waumans et al. 2011): the wave bearing's film stiffness
(sections 3.2 and 4.3), the squeeze-film damper (section 4.3) and the threshold speeds and
whirl frequencies of Table 3, against the model of :mod:`stabkit.examples.waumans2011`.

Table 3 is a measurement with a support whose O-ring damping the paper calls unknown (zero
in the prediction) and whose stiffness is a rough static estimate (note a); the paper itself
draws only qualitative conclusions from it (section 4.3). The cases compare at the
tolerance its printed digits support, so most of them are documented known misses; the
predicted thresholds are also held as regression pins.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from ..examples import waumans2011 as w
from ..fluids import Oil
from ..rotor import RigidRotor
from ..support import SqueezeFilmDamper
from .case import Case

__all__ = ["COMPUTATIONS", "SOURCE", "cases", "damper", "rotor", "table3_row", "wave_bearing"]

SOURCE = ("T. Waumans, J. Peirs, F. Al-Bender, D. Reynaerts, \"Aerodynamic journal bearing "
          "with a flexible, damped support operating at 7.2 million DN\", J. Micromech. "
          "Microeng. 21 (2011) 104014 (seed 002)")

#: Predicted onsets (stabkit, no O-ring damping) of the rows that whirl: regression pins
#: (earlier stabkit values, no independent reference) [rpm] and [Hz].
PINNED = {(0.04, None): (61_194.9679, 407.296104), (0.14, None): (93_112.9624, 642.863849),
          (0.14, 1): (99_368.1505, 656.088325), (0.38, None): (118_021.036, 836.495484),
          (0.38, 5.3): (132_089.996, 874.797473)}
PIN_TOLERANCE = ("a regression pin (an earlier stabkit value, printed to 9 figures): the "
                 "threshold search is deterministic, so 1e-7 catches any change of the model")

GAP = ("the prediction has no O-ring damping, which the paper calls unknown (\"difficult to "
       "estimate\", section 4.3), and k_e is a rough static estimate (note a); the measured "
       "threshold (1 um of whirl, note b) is an upper bound of the onset. ")


@cache
def _spindle() -> w.Spindle:
    return w.Spindle()


@cache
def table3_row(k_e: float, cst: float | None) -> dict:
    """Predicted onset for the Table 3 row (k_e [N/um], oil [cSt] or None): ``whirl`` (1.0 if
    the model whirls below 600 000 rpm, else 0.0), ``threshold`` [rpm] and ``whirl_freq``
    [Hz] (NaN when stable)."""
    sp = _spindle()
    row = next(r for r in sp.rows() if r.k_e == k_e * 1e6 and r.cst == cst)
    th = sp.threshold(sp.system(row.k_e, row.c_e))
    if th.stable_range:
        return {"whirl": 0.0, "threshold": float("nan"), "whirl_freq": float("nan")}
    return {"whirl": 1.0, "threshold": float(th.speed / w.RPM),
            "whirl_freq": float(th.whirl_freq / (2 * np.pi))}


@cache
def wave_bearing(speed_rpm: float) -> dict:
    """Direct and cross-coupled stiffness k_ii, k_ij [N/um] of the centred wave bearing at
    half-synchronous whirl."""
    speed = speed_rpm * w.RPM
    K = w.bearing().coefficients(speed, 0.5 * speed, eccentricity=(0.0, 0.0)).K
    return {"k_ii": float(K[0, 0] + K[1, 1]) / 2e6, "k_ij": float(K[0, 1] - K[1, 0]) / 2e6}


@cache
def damper(cst: float) -> dict:
    """Damping [N s/m] of the section 4.3 damper with silicone oil of ``cst`` [cSt]:
    finite-length Reynolds solution (``damping``, used by the model) and short-damper closed
    form (``short_damping``)."""
    sfd = SqueezeFilmDamper(*w.DAMPER, Oil.silicone(cst))
    return {"damping": float(sfd.damping()), "short_damping": float(sfd.short_damping())}


@cache
def rotor(density: float) -> dict:
    """Mass [g] and polar inertia [g mm^2] of the rotor as a uniform 6 mm x 30 mm cylinder of
    ``density`` [kg/m^3]."""
    r = RigidRotor.cylinder(6e-3, 30e-3, density=density)
    return {"mass": float(r.mass * 1e3), "polar_inertia": float(r.polar_inertia * 1e9)}


COMPUTATIONS = {"waumans_table3": table3_row, "waumans_wave_bearing": wave_bearing,
                "waumans_damper": damper, "waumans_rotor": rotor}


def _table3_cases() -> list[Case]:
    out = []
    for k_e, cst, rpm, hz in w.TABLE3:
        row = f"k_e = {k_e:g} N/um, {w.oil_label(cst)}"
        slug = f"waumans2011/table3/ke{k_e:g}-{'dry' if cst is None else f'{cst:g}cSt'}"
        inputs = {"k_e": k_e, "cst": cst}
        measured = rpm is not None
        pinned = PINNED.get((k_e, cst))
        whirl_miss = None
        if measured and pinned is None:
            whirl_miss = ("whirl measured, the model stable to 600 000 rpm: " + GAP
                          + "The fits on docs/validation.md give the O-ring damping that "
                          "would close the gap")
        elif not measured and pinned is not None:
            whirl_miss = ("the model whirls where none was seen: at 0.04 N/um without oil "
                          "the O-rings' own damping is what keeps the spindle stable "
                          "(section 4.3), and the prediction has none")
        out.append(Case(f"{slug}/whirl", SOURCE, "Table 3", row,
                        "subsynchronous whirl below 600 000 rpm (1 yes, 0 no)", inputs,
                        1.0 if measured else 0.0, 0.5, "absolute",
                        "the table states only whether whirl was seen in the test range "
                        "('-' for none): the comparison is exact", "waumans_table3", "whirl",
                        whirl_miss, fast=True))
        if measured:
            for key, quantity, ref, unit in (("threshold", "threshold speed [rpm]", rpm, 10),
                                             ("whirl_freq", "whirl frequency [Hz]", hz, 1)):
                off = ("the model is stable (no onset to compare)" if pinned is None else
                       "the model's onset lies 8 to 27 % below the measured one and its "
                       "whirl 7 to 25 % low (whirl ratio within 6 %)")
                out.append(Case(
                    f"{slug}/{key}", SOURCE, "Table 3", row, quantity, inputs, float(ref),
                    0.5 * unit / ref, "relative",
                    f"printed to {unit} {'rpm' if unit == 10 else 'Hz'}: half of that",
                    "waumans_table3", key, GAP + off, fast=True))
        if pinned is not None:
            for key, quantity, ref in (("threshold", "predicted threshold [rpm]", pinned[0]),
                                       ("whirl_freq", "predicted whirl [Hz]", pinned[1])):
                out.append(Case(f"{slug}/{key}_pin", "stabkit (regression pin)",
                                "Table 3 prediction", row, quantity, inputs, ref, 1e-7,
                                "relative", PIN_TOLERANCE, "waumans_table3", key, pin=True,
                                fast=True))
    return out


def _bearing_cases() -> list[Case]:
    default_grid = ("stabkit's default grid is 0.32 % above its grid-converged k_ii "
                    "(docs/validation-gas.md, 4.3); the converged value differs from the "
                    "paper's by -0.1 %, within the printed digits")
    (kii, kij), kii150 = (k / 1e6 for k in w.PAPER_K500), w.PAPER_KII / 1e6
    specs = (("section 3.2", 500_000.0, "k_ii", kii, 0.0005, default_grid),
             ("section 3.2", 500_000.0, "k_ij", kij, 0.0005, None),
             ("section 4.3", 150_000.0, "k_ii", kii150, 0.005, None))
    out = [Case(f"waumans2011/wave_bearing/{int(rpm)}rpm/{key}", SOURCE, where,
                f"centred journal, {rpm / 1e3:g} 000 rpm, whirl at half speed",
                f"{key} [N/um]", {"speed_rpm": rpm}, ref, half_unit / ref, "relative",
                f"printed as {ref:g}: half a unit of the last digit", "waumans_wave_bearing",
                key, miss) for where, rpm, key, ref, half_unit, miss in specs]
    finite = ("the paper's 0.78 N s/m (which it calls a finite-difference Reynolds solution) "
              "is the short-damper closed form (0.776); the finite-length solution, which "
              "the model uses, is 11.5 % lower at this L/D = 0.566")
    for key, miss in (("damping", finite), ("short_damping", None)):
        out.append(Case(f"waumans2011/damper/1cSt/{key}", SOURCE, "section 4.3",
                        "R = 3.8 mm, L = 4.3 mm, c = 100 um, 1 cSt",
                        f"damper {key.replace('_', ' ')} [N s/m]", {"cst": 1.0},
                        w.PAPER_C1CST, 0.005 / w.PAPER_C1CST, "relative",
                        "printed as 0.78: half a unit of the last digit", "waumans_damper",
                        key, miss, fast=True))
    return out


def _rotor_cases() -> list[Case]:
    cylinder = ("the rotor (with its turbine) is not a uniform cylinder, whose shape the "
                "paper does not give: the 6 mm x 30 mm steel cylinder of 7850 kg/m^3 is "
                "0.2 % light and its polar inertia 0.1 % low; the model uses the paper's "
                "6.67 g")
    return [Case(f"waumans2011/rotor/{key}", SOURCE, where, "6 mm x 30 mm, 7850 kg/m^3",
                 quantity, {"density": 7850.0}, ref, unit / 2 / ref, "relative",
                 f"printed as {ref:.{digits}f}: half a unit of the last digit",
                 "waumans_rotor", key, cylinder, fast=True)
            for key, where, quantity, ref, unit, digits in (
                ("mass", "section 4.1", "rotor mass [g]", 6.67, 0.01, 2),
                ("polar_inertia", "section 4.5", "polar moment of inertia [g mm^2]", 30.00,
                 0.01, 2))]


def cases() -> list[Case]:
    """The seed paper's cases: rotor, wave bearing, damper, Table 3 row by row."""
    return _rotor_cases() + _bearing_cases() + _table3_cases()
