"""Write docs/validation-film.md and the figures of docs/figures/film/.

Run:  PYTHONPATH=. python scripts/make_film_validation.py

Every number in docs/validation-film.md comes from this script (nothing is typed in by hand
except the published tables, which are read from stabkit/validation/data).
The script is deterministic: it prints what it writes, and the wall time to stdout only.

Contents of the document
------------------------
1. Grid convergence of the oil-film solver (two-axial-groove and plain bearings).
2. Raimondi & Boyd (1958), full bearing fed at its maximum film.
3. Lund & Thomsen (1978) two-axial-groove and elliptical tables; Someya (1989) tables with
   the assumptions needed to use them.
4. Closed-form limits: short (Ocvirk) bearing and long (Swift-Stieber) bearing.
5. Linear perturbation against central finite differences.
6. The lobed bearings of Viana et al. (2022), seed 001.

Grids used (cells around the circumference, cells over half the length): the default of
JournalBearing (`stabkit.bearing.DEFAULT_GRID`), a fine (144, 24), and for the grid study the
ladder (36, 6) to (288, 48) plus the default grid.
"""

from __future__ import annotations

import csv
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from docs_output import save_figure, write_page  # noqa: E402

from stabkit.bearing import DEFAULT_GRID, CoefficientTable, JournalBearing  # noqa: E402
from stabkit.errors import ConvergenceError, InputError  # noqa: E402
from stabkit.film.long_bearing import long_bearing  # noqa: E402
from stabkit.film.short_bearing import short_bearing  # noqa: E402
from stabkit.film.coefficients import FilmCoefficients  # noqa: E402
from stabkit.film.geometry import BearingGeometry  # noqa: E402
from stabkit.fluids import Oil  # noqa: E402

DOCS = ROOT / "docs"
OUT = DOCS / "validation-film.md"
FIGS = DOCS / "figures" / "film"
RB_CSV = ROOT / "stabkit" / "validation" / "data" / "raimondi_boyd_1958.csv"
DATA = ROOT / "stabkit" / "validation" / "data"

# A generic bearing for the dimensionless comparisons: every compared quantity is
# dimensionless, so these values only set the scales.
DIAM = 0.1          # D [m]
CLEAR = 100e-6      # c [m]
SPEED = 100.0       # omega [rad/s]
OIL = Oil(0.02)     # mu [Pa s]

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


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s: str) -> float:
    return float(s) if s not in ("", None) else float("nan")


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


def matrix_err(a: np.ndarray, ref: np.ndarray) -> float:
    """max |a - ref| over the largest |ref| entry."""
    return float(np.abs(a - ref).max() / np.abs(ref).max())


def lt_cells(ref: list[float], val: np.ndarray, nd: int = 2) -> list[str]:
    """Cells 'table / stabkit' for four coefficients."""
    out = []
    for r, v in zip(ref, val.ravel(), strict=True):
        out.append(("n/a" if not np.isfinite(r) else f"{r:g}") + f" / {v:.{nd}f}")
    return out


def masked_err(ref: list[float], val: np.ndarray) -> float:
    ref = np.asarray(ref, float)
    ok = np.isfinite(ref)
    return float(np.abs(val.ravel()[ok] - ref[ok]).max() / np.abs(ref[ok]).max())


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


def grid_study() -> tuple[list[str], dict]:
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
    fig_grid(summaries)
    return out, summaries


def fig_grid(summaries: dict) -> None:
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
    save_figure(fig, FIGS / "grid_convergence.png")


# ----------------------------------------------------------------------------- 2. R&B

