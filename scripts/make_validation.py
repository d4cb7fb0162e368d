"""Write docs/validation.md and the iso-damping figures of docs/figures/.

Run:  python scripts/make_validation.py                 (every section, about 3 minutes)
      python scripts/make_validation.py --only-table3   (rewrite the seed's Table 3 section
                                                         of docs/validation.md alone)

The page is written from stabkit/validation/results.json: its case tables and the studies
this script computes and stores there; rerun it after a change to the models or the maps.
The Table 3 section (seed 002: threshold speeds against support stiffness and oil) is
computed with stabkit.examples.waumans2011 and rendered by
stabkit/validation/studies/table3.py.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.optimize import brentq, differential_evolution  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "scripts"))

from docs_output import md, save_figure, store_page  # noqa: E402
from helpers import hand_assembled_eigenvalues, match  # noqa: E402

from stabkit import (DimensionlessGroups, RotorBearingSystem,  # noqa: E402
                     modal_analysis)
from stabkit.design import load_design  # noqa: E402
from stabkit.examples import bundled_example  # noqa: E402
from stabkit.maps import iso_damping_map  # noqa: E402
from stabkit.study import Study  # noqa: E402
from stabkit.rules import CONSTANT_COEFFICIENTS  # noqa: E402
from stabkit.stability import damping_ratio  # noqa: E402
from stabkit.validation import results  # noqa: E402

DOCS = ROOT / "docs"
FIGS = DOCS / "figures"

BASE = dict(M_b=0.1, kappa=0.5, zeta_n=0.05)
FIG4_ROWS = [("M_b", (0.01, 0.1, 0.5)), ("kappa", (0.2, 0.5, 1.0)),
             ("zeta_n", (0.02, 0.05, 0.1))]


def least_stable_re(groups: DimensionlessGroups) -> float:
    """Largest real part of python-control's poles() of the model [omega_n]."""
    return float(RotorBearingSystem.from_groups(groups).model().poles().real.max())


def neutral_line() -> list[str]:
    rows = ["| zeta_n | kappa at neutral stability (root of max Re s = 0) | 2 zeta_n (eq. 12) "
            "| relative error | whirl frequency / omega_n |", "|---|---|---|---|---|"]
    for zn in (0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5):
        k = brentq(lambda kap: least_stable_re(DimensionlessGroups(kap, zn)), 0.0, 4 * zn + 1,
                   xtol=1e-15, rtol=1e-15)
        ma = modal_analysis(RotorBearingSystem.from_groups(DimensionlessGroups(k, zn)).model())
        rows.append(f"| {zn:g} | {k:.12f} | {2 * zn:.12f} | {abs(k - 2 * zn) / (2 * zn):.1e} "
                    f"| {ma.least_stable.damped_freq:.12f} |")
    return rows


def rigid_limit() -> list[str]:
    rigid = DimensionlessGroups(0.3, 0.1)
    s0 = modal_analysis(RotorBearingSystem.from_groups(rigid).model()).least_stable.eigenvalue
    rows = [f"Rigid mount (kappa, zeta_n) = (0.3, 0.1): least-stable eigenvalue "
            f"{s0.real:.6f} {s0.imag:+.6f}i [omega_n].", "",
            "| K_e (M_b = 0.1, C_e = 5) | least-stable eigenvalue [omega_n] "
            "| distance to rigid result |", "|---|---|---|"]
    for K_e in (1e1, 1e2, 1e3, 1e4, 1e5, 1e6):
        g = DimensionlessGroups(0.3, 0.1, 0.1, K_e, 5.0)
        s = modal_analysis(RotorBearingSystem.from_groups(g).model()).least_stable.eigenvalue
        rows.append(f"| {K_e:.0e} | {s.real:.6f} {s.imag:+.6f}i | {abs(s - s0):.2e} |")
    return rows


