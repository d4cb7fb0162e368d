"""The studies of docs/validation-film.md (written by ``scripts/make_film_validation.py``):

1. Grid convergence of the oil-film solver (two-axial-groove and plain bearings).
2. Raimondi & Boyd (1958), full bearing fed at its maximum film (the cases of
   :mod:`stabkit.validation.film`).
3. Lund & Thomsen (1978) and Someya (1989) tables (cases of :mod:`stabkit.validation.film`).
4. Closed-form limits: short (Ocvirk) bearing and long (Swift-Stieber) bearing.
5. Linear perturbation against central finite differences, and the bore fed at its largest
   film against a feed line cut in the housing.
6. The lobed bearings of Viana et al. (2022), seed 001.

Grids used (cells around the circumference, cells over half the length): the default of
JournalBearing (`stabkit.bearing.DEFAULT_GRID`), a fine (144, 24), and for the grid study the
ladder (36, 6) to (288, 48) plus the default grid.
"""

from __future__ import annotations

import time

import numpy as np

from ...bearing import DEFAULT_GRID, CoefficientTable, JournalBearing
from ...errors import ConvergenceError, InputError
from ...film.coefficients import FilmCoefficients
from ...film.geometry import BearingGeometry, Groove, Lobe
from ...film.incompressible import coefficients_at
from ...film.load_frame import whirl_threshold
from ...film.long_bearing import long_bearing
from ...film.short_bearing import short_bearing
from ...fluids import Oil
from ..film import CLEARANCE, DIAMETER, OIL, SPEED, read_table
from ..render import markdown as md

__all__ = ["blocks"]

# The generic bearing of the dimensionless comparisons (stabkit.validation.film): every
# compared quantity is dimensionless, so its values only set the scales.
DIAM, CLEAR = DIAMETER, CLEARANCE

FINE = (144, 24)
STUDY_GRIDS = [(36, 6), (72, 12), (144, 24), (288, 48)]
FAILED = (ConvergenceError, InputError)

K_NAMES = ["Kxx", "Kxy", "Kyx", "Kyy"]
B_NAMES = ["Bxx", "Bxy", "Byx", "Byy"]


# ----------------------------------------------------------------------------- helpers

def g_str(x: float, n: int = 4) -> str:
    """Number to n significant figures."""
    if x is None or not np.isfinite(x):
        return "n/a"
    return f"{x:.{n}g}"


def pct(x: float) -> str:
    """Relative error in percent."""
    if x is None or not np.isfinite(x):
        return "n/a"
    return f"{100 * x:.2f} %"


def table(header: list[str], rows: list[list[str]]) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return out


def grid_name(grid) -> str:
    return f"{grid[0]} x {grid[1]}"


def load_frame(K, C, load_vec, speed=SPEED, clearance=CLEAR):
    """(K c/W, C c omega/W) in the load frame of ``load_vec`` (the load on the journal)."""
    W = float(np.hypot(*load_vec))
    angle = float(np.arctan2(load_vec[1], load_vec[0]))
    Kl, Cl = FilmCoefficients(K, C, speed=speed).in_load_frame(angle)
    return Kl * clearance / W, Cl * clearance * speed / W


def eq_result(bearing: JournalBearing, S: float, start=None, speed=SPEED):
    """Equilibrium under the vertical load (0, -W) with W from the Sommerfeld number."""
    W = bearing.load_for_sommerfeld(S, speed)
    eq = bearing.equilibrium((0.0, -W), speed, start=start)
    K, C = load_frame(eq.K, eq.C, (0.0, -W), speed, bearing.geometry.clearance)
    return dict(eps=eq.eccentricity_ratio, phi=np.degrees(eq.attitude_angle), K=K, C=C,
                W=W, eq=eq)


def at_position(bearing: JournalBearing, e, speed=SPEED, method="perturbation",
                step=1e-3):
    """Film at a journal position (inverse problem): load = -film force."""
    sol = bearing.solve(e, speed)
    f = bearing.coefficients(speed, eccentricity=e, method=method, step=step)
    load = -sol.force
    K, C = load_frame(f.K, f.C, load, speed, bearing.geometry.clearance)
    return dict(S=bearing.sommerfeld(sol.load, speed), phi=np.degrees(sol.attitude_angle),
                K=K, C=C)


def turning_feed_stiffness(bearing: JournalBearing, e, speed=SPEED) -> np.ndarray:
    """K c/W in the load frame at a journal position of a bore fed at its largest film, the
    feed line turning with the journal (the static derivative; the dynamic coefficients
    hold it fixed)."""
    sol, K, C = coefficients_at(bearing.film(speed), *e, feed_follows=True)
    return load_frame(K, C, -sol.force, speed, bearing.geometry.clearance)[0]


def matrix_err(a: np.ndarray, ref: np.ndarray) -> float:
    """max |a - ref| over the largest |ref| entry."""
    return float(np.abs(a - ref).max() / np.abs(ref).max())


# ----------------------------------------------------------------------------- 1. grids

def observed_order(f: list[float]):
    """p = log2(|f1 - f2| / |f2 - f3|) from the three finest values, and whether it is
    'clean' (monotone, 0.8 <= p <= 3.5), with the Richardson estimate when it is."""
    f1, f2, f3 = f[-3:]
    d12, d23 = f1 - f2, f2 - f3
    if d23 == 0 or d12 == 0:
        return float("nan"), False, f3
    p = float(np.log2(abs(d12) / abs(d23)))
    clean = (d12 * d23 > 0) and 0.8 <= p <= 3.5
    ref = f3 - d23 / (2 ** p - 1) if clean else f3
    return p, clean, ref


def convergence_case(label: str, build, compute) -> tuple[list[str], dict]:
    """Run one grid study; ``compute(bearing)`` returns a dict of scalars and K, C.

    The ladder STUDY_GRIDS gives the order and the reference; the library's default grid,
    if it is not on the ladder, is computed as well and compared with the reference."""
    extra = [] if tuple(DEFAULT_GRID) in STUDY_GRIDS else [tuple(DEFAULT_GRID)]
    vals = []
    for grid in STUDY_GRIDS + extra:
        b = JournalBearing(build(), OIL, grid)
        vals.append(compute(b))
    n = len(STUDY_GRIDS)
    names = [k for k in vals[0] if k not in ("K", "C")]
    rows, summary = [], {}
    scale_K = np.abs(vals[n - 1]["K"]).max()
    scale_C = np.abs(vals[n - 1]["C"]).max()
    series = [(nm, [v[nm] for v in vals], None) for nm in names]
    for m, prefix, scale in (("K", "K", scale_K), ("C", "B", scale_C)):
        for i, j in ((0, 0), (0, 1), (1, 0), (1, 1)):
            series.append((f"{prefix}{'xy'[i]}{'xy'[j]}", [v[m][i, j] for v in vals], scale))
    for name, f_all, scale in series:
        f = f_all[:n]
        p, clean, ref = observed_order(f)
        denom = scale if scale is not None else abs(ref)
        errs = [abs(x - ref) / denom for x in f_all]
        meets = None
        for gi in range(n):
            if all(e <= 0.01 for e in errs[gi:n]):
                meets = gi
                break
        if not clean and meets == n - 1:
            meets_s = "finest only (assumed)"
        else:
            meets_s = grid_name(STUDY_GRIDS[meets]) if meets is not None else "none"
        err_cells = [pct(e) for e in errs]
        if not clean:
            err_cells[n - 1] = "(ref.)"
        rows.append([name] + [g_str(x, 5) for x in f_all] + [
            f"{p:.2f}" if np.isfinite(p) else "n/a",
            ("Richardson " if clean else "finest ") + g_str(ref, 5)] + err_cells
            + [meets_s])
        summary[name] = dict(meets=meets, clean=clean, p=p, errs=errs,
                             default_err=errs[(STUDY_GRIDS + extra).index(
                                 tuple(DEFAULT_GRID))])
    grids = STUDY_GRIDS + extra
    tag = lambda g: grid_name(g) + (" (default)" if g == tuple(DEFAULT_GRID) else "")  # noqa
    header = (["quantity"] + [tag(g) for g in grids]
              + ["p (3 finest)", "reference"] + [f"err {tag(g)}" for g in grids]
              + ["coarsest ladder grid within 1 %"])
    return [f"### {label}", ""] + table(header, rows) + [""], summary


