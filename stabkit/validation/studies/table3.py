"""The seed's Table 3 (threshold speed and whirl frequency of the spindle against support
stiffness and damping oil) side by side with stabkit's predictions.

Run by ``scripts/make_validation.py``, which writes the section into docs/validation.md
(``python scripts/make_validation.py``, or ``--only-table3`` to redo this section alone).
The model, its choices and the fits are :mod:`stabkit.examples.waumans2011`; this module
computes the section's numbers with it and renders them.

Seed: T. Waumans, J. Peirs, F. Al-Bender, D. Reynaerts, J. Micromech. Microeng. 21 (2011)
104014 (seed document 002), sections 3.2, 4.1, 4.3, 4.4 and Table 3.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from ...examples.waumans2011 import (BUSH_MASS, C_GRID, DAMPER, HI_RPM, LO_RPM,
                                          MASS_PER_BEARING, MINERAL_DENSITY, PAPER_C1CST,
                                          PAPER_KII, POINTS, ROTOR_MASS, RPM, SPANS, SPEED_KII,
                                          Row, Spindle, fit_damping, fit_stiffness, oil_label,
                                          optimal_damping, stable_window, two_bearing)
from ...fluids import SILICONE_GRADES, Oil
from ...rigid_modes import rigid_rotor_modes
from ...rotor import RigidRotor
from ...stability import threshold_speed
from ...support import SqueezeFilmDamper

def rpm(x: float) -> str:
    """120540.3 -> '120 540'."""
    return f"{x:,.0f}".replace(",", " ")


def pct(pred: float, meas: float) -> str:
    return f"{100 * (pred - meas) / meas:+.1f}"


# --------------------------------------------------------------------------- figure
def figure(sp: Spindle, rows: list[Row], fits: dict, path: Path, save) -> None:
    import matplotlib.pyplot as plt

    speeds = np.geomspace(LO_RPM, HI_RPM, 28)
    cs = np.geomspace(3e-3, 1e4, 40)
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.8), constrained_layout=True, sharey=True)
    for ax, k in zip(axes, (0.04e6, 0.14e6, 0.38e6), strict=True):
        G = np.array([[sp.growth(sp.system(k, c), n * RPM) for c in cs] for n in speeds])
        ax.contourf(cs, speeds / 1e3, G, levels=[0, max(G.max(), 1e-9)], colors=["0.85"])
        ax.contour(cs, speeds / 1e3, G, levels=[0], colors="k", linewidths=1.5)
        mine = [r for r in rows if r.k_e == k]
        for i, r in enumerate(mine):
            y = (r.measured or HI_RPM) / 1e3
            if r.measured is None:
                ax.plot(r.c_e, y, "^", color="tab:blue", ms=9, mec="k", zorder=3)
            else:
                ax.plot(r.c_e, y, "o", color="tab:red", ms=7, mec="k", zorder=3)
                u = fits[id(r)].under()
                if u is not None:
                    ax.annotate("", (u[0], y), (r.c_e, y), zorder=2,
                                arrowprops=dict(arrowstyle="->", color="tab:red", lw=0.9))
            ax.annotate(oil_label(r.cst), (r.c_e, y), textcoords="offset points",
                        xytext=(4, -12 if i % 2 == 0 else 6), fontsize=7)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_yticks([20, 50, 100, 200, 300, 600])
        ax.set_yticklabels(["20", "50", "100", "200", "300", "600"])
        ax.minorticks_off()
        ax.set_xlabel("support damping c_e [N s/m]")
        ax.set_title(f"k_e = {k / 1e6:g} N/um")
    axes[0].set_ylabel("speed [1000 rpm]")
    axes[0].set_ylim(LO_RPM / 1e3, HI_RPM / 1e3 * 1.15)
    fig.suptitle("stabkit, no O-ring damping: unstable in grey, onset = black line.\n"
                 "Seed Table 3 at the damper's c_e: red = measured threshold (arrow: to the "
                 "total damping that would match it, a FIT), blue = no whirl up to 600 000 rpm",
                 fontsize=10)
    save(fig, path)
    plt.close(fig)


# --------------------------------------------------------------------------- section
def _onset(th) -> str:
    return "–" if th.stable_range else rpm(th.speed / RPM)


def _span(values, fmt="{:.3g}") -> str:
    lo, hi = min(values), max(values)
    return fmt.format(lo) if fmt.format(lo) == fmt.format(hi) else \
        f"{fmt.format(lo)} to {fmt.format(hi)}"


def section(figs_dir: Path, save) -> list[str]:
    """The markdown lines of the Table 3 section; prints its timings."""
    t_all = time.perf_counter()
    clock = {}
    sp = Spindle()

    def tick(name, t0):
        clock[name] = time.perf_counter() - t0
        print(f"  table3: {name}: {clock[name]:.1f} s (gas films solved so far: "
              f"{sp.cache.solves})", flush=True)

    # ================================================================ computations
    t0 = time.perf_counter()
    rows = sp.rows()
    for r in rows:
        r.prediction = sp.threshold(sp.system(r.k_e, r.c_e))
    KS = (0.04e6, 0.14e6, 0.38e6)
    w150, w600 = SPEED_KII * RPM, HI_RPM * RPM
    f150 = sp.bearing.coefficients(w150, 0.5 * w150, eccentricity=(0.0, 0.0))
    f600 = sp.bearing.coefficients(w600, 0.5 * w600, eccentricity=(0.0, 0.0))
    kii150, kii600 = float(f150.K[0, 0]), float(f600.K[0, 0])
    rigid = sp.threshold(sp.rigid())
    tick("predictions", t0)

    t0 = time.perf_counter()
    meas = [r for r in rows if r.measured is not None]
    fits = {id(r): fit_damping(sp, r) for r in meas}
    windows = {k: stable_window(sp, k) for k in KS}
    over_limit = {k: sp.threshold(sp.system(k, C_GRID[-1])) for k in KS}
    tick("O-ring damping fits and stable windows", t0)
    t0 = time.perf_counter()
    kfits = {id(r): fit_stiffness(sp, r) for r in meas}
    opt = {k: optimal_damping(sp, k, SPEED_KII) for k in KS}
    tick("stiffness fits and optimal damping", t0)

    t0 = time.perf_counter()
    variants = [
        ("c_e = 0 for no oil (no air in the damper)", "no air damping",
         lambda r: (r.k_e, 0.0 if r.oil is None else r.c_e, BUSH_MASS), True),
        ("short-damper c_e", "the short-damper c_e",
         lambda r: (r.k_e, r.c_short, BUSH_MASS), True),
        (f"mineral-oil density {MINERAL_DENSITY:g} kg/m^3", "the mineral-oil density",
         lambda r: (r.k_e, r.c_e if r.oil is None else
                    sp.per_mu * r.cst * 1e-6 * MINERAL_DENSITY, BUSH_MASS), True),
        ("pi (cavitated) damper film: c_e / 2", "the pi film",
         lambda r: (r.k_e, r.c_e / 2, BUSH_MASS), False),
        ("bush + squeeze-film added mass", "the added mass",
         lambda r: (r.k_e, r.c_e, BUSH_MASS + (0.0 if r.oil is None else
                                              SqueezeFilmDamper(*DAMPER, r.oil).added_mass())),
         False),
        ("dynamic stiffness 2 k_e", "2 k_e", lambda r: (2 * r.k_e, r.c_e, BUSH_MASS), False),
    ]
    sens = {id(r): [sp.threshold(sp.system(*fn(r))) for _, _, fn, _ in variants]
            for r in rows}
    tick("sensitivities", t0)

    t0 = time.perf_counter()
    rotor0 = RigidRotor.cylinder(6e-3, 30e-3, mass=ROTOR_MASS)
    a_star = float(np.sqrt(rotor0.diametral_inertia / ROTOR_MASS))
    conical = {}
    for a in SPANS:
        rotor = RigidRotor.cylinder(6e-3, 30e-3, (-a, a), mass=ROTOR_MASS)
        for r in rows:
            at = two_bearing(sp, rotor, r.k_e, r.c_e)
            th = threshold_speed(at, (LO_RPM * RPM, HI_RPM * RPM), points=POINTS)
            mode = (None if th.stable_range else
                    rigid_rotor_modes(rotor, at(th.speed).model(), th.speed).modes[0])
            conical[(a, id(r))] = (th, mode, rotor.conical_mass)
    tick("conical mode", t0)

    t0 = time.perf_counter()
    runs = []
    for name, oil, top in (("22 cSt mineral oil (density 870 kg/m^3 assumed)",
                            Oil.from_kinematic(22e-6, MINERAL_DENSITY), 683_280),
                           ("20 cSt silicone oil", Oil.silicone(20), 1_203_000)):
        c = sp.per_mu * oil.viscosity
        runs.append((name, c, top, sp.threshold(sp.system(0.04e6, c), hi_rpm=top)))
    tick("section 4.4 runs", t0)

    t0 = time.perf_counter()
    figure(sp, rows, fits, figs_dir / "table3_onset.png", save)
    tick("figure", t0)
    fit_error = max(m.fit_error for _, m in sp.cache.films.values() if m is not None)

    # ================================================================ text
    L: list[str] = []
    g = sp.bearing.geometry
    mu_air = sp.air.viscosity
    c1 = sp.per_mu * Oil.silicone(1).viscosity
    L += [
        "## The seed's Table 3: threshold speed and whirl frequency against support "
        "stiffness and oil",
        "",
        "Seed paper 002 (Waumans et al. 2011), Table 3: the speed at which subsynchronous "
        "whirl of the spindle reached 1 um, and its frequency, for three support stiffnesses "
        "(O-ring preloads) and damping oils of 1 to 150 cSt in the squeeze-film cavity, "
        "against stabkit's predicted onset of instability for each row. Written by "
        "`python scripts/make_validation.py` (model in `stabkit/examples/waumans2011.py`, "
        "rendered by `stabkit/validation/studies/table3.py`; "
        "`python scripts/make_validation.py --only-table3` rewrites this section alone). "
        "**Nothing is tuned to the measurements**: every input is from the paper, the "
        "bundled design or an assumption stated here; the fits further down are labelled "
        "as fits and are not used in the prediction.",
        "",
        "### Model and assumptions",
        "",
        f"* Bearing: the bundled spindle's wave bearing (`stabkit/examples/spindle.toml`, "
        f"Table 2: L = {g.length * 1e3:g} mm, D = {g.diameter * 1e3:g} mm, "
        f"c = {g.clearance * 1e6:.3g} um, wave amplitude 5 um, three 36 deg grooves), air at "
        f"{sp.bearing.fluid.temperature - 273.15:g} C (mu = {mu_air * 1e6:.2f} uPa s), "
        f"ambient pressure {sp.bearing.ambient_pressure / 1e3:g} kPa, default grid "
        f"{sp.bearing.grid} (cells around, over half the length).",
        "* Journal centred (eccentricity (0, 0)): no load is given; the rotor weight "
        "(33 mN per bearing) is neglected, as in the bundled design.",
        "* Film: at every speed the gas-film impedance Z(nu) is solved at whirl ratios 0 to "
        "2 and fitted by a rational model (spring plus Maxwell elements) whose states join "
        "the python-control model (`SpeedDependentSystem`), so the eigenvalues hold at every "
        "whirl frequency, not only at half speed. Largest fit error over the "
        f"{len(sp.cache)} speeds solved for this section: {fit_error:.1e} (of the largest "
        "|Z| in the fitted band).",
        f"* Rotor: mass per bearing m = 6.67 g / 2 = {MASS_PER_BEARING * 1e3:.4g} g "
        "(section 4.1), one mass per bearing, i.e. the cylindrical mode of a symmetric rigid "
        "rotor (the conical mode is a check below). Bush mass "
        f"m_b = {BUSH_MASS * 1e3:g} g (Table 3 caption), M_b = m_b/m = "
        f"{BUSH_MASS / MASS_PER_BEARING:.3f}.",
        "* Support stiffness k_e: Table 3's 0.04, 0.14, 0.38 N/um (note a: estimates from a "
        "static deflection test), isotropic and frequency independent.",
        f"* Support damping c_e: the squeeze-film damper of section 4.3 (R = "
        f"{DAMPER[0] * 1e3:g} mm, L = {DAMPER[1] * 1e3:g} mm, radial clearance "
        f"{DAMPER[2] * 1e6:g} um), open ends, full (2 pi, uncavitated) film, centred, by the "
        f"finite-length Reynolds solution `SqueezeFilmDamper(...).damping()`: "
        f"{sp.per_mu * 1e-3:.4g} N s/m per mPa s of dynamic viscosity (the exact centred "
        f"solution `finite_damping()`: {sp.per_mu_exact * 1e-3:.4g}). With 1 cSt silicone "
        f"oil ({SILICONE_GRADES[1]:g} kg/m^3) that is {c1:.3f} N s/m; the short-damper "
        f"closed form `short_damping()` gives {sp.per_mu_short * Oil.silicone(1).viscosity:.3f}"
        f" N s/m, which reproduces the paper's {PAPER_C1CST} N s/m (the paper calls its "
        f"value a finite-difference Reynolds solution; at L/D = "
        f"{DAMPER[1] / (2 * DAMPER[0]):.3f} the short form is "
        f"{100 * (sp.per_mu_short / sp.per_mu - 1):.0f} % above the finite one). The finite "
        "solution is used; the short form is a sensitivity below.",
        "* Oils: the paper gives viscosities in cSt, not the oil type (section 4.4 names a "
        "mineral 22 cSt and a silicone 20 cSt oil). Assumed: silicone oils at their nominal "
        "viscosity (the film temperature is not given), density by log-linear interpolation "
        "of `stabkit.fluids.SILICONE_GRADES` in viscosity. The damping scales with the "
        "dynamic viscosity, so with the density at a given cSt; the spread is shown below.",
        f"* \"no oil\": an air-filled damper, c_e = mu_air x {sp.per_mu * 1e-3:.4g} N s/m "
        f"per mPa s = {sp.c_air:.4f} N s/m ({100 * sp.c_air / c1:.1f} % of the 1 cSt value), "
        "included (its effect on the onset is in the sensitivity table).",
        "* O-ring damping: **zero** in the prediction. The paper calls it unknown (\"difficult "
        "to estimate\", section 4.3); the section \"The gap\" fits it.",
        f"* Threshold: onset of instability (largest real part of the poles through zero) "
        f"searched from {rpm(LO_RPM)} to {rpm(HI_RPM)} rpm (Table 3's test range) from a "
        f"log-spaced grid of {POINTS} speeds refined by Brent's method "
        "(`SpeedDependentSystem.threshold`); \"–\" when stable over the whole range. The "
        "paper's threshold is where the whirl amplitude reached 1 um (note b), at or above "
        "the linear onset: a measured threshold is an upper bound of the onset.",
        "",
        f"Film at {rpm(SPEED_KII)} rpm, half-synchronous whirl "
        "(`bearing.coefficients(w, 0.5*w, eccentricity=(0, 0))`): k_ii = "
        f"{kii150 / 1e6:.4f} N/um (paper: 0.17 N/um), k_ij = {f150.K[0, 1] / 1e6:.4f} N/um, "
        f"c_ii = {f150.C[0, 0]:.3f} N s/m, so K_e = k_e/k_ii = "
        + ", ".join(f"{k / kii150:.2f}" for k in KS)
        + f"; at {rpm(HI_RPM)} rpm k_ii = {kii600 / 1e6:.4f} N/um. The same rotor on a rigid "
        f"mount (no bush) goes unstable at {rpm(rigid.speed / RPM)} rpm, whirling at "
        f"{rigid.whirl_freq / (2 * np.pi):.0f} Hz (whirl ratio {rigid.whirl_ratio:.3f}).",
        "",
    ]

    # ---------------------------------------------------------------- damper table
    nu_w = {r.cst: 2 * np.pi * max([x.measured_hz for x in meas if x.cst == r.cst],
                                   default=900.0) for r in rows}
    L += ["### Damper damping per oil", "",
          "| oil | assumed density [kg/m^3] | mu [mPa s] | c_e finite Reynolds (used) [N s/m] "
          f"| c_e short closed form [N s/m] | c_e at density {MINERAL_DENSITY:g} kg/m^3 "
          "[N s/m] | squeeze Reynolds number rho nu c^2/mu at the measured whirl (900 Hz if "
          "none) | film added mass [g] |", "|---|---|---|---|---|---|---|---|"]
    seen, res, madd = set(), [], []
    for r in sorted(rows, key=lambda r: -1 if r.cst is None else r.cst):
        if r.cst in seen:
            continue
        seen.add(r.cst)
        if r.oil is None:
            L.append(f"| no oil (air) | – | {mu_air * 1e3:.4f} | {r.c_e:.4f} | "
                     f"{r.c_short:.4f} | – | – | – |")
            continue
        sfd = SqueezeFilmDamper(*DAMPER, r.oil)
        c_min = sp.per_mu * r.cst * 1e-6 * MINERAL_DENSITY
        res.append((r.cst, sfd.squeeze_reynolds_number(nu_w[r.cst])))
        madd.append(sfd.added_mass())
        L.append(f"| {r.cst:g} cSt | {r.oil.density:.1f} | {r.oil.viscosity * 1e3:.3f} | "
                 f"{r.c_e:.3f} | {r.c_short:.3f} | {c_min:.3f} ({pct(c_min, r.c_e)} %) | "
                 f"{res[-1][1]:.2g} | {madd[-1] * 1e3:.3f} |")
    dens = [r.oil.density for r in rows if r.oil]
    spread = max(abs(MINERAL_DENSITY / d - 1) for d in dens)
    thin = [c for c, re_ in res if re_ > 10]
    L += ["", f"The assumed silicone densities run from {min(dens):.0f} to {max(dens):.0f} "
          f"kg/m^3; a mineral oil of {MINERAL_DENSITY:g} kg/m^3 would change c_e by at most "
          f"{100 * spread:.0f} %. The squeeze Reynolds number exceeds 10 for "
          + ", ".join(f"{c:g} cSt" for c in thin)
          + ", where the viscous damper model (no fluid inertia) is not valid, and the "
          f"film's added mass ({_span([m * 1e3 for m in madd])} g) is about the bush mass "
          f"({BUSH_MASS * 1e3:g} g) for every oil (both left out of the prediction; see the "
          "sensitivities).", ""]

    # ---------------------------------------------------------------- main table
    L += ["### Prediction against measurement", "",
          "| k_e [N/um] | oil | c_e (finite Reynolds) [N s/m] | measured threshold [rpm] "
          "| predicted [rpm] | error % | measured whirl [Hz] | predicted [Hz] | error % "
          "| whirl ratio measured | predicted | verdict |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        p = r.prediction
        pf = "–" if p.stable_range else f"{p.whirl_freq / (2 * np.pi):.0f}"
        pr = "–" if p.stable_range else f"{p.whirl_ratio:.3f}"
        ms = "–" if r.measured is None else rpm(r.measured)
        mf = "–" if r.measured is None else f"{r.measured_hz:g}"
        mr = "–" if r.measured is None else f"{r.measured_hz / (r.measured / 60):.3f}"
        both = r.measured is not None and not p.stable_range
        e1 = pct(p.speed / RPM, r.measured) if both else "–"
        e2 = pct(p.whirl_freq / (2 * np.pi), r.measured_hz) if both else "–"
        v = ("agree: no whirl" if r.measured is None and p.stable_range else
             "both whirl" if both else
             "model whirls, none measured" if r.measured is None else
             "**model stable, whirl measured**")
        L.append(f"| {r.k_e / 1e6:g} | {oil_label(r.cst)} | {r.c_e:.4g} | {ms} | {_onset(p)} "
                 f"| {e1} | {mf} | {pf} | {e2} | {mr} | {pr} | {v} |")
    both = [r for r in meas if not r.prediction.stable_range]
    stab = [r for r in meas if r.prediction.stable_range]
    spurious = [r for r in rows if r.measured is None and not r.prediction.stable_range]
    agree = [r for r in rows if r.measured is None and r.prediction.stable_range]
    rr = [(r.prediction.whirl_ratio / (r.measured_hz / (r.measured / 60)) - 1) for r in both]
    L += ["", "Whirl ratio = whirl frequency / rotational frequency; errors are "
          "(predicted - measured)/measured.", "",
          f"In short: of {len(rows)} rows, {len(agree)} agree that there is no whirl up to "
          f"600 000 rpm; in {len(both)} both whirl, the model "
          f"{_span([-100 * (r.prediction.speed / RPM / r.measured - 1) for r in both], '{:.0f}')}"
          " % below the measured threshold (the 1 um definition of the measurement explains "
          "part of that sign) and its whirl frequency "
          f"{_span([-100 * (r.prediction.whirl_freq / 2 / np.pi / r.measured_hz - 1) for r in both], '{:.0f}')}"
          " % low, but its whirl ratio within "
          f"{_span([100 * abs(x) for x in rr], '{:.0f}')} % (the frequency error is mostly "
          f"the speed error); in {len(stab)} rows ("
          + "; ".join(r.label for r in stab)
          + ") the model is stable to 600 000 rpm where whirl was measured, and in "
          f"{len(spurious)} ("
          + "; ".join(r.label for r in spurious)
          + ") it whirls where none was seen.", ""]

    # ---------------------------------------------------------------- fits
    L += ["### The gap: O-ring damping that would close it (a FIT, not a prediction)", "",
          "For each row with whirl, the total support damping c_e + c_o at which the model's "
          "onset falls exactly at the measured threshold, by Brent's method on the damping "
          "(roots of the growth rate at the measured speed, bracketed on 0 and 60 "
          "log-spaced values from 1e-3 to 3e4 N s/m), each then checked by a full threshold "
          "search, which must give back the measured speed as the *first* onset. c_o = fit - "
          "c_e is the O-ring damping (in parallel with the damper) that the model would need: "
          "**a fit to the measurement, not a prediction**. Its loss factor is "
          "eta = c_o nu / k_e at the measured whirl frequency nu. A fit can lie on the "
          "under-damped branch (more damping, higher onset) or on the over-damped one (bush "
          f"locked to the housing, onset falling towards the rigid-mount {rpm(rigid.speed / RPM)}"
          " rpm). For the rows without whirl the observation is the stable window (damping for "
          "which the model is stable over the whole test range; its ends by Brent's method on "
          "the largest growth rate over 40 speeds, each end checked by a threshold search on "
          "another grid): c_o must bring c_e + c_o into it.", "",
          "| k_e [N/um] | oil | c_e [N s/m] | measured [rpm] | branch | fitted c_e + c_o "
          "[N s/m] | c_o = fit - c_e [N s/m] | eta | onset with the fit [rpm] "
          "| whirl with the fit [Hz] (measured) |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        head = f"| {r.k_e / 1e6:g} | {oil_label(r.cst)} | {r.c_e:.4g} | "
        if r.measured is None:
            w = windows[r.k_e]
            lo_o = max(0.0, w.low - r.c_e)
            p = r.prediction
            eta = ("any c_o >= 0" if lo_o == 0 else
                   f">= {lo_o * p.whirl_freq / r.k_e:.3f} (at the predicted "
                   f"{p.whirl_freq / (2 * np.pi):.0f} Hz)")
            L.append(head + f"– | stable window to 600 000 rpm | {w.low:.3g} to {w.high:.4g} "
                     f"| {lo_o:.3g} to {w.high - r.c_e:.4g} | {eta} | "
                     f"{'stable throughout (checked)' if w.checked else 'CHECK FAILED'} | – |")
            continue
        f = fits[id(r)]
        valid = f.valid()
        if not any(s > 0 for _, s, _ in valid):
            w = windows[r.k_e]
            L.append(head + f"{rpm(r.measured)} | under-damped | none | – | – | – | "
                     f"the model's onset rises to {rpm(w.nose.speed / RPM)} rpm at "
                     f"c = {w.low:.3g} N s/m, then jumps beyond 600 000 rpm |")
        for c, side, ch in valid:
            co = c - r.c_e
            eta = co * 2 * np.pi * r.measured_hz / r.k_e
            L.append(head + f"{rpm(r.measured)} | {'under' if side > 0 else 'over'}-damped | "
                     f"{c:.4g} | {co:+.4g}{' (negative: not a damping)' if co < 0 else ''} | "
                     f"{'–' if co < 0 else f'{eta:.3g}'} | {rpm(ch.speed / RPM)} | "
                     f"{ch.whirl_freq / (2 * np.pi):.0f} ({r.measured_hz:g}) |")
    no_over = [r for r in meas if fits[id(r)].over() is None]
    limits = {_onset(over_limit[k]) for k in KS}
    L += ["", f"No over-damped fit exists up to {rpm(C_GRID[-1])} N s/m for "
          + ("every row but " + "; ".join(r.label for r in meas if r not in no_over)
             if len(no_over) < len(meas) else "any row")
          + ": on that branch the onset falls towards the rigid-mount "
          f"{rpm(rigid.speed / RPM)} rpm from above (with {rpm(C_GRID[-1])} N s/m: "
          + (f"{limits.pop()} rpm for every k_e" if len(limits) == 1 else
             ", ".join(f"{_onset(over_limit[k])} rpm at {k / 1e6:g} N/um" for k in KS))
          + "), and their measured thresholds are below that.", ""]

    def co_under(r):
        u = fits[id(r)].under()
        return None if u is None else u[0] - r.c_e

    def eta_of(r, co):
        return co * 2 * np.pi * r.measured_hz / r.k_e

    dry = [r for r in meas if r.cst is None]
    r04 = [r for r in rows if r.k_e == 0.04e6 and r.cst is None][0]
    w04 = windows[0.04e6]
    oil_pos = [r for r in meas if r.cst is not None and co_under(r) is not None
               and co_under(r) >= 0]
    oil_neg = [r for r in meas if r.cst is not None and co_under(r) is not None
               and co_under(r) < 0]
    oil_none = [r for r in meas if r.cst is not None and co_under(r) is None]
    overs = [(eta_of(r, fits[id(r)].over()[0] - r.c_e), r) for r in meas
             if fits[id(r)].over() is not None]
    L += ["What the fits say:", ""]
    L += ["* **Dry rows: the O-ring damping is a sufficient explanation, with a plausible "
          "loss factor.** "
          + ". ".join(f"At {r.k_e / 1e6:g} N/um the model needs c_o = {co_under(r):.3g} N s/m "
                      f"(eta = {eta_of(r, co_under(r)):.3f}) to move its onset from "
                      f"{rpm(r.prediction.speed / RPM)} to the measured {rpm(r.measured)} rpm"
                      for r in dry if co_under(r) is not None)
          + f". At 0.04 N/um the model without O-ring damping whirls from "
          f"{rpm(r04.prediction.speed / RPM)} rpm where none was measured (the paper puts "
          "this down to the O-rings' damping, section 4.3); any c_o >= "
          f"{w04.low - r04.c_e:.3g} N s/m (eta >= "
          f"{(w04.low - r04.c_e) * r04.prediction.whirl_freq / r04.k_e:.3f} at the predicted "
          f"{r04.prediction.whirl_freq / (2 * np.pi):.0f} Hz) makes it stable to 600 000 "
          "rpm. Loss factors of this size (well below 1) are possible for a rubber (no "
          "measured value for these O-rings is available).",
          "* **Oil rows: the fitted c_o is not a consistent property of the O-rings.** "
          + ("Where the model whirls below the measurement ("
             + "; ".join(f"{r.label}: c_o = {co_under(r):.3g} N s/m, eta = "
                         f"{eta_of(r, co_under(r)):.3f}" for r in oil_pos)
             + ") the fit is positive but not the dry row's value at the same k_e ("
             + ", ".join(f"{co_under(r):.3g} N s/m at {r.k_e / 1e6:g} N/um" for r in dry
                         if co_under(r) is not None) + "). "
             if oil_pos else "")
          + (f"In {len(oil_neg) + len(oil_none)} oil rows the model is already more stable "
             "than the spindle was: "
             + ("the under-damped fit needs a total support damping of only "
                f"{_span([fits[id(r)].under()[0] for r in oil_neg])} N s/m, "
                f"{_span([r.c_e / fits[id(r)].under()[0] for r in oil_neg], '{:.1f}')} "
                "times less than the damper's c_e, i.e. c_o < 0 ("
                + "; ".join(f"{r.label}: {co_under(r):+.3g}" for r in oil_neg) + " N s/m), "
                "which no O-ring can supply" if oil_neg else "")
             + ("; " if oil_neg and oil_none else "")
             + ("; ".join(r.label for r in oil_none)
                + " cannot be fitted on the under-damped branch at all (the model's onset "
                "jumps from below the measured threshold to beyond 600 000 rpm)"
                if oil_none else "")
             + ". " if (oil_neg or oil_none) else "")
          + ("The only non-negative fits for these rows lie on the over-damped branch and "
             f"need eta = {_span([e for e, _ in overs], '{:.0f}')} (" 
             + "; ".join(r.label for _, r in overs)
             + "), far above any rubber's: not physical. " if overs else "")
          + "So for the oil rows the unknown O-ring damping does not explain the gap; the "
          "gap has the other sign: the model gets more stability from the oil than the "
          "spindle did.", ""]
    for k in (0.14e6, 0.38e6):
        rs = [r for r in meas if r.k_e == k]
        parts = []
        for r in rs:
            u = fits[id(r)].under()
            parts.append(f"{oil_label(r.cst)} {'no fit' if u is None else f'{u[0]:.3g}'}")
        L.append(f"  * at k_e = {k / 1e6:g} N/um the fitted total support damping c_e + c_o "
                 f"(under-damped branch) is: " + ", ".join(parts) + " N s/m, against c_e = "
                 + ", ".join(f"{r.c_e:.3g}" for r in rs) + " N s/m from the damper.")
    fitted = {k: [r for r in meas if r.k_e == k and fits[id(r)].under() is not None]
              for k in (0.14e6, 0.38e6)}
    L += ["",
          "  The matching total damping hardly depends on the oil: "
          + "; ".join(f"{_span([fits[id(r)].under()[0] for r in v])} N s/m at {k / 1e6:g} "
                      f"N/um while the damper's c_e runs from {min(r.c_e for r in v):.3g} to "
                      f"{max(r.c_e for r in v):.3g} N s/m" for k, v in fitted.items())
          + ". The "
          "spindle behaved as if the support damping were a few N s/m whatever the oil. "
          "The figure shows it: the measured thresholds sit at the right-hand edge of the "
          "model's unstable region, just left of the lower end of its stable window ("
          + ", ".join(f"{windows[k].low:.3g} N s/m at {k / 1e6:g} N/um" for k in fitted)
          + "), not at the damper's c_e. Candidate reasons, none in the prediction and none "
          "fitted here: fluid inertia in the squeeze film (squeeze Reynolds numbers "
          f"{_span([x for _, x in res], '{:.2g}')}; the viscous damper model fails above "
          "about 10, and the added mass is about the bush mass), air in the cavity or a "
          "partly filled damper, and a dynamic O-ring stiffness and damping that differ from "
          "the static estimate (see the sensitivities below). The measured thresholds vary "
          "much less "
          f"than the model's: {_span([r.measured for r in meas], '{:,.0f}').replace(',', ' ')}"
          f" rpm over all rows with whirl, against {rpm(min(r.prediction.speed for r in both) / RPM)}"
          " rpm to beyond 600 000 rpm.", ""]

    # stiffness fits
    L += ["A second single-parameter FIT (also not a prediction): the factor f on the "
          "support stiffness (a dynamic O-ring stiffness above the static estimate), with "
          "the damper's c_e and no O-ring damping, that puts the onset at the measured "
          "threshold (roots on 40 log-spaced factors from 0.25 to 20, Brent, each checked "
          "by a threshold search).", "",
          "| k_e [N/um] | oil | c_e [N s/m] | measured [rpm] | fitted factor f "
          "| f k_e [N/um] | whirl with the fit [Hz] (measured) |",
          "|---|---|---|---|---|---|---|"]
    allf = {}
    for r in meas:
        head = f"| {r.k_e / 1e6:g} | {oil_label(r.cst)} | {r.c_e:.4g} | {rpm(r.measured)} | "
        fk = kfits[id(r)]
        allf[id(r)] = [f for f, _ in fk]
        if not fk:
            L.append(head + "none in [0.25, 20] | – | – |")
        for f, ch in fk:
            L.append(head + f"{f:.3g} | {f * r.k_e / 1e6:.3g} | "
                     f"{ch.whirl_freq / (2 * np.pi):.0f} ({r.measured_hz:g}) |")
    L += ["", "The factors scatter ("
          + "; ".join(f"{_span([f for r in meas if r.k_e == k for f in allf[id(r)]])} "
                      f"at {k / 1e6:g} N/um" for k in (0.14e6, 0.38e6))
          + ", some rows with two roots, "
          + ("; ".join(r.label for r in meas if not allf[id(r)]) + " with none"
             if any(not allf[id(r)] for r in meas) else "every row with one")
          + "): a stiffer dynamic support alone does not explain the table either. The whirl "
          "frequency tells the two fits apart a little: with the damping fits the model "
          "whirls "
          + _span([100 * (u[2].whirl_freq / (2 * np.pi) / r.measured_hz - 1) for r in meas
                   for u in [fits[id(r)].under()] if u is not None], "{:+.0f}")
          + " % off the measured frequency, with the stiffness fits "
          + _span([100 * (ch.whirl_freq / (2 * np.pi) / r.measured_hz - 1) for r in meas
                   for _, ch in kfits[id(r)]], "{:+.0f}") + " %.", ""]

    # ---------------------------------------------------------------- trends
    best = {}
    for k in KS:
        rs = [r for r in rows if r.k_e == k]
        st = [oil_label(r.cst) for r in rs if r.measured is None]
        wh = [r for r in rs if r.measured is not None]
        txt = []
        if st:
            txt.append("no whirl with " + ", ".join(st))
        if wh:
            top = max(wh, key=lambda r: r.measured)
            txt.append(f"highest threshold with {oil_label(top.cst)} (c_e = {top.c_e:.3g}, "
                       f"{rpm(top.measured)} rpm)")
        best[k] = "; ".join(txt)
    L += ["### The qualitative trends of section 4.3", "",
          "| k_e [N/um] | K_e = k_e/k_ii at 150 000 rpm | model: support damping stable to "
          "600 000 rpm [N s/m] | model: onset just below the window [rpm] | model: "
          "damping of the largest least-stable damping ratio at 150 000 rpm [N s/m] (zeta) "
          "| Table 3 |", "|---|---|---|---|---|---|"]
    for k in KS:
        w = windows[k]
        L.append(f"| {k / 1e6:g} | {k / kii150:.2f} | {w.low:.3g} to {w.high:.4g}"
                 f"{'' if w.checked else ' (CHECK FAILED)'} | {_onset(w.nose)} | "
                 f"{opt[k][0]:.3g} ({opt[k][1]:.3f}) | {best[k]} |")
    r38 = [r for r in meas if r.k_e == 0.38e6]
    dry38 = [r for r in r38 if r.cst is None][0]
    gain38 = max(r.measured for r in r38) / dry38.measured - 1
    inside = [r for r in rows if r.cst is not None and r.measured is not None
              and windows[r.k_e].low <= r.c_e <= windows[r.k_e].high]
    L += ["",
          "* (i) An optimal damping for each stiffness: the model has one, a stable window "
          "bounded on both sides at every k_e, and a best damping at "
          f"{rpm(SPEED_KII)} rpm ({', '.join(f'{opt[k][0]:.3g}' for k in KS)} N s/m) that "
          + ("grows" if all(opt[a][0] < opt[b][0] for a, b in zip(KS[:-1], KS[1:], strict=True))
             else "does not grow monotonically")
          + " with k_e (Table 3's best oil: 22 cSt at 0.14 N/um, 32 cSt at 0.38 N/um; "
          "section 3.1: an optimum per stiffness). But its window is wide "
          "and holds oils that whirled in the test ("
          + "; ".join(r.label for r in inside) + ").",
          f"* (ii) Support stiffness below the film stiffness: stabkit's k_ii at "
          f"{rpm(SPEED_KII)} rpm is {kii150 / 1e6:.4f} N/um (paper 0.17 N/um, "
          f"{pct(kii150, PAPER_KII)} %). The measurements follow the rule: at 0.38 N/um "
          f"(K_e = {0.38e6 / kii150:.2f}) oil raised the threshold by at most "
          f"{100 * gain38:.0f} %. The model follows it only in part: the stiffer the "
          "support, the more damping it needs for stability to 600 000 rpm ("
          + ", ".join(f"{windows[k].low:.3g}" for k in KS)
          + " N s/m for the three k_e), but the damper would still be effective at "
          "0.38 N/um; the film stiffens with speed (k_ii = "
          f"{kii600 / 1e6:.3f} N/um at 600 000 rpm, K_e = {0.38e6 / kii600:.2f}).", ""]

    # ---------------------------------------------------------------- sensitivities
    L += ["### Sensitivity of the prediction", "",
          "Onset [rpm] (\"–\": stable to 600 000 rpm) with one assumption changed at a time. "
          "The first three change an input within its uncertainty; the last three add "
          "effects the prediction leaves out (pi film: half the damping; added mass "
          "pi rho R L^3/(12 c) of `SqueezeFilmDamper.added_mass` on the bush, a crude stand-in "
          "for the squeeze film's inertia; a dynamic stiffness twice the static one).", "",
          "| k_e [N/um] | oil | measured [rpm] | prediction [rpm] | "
          + " | ".join(v[0] for v in variants) + " |", "|" + "---|" * (4 + len(variants))]
    for r in rows:
        L.append(f"| {r.k_e / 1e6:g} | {oil_label(r.cst)} | "
                 f"{'–' if r.measured is None else rpm(r.measured)} | {_onset(r.prediction)} | "
                 + " | ".join(_onset(th) for th in sens[id(r)]) + " |")
    summary = []
    for j, (_, name, _, _) in enumerate(variants):
        ch = [abs(sens[id(r)][j].speed / r.prediction.speed - 1) for r in rows
              if not r.prediction.stable_range and not sens[id(r)][j].stable_range]
        flips = [r.label for r in rows
                 if r.prediction.stable_range != sens[id(r)][j].stable_range]
        summary.append(f"{name}, at most {100 * max(ch, default=0):.1f} %"
                       + (f" (and stable/unstable changes for {'; '.join(flips)})" if flips else ""))
    added = []
    for j, (_, name, _, within) in enumerate(variants):
        if within:
            continue
        still = [r for r in stab if sens[id(r)][j].stable_range]
        added.append(f"with {name}, {len(stab) - len(still)} of them whirl"
                     + (" (" + "; ".join(f"{r.label}: {_onset(sens[id(r)][j])} rpm against "
                                         f"{rpm(r.measured)} measured" for r in stab
                                         if not sens[id(r)][j].stable_range) + ")"
                        if len(still) < len(stab) else ""))
    L += ["", "Largest change of the onset: " + "; ".join(summary) + ".", "",
          "The input uncertainties (first three columns) are small against the gap. Of the "
          f"{len(stab)} rows that whirled in the test but not in the model, "
          + "; ".join(added) + ": no single added effect explains all of them.", ""]

    # conical mode
    L += ["**Conical mode (assumption: bearing positions).** The paper gives the rotor "
          "(d = 6 mm, 30 mm long, 6.67 g) but not where along it the bearings sit. Rigid "
          "rotor on two identical films and supports (`stabkit.rigid_modes.RigidRotorSystem`, film "
          "and rational model per speed from `SpeedDependentSystem.film`, gyroscopic "
          "coupling with I_p = "
          f"{rotor0.polar_inertia * 1e9:.2f} g mm^2), bearing centres at +-a (assumed): the "
          "conical mode has the equivalent mass I_d/(2 a^2) per bearing against m/2 = "
          f"{MASS_PER_BEARING * 1e3:.4g} g for the cylindrical one, so it is the heavier for "
          f"a < {a_star * 1e3:.2f} mm. Onset [rpm] and the mode that goes unstable:", "",
          "| k_e [N/um] | oil | measured [rpm] | one mass per bearing [rpm] | "
          + " | ".join(f"a = {a * 1e3:g} mm (conical mass "
                       f"{conical[(a, id(rows[0]))][2] * 1e3:.2f} g)" for a in SPANS) + " |",
          "|" + "---|" * (4 + len(SPANS))]
    same, kinds = 0.0, {a: set() for a in SPANS}
    for r in rows:
        cells = []
        for a in SPANS:
            th, m, _ = conical[(a, id(r))]
            if th.stable_range:
                cells.append("–")
                continue
            kinds[a].add(m.kind)
            cells.append(f"{rpm(th.speed / RPM)} ({m.kind}, "
                         f"{m.mode.damped_freq / (2 * np.pi):.0f} Hz)")
            if m.kind == "cylindrical" and not r.prediction.stable_range:
                same = max(same, abs(th.speed / r.prediction.speed - 1))
        L.append(f"| {r.k_e / 1e6:g} | {oil_label(r.cst)} | "
                 f"{'–' if r.measured is None else rpm(r.measured)} | {_onset(r.prediction)} | "
                 + " | ".join(cells) + " |")
    con = [(conical[(a, id(r))][0].speed / r.prediction.speed - 1) for a in SPANS
           for r in rows if not r.prediction.stable_range
           and not conical[(a, id(r))][0].stable_range
           and conical[(a, id(r))][1].kind == "conical"]
    flips = [(a, r.label) for a in SPANS for r in rows
             if r.prediction.stable_range != conical[(a, id(r))][0].stable_range]
    L += ["", "Where the cylindrical mode goes unstable first, the two-bearing model gives the "
          f"one-mass-per-bearing onset to {same:.1e} (relative; an independent path through "
          "`stabkit.rotor`). "
          + (f"Where the conical mode goes first, the onset is "
             f"{_span([-100 * x for x in con], '{:.0f}')} % lower, which widens the gap of the "
             "rows that whirled in both; " if con else "")
          + ("no row changes between stable and unstable, so the conical mode does not close "
             "the gap of the oil rows." if not flips else
             "rows that change between stable and unstable: "
             + ", ".join(f"{lab} at a = {a * 1e3:g} mm" for a, lab in flips) + "."), ""]

    # section 4.4
    L += ["**Section 4.4 runs** (k_e ~ 0.04 N/um, no whirl observed up to the top speed; "
          "same model, search up to that speed):", "",
          "| oil | c_e [N s/m] | top speed without whirl [rpm] | model onset [rpm] |",
          "|---|---|---|---|"]
    for name, c, top, th in runs:
        L.append(f"| {name} | {c:.3g} | {rpm(top)} | "
                 f"{'– (stable: agrees)' if th.stable_range else rpm(th.speed / RPM)} |")
    L += ["", "![Onset against support damping](figures/table3_onset.png)", "",
          "Figure: sign of the model's growth rate on a 40 x 28 grid of (c_e, speed) for each "
          "k_e; the black line is its zero contour (the onset). Markers: Table 3 at the "
          "damper's c_e.", ""]
    total = time.perf_counter() - t_all
    L += [f"_Table 3 section: {total:.0f} s, {sp.cache.solves} gas films solved ("
          + ", ".join(f"{k} {v:.0f} s" for k, v in clock.items()) + ")._", ""]
    print(f"  table3: total {total:.1f} s", flush=True)
    return L