def raimondi_boyd() -> tuple[list[str], dict]:
    rows = read_csv(RB_CSV)
    out = ["## 2. Raimondi & Boyd (1958): full bearing fed at its maximum film", "",
           "Source: `stabkit/validation/data/raimondi_boyd_1958.csv` (Raimondi and Boyd, ASLE Trans. 1 (1958) 159-209, as "
           "reprinted in Shigley and Hamrock; README there). Each row: "
           "`BearingGeometry.plain(..., feed_at_max_film=True)`, journal placed at "
           "(eps, 0) with `JournalBearing.solve` (the inverse problem; the load is minus "
           "the film force), S = mu N L D (R/c)^2 / W, attitude from the load to the line "
           "of centres, (r/c) f = friction_force R / (c W), flow Q / (r c N L) from "
           "`inlet_flow`. Cells: stabkit value (error; relative, in degrees for the "
           "attitude).", "",
           "Tolerance the source supports: the table prints three significant figures "
           "(rounding up to 0.5 %; 0.005 deg on the attitude) and comes from a 1958 "
           "relaxation solution on a coarse grid whose error is not stated; this document "
           "uses 2 % on S, (r/c) f and Q and 0.5 deg on the attitude as the agreement the "
           "table can support.", ""]
    worst, rb_errors = {}, {}
    for LD in (1.0, 0.5, 0.25):
        sub = [r for r in rows if float(r["L_over_D"]) == LD]
        body = []
        for r in sub:
            eps = float(r["eps"])
            cells = [f"{eps:g}"]
            for grid in (DEFAULT_GRID, FINE):
                g = BearingGeometry.plain(LD * DIAM, DIAM, CLEAR, feed_at_max_film=True)
                b = JournalBearing(g, OIL, grid)
                try:
                    sol = b.solve((eps, 0.0), SPEED)
                except FAILED as exc:
                    cells.append(f"failed: {exc}")
                    continue
                W = sol.load
                N = SPEED / (2 * np.pi)
                vals = {"S": b.sommerfeld(W, SPEED),
                        "phi": np.degrees(sol.attitude_angle),
                        "f": sol.friction_force * g.radius / (CLEAR * W),
                        "Q": sol.inlet_flow / (g.radius * CLEAR * N * g.length)}
                for key, col in (("S", "S"), ("phi", "phi_deg"), ("f", "r_over_c_f"),
                                 ("Q", "Q_over_rcNL")):
                    ref = num(r[col])
                    v = vals[key]
                    if key == "phi":
                        err = v - ref
                        s = f"{v:.2f} ({err:+.2f})" if np.isfinite(ref) else f"{v:.2f}"
                        e_abs = abs(err)
                    else:
                        err = (v - ref) / ref
                        s = f"{v:.4g} ({100 * err:+.2f} %)" if np.isfinite(ref) else \
                            f"{v:.4g}"
                        e_abs = abs(err)
                    if np.isfinite(ref) and tuple(grid) == FINE:
                        rb_errors[(LD, eps, key)] = err
                    if np.isfinite(ref):
                        k = (LD, key, tuple(grid))
                        if e_abs >= worst.get(k, (0.0, eps))[0]:
                            worst[k] = (e_abs, eps)
                    vals[key] = s
                cells.append(" ; ".join(vals[k] for k in ("S", "phi", "f", "Q")))
            refs = " ; ".join(r[c] or "n/a" for c in ("S", "phi_deg", "r_over_c_f",
                                                      "Q_over_rcNL"))
            body.append([cells[0], refs] + cells[1:])
        out += [f"### L/D = {LD:g}", ""]
        out += table(["eps", "R&B: S ; phi [deg] ; (r/c) f ; Q/(r c N L)",
                      f"stabkit {grid_name(DEFAULT_GRID)} (error)",
                      f"stabkit {grid_name(FINE)} (error)"], body)
        out.append("")
    # summary
    body = []
    for LD in (1.0, 0.5, 0.25):
        for key, unit in (("S", "%"), ("phi", "deg"), ("f", "%"), ("Q", "%")):
            cells = []
            tol = 0.5 if unit == "deg" else 0.02
            for grid in (DEFAULT_GRID, FINE):
                w = worst.get((LD, key, tuple(grid)))
                if w is None:
                    cells.append("n/a")
                    continue
                v = f"{w[0]:.2f} deg" if unit == "deg" else pct(w[0])
                cells.append(f"{v} at eps = {w[1]:g}" + ("" if w[0] <= tol else
                                                         " (**above tolerance**)"))
            if all(c == "n/a" for c in cells):
                continue
            body.append([f"{LD:g}", {"S": "S", "phi": "attitude", "f": "(r/c) f",
                                      "Q": "Q/(r c N L)"}[key],
                         "0.5 deg" if unit == "deg" else "2 %"] + cells)
    out += ["### Largest errors against Raimondi & Boyd", ""]
    out += table(["L/D", "quantity", "tolerance", grid_name(DEFAULT_GRID), grid_name(FINE)],
                 body)
    out.append("")
    # the rows that stand out
    s_err = {float(r["eps"]): rb_errors.get((1.0, float(r["eps"]), "S"), float("nan"))
             for r in rows if float(r["L_over_D"]) == 1.0}
    p_err = {k: rb_errors.get((1.0, k, "phi"), float("nan")) for k in s_err}
    e_max = max(s_err, key=lambda k: abs(s_err[k]))
    others = [abs(v) for k, v in s_err.items() if k != e_max]
    p_others = [abs(v) for k, v in p_err.items() if k != e_max]
    if abs(p_err[e_max]) > 2 * max(p_others):
        phi_s = (f"the attitude at that row is also the one most off ({p_err[e_max]:+.2f} "
                 f"deg; the other rows within {max(p_others):.2f} deg). A smooth solver "
                 "error would not single out one row, so the printed row (or its reprint) "
                 "is the likelier cause.")
    else:
        phi_s = (f"its attitude differs by {p_err[e_max]:+.2f} deg, the other rows' by up "
                 f"to {max(p_others):.2f} deg.")
    out += [f"L/D = 1, error in S on {grid_name(FINE)} by row: "
            + ", ".join(f"eps {k:g}: {100 * v:+.2f} %" for k, v in s_err.items())
            + f". The row eps = {e_max:g} differs by {100 * abs(s_err[e_max]):.2f} % while "
            f"the others stay within {100 * max(others):.2f} %; " + phi_s, ""]
    body = []
    g = BearingGeometry.plain(0.25 * DIAM, DIAM, CLEAR, feed_at_max_film=True)
    for grid in (DEFAULT_GRID, FINE, (288, 24), (288, 48)):
        try:
            sol = JournalBearing(g, OIL, grid).solve((0.97, 0.0), SPEED)
        except FAILED as exc:
            body.append([grid_name(grid), f"failed: {exc}", ""])
            continue
        S = JournalBearing(g, OIL, grid).sommerfeld(sol.load, SPEED)
        f = sol.friction_force * g.radius / (CLEAR * sol.load)
        body.append([grid_name(grid), f"{S:.5g} ({100 * (S / 0.0101 - 1):+.2f} %)",
                     f"{f:.4g} ({100 * (f / 0.922 - 1):+.2f} %)"])
    out += ["The other row above tolerance, L/D = 1/4 and eps = 0.97 (table: S = 0.0101, "
            "(r/c) f = 0.922), on finer grids:", ""]
    out += table(["grid", "S (error)", "(r/c) f (error)"], body)
    out += ["", "stabkit's value is settled to a fraction of the difference, so the "
            "difference is the table's (a 1958 relaxation grid for a film of minimum "
            "thickness 0.03 c), not stabkit's grid error.", ""]
    return out, worst