def interconnection_check() -> list[str]:
    from test_models import random_film

    worst_r = worst_f = 0.0
    for seed in range(200):
        rng = np.random.default_rng(seed)
        film, m = random_film(rng), rng.uniform(1e-3, 1.0)
        w = RotorBearingSystem(m, film).model().poles()
        ref = hand_assembled_eigenvalues(m, film.K, film.C)
        worst_r = max(worst_r, np.max(np.abs(match(ref, w) - ref) / np.abs(ref)))
        m_b = rng.uniform(0.05, 1) * m
        k_e = np.diag(rng.uniform(0.05, 2, 2)) * 1e6 + rng.uniform(-1e4, 1e4, (2, 2))
        c_e = np.diag(rng.uniform(1, 500, 2)) + rng.uniform(-1, 1, (2, 2))
        w = RotorBearingSystem(m, film, m_b, k_e, c_e).model().poles()
        ref = hand_assembled_eigenvalues(m, film.K, film.C, m_b, k_e, c_e)
        worst_f = max(worst_f, np.max(np.abs(match(ref, w) - ref) / np.abs(ref)))
    return ["| model | random anisotropic coefficient sets | largest relative eigenvalue "
            "difference |", "|---|---|---|",
            f"| rigid mount (eq. 2), 4 states | 200 | {worst_r:.1e} |",
            f"| flexible support (eq. 14), 8 states, 2x2 support | 200 | {worst_f:.1e} |"]


def map_vs_poles() -> list[str]:
    rows = ["| (M_b, kappa, zeta_n) | points checked | largest difference in zeta |",
            "|---|---|---|"]
    rng = np.random.default_rng(7)
    for M_b, kappa, zn in ((0.1, 0.5, 0.05), (0.5, 0.163, 0.038), (0.02, 1.2, 0.2)):
        imap = iso_damping_map(M_b, kappa, zn, points=100)
        diff = 0.0
        for _ in range(50):
            i, j = rng.integers(100, size=2)
            g = DimensionlessGroups(kappa, zn, M_b, imap.K_e[j], imap.C_e[i])
            ref = damping_ratio(RotorBearingSystem.from_groups(g).model().poles()).min()
            diff = max(diff, abs(ref - imap.zeta[i, j]))
        rows.append(f"| ({M_b:g}, {kappa:g}, {zn:g}) | 50 | {diff:.1e} |")
    return rows


def optima() -> list[str]:
    rows = ["| (M_b, kappa, zeta_n) | grid optimum 200 x 200 (K_e, C_e, zeta) "
            "| refined (K_e, C_e, zeta) | differential evolution on poles() (K_e, C_e, zeta) "
            "| zeta difference | in rules' box |", "|---|---|---|---|---|---|"]
    cases = [(0.1, 0.5, 0.05), (0.01, 0.5, 0.05), (0.5, 0.5, 0.05), (0.1, 0.2, 0.05),
             (0.1, 1.0, 0.05), (0.1, 0.5, 0.02), (0.1, 0.5, 0.1)]
    for M_b, kappa, zn in cases:
        imap = iso_damping_map(M_b, kappa, zn, points=200)

        def f(u):
            g = DimensionlessGroups(kappa, zn, M_b, 10 ** u[0], 10 ** u[1])
            return -damping_ratio(RotorBearingSystem.from_groups(g).model().poles()).min()

        de = differential_evolution(f, [(-2, 1), (-1, 2)], seed=1, tol=1e-10, polish=True,
                                    maxiter=200)
        Kd, Cd, zd = 10 ** de.x[0], 10 ** de.x[1], -de.fun
        Kg, Cg, zg = imap.grid_optimum
        Ko, Co, zo = imap.optimum
        box = "yes" if (Ko <= 0.5 and 2 < Co < 20) else "no"
        rows.append(f"| ({M_b:g}, {kappa:g}, {zn:g}) | ({Kg:.4g}, {Cg:.4g}, {zg:.5f}) "
                    f"| ({Ko:.4g}, {Co:.4g}, {zo:.5f}) | ({Kd:.4g}, {Cd:.4g}, {zd:.5f}) "
                    f"| {abs(zo - zd):.1e} | {box} |")
    return rows