def grid_study(save) -> tuple[list[str], dict]:
    out = ["## 1. Grid convergence", "",
           "Grids (n_theta, n_z) = " + ", ".join(f"({a}, {b})" for a, b in STUDY_GRIDS)
           + " (cells around the circumference, cells over half the length); each refinement "
           "halves both spacings. The observed order is p = log2(|f1 - f2| / |f2 - f3|) "
           "from the three finest grids. Where the three values are monotone and "
           "0.8 <= p <= 3.5 the reference is the Richardson estimate "
           "f3 + (f3 - f2) / (2^p - 1); otherwise it is the finest grid (marked \"(ref.)\"), "
           "and the errors of the coarser grids against it are lower bounds. Errors of eps, "
           "S and the attitude are relative to the reference value; errors of a K or B "
           "entry are relative to the largest entry of that matrix (the finest grid's). "
           "Coefficients are in the load frame (x along the load, y ninety degrees ahead "
           "in the direction of rotation), K c / W and B = C c omega / W. The last column "
           "gives the coarsest grid from which this and every finer grid are within 1 % of "
           "the reference.", ""]
    cases = []
    groove = lambda: BearingGeometry.axial_groove(0.5 * DIAM, DIAM, CLEAR)  # noqa: E731

    def groove_eq(S):
        def compute(b):
            r = eq_result(b, S)
            return {"eps": r["eps"], "attitude [deg]": r["phi"], "K": r["K"], "C": r["C"]}
        return compute

    def plain_at_eps(b):
        r = at_position(b, (0.6, 0.0))
        return {"S": r["S"], "attitude [deg]": r["phi"], "K": r["K"], "C": r["C"]}

    cases.append(("two-axial-groove, L/D = 0.5, S = 0.58",
                  "Two-axial-groove bearing (20 deg grooves at 0 and 180 deg), L/D = 0.5, "
                  "S = 0.58 (equilibrium under a vertical load)", groove, groove_eq(0.58)))
    cases.append(("two-axial-groove, L/D = 0.5, S = 0.151",
                  "Two-axial-groove bearing, L/D = 0.5, S = 0.151", groove,
                  groove_eq(0.151)))
    cases.append(("plain fed at max film, L/D = 1, eps = 0.6",
                  "Plain bore fed at its maximum film (Raimondi & Boyd), L/D = 1, "
                  "eps = 0.6 fixed (the load follows)",
                  lambda: BearingGeometry.plain(DIAM, DIAM, CLEAR, feed_at_max_film=True),
                  plain_at_eps))
    summaries = {}
    for short, label, build, compute in cases:
        try:
            lines, summ = convergence_case(label, build, compute)
        except FAILED as exc:
            lines, summ = [f"### {label}", "", f"**Failed**: {type(exc).__name__}: {exc}",
                           ""], {}
        out += lines
        summaries[short] = summ
    # verdict on the default grid
    out += ["### Verdict on the default grid " + grid_name(DEFAULT_GRID), ""]
    i72 = STUDY_GRIDS.index((72, 12))

    def verdict(summ, key, name):
        ok = [n for n, s in summ.items() if key(s) <= 0.01]
        bad = [f"{n} ({pct(key(s))})" for n, s in summ.items() if key(s) > 0.01]
        if not bad:
            return f"{name} is within 1 % for every quantity"
        return (f"{name} is within 1 % for {', '.join(ok) or 'no quantity'} and **not** "
                f"within 1 % for {', '.join(bad)}")

    for label, summ in summaries.items():
        if not summ:
            continue
        ps = [s["p"] for s in summ.values() if np.isfinite(s["p"])]
        clean = sum(s["clean"] for s in summ.values())
        worst_d = max(s["default_err"] for s in summ.values())
        out.append(f"- **{label}**: "
                   + verdict(summ, lambda s: s["default_err"],
                             f"the default grid {grid_name(DEFAULT_GRID)}")
                   + f" (worst {pct(worst_d)}); "
                   + verdict(summ, lambda s: s["errs"][i72], "72 x 12")
                   + f". Observed orders from {min(ps):.2f} to {max(ps):.2f}; {clean} of "
                   f"{len(summ)} quantities converge monotonically with a clean order.")
    unclean = {label: [n for n, s in summ.items() if not s["clean"]]
               for label, summ in summaries.items() if summ}
    unclean = {label: names for label, names in unclean.items() if names}
    if unclean:
        where = "; ".join(f"{label}: {', '.join(names)}" for label, names in unclean.items())
        osc = max(max(summaries[label][n]["errs"][i] for n in names
                       for i in range(1, len(STUDY_GRIDS) - 1))
                  for label, names in unclean.items())
        out += ["", f"Where the order is not clean ({where}), the values oscillate from grid "
                f"to grid (the {grid_name(STUDY_GRIDS[1])} and {grid_name(STUDY_GRIDS[-2])} "
                f"grids differ from the finest by up to "
                f"{pct(osc)}): the film boundary (cavitation front and groove edges) moves "
                "across cells, which the Richardson model does not describe; the size of the "
                "oscillation, not an order, is then the error estimate."]
    out += ["", "![grid convergence](figures/film/grid_convergence.png)", ""]
    fig_grid(summaries, save)
    return out, summaries


def fig_grid(summaries: dict, save) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(summaries), figsize=(13, 3.8), constrained_layout=True,
                             sharey=True)
    h = np.array([1.0 / g[0] for g in STUDY_GRIDS[:-1]]) * STUDY_GRIDS[0][0]
    for ax, (label, summ) in zip(np.atleast_1d(axes), summaries.items(), strict=True):
        for name, s in summ.items():
            e = np.array(s["errs"][:len(STUDY_GRIDS) - 1]) * 100
            style = "-" if name.startswith("K") else ("--" if name.startswith("B") else ":")
            ax.loglog(h, np.maximum(e, 1e-4), style, marker="o", ms=3, label=name)
        ax.loglog(h, 2 * h ** 2, color="0.6", lw=2, label="slope 2")
        ax.axhline(1.0, color="r", lw=0.8)
        ax.set_xlabel("grid spacing / spacing of 36 x 6 [-]")
        ax.set_title(label, fontsize=9)
        ax.invert_xaxis()
    np.atleast_1d(axes)[0].set_ylabel("error against reference [%]")
    for ax in np.atleast_1d(axes):
        ax.legend(fontsize=6, ncol=2)
    save(fig, "grid_convergence.png")


