"""The studies of the validation page of the gas film (docs/validation-gas.md and the
figures of docs/figures/gas/), written by ``scripts/make_gas_validation.py``.

Every number of the page comes from these studies; the only numbers typed in are the seed
paper's (Waumans et al. 2011: Table 2 geometry, the coefficients of section 3.2 and 4.3, the
thresholds of Table 3). The studies are deterministic.

Contents of the page
--------------------
1. The centred plain bearing against the first-order theory (film.gas_first_order), grid ladder.
2. Lambda -> 0: the gas film against the incompressible full film.
3. Static stiffness by perturbation against central differences of the nonlinear force.
4. The seed's wave bearing: the reading of the groove position, figures, grid convergence,
   coefficients against whirl frequency.
5. The rational (Maxwell-element) film model of JournalBearing.impedance_model.
6. Threshold speed of the 3.335 g rotor on the rigidly mounted wave bearing.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.optimize import brentq

from ...bearing import DEFAULT_GRID, JournalBearing
from ...errors import ConvergenceError
from ...examples import waumans2011
from ...film.coefficients import FilmCoefficients
from ...film.compressible import GasFilmProblem, GasFilmState
from ...film.gas_first_order import first_order_gas_bearing
from ...film.geometry import BearingGeometry, Lobe
from ...film.impedance import fit_impedance
from ...film.incompressible import ReynoldsProblem, coefficients_at
from ...fluids import Gas
from ...models import RotorBearingSystem
from ...stability import modal_analysis, whirl_consistent_mode
from ..render import markdown as md

# The seed's bearing (Waumans et al. 2011, Table 2, design values; stabkit.examples.waumans2011)
R = waumans2011.WAVE["diameter"] / 2        # journal radius r [m]
L = waumans2011.WAVE["length"]              # bearing length [m]
C = waumans2011.WAVE["clearance"]           # radial clearance [m]
AW = waumans2011.WAVE["amplitude"]          # wave amplitude a_w [m]
WAVES = waumans2011.WAVE["waves"]           # section angle 120 deg
GROOVE = waumans2011.WAVE["groove_width"]   # [rad]
PA = waumans2011.AMBIENT_PRESSURE           # ambient pressure [Pa]
AIR = Gas.air()     # 20 C
MU = AIR.viscosity
ROTOR = waumans2011.MASS_PER_BEARING        # half of the seed's 6.67 g rotor [kg]
GRAVITY = 9.81

# The paper's predictions (section 3.2 and 4.3) and its Table 3 rows with whirl
PAPER_KII_500, PAPER_KIJ_500 = waumans2011.PAPER_K500
PAPER_KII_150 = waumans2011.PAPER_KII
PAPER_TABLE3 = [(k, waumans2011.oil_label(cst), n, f) for k, cst, n, f in waumans2011.TABLE3
                if n is not None]

STUDY_GRIDS = [(36, 6), (72, 12), (144, 24), (288, 48)]
GRIDS = STUDY_GRIDS + ([tuple(DEFAULT_GRID)] if tuple(DEFAULT_GRID) not in STUDY_GRIDS
                       else [])
READINGS = (0.0, 0.5, 1.0)
CHOSEN = 1.0


# ----------------------------------------------------------------------------- helpers

def rpm(n: float) -> float:
    """rpm -> rad/s."""
    return n * np.pi / 30.0


def g_str(x: float, n: int = 4) -> str:
    if x is None or not np.isfinite(x):
        return "n/a"
    return f"{x:.{n}g}"


def pct(x: float, nd: int = 2) -> str:
    if x is None or not np.isfinite(x):
        return "n/a"
    return f"{100 * x:.{nd}f} %"


def spct(x: float, nd: int = 1) -> str:
    """Signed percentage."""
    return f"{100 * x:+.{nd}f} %"


def table(header: list[str], rows: list[list[str]]) -> list[str]:
    """Markdown table; a "|" inside a cell (absolute values) is escaped."""
    def esc(cell: str) -> str:
        return cell.replace("|", "\\|")

    out = ["| " + " | ".join(map(esc, header)) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(map(esc, r)) + " |" for r in rows]
    return out


def grid_name(grid, tag: bool = False) -> str:
    mark = " (default)" if tag and tuple(grid) == tuple(DEFAULT_GRID) else ""
    return f"{grid[0]} x {grid[1]}{mark}"


def fmt_rpm(n: float) -> str:
    """Speed with a thin space as thousands separator."""
    return f"{n:,.0f}".replace(",", " ")


def sci(x: float) -> str:
    return f"{x:.1e}"




def wave(groove_position: float = CHOSEN, clearance: float = C) -> BearingGeometry:
    """The seed's wave bearing (Table 2) with its grooves at ``groove_position``."""
    return waumans2011.wave_geometry(groove_position, clearance)


def wave_without_grooves() -> BearingGeometry:
    """The same wave profile with no relief grooves (the diverging film kept)."""
    return BearingGeometry(L, 2 * R, C, (Lobe(0.0, 2 * np.pi, wave_amplitude=AW / C,
                                              waves=WAVES),), name="wave, no grooves")


def iso(Z: np.ndarray, nu: float) -> dict:
    """k_ii, k_ij, c_ii, c_ij of an impedance at whirl frequency nu [rad/s], and the
    anisotropy (largest deviation from the isotropic form over the largest entry)."""
    f = FilmCoefficients(Z.real, Z.imag / nu, speed=1.0)
    K, Cm = Z.real, Z.imag / nu
    an = max(max(abs(K[0, 0] - K[1, 1]), abs(K[0, 1] + K[1, 0])) / np.abs(K).max(),
             max(abs(Cm[0, 0] - Cm[1, 1]), abs(Cm[0, 1] + Cm[1, 0])) / np.abs(Cm).max())
    return dict(kii=f.k_direct, kij=f.k_cross, cii=f.c_direct, cij=f.c_cross, aniso=an)


def observed_order(f: list[float]):
    """p = log2(|f1 - f2| / |f2 - f3|) from the three finest values, whether it is clean
    (monotone, 0.8 <= p <= 3.5), and the Richardson estimate (finest value otherwise)."""
    f1, f2, f3 = f[-3:]
    d12, d23 = f1 - f2, f2 - f3
    if d23 == 0 or d12 == 0:
        return float("nan"), False, f3
    p = float(np.log2(abs(d12) / abs(d23)))
    clean = (d12 * d23 > 0) and 0.8 <= p <= 3.5
    return p, clean, (f3 - d23 / (2 ** p - 1) if clean else f3)


def gas_solve(problem: GasFilmProblem, e) -> tuple:
    """GasFilmProblem.solve; when it raises ConvergenceError, the solver's own Newton
    (same equations and Jacobian) with the tolerance 1e-9 instead of 1e-11. Returns the
    solution and the public solve's error message (None when it worked)."""
    try:
        return problem.solve(*e), None
    except ConvergenceError as exc:
        state = GasFilmState(problem, np.asarray(e, dtype=float))
        P, its, res = state.newton(problem.bearing_number, None, tol=1e-9)
        if P is None:
            raise
        state.set_solution(P)
        return state.solution(0.0, its, res), str(exc)


# ----------------------------------------------------------------------------- 1. theory