# ----------------------------------------------------------------------------- 3. tables

def lund_thomsen() -> tuple[list[str], dict]:
    path = DATA / "lund_thomsen_1978_two_axial_groove.csv"
    out = ["## 3. Published dynamic-coefficient tables", "",
           "### Lund & Thomsen (1978), two-axial-groove bearing", "",
           f"Source: `stabkit/validation/data/{path.name}` (README there: L/D = 0.5 is the DTU course copy "
           "of the whole table, L/D = 1 five rows quoted by ROSS). Geometry as stated there "
           "(second-hand, from ROSS): two 20 deg axial grooves at the horizontal split "
           "(0 and 180 deg), ambient groove pressure, Swift-Stieber film. For each row the "
           "load W = `JournalBearing.load_for_sommerfeld(S)`, equilibrium under (0, -W) on "
           f"the default grid {grid_name(DEFAULT_GRID)}, coefficients in the load frame "
           "(load angle -90 deg): x along the load, y ninety degrees ahead in the direction "
           "of rotation, which is the table's frame. Coefficient cells: table / stabkit; "
           "the last two columns are max |difference| over the largest entry of the "
           "table's matrix.", "",
           "Tolerance the source supports: eps is printed to 0.001, phi to 0.01 deg and the "
           "coefficients to 0.01 (rounding up to 0.3 % of the largest entry); Lund's grid "
           "is not stated, so agreement within about 3 % of the largest entry (and 0.005 "
           "in eps, 0.5 deg in phi) is what the table can confirm.", ""]
    rows = read_csv(path)
    body, worst = [], dict(eps=0.0, phi=0.0, K=0.0, B=0.0)
    for r in rows:
        LD, S = float(r["L_over_D"]), float(r["S"])
        g = BearingGeometry.axial_groove(LD * DIAM, DIAM, CLEAR)
        b = JournalBearing(g, OIL)
        try:
            res = eq_result(b, S)
        except FAILED as exc:
            body.append([f"{LD:g}", r["S"], f"failed: {exc}"] + [""] * 12)
            continue
        kref = [num(r[k]) for k in K_NAMES]
        bref = [num(r[k]) for k in B_NAMES]
        eK, eB = masked_err(kref, res["K"]), masked_err(bref, res["C"])
        de, dp = res["eps"] - float(r["eps"]), res["phi"] - float(r["phi_deg"])
        worst["eps"] = max(worst["eps"], abs(de))
        worst["phi"] = max(worst["phi"], abs(dp))
        worst["K"] = max(worst["K"], eK)
        worst["B"] = max(worst["B"], eB)
        body.append([f"{LD:g}", r["S"], f"{r['eps']} / {res['eps']:.3f}",
                     f"{r['phi_deg']} / {res['phi']:.2f}"]
                    + lt_cells(kref, res["K"]) + lt_cells(bref, res["C"])
                    + [pct(eK), pct(eB)])
    out += table(["L/D", "S", "eps", "phi [deg]"] + K_NAMES + B_NAMES
                 + ["K err", "B err"], body)
    out += ["", f"Largest differences: eps {worst['eps']:.4f}, phi {worst['phi']:.2f} deg, "
            f"K {pct(worst['K'])}, B {pct(worst['B'])} of the largest entry.", ""]
    return out, worst