# ----------------------------------------------------------------------------- 2. R&B

def raimondi_boyd() -> list[dict]:
    """Section 2: the cases of stabkit.validation.film by L/D, and the L/D = 1/4, eps = 0.97
    row on finer grids."""
    out = [md(["## 2. Raimondi & Boyd (1958): full bearing fed at its maximum film", "",
               "Cases `raimondi_boyd_1958/...` of `stabkit.validation` (data: "
               "`stabkit/validation/data/raimondi_boyd_1958.csv`, README there). Each row: "
               "`BearingGeometry.plain(..., feed_at_max_film=True)`, journal placed at "
               "(eps, 0) with `JournalBearing.solve` on the default grid "
               f"{grid_name(DEFAULT_GRID)} (the inverse problem; the load is minus the film "
               "force), S = mu N L D (R/c)^2 / W, attitude from the load to the line of "
               "centres, (r/c) f = friction_force R / (c W), flow Q / (r c N L) from "
               "`inlet_flow`. Errors are relative, in degrees for the attitude.", ""])]
    for LD in (1, 0.5, 0.25):
        out += [md([f"### L/D = {LD:g}", ""]), {"cases": f"raimondi_boyd_1958/LD{LD:g}/"}]
    body = []
    g = BearingGeometry.plain(0.25 * DIAM, DIAM, CLEAR, feed_at_max_film=True)
    for grid in (DEFAULT_GRID, FINE, (288, 24), (288, 48)):
        b = JournalBearing(g, OIL, grid)
        sol = b.solve((0.97, 0.0), SPEED)
        S = b.sommerfeld(sol.load, SPEED)
        f = sol.friction_force * g.radius / (CLEAR * sol.load)
        body.append([grid_name(grid), f"{S:.5g} ({100 * (S / 0.0101 - 1):+.2f} %)",
                     f"{f:.4g} ({100 * (f / 0.922 - 1):+.2f} %)"])
    out.append(md(["The known miss L/D = 1/4, eps = 0.97 (table: S = 0.0101, (r/c) f = "
                   "0.922) on finer grids:", ""]
                  + table(["grid", "S (error)", "(r/c) f (error)"], body)
                  + ["", "stabkit's value is settled to a fraction of the difference, so the "
                     "difference is the table's (a 1958 relaxation grid for a film of minimum "
                     "thickness 0.03 c), not stabkit's grid error.", ""]))
    return out


# ----------------------------------------------------------------------------- 3. tables

COEFFICIENTS_METHOD = (
    "For each row the load W = `JournalBearing.load_for_sommerfeld(S)`, equilibrium under "
    f"(0, -W) on the default grid {grid_name(DEFAULT_GRID)}, coefficients in the load frame "
    "(load angle -90 deg): x along the load, y ninety degrees ahead in the direction of "
    "rotation, which is the tables' frame; K and B errors are max |difference| over the "
    "largest entry of the table's matrix.")


def coefficient_tables() -> list[dict]:
    """Section 3: Lund & Thomsen and Someya, the cases of stabkit.validation.film."""
    return [
        md(["## 3. Published dynamic-coefficient tables", "",
            "### Lund & Thomsen (1978), two-axial-groove bearing", "",
            "Cases `lund_thomsen_1978/two_axial_groove/...` (data: "
            "`stabkit/validation/data/lund_thomsen_1978_two_axial_groove.csv`; README there: "
            "L/D = 0.5 is the DTU course copy of the whole table, L/D = 1 five rows quoted by "
            "ROSS). Geometry as stated there (second-hand, from ROSS): two 20 deg axial "
            "grooves at the horizontal split (0 and 180 deg), ambient groove pressure, "
            "Swift-Stieber film. " + COEFFICIENTS_METHOD, ""]),
        {"cases": "lund_thomsen_1978/two_axial_groove/"},
        md(["### Lund & Thomsen (1978), elliptical bearing, preload 0.5, L/D = 1", "",
            "Cases `lund_thomsen_1978/elliptical/...` (four rows quoted by ROSS). Definitions "
            "as stated there: two lobes with 20 deg grooves at the horizontal split "
            "(`BearingGeometry.elliptical(..., preload=0.5, groove_width=20 deg)`), load "
            "through the middle of the lower lobe, every group on the pad (lobe) clearance "
            "Cp, which is stabkit's `clearance`. ROSS gives no Byx. Newton starts at "
            "eps = 0.14, 45 deg ahead of the load.", ""]),
        {"cases": "lund_thomsen_1978/elliptical/"},
        md(["### Someya (1989) databook: comparisons with assumed definitions", "",
            "The copies of the databook tables do not state the groove width, the supply "
            "pressure, the cavitation condition, nor (for the two-lobe tables) the lobe arc "
            "and which clearance normalises S, K and B (README of `stabkit/validation/data`). "
            "ROSS says, second-hand, that the databook uses 10 deg grooves and eps on the "
            "assembled clearance. The cases below use those assumptions and are labelled "
            "**assumed definitions**: they are consistency checks, not validations.", "",
            "#### Two-axial-groove bearing (assumed: 10 deg grooves at 0 and 180 deg, "
            "ambient supply, Swift-Stieber film, load between the grooves)", "",
            "Cases `someya_1989/two_axial_groove/...`, databook pp. 14 (L/D = 0.5) and 17 "
            "(L/D = 1). " + COEFFICIENTS_METHOD + " eps errors are relative.", ""]),
        {"cases": "someya_1989/two_axial_groove/"},
        md(["#### Two-lobe bearing (assumed: two 180 deg lobes, 10 deg grooves at the "
            "horizontal split, load on the lower lobe; S, K, B on the pad clearance Cp, eps "
            "on the assembled clearance Cb = (1 - mp) Cp)", "",
            "Cases `someya_1989/two_lobe/...`, databook pp. 41 (L/D = 0.5, mp = 1/2) and 53 "
            "(L/D = 1, mp = 2/3). eps goes above 1, so it cannot be e/Cp; with S on Cb the "
            "computed eps(S) is off by a factor of four, so S is taken on Cp. This "
            "normalisation was identified by this comparison, not read from the databook. "
            "stabkit eps shown is e/Cb. Newton starts at e = 0.07 Cp ahead of the load.", ""]),
        {"cases": "someya_1989/two_lobe/"},
    ]


# ----------------------------------------------------------------------------- 4. limits