def first_order(save) -> tuple[list[str], dict]:
    import matplotlib.pyplot as plt

    ratios = np.array([0.0, 0.5, 1.0])
    lams = (0.1, 1.0, 5.0, 20.0)
    cases = []
    for ell in (1.0, 0.5):
        g = BearingGeometry.plain(ell * 2 * R, 2 * R, C)
        scale = PA * R * ell * 2 * R / C
        for lam in lams:
            w = lam * PA * C ** 2 / (6 * MU * R ** 2)
            ref = first_order_gas_bearing(lam, ell, ratios)
            Zref = (ref.K + 1j * ratios[:, None, None] * ref.C) * scale
            errs = []
            for grid in GRIDS:
                pr = GasFilmProblem(g, MU, w, PA, *grid)
                Z = pr.solve(0.0, 0.0).state.impedance(ratios)
                errs.append(float(np.abs(Z - Zref).max() / np.abs(Zref).max()))
            half = first_order_gas_bearing(lam, ell, 0.5)
            cases.append(dict(ell=ell, lam=lam, errs=errs, half=half))
    n = len(STUDY_GRIDS)
    rows = []
    for c in cases:
        e = c["errs"]
        orders = [np.log2(e[k] / e[k + 1]) for k in range(n - 1)]
        h = c["half"]
        rows.append([f"{c['ell']:g}", f"{c['lam']:g}",
                     f"{float(h.k_direct):.4f} ; {float(h.k_cross):.4f} ; "
                     f"{float(h.c_direct):.4f} ; {float(h.c_cross):.4f}"]
                    + [pct(x, 3) for x in e] + [f"{p:.2f}" for p in orders])
    header = (["L/D", "Λ", "theory at ν/ω = 0.5: k_d ; k_c ; c_d ; c_c"]
              + [f"err {grid_name(g, True)}" for g in GRIDS]
              + [f"p {STUDY_GRIDS[k][0]}→{STUDY_GRIDS[k + 1][0]}" for k in range(n - 1)])
    all_e = np.array([c["errs"] for c in cases])
    i144, i72 = GRIDS.index((144, 24)), GRIDS.index((72, 12))
    idef = GRIDS.index(tuple(DEFAULT_GRID))
    last_p = [np.log2(c["errs"][n - 2] / c["errs"][n - 1]) for c in cases]
    worst = cases[int(np.argmax(all_e[:, idef]))]
    lo_rows = [k for k, c in enumerate(cases) if c["lam"] <= 5]
    hi_rows = [k for k, c in enumerate(cases) if c["lam"] > 5]
    out = ["## 1. First-order theory: the centred plain bearing", "",
           "`first_order_gas_bearing(Lambda, L/D, whirl_ratio)` (docs/gas-first-order.md) is "
           "the exact eps -> 0 limit of the isothermal Reynolds equation; the solver's "
           "`impedance` at the centred journal is that limit of the discrete equations, so "
           "the difference is the discretisation error alone. Plain bore of radius 3 mm and "
           "clearance 10 µm in air (the numbers are dimensionless; the speed sets Λ), whirl "
           "ratios ν/ω = 0, 0.5 and 1 together. Error: max over the three whirl ratios and "
           "the four entries of |Z - Z_theory|, over the largest |Z_theory| entry. Observed "
           "order p = log2(err_coarse / err_fine) between successive ladder grids (each "
           "halves both spacings). The theory columns give K c / (p_a R L) and "
           "C c ω / (p_a R L) in the inertial frame (k_d, k_c: direct and cross-coupled "
           "stiffness; c_d, c_c: damping) as a scale.", ""]
    out += table(header, rows) + [""]
    out += [f"The error falls as the square of the grid spacing: the order between the two "
            f"finest grids is {min(last_p):.2f} to {max(last_p):.2f}; on "
            f"{grid_name((144, 24))} the error is at most {pct(all_e[:, i144].max(), 3)} "
            f"(the test's 0.5 % bound), on {grid_name((288, 48))} at most "
            f"{pct(all_e[:, n - 1].max(), 3)}. Λ = 20 converges more slowly on the coarse "
            f"grids (cell Peclet number Λ Δθ up to {20 * 2 * np.pi / 36:.1f} on 36 cells) "
            "but reaches the same order.",
            "",
            f"The default grid {grid_name(DEFAULT_GRID)} is within "
            f"{pct(all_e[:, idef].max(), 3)} everywhere (worst at L/D = {worst['ell']:g}, "
            f"Λ = {worst['lam']:g}). Where Λ <= 5 it is no better than "
            f"{grid_name((72, 12))} ({pct(all_e[lo_rows, idef].min(), 3)} to "
            f"{pct(all_e[lo_rows, idef].max(), 3)} against "
            f"{pct(all_e[lo_rows, i72].min(), 3)} to {pct(all_e[lo_rows, i72].max(), 3)}): "
            "with the same 12 axial cells, the axial spacing sets the error once the "
            "circumference is resolved. At Λ = 20, where the circumferential error "
            f"dominates, it gains ({pct(all_e[hi_rows, idef].max(), 3)} against "
            f"{pct(all_e[hi_rows, i72].max(), 3)}).", "",
            "![first-order convergence](figures/gas/first_order_convergence.png)", ""]
    fig, ax = plt.subplots(figsize=(6.2, 4.2), constrained_layout=True)
    h = np.array([STUDY_GRIDS[0][0] / g[0] for g in STUDY_GRIDS])
    for c in cases:
        ls = "-" if c["ell"] == 1.0 else "--"
        ax.loglog(h, np.array(c["errs"][:n]) * 100, ls, marker="o", ms=3,
                  color=f"C{lams.index(c['lam'])}",
                  label=f"L/D = {c['ell']:g}, Λ = {c['lam']:g}")
    ax.loglog(h, 1.2 * h ** 2, color="0.6", lw=3, alpha=0.6, label="slope 2")
    ax.invert_xaxis()
    ax.set_xlabel("grid spacing / spacing of 36 x 6 [-]")
    ax.set_ylabel("max |Z − Z_theory| / max |Z_theory| [%]")
    ax.set_title("centred plain gas bearing against the first-order theory", fontsize=10)
    ax.legend(fontsize=7, ncol=2)
    save(fig, "first_order_convergence.png")
    return out, dict(max144=float(all_e[:, i144].max()), orders=last_p,
                     max_default=float(all_e[:, idef].max()))


# ----------------------------------------------------------------------------- 2. Lambda->0

def small_lambda() -> tuple[list[str], dict]:
    g = BearingGeometry.plain(L, 2 * R, C)
    grid = tuple(DEFAULT_GRID)
    rows, failures, ratios = [], [], []
    small = 1e-6                       # whirl ratio for the damping (Im Z / nu as nu -> 0)
    for e in ((0.2, 0.1), (0.5, -0.3)):
        for lam in (0.001, 0.01, 0.1):
            w = lam * PA * C ** 2 / (6 * MU * R ** 2)
            gas = GasFilmProblem(g, MU, w, PA, *grid)
            ps = 6 * MU * w * (R / C) ** 2
            inc = ReynoldsProblem(g, MU, w, *grid, end_pressure=1e3 * ps)
            sol, msg = gas_solve(gas, e)
            if msg:
                # the residual Newton levels off at (run on with no stopping test)
                floor = GasFilmState(gas, np.asarray(e, dtype=float)).newton(lam, None,
                                                                          tol=0.0)[2]
                failures.append((lam, e, msg, floor))
            Z = sol.state.impedance([0.0, small])
            Kg, Cg = Z[0].real, Z[1].imag / (small * w)
            so, Ki, Ci = coefficients_at(inc, *e)
            errs = [float(np.abs(sol.force - so.force).max() / np.abs(so.force).max()),
                    float(np.abs(Kg - Ki).max() / np.abs(Ki).max()),
                    float(np.abs(Cg - Ci).max() / np.abs(Ci).max())]
            ratios.append([x / lam for x in errs])
            rows.append([f"({e[0]:g}, {e[1]:g})", f"{lam:g}", f"{so.load:.4g}",
                         "yes" if so.cavitated.any() else "no"]
                        + [pct(x, 3) for x in errs] + [" ; ".join(f"{x / lam:.3f}"
                                                               for x in errs)]
                        + ["public solve" if not msg else "Newton tol 1e-9 (see below)"])
    ratios = np.array(ratios)
    out = ["## 2. Λ → 0: the incompressible full film", "",
           "As Λ → 0 the gas pressure is P = 1 + Λ p̃ + O(Λ²) with p̃ the incompressible "
           "pressure in units of 6 µ ω (R/c)², and the film is full (a gas does not "
           "cavitate). Reference: `ReynoldsProblem` (the oil-film solver) with the same "
           "viscosity, speed and grid and an end pressure of 1000 · 6 µ ω (R/c)², so that "
           "no cell cavitates (column \"cavitated\"); a uniform pressure adds no force. Seed "
           f"bearing geometry as a plain bore (R = 3 mm, L = 6 mm, c = 10 µm, air), grid "
           f"{grid_name(grid)}. Errors: |F_gas - F_inc| over |F_inc|, and for the static "
           "stiffness K (gas: Re Z(0)) and the damping C (gas: Im Z(ν)/ν at ν/ω = 1e-6) "
           "the largest entry difference over the largest incompressible entry.", ""]
    out += table(["e/c", "Λ", "|F| inc. [N]", "cavitated", "force err", "K err", "C err",
                  "err / Λ (F ; K ; C)", "gas solution"], rows) + [""]
    out += [f"Every error is proportional to Λ: error / Λ stays within "
            f"{pct(np.max(np.ptp(ratios.reshape(2, 3, 3), axis=1) / ratios.reshape(2, 3, 3).mean(axis=1)), 1)} "
            "of its mean over three decades of Λ at each position, so the gas solver tends "
            "to the incompressible one with the first-order compressibility correction and "
            "no other difference (the two solvers' discretisations agree on the same grid).",
            ""]
    if failures:
        lam0, e0, msg0, _ = failures[0]
        lams = sorted({f[0] for f in failures})
        floors = [f[3] for f in failures]
        out += [f"**Solver failure at small Λ.** `GasFilmProblem.solve` raised "
                f"`ConvergenceError` at Λ = {', '.join(f'{x:g}' for x in lams)} "
                f"(e.g. at e/c = ({e0[0]:g}, {e0[1]:g}): \"{msg0}\"). Newton converges, but "
                "its residual (relative to the Couette flux Λ H Δζ) levels off at "
                f"{min(floors):.2g} to {max(floors):.2g} at Λ = {lam0:g} (50 iterations "
                "with no stopping test), above the stopping test's 1e-11: with "
                "P ≈ 1 + O(Λ) the round-off of the residual relative to that scale grows "
                "like 1/Λ, and crosses 1e-11 near Λ = 1e-3 on this grid; the continuation in Λ that follows the "
                "failure starts at Λ/16, where the floor is higher still. The rows marked "
                "\"Newton tol 1e-9\" use the solver's own Newton iteration "
                "(`GasFilmState.newton`, same equations and Jacobian) with the tolerance 1e-9. "
                "Reported as a bug.", ""]
    return out, dict(failures=failures, ratio_mean=ratios.mean(axis=0))