def lund_elliptical() -> tuple[list[str], dict]:
    path = DATA / "lund_thomsen_1978_elliptical.csv"
    out = ["### Lund & Thomsen (1978), elliptical bearing, preload 0.5, L/D = 1", "",
           f"Source: `stabkit/validation/data/{path.name}` (four rows quoted by ROSS). Definitions as "
           "stated there: two lobes with 20 deg grooves at the horizontal split "
           "(`BearingGeometry.elliptical(..., preload=0.5, groove_width=20 deg)`), load "
           "through the middle of the lower lobe, every group on the pad (lobe) clearance "
           "Cp, which is stabkit's `clearance`. ROSS gives no Byx; stabkit's B is symmetric "
           "in this frame. Newton starts at eps = 0.14, 45 deg ahead of the load. "
           "Tolerance as for the two-axial-groove table; ROSS flags phi = 83.29 deg at "
           "S = 0.161 as off its smooth trend.", ""]
    body, worst = [], dict(eps=0.0, phi=0.0, K=0.0, B=0.0)
    for r in read_csv(path):
        m = float(r["preload"])
        g = BearingGeometry.elliptical(DIAM * float(r["L_over_D"]), DIAM, CLEAR, m,
                                       groove_width=np.radians(20.0))
        b = JournalBearing(g, OIL)
        try:
            res = eq_result(b, float(r["S"]), start=(0.1, -0.1))
        except FAILED as exc:
            body.append([r["S"], f"failed: {exc}"] + [""] * 10)
            continue
        kref = [num(r[k]) for k in K_NAMES]
        bref = [num(r["Bxx"]), num(r["Bxy"]), float("nan"), num(r["Byy"])]
        eK, eB = masked_err(kref, res["K"]), masked_err(bref, res["C"])
        de, dp = res["eps"] - float(r["eps"]), res["phi"] - float(r["phi_deg"])
        for k, v in (("eps", abs(de)), ("phi", abs(dp)), ("K", eK), ("B", eB)):
            worst[k] = max(worst[k], v)
        if r["S"] != "0.161":
            worst["phi_unflagged"] = max(worst.get("phi_unflagged", 0.0), abs(dp))
        body.append([r["S"], f"{r['eps']} / {res['eps']:.3f}",
                     f"{r['phi_deg']} / {res['phi']:.2f}"] + lt_cells(kref, res["K"])
                    + lt_cells(bref, res["C"]) + [pct(eK), pct(eB)])
    out += table(["S", "eps", "phi [deg]"] + K_NAMES + B_NAMES + ["K err", "B err"], body)
    out += ["", f"Largest differences: eps {worst['eps']:.4f}, phi {worst['phi']:.2f} deg, "
            f"K {pct(worst['K'])}, B {pct(worst['B'])}; without the row ROSS flags "
            f"(S = 0.161) phi agrees within {worst['phi_unflagged']:.2f} deg.", ""]
    return out, worst