def figure4() -> list[str]:
    FIGS.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(3, 3, figsize=(13, 12), constrained_layout=True)
    for row, (name, values) in enumerate(FIG4_ROWS):
        for col, v in enumerate(values):
            imap = iso_damping_map(**(BASE | {name: v}), points=200)
            imap.plot(ax=axes[row, col])
    fig.suptitle("Least-stable damping ratio over (K_e, C_e): effect of M_b (top), kappa "
                 "(middle) and zeta_n (bottom); the others at (M_b, kappa, zeta_n) = "
                 "(0.1, 0.5, 0.05)", fontsize=11)
    save_figure(fig, FIGS / "fig4_iso_damping.png")
    chk = Study(load_design(bundled_example("spindle"))).check()
    ax = chk.plot()
    save_figure(ax.figure, FIGS / "spindle_map.png")
    return ["![Iso-damping maps](figures/fig4_iso_damping.png)", "",
            f"The bundled spindle (`stabkit map -o spindle_map.png`): on the map, whose "
            f"model is {CONSTANT_COEFFICIENTS} (the gas film's coefficients at "
            f"half-synchronous whirl), least-stable damping ratio "
            f"{chk.zeta_constant_coefficients:.4f} at the design point and "
            f"{chk.map.optimum[2]:.4f} at the optimum (K_e, C_e) = "
            f"({chk.map.optimum[0]:.3g}, {chk.map.optimum[1]:.3g}); the design's own number, "
            f"that of {chk.design_damping.model}, is {chk.zeta_design:.4f} (the marker's "
            f"label).", "",
            "![Spindle map](figures/spindle_map.png)"]


PAGE = "validation.md"


def table3() -> list[dict]:
    """The seed's Table 3 against stabkit's predictions (stabkit/validation/studies/table3.py),
    then the seed's values as validation cases (its wave-bearing stiffness is on the gas
    page)."""
    from stabkit.validation.studies.table3 import section

    return [md(section(FIGS, save_figure)),
            md(["### The seed's values as validation cases", "",
                "The cases `waumans2011/...` of `stabkit.validation` (model: "
                "`stabkit.examples.waumans2011`), asserted by `tests/test_validation.py` at "
                "the tolerance the printed values support; most are known misses, for the "
                "reasons above.", ""]),
            {"cases": "waumans2011/table3/"},
            md(["The rotor and the damper of the model against the paper:", ""]),
            {"cases": "waumans2011/rotor/"}, {"cases": "waumans2011/damper/"}]


def lobed_rotor() -> list[dict]:
    """The lobed-bearing rotor of Viana et al. (2022): orbits and full spectra
    (stabkit/validation/studies/lobed.py)."""
    from stabkit.validation.studies.lobed import section

    return [md(section(FIGS, save_figure)),
            md(["### The linear rows of Tables 1 to 4 as validation cases", "",
                "The cases `viana2022/...` of `stabkit.validation`: the -1x and +1x peaks of "
                "the paper's linear model against the settled unbalance response of "
                "stabkit's linear model (the column \"settled linear\" above), at the "
                "tolerance of the printed digits.", ""]),
            {"cases": "viana2022/"}]


def fe_rotor() -> list[dict]:
    """The FE rotor against textbook examples and closed forms (stabkit/validation/studies/fe_rotor.py)."""
    from stabkit.validation.studies.fe_rotor import section

    return section()


SECTIONS = {"table3": table3, "fe": fe_rotor, "lobed": lobed_rotor}


def tagged(name: str, blocks: list[dict]) -> list[dict]:
    """``blocks`` marked as the section ``name`` of the page (for ``--only-<name>``)."""
    return [dict(b, section=name) for b in blocks]