# ----------------------------------------------------------------------------- 3. FD

def perturbation_vs_fd() -> tuple[list[str], dict]:
    w = rpm(500000)
    cases = [("plain", BearingGeometry.plain(L, 2 * R, C),
              [(0.2, -0.1), (0.5, 0.3), (0.7, 0.0)]),
             ("wave (reading 1)", wave(CHOSEN), [(0.1, 0.0), (0.2, -0.1), (0.25, 0.2)])]
    steps = (1e-4, 1e-5, 1e-6)
    rows, worst, slopes = [], {}, []
    for name, g, positions in cases:
        pr = GasFilmProblem(g, MU, w, PA, *DEFAULT_GRID)
        for e in positions:
            e = np.asarray(e, dtype=float)
            sol = pr.solve(*e)
            K = sol.state.impedance([0.0])[0].real
            errs = []
            for h in steps:
                Kfd = np.zeros((2, 2))
                for k in range(2):
                    d = np.zeros(2)
                    d[k] = h
                    fp = pr.solve(*(e + d), start=sol.state.P).force
                    fm = pr.solve(*(e - d), start=sol.state.P).force
                    Kfd[:, k] = -(fp - fm) / (2 * h * C)
                errs.append(float(np.abs(K - Kfd).max() / np.abs(Kfd).max()))
            worst[name] = max(worst.get(name, 0.0), min(errs))
            slopes.append(np.log10(errs[0] / errs[1]))
            rows.append([name, f"({e[0]:g}, {e[1]:g})", f"{np.hypot(*e):.3f}",
                         f"{sol.load:.4g}"]
                        + [f"{x * 1e-6:.4f}" for x in K.ravel()]
                        + [sci(x) for x in errs])
    out = ["## 3. Perturbation against finite differences of the nonlinear force", "",
           "Static stiffness (whirl ratio 0) at eccentric positions, 500 000 rpm "
           f"(Λ = {GasFilmProblem(BearingGeometry.plain(L, 2 * R, C), MU, w, PA).bearing_number:.3f}), "
           f"grid {grid_name(DEFAULT_GRID)}: K = Re Z(0) from the linear perturbation of the "
           "discrete equations, against central differences of the nonlinear film force "
           "with steps h c in x and y (each solve from the unperturbed pressure). Error: "
           "largest entry difference over the largest FD entry (relative, not in per "
           "cent). The truncation error of the central difference falls as h²; the "
           "round-off of the force (Newton tolerance 1e-11) grows as 1/h.", ""]
    out += table(["bearing", "e/c", "eps", "|F| [N]", "Kxx [N/µm]", "Kxy", "Kyx", "Kyy"]
                 + [f"err h = {h:g}" for h in steps], rows) + [""]
    out += ["The perturbation is the derivative of the nonlinear force to "
            + " and ".join(f"{sci(v)} ({k})" for k, v in worst.items())
            + f" (relative, best step), far inside the test's 0.5 %. From h = 1e-4 to 1e-5 "
            f"the difference falls by 10^{min(slopes):.2f} to 10^{max(slopes):.2f}, the h² "
            "of the truncation error, so the perturbation is the exact derivative of the "
            "discrete force. Only the static (ν = 0) perturbation can be checked this way; "
            "at a whirl frequency the test suite integrates the nonlinear film in time "
            "(`transient_forces`, BDF2) under a small harmonic motion and recovers K(ν) and "
            "C(ν) within 1 % (tests/test_gas_film.py), and section 1 checks the whirl-ratio "
            "dependence against the theory.", ""]
    return out, worst


# ----------------------------------------------------------------------------- 4. seed