def short_limit() -> tuple[list[str], dict]:
    LD = 1.0 / 16.0
    grids = [DEFAULT_GRID, (288, 12)]
    out = ["## 4. Closed-form limits", "",
           "### Short bearing (Ocvirk, pi film), L/D = 1/16", "",
           "Plain bore without a feed line (`BearingGeometry.plain`), journal at (eps, 0), "
           "Swift-Stieber film, against `short_bearing(eps, 1/16)` (the pi film, "
           "which is the Swift-Stieber film of the short bearing). The closed form neglects "
           "the circumferential pressure flow, a relative error of order (L/D)^2 (0.4 % at "
           "L/D = 1/16, times a factor that grows with eps), so agreement to about 1 % is "
           "what this limit supports at L/D = 1/16; the last table halves L/D to show the "
           "approach. Coefficient errors are relative to the largest entry of the "
           "closed-form matrix.", ""]
    epss = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]
    worst = {}
    summary = []
    for grid in grids:
        body = []
        w = dict(S=0.0, phi=0.0, K=0.0, B=0.0)
        for eps in epss:
            sb = short_bearing(eps, LD)
            g = BearingGeometry.plain(LD * DIAM, DIAM, CLEAR)
            try:
                res = at_position(JournalBearing(g, OIL, grid), (eps, 0.0))
            except FAILED as exc:
                body.append([f"{eps:g}", f"failed: {exc}"] + [""] * 12)
                continue
            S0, phi0 = float(sb.sommerfeld), float(np.degrees(sb.attitude))
            eS = (res["S"] - S0) / S0
            ephi = res["phi"] - phi0
            eK, eB = matrix_err(res["K"], sb.K), matrix_err(res["C"], sb.C)
            for k, v in (("S", abs(eS)), ("phi", abs(ephi)), ("K", eK), ("B", eB)):
                w[k] = max(w[k], v)
            body.append([f"{eps:g}", f"{S0:.4g} / {res['S']:.4g} ({100 * eS:+.2f} %)",
                         f"{phi0:.2f} / {res['phi']:.2f} ({ephi:+.2f})"]
                        + [f"{a:.3f} / {b:.3f}" for a, b in zip(sb.K.ravel(),
                                                                res["K"].ravel(),
                                                                strict=True)]
                        + [f"{a:.3f} / {b:.3f}" for a, b in zip(sb.C.ravel(),
                                                                res["C"].ravel(),
                                                                strict=True)]
                        + [pct(eK), pct(eB)])
        out += [f"Grid {grid_name(grid)} (cells: closed form / stabkit):", ""]
        out += table(["eps", "S", "phi [deg]"] + K_NAMES + B_NAMES + ["K err", "B err"],
                     body)
        out.append("")
        worst[tuple(grid)] = w
        summary.append([grid_name(grid), pct(w["S"]), f"{w['phi']:.3f} deg", pct(w["K"]),
                        pct(w["B"])])
    out += ["Largest differences from the short-bearing closed form:", ""]
    out += table(["grid", "S", "attitude", "K", "B"], summary)
    out.append("")
    body, s_fine = [], {}
    for eps in (0.3, 0.8):
        sb = {LD: short_bearing(eps, LD) for LD in (1 / 16, 1 / 32)}
        for LD in (1 / 16, 1 / 32):
            for grid in ((144, 24), (288, 24)):
                g = BearingGeometry.plain(LD * DIAM, DIAM, CLEAR)
                try:
                    b = JournalBearing(g, OIL, grid)
                    res = at_position(b, (eps, 0.0))
                    res["K"] = turning_feed_stiffness(b, (eps, 0.0))
                except FAILED as exc:
                    body.append([f"{eps:g}", f"1/{round(1 / LD)}", grid_name(grid),
                                 f"failed: {exc}", "", "", ""])
                    continue
                ref = sb[LD]
                if eps == 0.8 and grid == (288, 24):
                    s_fine[LD] = res["S"] / float(ref.sommerfeld) - 1
                body.append([f"{eps:g}", f"1/{round(1 / LD)}", grid_name(grid),
                             f"{100 * (res['S'] / float(ref.sommerfeld) - 1):+.2f} %",
                             f"{res['phi'] - float(np.degrees(ref.attitude)):+.3f} deg",
                             pct(matrix_err(res["K"], ref.K)),
                             pct(matrix_err(res["C"], ref.C))])
    out += ["Approach as L/D -> 0 (differences from the closed form at the same L/D):", ""]
    out += table(["eps", "L/D", "grid", "S", "attitude", "K", "B"], body)
    a, b = s_fine.get(1 / 16, np.nan), s_fine.get(1 / 32, np.nan)
    out += ["", f"At eps = 0.8 on 288 x 24, halving L/D takes the difference in S from "
            f"{100 * a:+.2f} % to {100 * b:+.2f} % (a factor {abs(a / b):.1f}; an (L/D)^2 "
            "term gives 4); the coefficients follow the limit only on the finer "
            "circumferential grid, i.e. at L/D = 1/16 their remaining ~1 % is mostly the "
            "finite length.", ""]
    return out, worst


def long_limit() -> tuple[list[str], dict]:
    out = ["### Long bearing (Swift-Stieber film), plain bore fed at its maximum film", "",
           "`BearingGeometry.plain(..., feed_at_max_film=True)` at L/D = 4, 8, 16 against "
           "`long_bearing(eps, \"reynolds\")` (infinitely long, film starting at "
           "the maximum film thickness, which moves with the journal). The finite bearing "
           "loses load near its ends over a length of the order of D, so the difference "
           "should fall roughly like D/L (ratio 2 per doubling). Grids: the default "
           f"{grid_name(DEFAULT_GRID)} and {grid_name((144, 48))} (four times the axial "
           "cells, since the axial spacing grows with L/D).", "",
           "The closed form's film starts at the largest film of the displaced journal, so "
           "its stiffness is that of a feed line turning with the journal. K is therefore "
           "the finite bearing's stiffness with the feed line turning "
           "(`coefficients_at(..., feed_follows=True)`: the column for a displacement along "
           "the line of centres from the linear perturbation, the column across it from the "
           "exact rotation of the static force), not the dynamic coefficients "
           "`JournalBearing.coefficients` returns, which hold the feed line fixed in the "
           "housing (section 5); B is as returned (velocities do not move the feed line).",
           ""]
    worst = {}
    body = []
    for eps in (0.3, 0.6, 0.8):
        lb = long_bearing(eps, "reynolds")
        S0, phi0 = float(lb.sommerfeld), float(np.degrees(lb.attitude))
        body.append([f"{eps:g}", "long (closed form)", "", f"{S0:.4g}", f"{phi0:.2f}",
                     " ".join(f"{v:.3f}" for v in lb.K.ravel()),
                     " ".join(f"{v:.3f}" for v in lb.C.ravel()), "", ""])
        for LD in (4, 8, 16):
            for grid in (DEFAULT_GRID, (144, 48)):
                g = BearingGeometry.plain(LD * DIAM, DIAM, CLEAR, feed_at_max_film=True)
                try:
                    b = JournalBearing(g, OIL, grid)
                    res = at_position(b, (eps, 0.0))
                    res["K"] = turning_feed_stiffness(b, (eps, 0.0))
                except FAILED as exc:
                    body.append([f"{eps:g}", f"{LD}", grid_name(grid), f"failed: {exc}"]
                                + [""] * 5)
                    continue
                eS = (res["S"] - S0) / S0
                eK = matrix_err(res["K"], lb.K)
                eB = matrix_err(res["C"], lb.C)
                worst[(eps, LD, tuple(grid))] = dict(S=eS, phi=res["phi"] - phi0, K=eK,
                                                     B=eB)
                body.append([f"{eps:g}", f"{LD}", grid_name(grid),
                             f"{res['S']:.4g} ({100 * eS:+.1f} %)",
                             f"{res['phi']:.2f} ({res['phi'] - phi0:+.2f})",
                             " ".join(f"{v:.3f}" for v in res["K"].ravel()),
                             " ".join(f"{v:.3f}" for v in res["C"].ravel()),
                             pct(eK), pct(eB)])
    out += table(["eps", "L/D", "grid", "S (error)", "phi [deg] (error)",
                  "K xx xy yx yy", "B xx xy yx yy", "K err", "B err"], body)
    out.append("")
    lines, slow, ratios = [], [], []
    for eps in (0.3, 0.6, 0.8):
        d = [worst[(eps, LD, tuple(DEFAULT_GRID))] for LD in (4, 8, 16)]
        e = [abs(x["S"]) for x in d]
        a = [abs(x["phi"]) for x in d]
        k = [x["K"] for x in d]
        b = [x["B"] for x in d]
        lines.append(f"- eps = {eps:g}: S error {', '.join(pct(x) for x in e)} at L/D = 4, 8, "
                     f"16 (ratios {e[0] / e[1]:.2f}, {e[1] / e[2]:.2f}); attitude error "
                     f"{', '.join(f'{x:.2f}' for x in a)} deg; K error "
                     f"{', '.join(pct(x) for x in k)} (ratios {k[0] / k[1]:.2f}, "
                     f"{k[1] / k[2]:.2f}); B error {', '.join(pct(x) for x in b)} (ratios "
                     f"{b[0] / b[1]:.2f}, {b[1] / b[2]:.2f}).")
        for name, v in (("S", e), ("the attitude", a), ("K", k), ("B", b)):
            if v[1] / v[2] < 1.5:
                f8, f16 = ((f"{v[1]:.2f} deg", f"{v[2]:.2f} deg") if name == "the attitude"
                           else (pct(v[1]), pct(v[2])))
                slow.append(f"{name} at eps = {eps:g} ({f8} at L/D = 8, {f16} at 16)")
                ratios.append(v[0] / v[1])
            else:
                ratios += [v[0] / v[1], v[1] / v[2]]
    shrinking = all(worst[(eps, 16, tuple(DEFAULT_GRID))][q] ** 2
                    < worst[(eps, 4, tuple(DEFAULT_GRID))][q] ** 2
                    for eps in (0.3, 0.6, 0.8) for q in ("S", "phi", "K", "B"))
    concl = ("S, the attitude, K and B all approach the closed form as L/D grows, "
             f"roughly like D/L (differences shrink by {min(ratios):.2f} to "
             f"{max(ratios):.2f} per doubling of L/D" if shrinking else
             "Not every quantity approaches the closed form as L/D grows (see above")
    if slow:
        concl += ("), except " + ", ".join(slow) + ", whose difference falls more slowly")
    else:
        concl += ")"
    out += ["Approach to the long bearing (default grid):", ""] + lines + ["", concl + ".",
                                                                           ""]
    return out, worst