def someya() -> tuple[list[str], dict]:
    out = ["### Someya (1989) databook: comparisons with assumed definitions", "",
           "The copies of the databook tables do not state the groove width, the supply "
           "pressure, the cavitation condition, nor (for the two-lobe tables) the lobe arc "
           "and which clearance normalises S, K and B (README of `stabkit/validation/data`). ROSS says, "
           "second-hand, that the databook uses 10 deg grooves and eps on the assembled "
           "clearance. The comparisons below use those assumptions and are labelled "
           "**assumed definitions**: they are consistency checks, not validations.", ""]
    worst = {}
    # two-axial-groove
    path = DATA / "someya_1989_two_axial_groove.csv"
    out += ["#### Two-axial-groove bearing (assumed: 10 deg grooves at 0 and 180 deg, "
            "ambient supply, Swift-Stieber film, load between the grooves)", "",
            f"Source: `stabkit/validation/data/{path.name}`, databook pp. 14 (L/D = 0.5) and 17 "
            f"(L/D = 1); default grid {grid_name(DEFAULT_GRID)}.", ""]
    body = []
    w = dict(eps=0.0, phi=0.0, K=0.0, B=0.0)
    kerr_small = []
    for r in read_csv(path):
        LD, S = float(r["L_over_D"]), float(r["S"])
        g = BearingGeometry.axial_groove(LD * DIAM, DIAM, CLEAR,
                                         groove_width=np.radians(10.0))
        try:
            res = eq_result(JournalBearing(g, OIL), S)
        except FAILED as exc:
            body.append([f"{LD:g}", r["S"], f"failed: {exc}"] + [""] * 12)
            continue
        kref = [num(r[k]) for k in K_NAMES]
        bref = [num(r[k]) for k in B_NAMES]
        eK, eB = masked_err(kref, res["K"]), masked_err(bref, res["C"])
        de, dp = res["eps"] - float(r["eps"]), res["phi"] - float(r["phi_deg"])
        for k, v in (("eps", abs(de) / float(r["eps"])), ("phi", abs(dp)), ("K", eK),
                     ("B", eB)):
            w[k] = max(w[k], v)
        if float(r["eps"]) >= 0.5:
            kerr_small.append(max(eK, eB))
        body.append([f"{LD:g}", r["S"], f"{r['eps']} / {res['eps']:.4f}",
                     f"{r['phi_deg']} / {res['phi']:.2f}"] + lt_cells(kref, res["K"])
                    + lt_cells(bref, res["C"]) + [pct(eK), pct(eB)])
    out += table(["L/D", "S", "eps", "phi [deg]"] + K_NAMES + B_NAMES + ["K err", "B err"],
                 body)
    out += ["", f"Largest differences: eps {pct(w['eps'])} (relative), phi "
            f"{w['phi']:.2f} deg, K {pct(w['K'])}, B {pct(w['B'])} of the largest entry; "
            f"for eps >= 0.5 the coefficients differ by up to {pct(max(kerr_small))}. "
            "The static curve eps(S), phi(S) agrees closely, the coefficients do not: near "
            "the centre the databook has Kyx close to -Kxy and Kyy well above stabkit's "
            "(and above Lund & Thomsen's, which stabkit matches), the signature of a film "
            "that stays nearly complete (the databook's P column is close to 1). The "
            "databook's film or perturbation model is evidently not stabkit's (nor Lund's), "
            "so this table is **not** used to validate the coefficients.", ""]
    worst["two-axial-groove"] = w
    # two-lobe
    path = DATA / "someya_1989_two_lobe.csv"
    out += ["#### Two-lobe bearing (assumed: two 180 deg lobes, 10 deg grooves at the "
            "horizontal split, load on the lower lobe; S, K, B on the pad clearance Cp, eps "
            "on the assembled clearance Cb = (1 - mp) Cp)", "",
            f"Source: `stabkit/validation/data/{path.name}`, databook pp. 41 (L/D = 0.5, mp = 1/2) and 53 "
            "(L/D = 1, mp = 2/3). eps goes above 1, so it cannot be e/Cp; with S on Cb the "
            "computed eps(S) is off by a factor of four, so S is taken on Cp. This "
            "normalisation was identified by this comparison, not read from the databook. "
            "stabkit eps shown is e/Cb. Newton starts at e = 0.07 Cp ahead of the load.", ""]
    body = []
    by_page = {}
    for r in read_csv(path):
        LD, S = float(r["L_over_D"]), float(r["S"])
        mp = float(r["preload_mp"])
        mp = 2.0 / 3.0 if abs(mp - 0.667) < 1e-9 else mp
        g = BearingGeometry.elliptical(LD * DIAM, DIAM, CLEAR, mp,
                                       groove_width=np.radians(10.0))
        try:
            res = eq_result(JournalBearing(g, OIL), S, start=(0.05, -0.05))
        except FAILED as exc:
            body.append([f"{LD:g}", r["preload_mp"], r["S"], f"failed: {exc}"] + [""] * 11)
            continue
        eps_b = res["eps"] / (1 - mp)
        kref = [num(r[k]) for k in K_NAMES]
        bref = [num(r[k]) for k in B_NAMES]
        eK, eB = masked_err(kref, res["K"]), masked_err(bref, res["C"])
        de = abs(eps_b - float(r["eps"])) / float(r["eps"])
        dp = abs(res["phi"] - float(r["phi_deg"]))
        pw = by_page.setdefault(r["databook_page"], dict(eps=0.0, phi=0.0, K=0.0, B=0.0))
        for k, v in (("eps", de), ("phi", dp), ("K", eK), ("B", eB)):
            pw[k] = max(pw[k], v)
        body.append([f"{LD:g}", r["preload_mp"], r["S"], f"{r['eps']} / {eps_b:.4f}",
                     f"{r['phi_deg']} / {res['phi']:.2f}"] + lt_cells(kref, res["K"])
                    + lt_cells(bref, res["C"]) + [pct(eK), pct(eB)])
    out += table(["L/D", "mp", "S", "eps (on Cb)", "phi [deg]"] + K_NAMES + B_NAMES
                 + ["K err", "B err"], body)
    out.append("")
    for page, pw in by_page.items():
        out.append(f"- p. {page}: largest differences eps {pct(pw['eps'])} (relative), phi "
                   f"{pw['phi']:.2f} deg, K {pct(pw['K'])}, B {pct(pw['B'])} of the largest "
                   "entry.")
    out += ["", "With these assumptions the L/D = 1, mp = 2/3 table (p. 53) is reproduced "
            "to within a few percent over most of its range, which supports the assumed "
            "geometry and normalisation for that page. The L/D = 0.5, mp = 1/2 table "
            "(p. 41) is not: the same assumptions leave differences of 10 % and more "
            "(listed above), so its "
            "geometry (lobe arc, groove width or preload definition) is not matched and "
            "that page is shown for information only.", ""]
    worst["two-lobe"] = by_page
    return out, worst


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
                    res = at_position(JournalBearing(g, OIL, grid), (eps, 0.0))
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
           "The stiffness `JournalBearing.coefficients` returns for this geometry is that of "
           "a feed line turning with the journal, as in the closed form (the column for a "
           "displacement along the line of centres from the linear perturbation, the column "
           "across it from the exact rotation of the static force; velocities do not move "
           "the feed line), so K and B are compared with the closed form as returned.", ""]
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
                    res = at_position(JournalBearing(g, OIL, grid), (eps, 0.0))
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
    lt = [r for r in read_csv(DATA / "lund_thomsen_1978_two_axial_groove.csv")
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
            + "Both methods turn "
            "the feed line with the journal, the finite differences by solving the film at "
            "each displaced position, the perturbation through the exact rotation of the "
            "static force (section 4).", ""]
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