def seed_readings() -> tuple[list[str], dict]:
    w5, w15 = rpm(500000), rpm(150000)
    res = {}
    rows = []
    cases = [(f"{gp:g}", wave(gp)) for gp in READINGS] + [("no grooves",
                                                            wave_without_grooves())]
    for label, g in cases:
        b = JournalBearing(g, AIR, ambient_pressure=PA)
        sol5 = b.solve((0.0, 0.0), w5)
        Z5 = sol5.state.impedance([0.5])[0]
        Z15 = b.impedance(w15, [0.5], eccentricity=(0.0, 0.0))[0]
        d = iso(Z5, 0.5 * w5)
        d["kii150"] = iso(Z15, 0.5 * w15)["kii"]
        d["power"] = sol5.power_loss
        d["cells"] = sol5.mesh.n_theta
        res[label] = d
    base_power = res["no grooves"]["power"]
    for label, d in res.items():
        dev = (f"{spct(d['kii'] / PAPER_KII_500 - 1)} ; {spct(d['kij'] / PAPER_KIJ_500 - 1)}"
               f" ; {spct(d['kii150'] / PAPER_KII_150 - 1)}")
        d["eff"] = d["cii"] - d["kij"] / (0.5 * w5)
        rows.append([label, f"{d['kii'] * 1e-6:.4f}", f"{d['kij'] * 1e-6:.4f}",
                     f"{d['kij'] / d['kii']:.3f}", f"{d['cii']:.3f}", f"{d['cij']:.3f}",
                     f"{d['eff']:+.3f}",
                     f"{d['kii150'] * 1e-6:.4f}", dev, f"{d['power']:.3f}",
                     spct(d["power"] / base_power - 1), f"{d['aniso']:.1e}"])
    rows.append(["paper (sect. 3.2, 4.3)", f"{PAPER_KII_500 * 1e-6:g}",
                 f"{PAPER_KIJ_500 * 1e-6:g}", f"{PAPER_KIJ_500 / PAPER_KII_500:.3f}", "–",
                 "–", "–", f"{PAPER_KII_150 * 1e-6:g}", "", "", "ca −20 %", ""])
    # clearance tolerance of the as-built bushes (Table 2: c = 10 +- 2 um)
    sens = []
    for c in (8e-6, 10e-6, 12e-6):
        b = JournalBearing(wave(CHOSEN, clearance=c), AIR, ambient_pressure=PA)
        d5 = iso(b.impedance(w5, [0.5], eccentricity=(0.0, 0.0))[0], 0.5 * w5)
        d15 = iso(b.impedance(w15, [0.5], eccentricity=(0.0, 0.0))[0], 0.5 * w15)
        sens.append([f"{c * 1e6:g}", f"{d5['kii'] * 1e-6:.4f}", f"{d5['kij'] * 1e-6:.4f}",
                     f"{d15['kii'] * 1e-6:.4f}"])
    lam5 = GasFilmProblem(wave(), MU, w5, PA).bearing_number
    lam15 = GasFilmProblem(wave(), MU, w15, PA).bearing_number
    ch = res[f"{CHOSEN:g}"]
    ng = res["no grooves"]
    groove_power = MU * (w5 * R) ** 2 * R * GROOVE * L / 100e-6 * WAVES
    devs = {k: max(abs(d["kii"] / PAPER_KII_500 - 1), abs(d["kij"] / PAPER_KIJ_500 - 1),
                   abs(d["kii150"] / PAPER_KII_150 - 1))
            for k, d in res.items() if k != "no grooves"}
    out = ["## 4. The seed's wave bearing (Waumans et al. 2011)", "",
           "Table 2 design values: r = 3 mm, L = 6 mm, c = 10 µm, wave amplitude "
           "a_w = 5 µm, three waves (section angle 120 deg), relief grooves of 36 deg at "
           "ambient pressure; `BearingGeometry.wave` gives h = c + a_w cos(3 (θ − θ_max)), "
           "largest film at θ_max = 0, 120, 240 deg. Air by `Gas.air()` at 20 °C "
           f"(µ = {MU:.5g} Pa s), p_a = {PA:g} Pa: Λ = {lam5:.3f} at 500 000 rpm and "
           f"{lam15:.3f} at 150 000 rpm. Centred journal; coefficients at half-synchronous "
           "whirl ν = ω/2 (the paper's perturbation frequency), k_ii = (k_xx + k_yy)/2, "
           "k_ij = (k_xy − k_yx)/2 (positive: drives forward whirl), likewise c_ii, c_ij; "
           f"grid {grid_name(DEFAULT_GRID)} (the film, without the grooves, has "
           f"{ch['cells']} of the 144 cells).", "",
           "### 4.1 Where the grooves sit: the geometry reading", "",
           "Each 120 deg section has a 60 deg converging part (largest to smallest film, in "
           "the direction of rotation) and a 60 deg diverging part. The paper says only "
           "that the 36 deg groove is cut \"in order to induce atmospheric pressure at the "
           "diverging film sections\", which leaves 24 deg of diverging film whose place "
           "is not stated. `groove_position` places the groove in the diverging part: 0 "
           "right after the smallest film, 0.5 in the middle, 1 ending at the next largest "
           "film. The table gives the three readings and, for the claim that the grooves "
           "lower k_ij and the friction, the same wave without grooves. Deviations are "
           "from the paper's k_ii (500 000 rpm) ; k_ij (500 000 rpm) ; k_ii (150 000 rpm). "
           "Power: viscous loss of the film at 500 000 rpm (the groove's own shear, 100 µm "
           "deep, is not included) and its change from the bore without grooves. "
           "c_ii − k_ij/(ω/2): the forward effective damping at half-synchronous whirl "
           "(section 4.4).", ""]
    out += table(["groove_position", "k_ii [N/µm]", "k_ij [N/µm]", "κ = k_ij/k_ii",
                  "c_ii [N s/m]", "c_ij [N s/m]", "c_ii − k_ij/(ω/2) [N s/m]",
                  "k_ii 150 krpm [N/µm]",
                  "deviation from paper", "power [W]", "vs no grooves", "anisotropy"],
                 rows) + [""]
    best = min(devs, key=devs.get)
    out += [f"**Chosen reading: groove_position = {CHOSEN:g}** (the groove ends at the "
            "largest film; the 24 deg of diverging film left sit right after the smallest "
            "film, at the end of each land). The paper's own words point there:", "",
            "- *\"Pressure is generated by means of a series of converging film sections\"* "
            "and *\"the removal of the diverging film sections\"* (section 3.2): every "
            "reading removes 36 of the 60 deg of diverging film, but only with reading 1 "
            "is each lubricated land a converging section from its start (the diverging "
            "remainder trails the smallest film); with reading 0 or 0.5 each land would "
            "begin with 24 or 12 deg of diverging film before its converging part.",
            "- *\"The points where the bush is in contact with the clamping part will "
            "elastically deform, forming the troughs of the wave-shaped profile\"* and "
            "*\"the gap height is increased to 100 µm over a circumferential angle of "
            "36 deg by wire-EDM in order to induce atmospheric pressure at the diverging "
            "film sections\"* (section 4.2): the troughs (largest films) are the only "
            "angular features the process defines, at the clamping points, so the grooves "
            "are naturally placed from them; a groove that lies in the diverging part and "
            "is referenced to a trough ends at the trough.",
            "- The film then starts at the groove edge at ambient pressure at the largest "
            "film thickness, which is the classical feed at the largest film (the condition "
            "of Raimondi and Boyd's tables): each land is a converging wedge fed at "
            "ambient pressure from the groove before it.", "",
            "The paper does not state the groove position in so many words; this is a "
            "reading of its description, and the comparison below is how much it matters.",
            "",
            f"The numbers agree: reading {CHOSEN:g} is within "
            f"{pct(devs[f'{CHOSEN:g}'], 1)} of all three of the paper's values (κ = "
            f"{ch['kij'] / ch['kii']:.3f} against 0.163), reading 0.5 is within "
            f"{pct(devs['0.5'], 1)} (its k_ii at 150 000 rpm is the one off) and reading 0 "
            f"within {pct(devs['0'], 1)}; the best is reading {best}. The agreement at "
            "500 000 rpm does not by itself single out reading 1 against 0.5 (both within "
            "a few per cent, well inside what the as-built tolerance c = 10 ± 2 µm moves, "
            "below); the 150 000 rpm value does.", "",
            "Against the same wave without grooves: " + (
                "the grooves lower k_ij, as the paper says "
                f"({spct(ch['kij'] / ng['kij'] - 1)}). "
                if ch["kij"] < ng["kij"] else
                f"the grooves do **not** lower k_ij here ({ng['kij'] * 1e-6:.4f} → "
                f"{ch['kij'] * 1e-6:.4f} N/µm, {spct(ch['kij'] / ng['kij'] - 1)}; κ "
                f"{ng['kij'] / ng['kii']:.3f} → {ch['kij'] / ch['kii']:.3f}), and the "
                f"forward effective damping at ω/2 drops from {ng['eff']:+.3f} to "
                f"{ch['eff']:+.3f} N s/m. The paper's \"significantly lower "
                "cross-coupled stiffness\" is a comparison with the lobed and wave "
                "geometries of its references [26, 27], not with this profile without "
                "grooves, so this is no contradiction of the paper; and the coefficients "
                "at ω/2 alone do not decide stability: section 6 shows the grooved "
                "bearing far more stable than the one without grooves. ")
            + f"The friction falls (power "
            f"{spct(ch['power'] / base_power - 1)} against the paper's \"ca 20 %\"; the "
            f"Couette shear of the three 100 µm deep grooves, 3 µ (ωR)² R θ_g L / h_g = "
            f"{groove_power:.3f} W, would make it "
            f"{spct((ch['power'] + groove_power) / base_power - 1)}). The centred film is "
            "isotropic up to the anisotropy column: readings 0 and 0.5 put a groove across "
            "θ = 0, where the grid's segments are cut, so their three lands get slightly "
            "different cells.", "",
            "Clearance tolerance of the as-built bushes (Table 2, c = 10 ± 2 µm, a_w = 5 µm "
            f"kept), reading {CHOSEN:g}:", ""]
    out += table(["c [µm]", "k_ii 500 krpm [N/µm]", "k_ij 500 krpm [N/µm]",
                  "k_ii 150 krpm [N/µm]"], sens) + [""]
    return out, dict(res=res, devs=devs)