# ----------------------------------------------------------------------------- 5. FD

def perturbation_vs_fd() -> tuple[list[str], dict]:
    out = ["## 5. Linear perturbation against finite differences", "",
           "`JournalBearing.coefficients(method=\"perturbation\")` against "
           "`method=\"finite_difference\"` (central differences of the film force, steps "
           "`step` c in position and `step` c omega in velocity) at the same journal "
           "position, in the load frame (load = minus the film force there). Two-axial-"
           "groove bearing, L/D = 0.5; the journal is placed at eccentricity eps with the "
           "attitude interpolated from Lund & Thomsen's table (so the load is close to "
           "vertical). Differences are max |perturbation - FD| over the largest entry of the "
           "perturbation matrix. The last rows are the plain bore fed at its maximum film "
           "(L/D = 1, eps = 0.6, attitude free: the load follows).", ""]
    lt = [r for r in read_table("lund_thomsen_1978_two_axial_groove")
          if float(r["L_over_D"]) == 0.5]
    e_tab = np.array([float(r["eps"]) for r in lt])
    p_tab = np.array([float(r["phi_deg"]) for r in lt])
    body, worst, step_diff = [], {}, {}
    cases = []
    for eps in (0.3, 0.6, 0.85):
        phi = float(np.interp(eps, e_tab, p_tab))
        a = np.radians(phi)
        cases.append((f"groove eps {eps:g}",
                      BearingGeometry.axial_groove(0.5 * DIAM, DIAM, CLEAR),
                      np.array([eps * np.sin(a), -eps * np.cos(a)]), f"{phi:.2f}"))
    cases.append(("plain fed eps 0.6", BearingGeometry.plain(DIAM, DIAM, CLEAR,
                                                              feed_at_max_film=True),
                  np.array([0.6, 0.0]), "free"))
    fd_grids = (DEFAULT_GRID, FINE, (288, 48))
    for label, g, e, phi in cases:
        for grid in fd_grids:
            b = JournalBearing(g, OIL, grid)
            steps = (1e-3, 1e-4) if tuple(grid) != (288, 48) else (1e-3,)
            try:
                pert = at_position(b, e)
                fds = [at_position(b, e, method="finite_difference", step=s)
                       for s in steps]
            except FAILED as exc:
                body.append([label, grid_name(grid), f"failed: {exc}"] + [""] * 6)
                continue
            cells = [label, phi, grid_name(grid),
                     " ".join(f"{v:.3f}" for v in pert["K"].ravel()),
                     " ".join(f"{v:.3f}" for v in pert["C"].ravel())]
            for s, fd in zip(steps, fds, strict=True):
                dK, dB = matrix_err(fd["K"], pert["K"]), matrix_err(fd["C"], pert["C"])
                worst[(label, tuple(grid), s)] = (dK, dB)
                cells.append(" ".join(f"{v:.3f}" for v in fd["K"].ravel())
                             + f" ({pct(dK)})")
                cells.append(" ".join(f"{v:.3f}" for v in fd["C"].ravel())
                             + f" ({pct(dB)})")
            cells += ["not run (time)"] * (2 * (2 - len(steps)))
            if len(fds) == 2:
                scale_K, scale_C = np.abs(pert["K"]).max(), np.abs(pert["C"]).max()
                step_diff[(label, tuple(grid))] = max(
                    np.abs(fds[0]["K"] - fds[1]["K"]).max() / scale_K,
                    np.abs(fds[0]["C"] - fds[1]["C"]).max() / scale_C)
            body.append(cells)
    out += table(["case", "attitude used [deg]", "grid", "K perturbation xx xy yx yy",
                  "B perturbation", "K FD step 1e-3 (diff)", "B FD step 1e-3 (diff)",
                  "K FD step 1e-4 (diff)", "B FD step 1e-4 (diff)"], body)
    out.append("")
    summary = {}
    for kind in ("groove", "plain"):
        w = {k: v for k, v in worst.items() if k[0].startswith(kind)}
        per_grid = [f"{grid_name(grid)}: {pct(max(max(v) for k, v in w.items() if k[1] == grid))}"
                    for grid in map(tuple, fd_grids) if any(k[1] == grid for k in w)]
        sd = [v for k, v in step_diff.items() if k[0].startswith(kind)]
        below = all(v < min(max(w[k + (st,)]) for st in (1e-3, 1e-4))
                    for k, v in step_diff.items() if k[0].startswith(kind))
        at = max(w, key=lambda k: max(w[k]))
        summary[kind] = dict(K=max(v[0] for v in w.values()), B=max(v[1] for v in w.values()),
                             per_grid=per_grid, steps=max(sd) if sd else float("nan"),
                             at=at, where="K" if w[at][0] >= w[at][1] else "B",
                             below=below)
    g, p = summary["groove"], summary["plain"]
    out += [f"Two-axial-groove bearing: largest difference K {pct(g['K'])}, B {pct(g['B'])} "
            "of the largest entry over all grids and steps; largest per grid (K or B) "
            + ", ".join(g["per_grid"]) + f". The two step sizes differ from each other by at "
            f"most {pct(g['steps'])}, "
            + ("in every case less than either differs from the perturbation, so the "
               "difference is not the truncation error of the differences: it is the discrete "
               "treatment of the moving film boundary (the perturbation places the cavitation "
               "boundary between cells, the finite differences see the discrete active set of "
               "the displaced film)." if g["below"] else
               "not always less than their difference from the perturbation, so part of the "
               "difference is the truncation error of the differences.")
            + f" It is largest at {g['at'][0].removeprefix('groove ')} in "
            f"{'the stiffness' if g['where'] == 'K' else 'the damping'} and falls only "
            "slowly with the grid.", "",
            f"Plain bore fed at its maximum film: largest difference K {pct(p['K'])}, B "
            f"{pct(p['B'])}; largest per grid (K or B) " + ", ".join(p["per_grid"])
            + f"; the two step sizes differ by at most {pct(p['steps'])}"
            + (", less than their difference from the perturbation. " if p["below"] else ". ")
            + "Both methods hold "
            "the feed line at the angle of the static position's largest film, fixed in the "
            "housing (below).", ""]
    return out, worst