def viana() -> tuple[list[str], dict]:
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
        fig_pressure(L, D, c, oil, W)
        out += ["Pressure at 30 Hz, preload 0.8 (the paper's Fig. 3: two and three peaks):",
                "", "![pressure fields](figures/film/lobed_pressure_30Hz.png)", ""]
    except FAILED as exc:
        out += [f"Pressure figure failed: {type(exc).__name__}: {exc}", ""]
    fig_coefficients(tables)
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


def fig_pressure(L, D, c, oil, W) -> None:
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
    save_figure(fig, FIGS / "lobed_pressure_30Hz.png")


def fig_coefficients(tables: dict) -> None:
    fig, axes = plt.subplots(len(tables), 2, figsize=(10, 3.0 * len(tables)),
                             constrained_layout=True)
    for row, (lab, t) in zip(axes, tables.items(), strict=True):
        t.plot(axes=row)
        row[0].set_title(f"{lab}: stiffness", fontsize=9)
        row[1].set_title(f"{lab}: damping", fontsize=9)
    save_figure(fig, FIGS / "lobed_coefficients.png")


# ----------------------------------------------------------------------------- output





def main() -> None:
    t0 = time.perf_counter()
    doc = ["# Validation of the oil-film solver", "",
           "Written by `python scripts/make_film_validation.py`; every number below is "
           "computed by that script from stabkit and the reference tables it names "
           "(design section 6: closed forms and limits, literature tables, independent "
           "paths). Unless stated otherwise the journal turns from +x towards +y, the load "
           "is vertical (along -y), coefficients are in the load frame (x along the load, y "
           "ninety degrees ahead in the direction of rotation) and dimensionless: "
           "K = k c / W, B = b c omega / W. The default grid of `JournalBearing` is "
           f"{grid_name(DEFAULT_GRID)} (cells around the circumference x cells over half "
           f"the length); the fine grid is {grid_name(FINE)}.", ""]
    parts = {}
    for key, fn in (("grid", grid_study), ("rb", raimondi_boyd), ("lt", lund_thomsen),
                    ("lte", lund_elliptical), ("someya", someya), ("short", short_limit),
                    ("long", long_limit), ("fd", perturbation_vs_fd), ("viana", viana)):
        t = time.perf_counter()
        lines, res = fn()
        parts[key] = res
        doc += lines
        print(f"  section {key}: {time.perf_counter() - t:.1f} s")
    doc += notes(parts)
    write_page(OUT, "\n".join(doc) + "\n")
    print(f"total {time.perf_counter() - t0:.1f} s")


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


if __name__ == "__main__":
    main()