def seed_figures(save) -> list[str]:
    import matplotlib.pyplot as plt

    w5 = rpm(500000)
    grid = (288, 24)
    pr = GasFilmProblem(wave(CHOSEN), MU, w5, PA, *grid)
    sol = pr.solve(0.0, 0.0)
    fig, ax = plt.subplots(figsize=(7.5, 3.8), constrained_layout=True)
    sol.plot(ax)
    for gr in wave(CHOSEN).grooves:
        a = np.degrees(gr.center - gr.width / 2) % 360
        ax.axvspan(a, a + np.degrees(gr.width), facecolor="white", edgecolor="0.3",
                   hatch="//", lw=0.5)
    ax.set_title(f"wave bearing (groove_position = {CHOSEN:g}), centred, 500 000 rpm, "
                 f"Λ = {sol.bearing_number:.3g}, grid {grid[0]} x {grid[1]} "
                 "(hatched: relief grooves)", fontsize=9)
    save(fig, "wave_pressure_500krpm.png")
    pmax = (sol.pressure.max() - PA) / PA
    pmin = (sol.pressure.min() - PA) / PA
    i_max = np.unravel_index(np.argmax(sol.pressure), sol.pressure.shape)[0]
    i_min = np.unravel_index(np.argmin(sol.pressure), sol.pressure.shape)[0]
    th_max = np.degrees(sol.mesh.theta[i_max]) % (360 / WAVES)
    th_min = np.degrees(sol.mesh.theta[i_min]) % (360 / WAVES)
    # film thickness
    th = np.linspace(0, 2 * np.pi, 1441)
    g1 = wave(CHOSEN)
    h = g1.film_thickness(th, np.zeros(th.size, dtype=int), 0.0, 0.0) * C * 1e6
    fig, ax = plt.subplots(figsize=(7.5, 3.6), constrained_layout=True)
    ax.plot(np.degrees(th), h, color="k", lw=1.2, label="h(θ), centred")
    styles = {0.0: (0.5, "0.75"), 0.5: (1.5, "0.5"), 1.0: (2.5, "k")}
    for gp in READINGS:
        y, col = styles[gp]
        for k, gr in enumerate(wave(gp).grooves):
            a = np.degrees(gr.center - gr.width / 2) % 360
            ax.plot([a, a + np.degrees(gr.width)], [y, y], color=col, lw=5,
                    solid_capstyle="butt",
                    label=f"grooves, groove_position = {gp:g}" if k == 0 else None)
            if gp == CHOSEN:
                ax.axvspan(a, a + np.degrees(gr.width), color="0.85", zorder=0)
    for k in range(WAVES):
        ax.annotate("largest film", (120 * k, 15.2), fontsize=7, ha="center")
        ax.annotate("smallest", (120 * k + 60, 4.2), fontsize=7, ha="center")
    ax.annotate("", xy=(215, 17.3), xytext=(145, 17.3),
                arrowprops=dict(arrowstyle="->", color="0.3"))
    ax.text(160, 17.7, "rotation", fontsize=7, color="0.3")
    ax.set_xlim(0, 360)
    ax.set_ylim(0, 22)
    ax.set_xticks(np.arange(0, 361, 60))
    ax.set_xlabel("θ from +x in the direction of rotation [deg]")
    ax.set_ylabel("film thickness [µm]")
    ax.set_title("wave profile c + a_w cos 3θ (c = 10 µm, a_w = 5 µm), 36 deg grooves "
                 f"(shaded: chosen reading {CHOSEN:g})", fontsize=9)
    ax.legend(fontsize=7, loc="upper center", ncol=4, frameon=False)
    save(fig, "wave_film_thickness.png")
    return ["### 4.2 Pressure field and film thickness", "",
            f"Centred journal at 500 000 rpm on reading {CHOSEN:g} (grid {grid[0]} x "
            f"{grid[1]}): the largest pressure is {pmax:.3f} p_a above ambient at "
            f"θ = {th_max:.1f} deg (and 120, 240 deg on), {60 - th_max:.1f} deg "
            f"before the smallest film; the lowest is {pmin:+.4f} p_a, at θ = "
            f"{th_min:.1f} deg (and 120, 240 deg on)"
            + (", in the diverging film left after the smallest film (60 to 84 deg). "
               if 60 < th_min < 84 else ". ")
            +
            "Each land starts at ambient pressure at its groove edge. "
            "`GasFilmSolution.plot` contours the lubricated cells only and "
            "interpolates across the grooves; the hatched bands mark the grooves, where the "
            "pressure is ambient.", "",
            "![pressure field](figures/gas/wave_pressure_500krpm.png)", "",
            "![film thickness](figures/gas/wave_film_thickness.png)", ""]


def seed_convergence() -> tuple[list[str], dict]:
    w5, w15 = rpm(500000), rpm(150000)
    vals = []
    for grid in GRIDS:
        pr5 = GasFilmProblem(wave(CHOSEN), MU, w5, PA, *grid)
        pr15 = GasFilmProblem(wave(CHOSEN), MU, w15, PA, *grid)
        d = iso(pr5.solve(0.0, 0.0).state.impedance([0.5])[0], 0.5 * w5)
        d["kii150"] = iso(pr15.solve(0.0, 0.0).state.impedance([0.5])[0], 0.5 * w15)["kii"]
        vals.append(d)
    n = len(STUDY_GRIDS)
    names = [("kii", "k_ii [N/µm]", 1e-6), ("kij", "k_ij [N/µm]", 1e-6),
             ("cii", "c_ii [N s/m]", 1.0), ("cij", "c_ij [N s/m]", 1.0),
             ("kii150", "k_ii 150 krpm [N/µm]", 1e-6)]
    rows, summary = [], {}
    for key, label, unit in names:
        f_all = [v[key] for v in vals]
        p, clean, ref = observed_order(f_all[:n])
        errs = [abs(x - ref) / abs(ref) for x in f_all]
        cells = [pct(e) for e in errs]
        if not clean:
            cells[n - 1] = "(ref.)"
        rows.append([label] + [f"{x * unit:.5g}" for x in f_all]
                    + [f"{p:.2f}" if np.isfinite(p) else "n/a",
                       ("Richardson " if clean else "finest ") + f"{ref * unit:.5g}"] + cells)
        summary[key] = dict(p=p, clean=clean, ref=ref, errs=errs)
    idef = GRIDS.index(tuple(DEFAULT_GRID))
    worst_def = max(s["errs"][idef] for s in summary.values())
    ps = [s["p"] for s in summary.values()]
    out = ["### 4.3 Grid convergence (reading 1, 500 000 rpm, ν = ω/2)", "",
           "Grid ladder as in section 1 plus the default grid; observed order "
           "p = log2(|f1 − f2| / |f2 − f3|) from the three finest grids, Richardson "
           "reference f3 + (f3 − f2)/(2^p − 1) where the values are monotone with "
           "0.8 <= p <= 3.5 (else the finest grid). Errors relative to the reference.", ""]
    out += table(["quantity"] + [grid_name(g, True) for g in GRIDS] + ["p", "reference"]
                 + [f"err {grid_name(g, True)}" for g in GRIDS], rows) + [""]
    out += [f"Orders {min(ps):.2f} to {max(ps):.2f}; the default grid is within "
            f"{pct(worst_def)} of the converged coefficients, so the differences between "
            "readings in section 4.1 (several per cent) are not grid effects. Against the "
            f"converged values the paper's k_ii = 0.472 and k_ij = 0.077 N/µm differ by "
            f"{spct(PAPER_KII_500 / summary['kii']['ref'] - 1)} and "
            f"{spct(PAPER_KIJ_500 / summary['kij']['ref'] - 1)}, its 0.17 N/µm at "
            f"150 000 rpm by {spct(PAPER_KII_150 / summary['kii150']['ref'] - 1)} (the "
            "paper prints two or three digits).", ""]
    return out, summary