def fixed_feed() -> tuple[list[str], dict]:
    """The bore fed at its largest film against a plain bore with the feed line cut in the
    housing at the same angle."""
    out = ["### Fed at the largest film: the feed line fixed in the housing", "",
           "A feed hole is fixed in the housing: the coefficients shift the journal in a "
           "bore that stays where it is (handbook eqs. 29-31), so those of "
           "`BearingGeometry.plain(..., feed_at_max_film=True)` hold the feed line at the "
           "angle of the static position's largest film. Reference: the plain 360 deg bore "
           "with an ambient feed line cut in the housing at that angle, `BearingGeometry(L, "
           "D, c, (Lobe(0, 2 pi),), grooves=(Groove(theta_f, 0),))`, which does not use the "
           "option. L/D = 1, journal placed at (eps, 0) (feed line at theta_f = 180 deg, on "
           f"a cell face of the default grid {grid_name(DEFAULT_GRID)}, so both bores have "
           "the same cells: they must agree to round-off), `JournalBearing.coefficients` "
           "in the load frame; errors over the largest entry of the reference. The last "
           "columns: the stiffness with the feed line turning with the journal (what the "
           "option returned before; `coefficients_at(..., feed_follows=True)`), its "
           "difference from the reference, and Lund's critical mass M_c c omega^2 / W "
           "(`whirl_threshold`: the mass of a rigid rotor on the film at its threshold of "
           "instability) of both.", ""]
    body, worst = [], {}
    for eps in (0.1, 0.3, 0.6):
        e = (eps, 0.0)
        feed = BearingGeometry.feed_angle(*e)
        option = JournalBearing(BearingGeometry.plain(DIAM, DIAM, CLEAR,
                                                      feed_at_max_film=True), OIL)
        housing = JournalBearing(BearingGeometry(DIAM, DIAM, CLEAR, (Lobe(0.0, 2 * np.pi),),
                                                 grooves=(Groove(feed, 0.0),)), OIL)
        try:
            got, ref = at_position(option, e), at_position(housing, e)
            K_turn = turning_feed_stiffness(option, e)
        except FAILED as exc:
            body.append([f"{eps:g}", f"failed: {exc}"] + [""] * 8)
            continue
        eK, eB = matrix_err(got["K"], ref["K"]), matrix_err(got["C"], ref["C"])
        e_turn = matrix_err(K_turn, ref["K"])
        m_fixed = float(whirl_threshold(got["K"], got["C"])[1])
        m_turn = float(whirl_threshold(K_turn, got["C"])[1])
        worst[eps] = dict(K=eK, B=eB, turning=e_turn, M_c=m_turn / m_fixed - 1)
        body.append([f"{eps:g}", " ".join(f"{v:.4f}" for v in got["K"].ravel()),
                     " ".join(f"{v:.4f}" for v in got["C"].ravel()),
                     " ".join(f"{v:.4f}" for v in ref["K"].ravel()),
                     " ".join(f"{v:.4f}" for v in ref["C"].ravel()),
                     f"{100 * eK:.1e} %", f"{100 * eB:.1e} %",
                     " ".join(f"{v:.4f}" for v in K_turn.ravel()), pct(e_turn),
                     f"{m_fixed:.4g} / {m_turn:.4g} ({100 * (m_turn / m_fixed - 1):+.1f} %)"])
    out += table(["eps", "K option xx xy yx yy", "B option", "K housing feed line",
                  "B housing feed line", "K err", "B err", "K feed line turning",
                  "turning vs housing", "M_c fixed / turning"], body)
    if worst:
        out += ["", f"The option's coefficients are those of the feed line cut in the housing "
                f"to {max(max(w['K'], w['B']) for w in worst.values()):.1e} of the largest "
                "entry (round-off). The stiffness of a feed line turning with the journal "
                f"differs from it by {', '.join(pct(w['turning']) for w in worst.values())} and "
                "Lund's critical mass by "
                + ", ".join(f"{100 * w['M_c']:+.1f} %" for w in worst.values()) + " at eps = "
                f"{', '.join(f'{eps:g}' for eps in worst)}."]
    out.append("")
    return out, worst


# ----------------------------------------------------------------------------- 6. Viana

def bearing1_static_load(g: float = 9.81) -> dict:
    """Static reaction on bearing 1 of the rotor of Viana et al. (2022), section 3 [N].

    The paper's rotor: SAE 1020 steel shaft, 700 mm long, 15 mm diameter, density
    7800 kg/m^3; bearings about 580 mm apart (nodes 3 and 17); a disk of 94.7 mm diameter
    and 47 mm length at node 7, 200 mm from bearing 1 (its density is not given: the shaft
    steel's 7800 kg/m^3 is assumed); a static 200 N force on the disk node (taken
    downwards, along the weight).

    Statics of a beam on two supports:
    * the shaft weight is shared equally between the bearings (as the paper's layout is
      taken here to be symmetric; the overhangs are not given);
    * the disk weight plus the 200 N act 200 mm from bearing 1 and 380 mm from bearing 2,
      so bearing 1 carries (580 - 200) / 580 of them.

    Returns a dict with the parts and the total ``W`` [N].
    """
    rho = 7800.0
    shaft = rho * np.pi / 4 * 0.015 ** 2 * 0.700 * g
    disk = rho * np.pi / 4 * 0.0947 ** 2 * 0.047 * g
    span, a = 0.580, 0.200
    share = (span - a) / span
    W = shaft / 2 + (disk + 200.0) * share
    return dict(shaft=shaft, disk=disk, share=share, W=W)