def only(name: str) -> None:
    """Recompute one section of the stored page (Table 3, the FE rotor or the lobed rotor)
    and write the page again."""
    blocks = results.load()["pages"][PAGE]
    at = [i for i, b in enumerate(blocks) if b.get("section") == name]
    blocks[at[0]:at[-1] + 1] = tagged(name, SECTIONS[name]())
    store_page(PAGE, blocks)


def main() -> None:
    t0 = time.perf_counter()
    parts = [
        "# Validation",
        "",
        "Written by `python scripts/make_validation.py` from "
        "`stabkit/validation/results.json`: the tables of cases are the validation cases of "
        "`stabkit.validation` (asserted by `tests/test_validation.py` at the tolerances of "
        "their sources), the other numbers the studies that script computes. The film solvers have pages of their own: the oil film "
        "in [validation-film.md](validation-film.md), the gas film (with the seed's wave "
        "bearing: its geometry reading, coefficients and grid convergence) in "
        "[validation-gas.md](validation-gas.md).",
        "",
        "## Interconnected python-control model against M, C, K assembled by hand",
        "",
        "The models of `stabkit.models` are joined by `control.interconnect` from named "
        "blocks. The reference assembles M, C and K of seed eqs. 2 and 14 directly and "
        "solves the generalised eigenproblem with `scipy.linalg.eigvals`.",
        "",
        *interconnection_check(),
        "",
        "## Neutral stability on a rigid mount (seed eq. 12)",
        "",
        "For each zeta_n the cross-coupling ratio at which the largest real part of the "
        "python-control model's poles crosses zero is found with Brent's method; eq. 12 "
        "predicts kappa = 2 zeta_n exactly, with whirl at omega_n (eq. 11).",
        "",
        *neutral_line(),
        "",
        "## Very stiff support recovers the rigid mount",
        "",
        *rigid_limit(),
        "",
        "The distance falls as 1/K_e, as the series compliance of the support does.",
        "",
        "## Map values against single-point poles",
        "",
        "Map values (whirl-coordinate quartic, batched closed form) against the least-stable "
        "damping ratio of python-control's `poles()` of the model built at the same point.",
        "",
        *map_vs_poles(),
        "",
        "## Map optima",
        "",
        "Method: the best point of a log-spaced 200 x 200 grid over K_e in [0.01, 10] and "
        "C_e in [0.1, 100], refined by Nelder-Mead in (log K_e, log C_e) on the exact "
        "least-stable damping ratio within the grid's range. Independent check: "
        "differential evolution (scipy, seed 1) over the same box on the damping ratio of "
        "python-control's `poles()`, which does not use the quartic kernel.",
        "",
        *optima(),
        "",
        "## The seed's Fig. 4 set",
        "",
        "The parameter values of the published figure were lost with it; the set below "
        "varies one group at a time about (M_b, kappa, zeta_n) = (0.1, 0.5, 0.05). "
        "Grey: stable region (zeta > 0); thick line: zeta = 0; box: the design rules "
        "(K_e <= 0.5, dotted at 0.3; 2 < C_e < 20); star: optimum.",
        "",
        *figure4(),
        "",
    ]
    print(f"sections before Table 3: {time.perf_counter() - t0:.1f} s", flush=True)
    blocks = [md(parts)]
    for name, build in SECTIONS.items():
        blocks += tagged(name, build())
    blocks.append(md([f"_Generated in {time.perf_counter() - t0:.0f} s._", ""]))
    store_page(PAGE, blocks)
    print(f"total {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    if len(sys.argv) == 2 and sys.argv[1].removeprefix("--only-") in SECTIONS:
        only(sys.argv[1].removeprefix("--only-"))
    elif sys.argv[1:]:
        sys.exit("usage: python scripts/make_validation.py [--only-table3 | --only-fe | "
                 "--only-lobed]")
    else:
        main()