def seed_whirl(save) -> tuple[list[str], dict]:
    import matplotlib.pyplot as plt

    b = JournalBearing(wave(CHOSEN), AIR, ambient_pressure=PA)
    r = np.linspace(0.0, 2.0, 81)
    r[0] = 1e-4                                    # C = Im Z / nu at nu -> 0
    out_d = {}
    for n_rpm in (500000, 150000):
        w = rpm(n_rpm)
        Z = b.impedance(w, r, eccentricity=(0.0, 0.0))
        out_d[n_rpm] = [iso(Z[k], r[k] * w) for k in range(r.size)]
    d5 = out_d[500000]
    pick = [0, 10, 20, 40, 60, 80]
    w5 = rpm(500000)
    eff = np.array([d5[k]["cii"] - d5[k]["kij"] / (r[k] * w5) for k in range(r.size)])
    rows = [[("→0" if k == 0 else f"{r[k]:g}"), f"{d5[k]['kii'] * 1e-6:.4f}",
             f"{d5[k]['kij'] * 1e-6:.4f}", f"{d5[k]['cii']:.3f}", f"{d5[k]['cij']:.3f}",
             ("–" if k == 0 else f"{eff[k]:.3f}")]
            for k in pick]
    j = int(np.flatnonzero((eff[1:-1] < 0) & (eff[2:] >= 0))[0]) + 1
    cross = float(r[j] - eff[j] * (r[j + 1] - r[j]) / (eff[j + 1] - eff[j]))
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
    for n_rpm, ls in ((500000, "-"), (150000, "--")):
        d = out_d[n_rpm]
        for key, lab, ax, col in (("kii", "k_ii", axes[0], "k"), ("kij", "k_ij", axes[0], "0.5"),
                                  ("cii", "c_ii", axes[1], "k"), ("cij", "c_ij", axes[1], "0.5")):
            scale = 1e-6 if key.startswith("k") else 1.0
            ax.plot(r, [x[key] * scale for x in d], ls, color=col,
                    label=f"{lab}, {n_rpm // 1000} krpm")
    axes[0].set_ylabel("stiffness [N/µm]")
    axes[1].set_ylabel("damping [N s/m]")
    for ax in axes:
        ax.axhline(0, color="0.7", lw=0.6)
        ax.axvline(0.5, color="0.8", lw=0.6, ls=":")
        ax.set_xlabel("whirl ratio ν/ω [-]")
        ax.legend(fontsize=7)
    axes[0].set_title(f"wave bearing, reading {CHOSEN:g}, centred: K(ν)", fontsize=9)
    axes[1].set_title("C(ν): the damping falls at high frequency", fontsize=9)
    save(fig, "wave_coefficients_whirl.png")
    c05 = d5[20]["cii"]
    out = ["### 4.4 Coefficients against whirl frequency (500 000 rpm)", "",
           f"Reading {CHOSEN:g}, centred, default grid. The last column is the forward "
           "effective damping c_ii − k_ij/ν: a forward circular whirl at ν is damped by the "
           "film only where it is positive. For the plain bearing it vanishes exactly at "
           f"ν = ω/2 (gas-first-order.md); for this wave bearing it crosses zero at "
           f"ν/ω = {cross:.3f} (linear interpolation on steps of 0.025), so a forward "
           "whirl below about half speed draws energy from the film and the rotor must "
           "bring its own damping or whirl above that ratio.", ""]
    out += table(["ν/ω", "k_ii [N/µm]", "k_ij [N/µm]", "c_ii [N s/m]", "c_ij [N s/m]",
                  "c_ii − k_ij/ν [N s/m]"], rows) + [""]
    out += [f"The direct stiffness rises with frequency ({d5[0]['kii'] * 1e-6:.3f} → "
            f"{d5[-1]['kii'] * 1e-6:.3f} N/µm from ν → 0 to ν = 2ω: the gas is trapped "
            f"and acts as a spring) while the direct damping falls from "
            f"{d5[0]['cii']:.3f} to {d5[-1]['cii']:.3f} N s/m ({d5[-1]['cii'] / c05:.2f} "
            "of its value at ν = ω/2), the vanishing gas-film damping at high perturbation "
            "frequency of the paper's section 2.3.", "",
            "![coefficients against whirl ratio](figures/gas/wave_coefficients_whirl.png)",
            ""]
    return out, dict(c_ratio=d5[-1]["cii"] / c05, cross=cross)


# ----------------------------------------------------------------------------- 5. model

def rational_model(save) -> tuple[list[str], dict]:
    import matplotlib.pyplot as plt

    b = JournalBearing(wave(CHOSEN), AIR, ambient_pressure=PA)
    rows, res = [], {}
    dense = np.linspace(0.0, 2.0, 201)
    beyond = np.linspace(2.0, 4.0, 41)
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.4), constrained_layout=True)
    for i, n_rpm in enumerate((150000, 500000)):
        w = rpm(n_rpm)
        t = time.perf_counter()
        model = b.impedance_model(w, eccentricity=(0.0, 0.0))
        t_fit = time.perf_counter() - t
        fr = model.frequencies / w
        pos = fr[fr > 0]
        mids = np.concatenate([[pos[0] / 2], np.sqrt(pos[:-1] * pos[1:])])
        Zm = b.impedance(w, mids, eccentricity=(0.0, 0.0))
        Zd = b.impedance(w, dense, eccentricity=(0.0, 0.0))
        Zb = b.impedance(w, beyond, eccentricity=(0.0, 0.0))
        sc = np.abs(b.impedance(w, fr, eccentricity=(0.0, 0.0))).max()
        e_mid = float(np.abs(model(mids * w) - Zm).max() / sc)
        e_dense = float(np.abs(model(dense * w) - Zd).max() / sc)
        e_beyond = float(np.abs(model(beyond * w) - Zb).max() / sc)
        big = float(np.abs(model.A).max() / sc) if model.A.size else 0.0
        p = np.sort(model.poles / w)
        sep = float(np.min(np.diff(p) / p[1:])) if p.size > 1 else float("nan")
        res[n_rpm] = dict(model=model, err=model.fit_error, n=model.poles.size,
                          mid=e_mid, dense=e_dense, beyond=e_beyond, big=big, sep=sep,
                          poles=p, t=t_fit)
        rows.append([f"{n_rpm:,}".replace(",", " "), f"{model.poles.size}",
                     ", ".join(f"{x:.4g}" for x in p), pct(model.fit_error, 3),
                     pct(e_mid, 3), pct(e_dense, 3), pct(e_beyond, 2), f"{big:.3g}",
                     f"{sep:.2g}" if np.isfinite(sep) else "–"])
        # figure
        for j, (part, lab) in enumerate(((np.real, "Re Z = K"), (np.imag, "Im Z = ν C"))):
            ax = axes[i, j]
            Zfine = model(dense * w)
            for (a, bb), name, col in (((0, 0), "xx", "k"), ((0, 1), "xy", "0.5")):
                ax.plot(dense, part(Zd[:, a, bb]) * 1e-6, color=col, lw=2.2, alpha=0.45,
                        label=f"{lab}_{name}, computed")
                ax.plot(dense, part(Zfine[:, a, bb]) * 1e-6, "--", color=col, lw=1,
                        label=f"{lab}_{name}, rational model")
                Zf = b.impedance(w, fr, eccentricity=(0.0, 0.0))
                ax.plot(fr, part(Zf[:, a, bb]) * 1e-6, "o", color=col, ms=3,
                        label="fitted points" if name == "xx" else None)
            ax.set_xlabel("whirl ratio ν/ω [-]")
            ax.set_ylabel("[N/µm]")
            ax.set_title(f"{n_rpm // 1000} krpm: {lab} ({model.poles.size} Maxwell "
                         "elements)", fontsize=9)
            ax.legend(fontsize=6)
    save(fig, "rational_model.png")
    # the 500 000 rpm fit with a given number of elements (same data, same optimiser)
    w5 = rpm(500000)
    fr5 = res[500000]["model"].frequencies
    Z5 = b.impedance(w5, fr5 / w5, eccentricity=(0.0, 0.0))
    sc5 = np.abs(Z5).max()
    n_rows, by_n = [], {}
    for n_el in range(1, 5):
        f = fit_impedance(fr5, Z5, tol=0.0, max_elements=n_el)
        p = np.sort(f.poles / w5)
        gap = float(np.min(np.diff(p) / p[1:])) if p.size > 1 else float("nan")
        by_n[n_el] = dict(err=f.fit_error, big=float(np.abs(f.A).max() / sc5), gap=gap)
        n_rows.append([f"{f.poles.size}", ", ".join(f"{x:.4g}" for x in p),
                       pct(f.fit_error, 4), f"{by_n[n_el]['big']:.3g}",
                       f"{gap:.2g}" if np.isfinite(gap) else "–"])
    out = ["## 5. The rational film model", "",
           "`JournalBearing.impedance_model(speed, eccentricity=(0, 0))` (defaults: "
           "whirl ratios 0 and 16 log-spaced from 0.05 to 2, target fit error 2e-3; "
           "rates at least 5 % apart) fits "
           "Z(s) = A0 + Σ A_k s / (s + p_k) to the computed impedance of reading 1 "
           "(default grid). Errors: largest entry error over the largest |Z| of the "
           "fitted data; \"between\" at the geometric midpoints of consecutive fitted "
           "ratios (and at 0.025); \"dense\" on 201 ratios from 0 to 2; \"beyond\" on "
           "ratios 2 to 4, outside the fitted range. The last two columns are the largest "
           "residue |A_k| over the largest |Z| and the smallest relative gap between poles.",
           ""]
    out += table(["speed [rpm]", "elements", "poles p_k / ω", "fit error", "between",
                  "dense 0–2", "beyond 2–4", "max |A_k| / max |Z|", "min pole gap"],
                 rows) + [""]
    r5 = res[500000]
    out += [f"Both fits meet the target on the data and between them (largest "
            f"{pct(max(r['mid'] for r in res.values()), 3)}), and the model stays within "
            f"{pct(max(r['beyond'] for r in res.values()), 2)} up to twice the fitted "
            "range.", ""]
    if r5["big"] > 100:
        out += [f"**Ill-conditioned fit at 500 000 rpm.** The {r5['n']}-element model has "
                f"poles {', '.join(f'{x:.4g}' for x in r5['poles'])} ω: some are nearly "
                f"coincident (relative gap {r5['sep']:.2g}) and their residues are "
                f"{r5['big']:.3g} times the largest |Z|, of alternating sign, cancelling to "
                "the small remainder. The optimiser is building a double pole (a term "
                "s/(s + p)², which the real-pole Maxwell form can only approach as a limit) "
                "out of near-equal real poles. The model is accurate as a function, and "
                "its eigenvalues agree with the iterated method at that speed (section 6), "
                "but the residues are not physical element stiffnesses and the realisation "
                "loses about "
                f"{np.log10(r5['big']):.0f} digits to cancellation. The default target "
                "1e-3 is what pushes the fit past the well-conditioned two-element model "
                f"(fit error {pct(by_n[2]['err'], 3)}, residues {by_n[2]['big']:.2g} of "
                "|Z|). The docstring of `impedance_model` says three elements fit the "
                f"seed's wave bearing to 0.1 %; here three give {pct(by_n[3]['err'], 4)}, "
                "just above the target, with near-coincident poles already, and the fit "
                f"goes on to {r5['n']}. The same data with 1 to 4 elements:", ""]
        out += table(["elements", "poles p_k / ω", "fit error", "max |A_k| / max |Z|",
                      "min pole gap"], n_rows) + [""]
        out += ["Reported, not changed.", ""]
    out += ["![rational model](figures/gas/rational_model.png)", ""]
    return out, res