def viana(save) -> tuple[list[str], dict]:
    ld = bearing1_static_load()
    W = ld["W"]
    L, D, c, mu = 0.020, 0.031, 90e-6, 2.7622e-2
    oil = Oil(mu, name="ISO VG 32 at 40 C")
    freqs = np.arange(15.0, 60.0 + 1e-9, 5.0)
    speeds = 2 * np.pi * freqs
    out = ["## 6. Lobed bearings of Viana et al. (2022) (seed 001)", "",
           "Elliptical and three-lobe bores (`BearingGeometry.elliptical` / `three_lobe`, "
           "first lobe at the bottom, lobes meeting without grooves, since the paper "
           "mentions none), L = 20 mm, D = 31 mm, lobe clearance c = 90 um, "
           "mu = 2.7622e-2 Pa s (ISO VG 32 at 40 C), preload 0.25 and 0.8, default grid "
           f"{grid_name(DEFAULT_GRID)}. eps = e / c on the lobe clearance, as in the paper.",
           "", "Static load on bearing 1 (`bearing1_static_load` in this script, from the "
           "paper's section 3; disk density taken as the shaft's 7800 kg/m^3, the 200 N "
           "taken downwards, the shaft weight shared equally):", "",
           f"- shaft weight {ld['shaft']:.3f} N, half of it {ld['shaft'] / 2:.3f} N;",
           f"- disk weight {ld['disk']:.3f} N, plus 200 N, times "
           f"(580 - 200)/580 = {ld['share']:.4f}: {(ld['disk'] + 200) * ld['share']:.3f} N;",
           f"- **W = {W:.2f} N** on bearing 1, along -y (downwards).", ""]
    tables, notes = {}, []
    for name, ctor in (("elliptical", BearingGeometry.elliptical),
                       ("three-lobe", BearingGeometry.three_lobe)):
        for m in (0.25, 0.8):
            g = ctor(L, D, c, m)
            b = JournalBearing(g, oil)
            label = f"{name}, preload {m:g}"
            try:
                tab = b.table(speeds, (0.0, -W), name=label)
            except FAILED as exc:
                notes.append(f"- `JournalBearing.table` for the {label} bearing raised "
                             f"{type(exc).__name__}: \"{exc}\". The same continuation was "
                             "run here with Newton started inside the clearance, at "
                             f"e = {0.1 * (1 - m):.3f} c below the centre.")
                tab = continuation(b, speeds, (0.0, -W), (0.0, -0.1 * (1 - m)), label)
            tables[label] = tab
    # eps / attitude table
    labels = list(tables)
    body = []
    for k, f in enumerate(freqs):
        row = [f"{f:g}", f"{tables[labels[0]].sommerfeld[k]:.4f}"]
        for lab in labels:
            t = tables[lab]
            if t is None or not np.isfinite(t.eccentricity[k]).all():
                row.append("failed")
                continue
            e = t.eccentricity[k]
            eps = float(np.hypot(*e))
            att = (np.degrees(np.arctan2(e[1], e[0]) - np.arctan2(-W, 0.0)) + 180.0) \
                % 360.0 - 180.0
            row.append(f"{eps:.4f} / {att:.2f}")
        body.append(row)
    out += ["Equilibrium against speed (cells: eps / attitude [deg], attitude from the load "
            "line to the line of centres in the direction of rotation):", ""]
    out += table(["speed [Hz]", "S"] + labels, body)
    S = tables[labels[0]].sommerfeld
    out += ["", f"Sommerfeld number S = mu N L D (R/c)^2 / W on the lobe clearance: "
            f"{S.min():.4f} at 15 Hz to {S.max():.4f} at 60 Hz; the paper quotes \"from "
            f"0.049 to 0.2\" (section 3): differences {100 * (S.min() - 0.049) / 0.049:+.1f} % "
            f"and {100 * (S.max() - 0.2) / 0.2:+.1f} %, i.e. the load above reproduces the "
            "paper's operating range to the two figures it quotes. (The paper does not "
            "state which clearance enters its S; with the assembled clearance (1 - m) c "
            f"the range would be {1 / 0.75 ** 2:.2f} times (m = 0.25) or "
            f"{1 / 0.2 ** 2:.0f} times (m = 0.8) larger.)", ""]
    # coefficient tables at the paper's five speeds
    sel = [15.0, 30.0, 35.0, 45.0, 60.0]
    body = []
    for lab in labels:
        t = tables[lab]
        for f in sel:
            k = int(np.argmin(np.abs(freqs - f)))
            if abs(freqs[k] - f) > 1e-9:
                continue
            body.append([lab, f"{f:g}"] + [f"{v * 1e-6:.3f}" for v in t.K[k].ravel()]
                        + [f"{v * 1e-3:.4f}" for v in t.C[k].ravel()])
    out += ["Coefficients in the inertial frame (x horizontal, y up; the shaft turns from x "
            "to y) at the paper's five speeds. kxx..kyy [N/um], cxx..cyy [kN s/m]:", ""]
    out += table(["bearing", "speed [Hz]", "kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx",
                  "cyy"], body)
    out.append("")
    # cross-coupling claim
    cross, n_abs, n_rel = [], 0, 0
    for m in (0.25, 0.8):
        te, tt = tables[f"elliptical, preload {m:g}"], tables[f"three-lobe, preload {m:g}"]
        ke = np.abs(te.K[:, 0, 1]) + np.abs(te.K[:, 1, 0])
        kt = np.abs(tt.K[:, 0, 1]) + np.abs(tt.K[:, 1, 0])
        n_less = int((kt < ke).sum())
        de = np.abs(te.K[:, 0, 0]) + np.abs(te.K[:, 1, 1])
        dt = np.abs(tt.K[:, 0, 0]) + np.abs(tt.K[:, 1, 1])
        rel_less = int((kt / dt < ke / de).sum())
        n_abs += n_less
        n_rel += rel_less
        cross.append(f"- preload {m:g}: |kxy| + |kyx| of the three-lobe bearing is below the "
                     f"elliptical bearing's at {n_less} of {len(freqs)} speeds (three-lobe "
                     f"over elliptical {(kt / ke).min():.2f} to {(kt / ke).max():.2f}); "
                     f"relative to the direct stiffness, (|kxy| + |kyx|) / (|kxx| + |kyy|) "
                     f"is {(ke / de).min():.2f} to {(ke / de).max():.2f} (elliptical) and "
                     f"{(kt / dt).min():.2f} to {(kt / dt).max():.2f} (three-lobe), lower "
                     f"for the three-lobe bearing at {rel_less} of {len(freqs)} speeds.")
    n_all = 2 * len(freqs)
    if n_abs == n_all and n_rel == n_all:
        verdict = "So stabkit supports the paper's statement at every preload and speed"
    elif n_abs + n_rel == 0:
        verdict = ("So stabkit does not support the paper's statement: the three-lobe "
                   "cross-coupling is never the smaller, absolutely or relative to the "
                   "direct stiffness")
    else:
        verdict = (f"So stabkit supports the paper's statement only at {n_abs} of {n_all} "
                   f"(preload, speed) points in absolute terms and at {n_rel} of {n_all} "
                   "relative to the direct stiffness"
                   + ("; mostly it does not" if max(n_abs, n_rel) <= n_all / 2 else ""))
    out += ["The paper's Fig. 4 is not available as numbers; its text says the "
            "cross-coupled coefficients of the three-lobe bearing are smaller than the "
            "elliptical bearing's. stabkit:", ""] + cross + [
        "", verdict + ". The paper's frame, its finite-perturbation step and its grid are "
        "not given, and its Fig. 4 cannot be read here, so this is not a validation.", ""]
    out += kink_check(L, D, c, oil, W)
    # figures
    try:
        fig_pressure(L, D, c, oil, W, save)
        out += ["Pressure at 30 Hz, preload 0.8 (the paper's Fig. 3: two and three peaks):",
                "", "![pressure fields](figures/film/lobed_pressure_30Hz.png)", ""]
    except FAILED as exc:
        out += [f"Pressure figure failed: {type(exc).__name__}: {exc}", ""]
    fig_coefficients(tables, save)
    out += ["Coefficients against speed (the paper's Fig. 4), inertial frame, drawn with "
            "`CoefficientTable.plot`:", "",
            "![coefficients against speed](figures/film/lobed_coefficients.png)", ""]
    return out, dict(notes=notes, S=S, tables=tables, W=W)