# ----------------------------------------------------------------------------- 6. threshold

def threshold(parts_cross: float) -> tuple[list[str], dict]:
    b = JournalBearing(wave(CHOSEN), AIR, ambient_pressure=PA)
    b_ng = JournalBearing(wave_without_grooves(), AIR, ambient_pressure=PA)
    m = ROTOR
    W = m * GRAVITY
    cache: dict = {}

    def half_film(w, Z):
        return FilmCoefficients(Z.real, Z.imag / (0.5 * w), speed=w)

    def setup(n_rpm, gravity):
        key = (n_rpm, gravity)
        if key not in cache:
            w = rpm(n_rpm)
            if gravity:
                eq = b.equilibrium((0.0, -W), w)
                state, pos = eq.solution.state, eq.eccentricity
            else:
                state, pos = b.film(w).solve(0.0, 0.0).state, np.zeros(2)
            cache[key] = (w, state, pos)
        return cache[key]

    def rational(n_rpm, gravity=False):
        w, state, pos = setup(n_rpm, gravity)
        ratios = np.concatenate([[0.0], np.geomspace(0.05, 2.0, 16)])
        model = b.impedance_model(w, eccentricity=pos, whirl_ratios=ratios)
        film = half_film(w, state.impedance([0.5])[0])
        return modal_analysis(RotorBearingSystem(m, film, film_model=model).model()
                              ).least_stable

    def iterated(n_rpm, gravity=False):
        w, state, _ = setup(n_rpm, gravity)

        def system_at(nu):
            z = state.impedance([nu / w])[0]
            return RotorBearingSystem(m, FilmCoefficients(z.real, z.imag / nu, speed=w))

        r = whirl_consistent_mode(system_at, 0.5 * w)
        return r.mode, r.iterations

    def constant_half(n_rpm, gravity=False):
        w, state, _ = setup(n_rpm, gravity)
        film = half_film(w, state.impedance([0.5])[0])
        return modal_analysis(RotorBearingSystem(m, film).model()).least_stable

    methods = [("rational film model", lambda n, gr: rational(n, gr)),
               ("iterated whirl frequency (whirl_consistent_mode)",
                lambda n, gr: iterated(n, gr)[0]),
               ("constant coefficients at ν = ω/2 (context)",
                lambda n, gr: constant_half(n, gr))]
    lo, hi = 80000.0, 300000.0
    rows, res = [], {}
    for gravity in (False, True):
        for name, fn in methods:
            growth = lambda n, fn=fn, gr=gravity: fn(n, gr).eigenvalue.real  # noqa: E731
            g_lo, g_hi = growth(lo), growth(hi)
            if g_lo * g_hi > 0:
                rows.append([name, "gravity" if gravity else "centred", "no sign change",
                             "", "", ""])
                continue
            n_t = brentq(growth, lo, hi, xtol=0.5, rtol=1e-10)
            mode = fn(n_t, gravity)
            w, _, pos = setup(n_t, gravity)
            ratio = mode.damped_freq / w
            res[(name, gravity)] = dict(rpm=n_t, ratio=ratio, hz=mode.damped_freq / (2 * np.pi),
                                        eps=float(np.hypot(*pos)))
            st_t = setup(n_t, gravity)[1]
            k_nu = iso(st_t.impedance([ratio])[0], mode.damped_freq)["kii"]
            res[(name, gravity)]["fn"] = float(np.sqrt(k_nu / m) / (2 * np.pi))
            rows.append([name, "gravity" if gravity else "centred",
                         fmt_rpm(n_t), f"{ratio:.4f}",
                         f"{mode.damped_freq / (2 * np.pi):.1f}",
                         f"{np.hypot(*pos):.4f}"])
    # context: the same wave without grooves, iterated whirl frequency, centred
    def iterated_ng(n_rpm):
        w = rpm(n_rpm)
        state = b_ng.film(w).solve(0.0, 0.0).state

        def system_at(nu):
            z = state.impedance([nu / w])[0]
            return RotorBearingSystem(m, FilmCoefficients(z.real, z.imag / nu, speed=w))

        return whirl_consistent_mode(system_at, 0.5 * w).mode

    ng_name = "wave without grooves, iterated whirl frequency (context)"
    ng_speeds = [10000, 20000, 40000, 80000, 150000, 300000]
    ng_modes = [iterated_ng(n) for n in ng_speeds]
    ng_growth = [md.eigenvalue.real for md in ng_modes]
    ng_ratio = [md.damped_freq / rpm(n) for md, n in zip(ng_modes, ng_speeds, strict=True)]
    if all(g > 0 for g in ng_growth):
        ng_text = (f"unstable at every speed checked ({', '.join(fmt_rpm(n) for n in ng_speeds)}"
                   " rpm)")
        rows.append([ng_name, "centred", f"below {fmt_rpm(ng_speeds[0])}",
                     f"{ng_ratio[0]:.3f} at {fmt_rpm(ng_speeds[0])} rpm", "", "0.0000"])
    else:
        k = next(i for i, g in enumerate(ng_growth) if g > 0) if any(
            g > 0 for g in ng_growth) else None
        ng_text = ("stable at every speed checked" if k is None else
                   f"unstable from between {fmt_rpm(ng_speeds[k - 1])} and "
                   f"{fmt_rpm(ng_speeds[k])} rpm")
        rows.append([ng_name, "centred", ng_text, "", "", "0.0000"])
    # the 500 000 rpm model against the iterated mode (conditioning check of section 5)
    m_rat = rational(500000)
    m_it, its = iterated(500000)
    check = abs(m_rat.eigenvalue - m_it.eigenvalue) / abs(m_it.eigenvalue)
    nr = res.get((methods[0][0], False))
    ni = res.get((methods[1][0], False))
    nc = res.get((methods[2][0], False))
    t3 = [[f"{k:g}", oil, fmt_rpm(n), f"{f:g}", f"{f * 60 / n:.3f}"]
          for k, oil, n, f in PAPER_TABLE3]
    t3_n = [n for _, _, n, _ in PAPER_TABLE3]
    t3_r = [f * 60 / n for _, _, n, f in PAPER_TABLE3]
    out = ["## 6. Threshold speed on the rigidly mounted wave bearing", "",
           f"Rotor mass per bearing m = {m * 1e3:g} g (half the seed's 6.67 g rotor), "
           f"bush rigidly mounted, bearing of reading {CHOSEN:g}, default grid. The "
           "threshold is the speed at which the least-stable mode's real part crosses "
           "zero (Brent's method on 80 000–300 000 rpm, to 0.5 rpm): with the rational film "
           "model (eigenvalues of the state-space model, the film's frequency dependence "
           "included exactly as fitted), and with the film evaluated at the mode's own "
           "whirl frequency, iterated to consistency (`whirl_consistent_mode`, started at "
           "ω/2). For context, the constant coefficients at ν = ω/2 (the paper's "
           "perturbation frequency). \"centred\": journal at the bearing centre; "
           f"\"gravity\": at the equilibrium under the weight m g = {W * 1e3:.4g} mN.", ""]
    out += table(["film", "journal", "threshold [rpm]", "whirl ratio ν/ω", "whirl [Hz]",
                  "eps at threshold"], rows) + [""]
    if nr and ni:
        out += [f"The rational model and the iterated method agree to "
                f"{pct(abs(nr['rpm'] / ni['rpm'] - 1), 3)} ({fmt_rpm(nr['rpm'])} and "
                f"{fmt_rpm(ni['rpm'])} rpm; the test asks 1 %), with the whirl at "
                f"{nr['ratio']:.4f} and {ni['ratio']:.4f} of the speed. The whirl frequency "
                f"is close to the rotor's natural frequency on the film, sqrt(k_ii(ν)/m) = "
                f"{ni['fn']:.1f} Hz at the threshold, and below the ratio "
                f"{parts_cross:.3f} under which the forward effective damping is negative "
                "(section 4.4). "
                + (f"The constant ω/2 coefficients give {fmt_rpm(nc['rpm'])} rpm "
                   f"({spct(nc['rpm'] / ni['rpm'] - 1)}): evaluating the film at half speed "
                   "instead of at the whirl frequency shifts the threshold by that much. "
                   if nc else "")
                + f"Without the grooves the same rotor is {ng_text}, whirling at "
                f"{ng_ratio[0]:.3f} of the speed at {fmt_rpm(ng_speeds[0])} rpm and "
                f"{ng_ratio[-1]:.3f} at {fmt_rpm(ng_speeds[-1])} rpm: the classical "
                "half-frequency whirl of a lightly loaded gas bearing. With the grooves "
                f"it sets in only at {fmt_rpm(ni['rpm'])} rpm, although the grooves raise "
                "k_ij at ω/2 (section 4.1). "
                + "The weight moves the journal by eps = "
                f"{res[(methods[1][0], True)]['eps']:.4f} and the threshold by "
                f"{spct(res[(methods[1][0], True)]['rpm'] / ni['rpm'] - 1)}. "
                f"At 500 000 rpm (above the threshold) the least-stable eigenvalue of "
                f"the rational model differs from the iterated one by {check:.1e} "
                f"(relative; {its} iterations), of the order of the model's fit error.",
                ""]
    out += ["**For context only: the paper's Table 3** (measured thresholds with the bush on "
            "nitrile O-rings, bush mass 0.74 g, various damping oils; whirl ratio computed "
            "here). These are flexibly supported bearings, which stabkit does not model yet "
            "for a gas film (a later issue); no agreement is claimed. They lie at "
            f"{fmt_rpm(min(t3_n))}–{fmt_rpm(max(t3_n))} rpm with whirl ratios "
            f"{min(t3_r):.3f}–{max(t3_r):.3f}; the rigid-support threshold above "
            f"({fmt_rpm(ni['rpm']) if ni else 'n/a'} rpm, ratio "
            f"{ni['ratio'] if ni else float('nan'):.3f}) falls in that speed range, with a "
            "somewhat higher whirl ratio.", ""]
    out += table(["support stiffness [N/µm]", "damping oil", "threshold [rpm]",
                  "whirl [Hz]", "whirl ratio"], t3) + [""]
    return out, dict(res=res, check=check)


# ----------------------------------------------------------------------------- main

def blocks(save) -> list:
    """The page's blocks (markdown, and the case tables by prefix), each section timed on
    stdout; ``save(fig, name)`` stores a figure of docs/figures/gas/."""
    blocks = [md([
           "# Validation of the gas-film solver", "",
           "Written by `python scripts/make_gas_validation.py` from "
           "`stabkit/validation/results.json`; every number below is "
           "computed by `stabkit/validation/studies/gas.py` from stabkit, except the seed paper's values (Waumans "
           "et al., J. Micromech. Microeng. 21 (2011) 104014: Table 2, sections 3.2 and "
           "4.3, Table 3), which it quotes. The journal turns from +x towards +y; the film "
           "force on the journal is f = −Z q for a motion q = Re(q̂ e^{iνt}), with the "
           "impedance Z(ν) = K(ν) + iν C(ν) (inertial frame). Cells: n_theta around the "
           "circumference (a target: grooves take their share) x n_z over half the length; "
           f"the default grid of `JournalBearing` is {grid_name(DEFAULT_GRID)}. The "
           "isothermal compressible Reynolds equation and its perturbation are in "
           "`stabkit/film/compressible.py`, the first-order theory in "
           "[gas-first-order.md](gas-first-order.md).", ""])]
    parts = {}
    for key, fn in (("theory", lambda: first_order(save)), ("small", small_lambda),
                    ("fd", perturbation_vs_fd), ("readings", seed_readings),
                    ("figures", lambda: seed_figures(save)), ("conv", seed_convergence),
                    ("whirl", lambda: seed_whirl(save)), ("model", lambda: rational_model(save)),
                    ("threshold", None)):
        t = time.perf_counter()
        if fn is None:
            fn = lambda: threshold(parts["whirl"]["cross"])  # noqa: E731
        result = fn()
        lines, res = (result, None) if key == "figures" else result
        parts[key] = res
        blocks.append(md(lines))
        if key == "readings":
            blocks += [md(["The paper's values of section 3.2 and 4.3 against the chosen "
                           "reading on the default grid, cases `waumans2011/wave_bearing/...` "
                           "of `stabkit.validation`:", ""]),
                       {"cases": "waumans2011/wave_bearing/"}]
        print(f"  section {key}: {time.perf_counter() - t:.1f} s")
    return blocks