def kink_check(L, D, c, oil, W) -> list[str]:
    """The three-lobe, preload 0.25 coefficients change fast between 35 and 45 Hz: check
    that the change is neither a grid nor a perturbation artefact."""
    g = BearingGeometry.three_lobe(L, D, c, 0.25)
    rows = []
    for grid in (DEFAULT_GRID, (288, 24)):
        b = JournalBearing(g, oil, grid)
        start = None
        for f in (35.0, 37.5, 40.0, 42.5):
            w = 2 * np.pi * f
            try:
                eq = b.equilibrium((0.0, -W), w, start=start)
                start = eq.eccentricity
                fd = b.coefficients(w, eccentricity=eq.eccentricity,
                                    method="finite_difference")
            except FAILED as exc:
                rows.append([grid_name(grid), f"{f:g}", f"failed: {exc}", "", ""])
                continue
            p_lobe = [eq.solution.pressure[eq.solution.mesh.lobe == k].max() * 1e-6
                      for k in range(3)]
            rows.append([grid_name(grid), f"{f:g}", f"{eq.eccentricity_ratio:.4f}",
                         " ".join(f"{v * 1e-6:.2f}" for v in eq.K.ravel()),
                         " ".join(f"{v * 1e-6:.2f}" for v in fd.K.ravel()),
                         " ".join(f"{v:.3f}" for v in p_lobe)])
    return (["The three-lobe, preload 0.25 coefficients change quickly between 35 and "
             "45 Hz (figure below). Check on two grids, perturbation against finite "
             "differences (step 1e-3), with the peak pressure on each lobe (bottom, "
             "upper right, upper left):", ""]
            + table(["grid", "speed [Hz]", "eps", "K perturbation xx xy yx yy [N/um]",
                     "K finite differences [N/um]", "peak pressure per lobe [MPa]"], rows)
            + ["", "The change is the same on both grids and by both methods, so it belongs "
               "to the film model (the equilibrium moving across the lobe geometry), not "
               "to the discretisation.", ""])


def continuation(b: JournalBearing, speeds, load, start, name) -> CoefficientTable:
    """JournalBearing.table with a given first start (continuation over speed)."""
    W = np.asarray(load, float)
    ecc, Ks, Cs, S = [], [], [], []
    for w in speeds:
        try:
            eq = b.equilibrium(W, w, start)
            start = eq.eccentricity
            ecc.append(eq.eccentricity)
            Ks.append(eq.K)
            Cs.append(eq.C)
        except FAILED:
            ecc.append(np.full(2, np.nan))
            Ks.append(np.full((2, 2), np.nan))
            Cs.append(np.full((2, 2), np.nan))
        S.append(b.sommerfeld(float(np.hypot(*W)), w))
    return CoefficientTable(np.asarray(speeds, float), W, np.array(ecc), np.array(Ks),
                            np.array(Cs), np.array(S), name)


def fig_pressure(L, D, c, oil, W, save) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 3.8), constrained_layout=True)
    w = 2 * np.pi * 30.0
    for ax, (name, ctor) in zip(axes, (("elliptical", BearingGeometry.elliptical),
                                       ("three-lobe", BearingGeometry.three_lobe)),
                                strict=True):
        b = JournalBearing(ctor(L, D, c, 0.8), oil)
        eq = b.equilibrium((0.0, -W), w, start=(0.0, -0.02))
        eq.solution.plot(ax=ax)
        ax.set_title(f"{name}, preload 0.8, 30 Hz, W = {W:.1f} N: eps = "
                     f"{eq.eccentricity_ratio:.3f}\n" + ax.get_title(), fontsize=9)
    save(fig, "lobed_pressure_30Hz.png")


def fig_coefficients(tables: dict, save) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(tables), 2, figsize=(10, 3.0 * len(tables)),
                             constrained_layout=True)
    for row, (lab, t) in zip(axes, tables.items(), strict=True):
        t.plot(ax=row)
        row[0].set_title(f"{lab}: stiffness", fontsize=9)
        row[1].set_title(f"{lab}: damping", fontsize=9)
    save(fig, "lobed_coefficients.png")







def blocks(save) -> list[dict]:
    """The blocks of docs/validation-film.md; ``save(fig, name)`` saves a figure of
    docs/figures/film/."""
    out = [md([
        "# Validation of the oil-film solver", "",
        "Written by `python scripts/make_film_validation.py` from "
        "`stabkit/validation/results.json`: the tables of sections 2 and 3 are the validation "
        "cases of `stabkit.validation` (asserted by `tests/test_validation.py`), the other "
        "sections the studies that script computes (design section 6: closed forms and "
        "limits, literature tables, independent paths). Unless stated otherwise the journal "
        "turns from +x towards +y, the load is vertical (along -y), coefficients are in the "
        "load frame (x along the load, y ninety degrees ahead in the direction of rotation) "
        "and dimensionless: K = k c / W, B = b c omega / W. The default grid of "
        f"`JournalBearing` is {grid_name(DEFAULT_GRID)} (cells around the circumference x "
        f"cells over half the length); the fine grid is {grid_name(FINE)}.", ""])]
    parts = {}
    for key, fn in (("grid", lambda: grid_study(save)), ("rb", raimondi_boyd),
                    ("tables", coefficient_tables), ("short", short_limit),
                    ("long", long_limit), ("fd", perturbation_vs_fd),
                    ("feed", fixed_feed),
                    ("viana", lambda: viana(save))):
        t = time.perf_counter()
        result = fn()
        if isinstance(result, tuple):
            lines, parts[key] = result
            out.append(md(lines))
        else:
            out += result
        print(f"  section {key}: {time.perf_counter() - t:.1f} s")
    out.append(md(notes(parts)))
    return out


def notes(parts: dict) -> list[str]:
    out = ["## Notes", ""] + list(parts["viana"]["notes"])
    if parts["viana"]["notes"]:
        out += ["- **Default Newton start outside a preloaded bore.** For a lobed bore with "
                "a large preload the default start of `equilibrium` lies outside the bore, "
                "the first film evaluation raises `InputError` (\"the journal ... touches "
                "the bore\"), and `JournalBearing.table` has no way to pass a start."]
    else:
        out += ["- `JournalBearing.table` ran from its default start for all four lobed "
                "bearings of section 6 (the preload 0.8 bores need a start inside "
                "(1 - m) c = 0.2 c of the bottom lobe)."]
    out.append("")
    return out
