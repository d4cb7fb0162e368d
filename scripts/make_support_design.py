"""Write docs/support-design.md and docs/figures/support_design_*.png.

Run:  PYTHONPATH=. python scripts/make_support_design.py

The convex support design (stabkit.optimize, DESIGN.md section 5) applied to the seed's
spindle (Waumans et al., J. Micromech. Microeng. 21 (2011) 104014; the bundled
``stabkit/examples/spindle.toml``): the nominal design at 500 000 rpm, a robust design over
the speed range of section 4.4, one over the as-built clearance 10 +/- 2 um of Table 2,
and their translation into an O-ring stiffness and a silicone oil for the damper of
section 4.3. Every number in the page is computed here from stabkit, except the seed's
own values (Table 2, Table 3, sections 4.3 and 4.4), which it quotes. The script is
deterministic; it prints what it writes and the wall times to stdout only.
"""

from __future__ import annotations

import sys
import time
from dataclasses import replace
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from docs_output import save_figure, write_page  # noqa: E402

from stabkit import BearingGeometry, Gas, JournalBearing, modal_analysis  # noqa: E402
from stabkit.design import load_design  # noqa: E402
from stabkit.examples import bundled_example  # noqa: E402
from stabkit.fluids import SILICONE_GRADES, Oil  # noqa: E402
from stabkit.maps import RULE_BOX, iso_damping_map_si, rank_hardware  # noqa: E402
from stabkit.models import AffineSupportModel  # noqa: E402
from stabkit.optimize import design_support_si  # noqa: E402
from stabkit.speed import SpeedDependentSystem  # noqa: E402
from stabkit.study import Study  # noqa: E402
from stabkit.support import SqueezeFilmDamper, SupportHardware  # noqa: E402

DOCS = ROOT / "docs"
OUT = DOCS / "support-design.md"
FIGS = DOCS / "figures"
RPM = np.pi / 30.0                      # rad/s per rpm

# The seed's values, quoted (Waumans et al. 2011)
DESIGN_RPM = 500_000                    # section 3.2
SPEEDS_RPM = (200_000, 350_000, 500_000, 800_000, 1_200_000)   # section 4.4: to 1.2 M rpm
CHECK_RPM = np.unique(np.r_[np.geomspace(150_000, 1_300_000, 13), SPEEDS_RPM])
CLEARANCES = (8e-6, 10e-6, 12e-6)       # Table 2: as built 10 +/- 2 um
TOL_SPEEDS_RPM = (200_000, 500_000, 1_200_000)
PRELOADS = {"preload 0.04 N/µm": 0.04e6, "preload 0.14 N/µm": 0.14e6,
            "preload 0.38 N/µm": 0.38e6}                       # Table 3, note a
PAPER_KE = 0.04e6                       # section 4.4: k_e ~ 0.04 N/um
PAPER_GRADE = 20                        # section 4.4: silicone damping oil 20 cSt
PAPER_PER_CST = 0.78                    # section 4.3: 0.78 N s/m for 1 cSt
DAMPER = dict(radius=3.8e-3, length=4.3e-3, clearance=100e-6, ends="open")  # section 4.3
TARGET_NOMINAL, TARGET_ROBUST = 10.0, 30.0   # benchmark targets [s]


# ----------------------------------------------------------------------------- format

def table(header: list[str], rows: list[list[str]]) -> list[str]:
    """Markdown table; a "|" inside a cell is escaped."""
    def esc(cell: str) -> str:
        return str(cell).replace("|", "\\|")

    out = ["| " + " | ".join(map(esc, header)) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(map(esc, r)) + " |" for r in rows]
    return out


def rpm(n: float) -> str:
    """Speed with a thin space as thousands separator."""
    return f"{n:,.0f}".replace(",", " ")


def f3(x: float) -> str:
    return "n/a" if x is None or not np.isfinite(x) else f"{x:.3f}"


def f4(x: float) -> str:
    return "n/a" if x is None or not np.isfinite(x) else f"{x:.4f}"


def nu(k: float) -> str:
    """Stiffness in N/um."""
    return f"{k * 1e-6:.4g}"






def timed(fn, *args, **kwargs):
    t = time.perf_counter()
    out = fn(*args, **kwargs)
    return out, time.perf_counter() - t


# ----------------------------------------------------------------------------- models

def constant(system):
    """The system with the film's constant coefficients only (at half-synchronous whirl,
    those of the dimensionless groups): the rational film model dropped."""
    return replace(system, film_model=None)


def zeta_of(system) -> float:
    """Least-stable damping ratio of the python-control model [-]."""
    return modal_analysis(system.model()).least_stable.damping_ratio


def cert_rows(res, labels: list[str]) -> list[list[str]]:
    """One row per certificate of a design: what it covers, its level, verified."""
    rows = []
    n = len(res.operating_points)
    for c in res.certificates:
        pts = sorted({v["operating_point"] for v in c.vertices})
        where = (labels[pts[0]] if len(pts) == 1 else
                 f"hull of all {n}" if len(pts) == n else ", ".join(labels[i] for i in pts))
        m = c.min_eigenvalues
        rows.append([where, f4(c.level), "yes" if c.verified else "no",
                     f"{m['gram']:.1e}", f"{m['lyapunov']:.1e}"])
    return rows


CERT_HEADER = ["certificate covers", "certified ζ", "verified (eigvalsh)",
               "min rel. eig. Gram", "min rel. eig. Lyapunov"]


def certified_words(res) -> str:
    """Least certified value, and how many points have none."""
    missing = int(np.sum(~np.isfinite(res.certified)))
    if missing == len(res.certified):
        return "n/a"
    least = f4(float(np.nanmin(res.certified)))
    return least if missing == 0 else f"{least} ({missing} of {len(res.certified)} n/a)"


def summary_rows(res, label: str, secs: float) -> list[str]:
    return [label, res.status, nu(res.k_e), f"{res.c_e:.4g}", f"{res.K_e:.4g}",
            f"{res.C_e:.4g}", f4(res.value), certified_words(res),
            str(res.iterations), str(res.n_sdp), f"{secs:.2f}"]


SUMMARY_HEADER = ["design", "status", "k_e [N/µm]", "c_e [N s/m]", "K_e", "C_e",
                  "worst ζ", "certified ζ", "convex steps", "SDPs", "time [s]"]


# ----------------------------------------------------------------------------- sections

def nominal(design, system) -> tuple[list[str], dict]:
    """1. The nominal design at 500 000 rpm (the design file's film)."""
    k, c = system.film.k_direct, system.film.c_direct
    g = system.groups()
    wide = ((0.01 * k, 10 * k), (0.1 * c, 100 * c))
    rules = ((0.01 * k, RULE_BOX["K_e_max"] * k),
             (RULE_BOX["C_e_min"] * c, RULE_BOX["C_e_max"] * c))
    res, t_wide = timed(design_support_si, system, *wide)
    res_rules, t_rules = timed(design_support_si, system, *rules)
    dense, t_dense = timed(iso_damping_map_si, system, *wide, points=300)
    ko, co, zo = dense.optimum
    zeta_paper = zeta_of(system)
    fig, ax = plt.subplots(figsize=(6.2, 5.0))
    res.plot(ax=ax)
    ax.plot(system.support_stiffness[0, 0] * 1e-6, system.support_damping[0, 0], "D",
            color="tab:red", ms=6, ls="none", label="design file (paper): 0.04 N/µm, 17 N s/m")
    ax.legend(fontsize=7, loc="lower right", framealpha=0.9)
    ax.set_title(f"spindle at {rpm(DESIGN_RPM)} rpm: design path on the iso-damping map",
                 fontsize=10)
    fig_path = save_figure(fig, FIGS / "support_design_nominal.png")

    cert = res.certificates[0]
    out = ["## 1. The nominal design at 500 000 rpm", "",
           f"The film of the bundled spindle (`stabkit/examples/spindle.toml`: the wave "
           f"bearing of Table 2 solved at {rpm(DESIGN_RPM)} rpm, journal centred, "
           f"half-synchronous whirl): k_ii = {nu(k)} N/µm, k_ij = "
           f"{nu(system.film.K[0, 1])} N/µm, c_ii = {c:.4g} N s/m, c_ij = "
           f"{system.film.C[0, 1]:.4g} N s/m; with the rotor mass per bearing "
           f"m = {system.rotor_mass * 1e3:.4g} g and the bush m_b = "
           f"{system.bush_mass * 1e3:.3g} g: κ = {g.kappa:.4f}, ζ_n = {g.zeta_n:.4f}, "
           f"M_b = {g.M_b:.4f} (the paper: k_ii = 0.472 N/µm, k_ij = 0.077 N/µm, "
           "κ = 0.163, section 3.2). The design maximises the least-stable damping ratio ζ "
           "of the python-control model (film with its cross-coupled damping, bush, "
           "support) over a box of (k_e, c_e): the wide box 0.01-10 k_ii by 0.1-100 c_ii, "
           f"and the rules' box of section 3.1 (K_e ≤ {RULE_BOX['K_e_max']}, "
           f"{RULE_BOX['C_e_min']:g} ≤ C_e ≤ {RULE_BOX['C_e_max']:g}).", ""]
    out += table(SUMMARY_HEADER, [summary_rows(res, "wide box", t_wide),
                                  summary_rows(res_rules, "rules' box", t_rules)]) + [""]
    inside = (res.K_e <= RULE_BOX["K_e_max"]
              and RULE_BOX["C_e_min"] <= res.C_e <= RULE_BOX["C_e_max"])
    out += [f"Message: \"{res.message}\" The optimum of the wide box lies "
            f"{'inside' if inside else 'outside'} the rules' box, so both designs "
            f"{'agree' if inside else 'differ'} (k_e differs by "
            f"{abs(res_rules.k_e / res.k_e - 1) * 100:.2g} %, c_e by "
            f"{abs(res_rules.c_e / res.c_e - 1) * 100:.2g} %). Certificate: level "
            f"{cert.level:.5f} (the achieved {res.value:.5f} less a back-off of "
            f"{res.value - cert.level:.2g}), verified with `numpy.linalg.eigvalsh` "
            f"(smallest relative eigenvalue of the Gram matrices "
            f"{cert.min_eigenvalues['gram']:.1e}, of the Lyapunov matrices "
            f"{cert.min_eigenvalues['lyapunov']:.1e}); scope: \"{cert.scope}\".", "",
            f"Independent check on a dense exact grid (`iso_damping_map_si`, 300 x 300 "
            f"points over the wide box, refined by a local search, {t_dense:.2f} s): "
            f"optimum ζ = {zo:.5f} at k_e = {nu(ko * k)} N/µm, c_e = {co * c:.4g} N s/m, "
            f"against the design's {res.value:.5f} (difference "
            f"{res.value - zo:+.1e}). The support of the design file (the paper's "
            f"k_e = 0.04 N/µm, c_e = 17 N s/m for 22 cSt) gives ζ = {zeta_paper:.4f}.", "",
            f"![Design path on the iso-damping map]({fig_path})", "",
            "The map is the optimiser's own seed map (64 x 64 exact points); squares are the "
            "accepted steps of the decay-rate phase, triangles those of the damping phase, "
            "the star the best grid point, the dot the design.", ""]
    return out, dict(res=res, res_rules=res_rules, t=t_wide, t_rules=t_rules,
                     zeta_paper=zeta_paper)


def films_over_speed(speed_system: SpeedDependentSystem, speeds_rpm) -> tuple[list, float]:
    t = time.perf_counter()
    systems = [speed_system.at(n * RPM) for n in speeds_rpm]
    return systems, time.perf_counter() - t


def shared_certificate(res):
    """The certificate shared by all operating points of a design, or None."""
    n = len(res.operating_points)
    return next((c for c in res.certificates
                 if len({v["operating_point"] for v in c.vertices}) == n), None)


def hull_check(systems, ke: float, ce: float, samples: int = 4000) -> float:
    """Least damping ratio over sampled convex combinations of the films (not a proof).

    At a fixed support and equal masses the whirl polynomial is affine in the film
    coefficients, so a convex combination of the films' polynomials is the polynomial of
    the combined film: random convex weights (Dirichlet) and the chords between every two
    operating points (41 points each), roots by ``numpy.roots``.
    """
    polys = []
    for s in systems:
        P = AffineSupportModel.from_system(s).whirl_poly
        polys.append(P[0] + ke * P[1] + ce * P[2])
    polys = np.array(polys)
    n = len(systems)
    rng = np.random.default_rng(0)
    weights = list(rng.dirichlet(np.full(n, 0.3), samples))
    for i in range(n):
        for j in range(i + 1, n):
            for t in np.linspace(0, 1, 41):
                w = np.zeros(n)
                w[i], w[j] = 1 - t, t
                weights.append(w)
    worst = np.inf
    for w in weights:
        r = np.roots(w @ polys)
        worst = min(worst, float(np.min(-r.real / np.abs(r))))
    return worst


def ridge(systems, ke: float, ce: float, drop: float = 0.01, points: int = 240):
    """Dense exact worst-case grid around a design (independent of the optimiser).

    The grid (an even number of log-spaced points either way) does not contain the design
    itself. Returns the best grid point (k_e, c_e, zeta) and the ranges of k_e and of c_e
    over which the best worst-case damping (over the other parameter) stays within
    ``drop`` of it.
    """
    K = np.geomspace(ke / 5, ke * 5, points)
    C = np.geomspace(ce / 5, ce * 5, points)
    z = np.full((points, points), np.inf)
    for s in systems:
        z = np.minimum(z, AffineSupportModel.from_system(s).least_stable_damping(
            K[None, :], C[:, None]))
    i, j = np.unravel_index(np.argmax(z), z.shape)
    best = float(z[i, j])
    k_ok = K[z.max(axis=0) >= best - drop]
    c_ok = C[z.max(axis=1) >= best - drop]
    return (float(K[j]), float(C[i]), best), (k_ok.min(), k_ok.max()), (c_ok.min(), c_ok.max())


def ridge_text(res, systems, what: str) -> tuple[str, tuple]:
    (kg, cg, zg), kr, cr = ridge(systems, res.k_e, res.c_e)
    text = (f"Dense exact check of {what} (worst case over its operating points on a "
            f"240 x 240 grid over k_e/5 to 5 k_e and c_e/5 to 5 c_e that misses the design "
            f"point, batched roots of the whirl polynomials): best grid point ζ = {zg:.5f} "
            f"at k_e = {nu(kg)} N/µm, c_e = {cg:.4g} N s/m, the design {res.value:.5f} "
            f"({res.value - zg:+.1e}). The worst case stays within 0.01 of the best grid "
            f"value for k_e from {nu(kr[0])} to {nu(kr[1])} N/µm (with c_e chosen for each) "
            f"and for c_e from {cr[0]:.3g} to {cr[1]:.3g} N s/m.")
    return text, (kr, cr)


def speed_range(speed_system, nominal_res) -> tuple[list[str], dict]:
    """2. The robust design over 200 000 - 1 200 000 rpm."""
    full, t_films = films_over_speed(speed_system, SPEEDS_RPM)
    systems = [constant(s) for s in full]
    k_ref, c_ref = systems[0].film.k_direct, systems[0].film.c_direct
    box = ((0.01 * k_ref, 10 * k_ref), (0.1 * c_ref, 100 * c_ref))
    res, t_res = timed(design_support_si, systems, *box)
    res_b, t_res_b = timed(design_support_si, systems, *box, backoff=0.01)
    res_f, t_res_f = timed(design_support_si, full, *box)
    labels = [f"{rpm(n)} rpm" for n in SPEEDS_RPM]

    fig, ax = plt.subplots(figsize=(6.2, 5.0))
    res.plot(ax=ax)
    ax.set_title(f"worst case over {len(SPEEDS_RPM)} speeds, {rpm(SPEEDS_RPM[0])} to "
                 f"{rpm(SPEEDS_RPM[-1])} rpm", fontsize=10)
    fig_map = save_figure(fig, FIGS / "support_design_speed_map.png")

    rows = []
    for n, s in zip(SPEEDS_RPM, systems):
        g = s.groups()
        rows.append([rpm(n), nu(s.film.k_direct), nu(s.film.K[0, 1]),
                     f"{s.film.c_direct:.4g}", f"{s.film.C[0, 1]:.4g}", f"{g.kappa:.4f}",
                     f"{g.zeta_n:.4f}", f"{res.k_e / s.film.k_direct:.3f}",
                     f"{res.c_e / s.film.c_direct:.3f}"])
    op_table = table(["speed", "k_ii [N/µm]", "k_ij [N/µm]", "c_ii [N s/m]",
                      "c_ij [N s/m]", "κ", "ζ_n", "K_e of the design", "C_e of the design"],
                     rows)

    # independent check at each speed: exact model, constant and frequency-dependent film
    per_speed = []
    for i, (n, s) in enumerate(zip(SPEEDS_RPM, full)):
        mode_c = modal_analysis(systems[i].with_support(res.k_e, res.c_e).model()).least_stable
        mode_f = modal_analysis(speed_system.with_support(res.k_e, res.c_e)
                                .at(n * RPM).model()).least_stable
        per_speed.append([labels[i], f4(res.damping[i]), f4(res.certified[i]),
                          f"{mode_c.damped_freq / (n * RPM):.3f}",
                          f4(mode_f.damping_ratio),
                          f"{mode_f.damping_ratio - res.damping[i]:+.4f}",
                          f"{mode_f.damped_freq / (n * RPM):.3f}",
                          str(s.film_model.poles.size)])
    z_f = np.array([float(r[4]) for r in per_speed])

    # over a dense speed grid: the robust, the nominal and the paper's support
    c_paper = paper_damping()
    designs = {"robust (speed range)": (res.k_e, res.c_e, "k"),
               f"nominal ({rpm(DESIGN_RPM)} rpm)": (nominal_res.k_e, nominal_res.c_e,
                                                     "tab:blue"),
               f"paper (0.04 N/µm, {PAPER_GRADE} cSt)": (PAPER_KE, c_paper, "tab:red")}
    check_full, t_check_films = films_over_speed(speed_system, CHECK_RPM)
    t0 = time.perf_counter()
    curves = {}
    for name, (ke, ce, _) in designs.items():
        const = [zeta_of(constant(s).with_support(ke, ce)) for s in check_full]
        freq = [zeta_of(speed_system.with_support(ke, ce).at(n * RPM)) for n in CHECK_RPM]
        curves[name] = (np.array(const), np.array(freq))
    t_check = time.perf_counter() - t0
    inside = (CHECK_RPM >= SPEEDS_RPM[0]) & (CHECK_RPM <= SPEEDS_RPM[-1])

    fig, ax = plt.subplots(figsize=(6.6, 4.4))
    for name, (zc, zf) in curves.items():
        color = designs[name][2]
        ax.plot(CHECK_RPM / 1e3, zc, "-", color=color, label=f"{name}: constant film")
        ax.plot(CHECK_RPM / 1e3, zf, "--", color=color, label="  frequency-dependent film")
    ax.plot(np.array(SPEEDS_RPM) / 1e3, res.damping, "o", color="k", mfc="w",
            label="design operating points")
    ax.axvspan(SPEEDS_RPM[0] / 1e3, SPEEDS_RPM[-1] / 1e3, color="0.94", zorder=0)
    ax.set_xscale("log")
    ticks = [150, 200, 300, 500, 800, 1200]
    ax.set_xticks(ticks, [str(t) for t in ticks])
    ax.minorticks_off()
    ax.set_xlabel("speed [1000 rpm]")
    ax.set_ylabel("least-stable damping ratio ζ [-]")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=7, loc="lower left", framealpha=0.9, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig_speed = save_figure(fig, FIGS / "support_design_speed.png")

    shared, shared_b = shared_certificate(res), shared_certificate(res_b)
    worst_i = [i for i in range(len(SPEEDS_RPM)) if res.damping[i] - res.value < 1e-6]
    hull_min = hull_check(systems, res.k_e, res.c_e)
    ridge_words, ridge_ranges = ridge_text(res, systems, "the robust design")
    zn_ratio = systems[-1].groups().zeta_n / systems[0].groups().zeta_n
    out = ["## 2. Robust design over the speed range", "",
           f"Section 4.4 ran the spindle to 1 203 000 rpm. Operating points at "
           f"{', '.join(rpm(n) for n in SPEEDS_RPM)} rpm, each with its film solved by "
           f"`SpeedDependentSystem.at(w)` ({t_films:.2f} s for the five films) and taken "
           "with its constant coefficients at half-synchronous whirl (the coefficients of "
           "the dimensionless groups; the rational film model is dropped for the design), "
           "are passed together to `design_support_si`, which maximises the worst "
           "damping ratio over them with one support (box: 0.01-10 k_ii by 0.1-100 c_ii of "
           f"the {rpm(SPEEDS_RPM[0])} rpm film):", ""]
    out += op_table + [""]
    out += table(SUMMARY_HEADER, [
        summary_rows(res, "5 speeds (default back-off 1e-3)", t_res),
        summary_rows(res_b, "5 speeds, back-off 1e-2", t_res_b)]) + [""]
    out += [f"The worst case ζ = {res.value:.4f} is reached at "
            f"{' and '.join(labels[i] for i in worst_i)} together: the design balances the "
            "lowest speed (the softest film, so the largest K_e) against the highest "
            f"(its film damping ratio ζ_n is {zn_ratio:.2g} times that at the lowest). "
            + ridge_words, "",
            "Damping at each speed, its certificate and, as an independent check, the "
            "least-stable damping ratio of the frequency-dependent model "
            "`SpeedDependentSystem(...).with_support(k_e, c_e).at(w).model()` (the gas "
            "film as a fitted rational impedance, its states in the model, so the "
            "eigenvalues hold at every whirl frequency); the whirl ratio is the damped "
            "frequency of the least-stable mode over the speed:", ""]
    out += table(["speed", "ζ (constant film)", "certified ζ", "whirl ratio (constant)",
                  "ζ (frequency-dependent film)", "difference", "whirl ratio (freq.-dep.)",
                  "film model poles"], per_speed) + [""]
    out += ["Certificates of the default run:", ""]
    out += table(CERT_HEADER, cert_rows(res, labels)) + [""]
    if shared is not None:
        out += [f"The shared certificate covers \"{shared.scope}\".", ""]
    else:
        out += [f"**No shared certificate verified** (status \"{res.status}\": "
                f"\"{res.message}\"). Every point has its own certificate "
                "(above), but one central polynomial for all five did not give positive "
                "Gram matrices at the worst level less any back-off the optimiser tries "
                "(up to 256 times `backoff`, i.e. 25.6 % of the level by default). The "
                "design itself is the same. With `backoff=0.01` the optimiser reaches "
                "larger back-offs:", ""]
        out += table(CERT_HEADER, cert_rows(res_b, labels)) + [""]
        if shared_b is not None:
            out += [f"Status \"{res_b.status}\"; the hull of the five films is certified "
                    f"at ζ ≥ {shared_b.level:.4f}, {res_b.value - shared_b.level:.3f} below "
                    f"the worst vertex ({res_b.value:.4f}); scope: \"{shared_b.scope}\".",
                    ""]
    out += [f"Is the hull itself less damped, or is the shared certificate conservative? "
            f"Sampling the hull (4000 random convex combinations of the five films plus "
            f"the 10 chords between them, at the robust support; not a proof) gives a "
            f"least damping ratio of {hull_min:.4f}, against {res.value:.4f} at the worst "
            "vertex: the hull is as damped as its vertices, and the gap is the "
            "conservatism of one central polynomial (the roots of the vertices' mean "
            "polynomial) over so wide a hull.", ""]
    out += [f"![Damping against speed]({fig_speed})", "",
            f"Damping over {rpm(CHECK_RPM[0])}-{rpm(CHECK_RPM[-1])} rpm "
            f"({len(CHECK_RPM)} speeds, the design speeds among them; films solved in "
            f"{t_check_films:.2f} s, models in {t_check:.2f} s). In the design range:", ""]
    rows = []
    for name, (zc, zf) in curves.items():
        rows.append([name, f4(zc[inside].min()), f4(zf[inside].min()),
                     f"{np.min(zf[inside] - zc[inside]):+.4f} to "
                     f"{np.max(zf[inside] - zc[inside]):+.4f}"])
    out += table(["support", "least ζ, constant film", "least ζ, frequency-dependent film",
                  "frequency dependence changes ζ by"], rows) + [""]
    out += [f"The frequency-dependent film lowers the robust design's worst case from "
            f"{res.value:.4f} to {z_f.min():.4f}; the constant coefficients are taken at "
            "half-synchronous whirl, while the least-stable mode whirls at the ratio in "
            "the table above, where the film's stiffness and damping differ.", "",
            "Designing on the frequency-dependent films directly (the systems of "
            "`SpeedDependentSystem.at(w)` with their rational film models passed to "
            "`design_support_si`):", ""]
    out += table(SUMMARY_HEADER, [summary_rows(res_f, "5 speeds, frequency-dependent",
                                               t_res_f)]) + [""]
    out += [f"Status \"{res_f.status}\": \"{res_f.message}\" The whirl polynomials have "
            f"degree {', '.join(str(p.shape[1] - 1) for p in poly_shapes(full))} (the film "
            "states); damping at each speed "
            f"{', '.join(f4(z) for z in res_f.damping)}, certified "
            f"{', '.join(f4(z) for z in res_f.certified)} (n/a: no certificate verified), "
            f"{res_f.iterations} convex steps accepted (the design comes from the seed map "
            f"and the polish on exact eigenvalues). Its worst case {res_f.value:.4f} is "
            f"{res_f.value - z_f.min():+.4f} against the constant-coefficient design "
            f"evaluated on the same films ({z_f.min():.4f}), at k_e = {nu(res_f.k_e)} N/µm, "
            f"c_e = {res_f.c_e:.4g} N s/m.", "",
            f"![Robust design path]({fig_map})", "",
            "The worst-case iso-damping map over the five speeds with the design path "
            "(axes in physical units).", ""]
    return out, dict(res=res, res_b=res_b, res_f=res_f, t=t_res, t_b=t_res_b,
                     t_f=t_res_f, systems=systems, full=full, curves=curves,
                     t_films=t_films, z_f=z_f, ridge=ridge_ranges, c_paper=c_paper,
                inside=inside)


def poly_shapes(systems) -> list:
    return [AffineSupportModel.from_system(s).whirl_poly for s in systems]


def paper_damping() -> float:
    """c_e of the paper's 20 cSt silicone in the seed's damper (stabkit's damper) [N s/m]."""
    return SqueezeFilmDamper(oil=Oil.silicone(PAPER_GRADE), **DAMPER).damping()


def tolerance(speed_system: SpeedDependentSystem) -> tuple[list[str], dict]:
    """3. The as-built clearance 10 +/- 2 um at the design speed, then with speeds."""
    geo = speed_system.bearing.geometry
    lobe = geo.lobes[0]
    amplitude = lobe.wave_amplitude * geo.clearance
    groove = geo.grooves[0].width
    t0 = time.perf_counter()
    bearings = {}
    for c in CLEARANCES:
        g = BearingGeometry.wave(geo.length, geo.diameter, c, amplitude, waves=lobe.waves,
                                 groove_width=groove, groove_position=1.0)
        bearings[c] = SpeedDependentSystem(
            JournalBearing(g, Gas.air()), speed_system.rotor_mass, speed_system.bush_mass,
            speed_system.support_stiffness, speed_system.support_damping,
            eccentricity=(0.0, 0.0), whirl_ratio=speed_system.whirl_ratio)
    grid = {(c, n): constant(bearings[c].at(n * RPM))
            for c in CLEARANCES for n in TOL_SPEEDS_RPM}
    at_design = {c: grid[(c, DESIGN_RPM)] for c in CLEARANCES}
    t_films = time.perf_counter() - t0
    ref = speed_system.at(DESIGN_RPM * RPM).film
    same = float(np.abs(at_design[10e-6].film.K - ref.K).max() / np.abs(ref.K).max())

    ref_sys = at_design[10e-6]
    k, c = ref_sys.film.k_direct, ref_sys.film.c_direct
    box = ((0.01 * k, 10 * k), (0.1 * c, 100 * c))
    order = [10e-6, 8e-6, 12e-6]
    sys_c = [at_design[cl] for cl in order]
    res_c, t_c = timed(design_support_si, sys_c, *box)
    keys = [(cl, n) for cl in order for n in TOL_SPEEDS_RPM]
    keys.sort(key=lambda kn: (kn[0] != 10e-6 or kn[1] != DESIGN_RPM))   # reference first
    sys_cs = [grid[kn] for kn in keys]
    res_cs, t_cs = timed(design_support_si, sys_cs, *box)
    res_cs_b, t_cs_b = timed(design_support_si, sys_cs, *box, backoff=0.01)
    labels_cs = [f"{cl * 1e6:.0f} µm, {rpm(n)} rpm" for cl, n in keys]

    rows = []
    for cl in CLEARANCES:
        s = at_design[cl]
        g = s.groups()
        rows.append([f"{cl * 1e6:.0f}", nu(s.film.k_direct), nu(s.film.K[0, 1]),
                     f"{s.film.c_direct:.4g}", f"{g.kappa:.4f}", f"{g.zeta_n:.4f}",
                     f4(res_c.damping[order.index(cl)])])
    # the frequency-dependent film at the tolerance design
    z_freq = [zeta_of(bearings[cl].with_support(res_cs.k_e, res_cs.c_e).at(n * RPM))
              for cl, n in keys]
    rows_cs = [[labels_cs[i], f4(res_cs.damping[i]), f4(res_cs.certified[i]), f4(z_freq[i])]
               for i in range(len(keys))]
    fig, ax = plt.subplots(figsize=(6.2, 5.0))
    res_cs.plot(ax=ax)
    ax.set_title(f"worst case over clearances 8, 10, 12 µm x "
                 f"{len(TOL_SPEEDS_RPM)} speeds", fontsize=10)
    fig_path = save_figure(fig, FIGS / "support_design_tolerance.png")
    worst_cs = [labels_cs[i] for i in range(len(keys))
                if res_cs.damping[i] - res_cs.value < 1e-6]
    hull_c = hull_check(sys_c, res_c.k_e, res_c.c_e)
    hull_cs = hull_check(sys_cs, res_cs.k_e, res_cs.c_e)
    ridge_words, ridge_ranges = ridge_text(res_cs, sys_cs, "the clearance-and-speed design")

    def cert_words(res, hull_min: float) -> str:
        cert = shared_certificate(res)
        if cert is not None:
            return f"shared certificate: ζ ≥ {cert.level:.4f} over \"{cert.scope}\""
        return (f"no shared certificate for the hull (status \"{res.status}\", each point "
                f"certified on its own); sampling the "
                f"hull gives ζ ≥ {hull_min:.4f} (vertices {res.value:.4f})")

    out = ["## 3. Manufacturing tolerance: the as-built clearance 10 ± 2 µm", "",
           f"Table 2 gives the as-built radial clearance as 10 ± 2 µm. The wave bearing is "
           f"built with c = 8, 10 and 12 µm (`BearingGeometry.wave`: length "
           f"{geo.length * 1e3:g} mm, diameter {geo.diameter * 1e3:g} mm, amplitude "
           f"{amplitude * 1e6:.3g} µm, {lobe.waves} waves, grooves {np.degrees(groove):.3g}° "
           f"at groove_position 1.0, as in spindle.toml; air by `Gas.air()`; "
           f"`JournalBearing`), journal centred, half-synchronous whirl "
           f"({len(grid)} films in {t_films:.2f} s; at c = 10 µm the film equals the design "
           f"file's bearing to {same:.1e} relative). The wave amplitude (5 ± 1 µm) and the "
           "groove angle (36 ± 2°) are held at their design values. At "
           f"{rpm(DESIGN_RPM)} rpm:", ""]
    out += table(["c [µm]", "k_ii [N/µm]", "k_ij [N/µm]", "c_ii [N s/m]", "κ", "ζ_n",
                  "ζ at the 3-clearance design"], rows) + [""]
    out += table(SUMMARY_HEADER, [
        summary_rows(res_c, f"3 clearances at {rpm(DESIGN_RPM)} rpm", t_c),
        summary_rows(res_cs, f"3 clearances x {len(TOL_SPEEDS_RPM)} speeds", t_cs),
        summary_rows(res_cs_b, f"3 clearances x {len(TOL_SPEEDS_RPM)} speeds, back-off 1e-2",
                     t_cs_b)]) + [""]
    out += [f"The clearance moves the film stiffness by a factor of "
            f"{at_design[8e-6].film.k_direct / at_design[12e-6].film.k_direct:.2g} between 8 "
            f"and 12 µm, so one support cannot sit at the optimum of both: at "
            f"{rpm(DESIGN_RPM)} rpm the worst case over the three clearances is ζ = "
            f"{res_c.value:.4f} (the 10 µm film alone allows {nom_value(ref_sys):.4f}); "
            f"{cert_words(res_c, hull_c)}.", "",
            f"Over clearances and speeds together ({', '.join(rpm(n) for n in TOL_SPEEDS_RPM)}"
            f" rpm) the worst case is ζ = {res_cs.value:.4f}, at {' and '.join(worst_cs)}; "
            f"{cert_words(res_cs_b, hull_cs)}. " + ridge_words, ""]
    out += table(["operating point", "ζ (constant film)", "certified ζ",
                  "ζ (frequency-dependent film)"], rows_cs) + [""]
    out += [f"With the frequency-dependent films the worst case of this design is "
            f"{min(z_freq):.4f}.", "",
            f"![Tolerance design]({fig_path})", ""]
    return out, dict(res_c=res_c, res_cs=res_cs, res_cs_b=res_cs_b, t_c=t_c, t_cs=t_cs,
                     t_cs_b=t_cs_b, grid=grid, keys=keys, t_films=t_films,
                     systems=sys_cs, ridge=ridge_ranges, z_freq=z_freq,
                     worst_words=" and ".join(worst_cs))


def nom_value(system) -> float:
    """Best damping of one film (wide box), for comparison."""
    k, c = system.film.k_direct, system.film.c_direct
    return design_support_si(system, (0.01 * k, 10 * k), (0.1 * c, 100 * c)).value


def worst_ranking(systems, hw: SupportHardware):
    """Options ranked by their worst damping over the systems (``rank_hardware`` at each)."""
    worst: dict[tuple[str, str], float] = {}
    where: dict[tuple[str, str], int] = {}
    opts = {}
    for i, s in enumerate(systems):
        for opt, z in rank_hardware(s, hw):
            key = (opt.stiffness_label, opt.oil_label)
            opts[key] = opt
            if z < worst.get(key, np.inf):
                worst[key], where[key] = z, i
    order = sorted(worst, key=lambda kk: -worst[kk])
    return order, worst, where, opts


def hardware(nom: dict, spd: dict, tol: dict) -> tuple[list[str], dict]:
    """4. Translation to an O-ring stiffness and a silicone oil; purchasable options."""
    probe = Oil.silicone(PAPER_GRADE)
    sfd = SqueezeFilmDamper(oil=probe, **DAMPER)
    per_mu = sfd.damping() / probe.viscosity          # N s/m per Pa s (finite length)
    per_mu_short = sfd.short_damping() / probe.viscosity
    grades = sorted(SILICONE_GRADES)
    mu_grades = [g * 1e-6 * SILICONE_GRADES[g] for g in grades]

    def grade_of(ce: float) -> tuple[float, float, float, float]:
        """Dynamic viscosity, nominal silicone grade of that viscosity (densities
        interpolated between grades), nearest grades below and above."""
        mu = ce / per_mu
        fit = float(np.interp(mu, mu_grades, grades))
        below = max([g for g in grades if g <= fit], default=grades[0])
        above = min([g for g in grades if g >= fit], default=grades[-1])
        return mu, fit, below, above

    designs = [("nominal, 500 000 rpm", nom["res"]),
               ("robust, 5 speeds", spd["res"]),
               ("robust, 5 speeds, frequency-dependent films", spd["res_f"]),
               ("robust, 3 clearances at 500 000 rpm", tol["res_c"]),
               ("robust, 3 clearances x 3 speeds", tol["res_cs"])]
    rows = []
    for name, res in designs:
        mu, fit, below, above = grade_of(res.c_e)
        rows.append([name, nu(res.k_e), f"{res.c_e:.4g}", f"{mu * 1e3:.4g}", f"{fit:.3g}",
                     f"{below:g} / {above:g}", f"{res.c_e / PAPER_PER_CST:.3g}"])
    oils = {f"silicone {g:g} cSt": Oil.silicone(g) for g in grades}
    paper_key = ("preload 0.04 N/µm", f"silicone {PAPER_GRADE:g} cSt")

    def ranking(res, systems, labels):
        stiff = dict(PRELOADS)
        stiff[f"designed {nu(res.k_e)} N/µm"] = res.k_e
        hw = SupportHardware(stiff, sfd, oils)
        (order, worst, where, opts), secs = timed(worst_ranking, systems, hw)
        top = order[:6]
        if paper_key not in top:
            top.append(paper_key)
        table_rows = [[str(order.index(kk) + 1), kk[0], kk[1], f"{opts[kk].damping:.4g}",
                       f4(worst[kk]), labels[where[kk]]] for kk in top]
        best_preload = next(kk for kk in order if kk[0] in PRELOADS)
        return dict(order=order, worst=worst, rows=table_rows, secs=secs,
                    best_preload=best_preload, n_options=len(order))

    labels_speed = [f"{rpm(n)} rpm" for n in SPEEDS_RPM]
    labels_tol = [f"{cl * 1e6:.0f} µm, {rpm(n)} rpm" for cl, n in tol["keys"]]
    r_speed = ranking(spd["res"], spd["systems"], labels_speed)
    r_tol = ranking(tol["res_cs"], tol["systems"], labels_tol)
    c_paper = spd["c_paper"]
    z_paper_speed = spd["curves"][f"paper (0.04 N/µm, {PAPER_GRADE} cSt)"]

    res = tol["res_cs"]
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    show = {g: oils[f"silicone {g:g} cSt"] for g in (5, 10, 20, 50, 100)}
    hw_fig = SupportHardware({f"{k * 1e-6:g} N/µm": k for k in PRELOADS.values()}, sfd,
                             {f"{g:g} cSt": o for g, o in show.items()})
    res.seed_map.plot(ax=ax, rules=False, hardware=hw_fig)
    ax.plot(res.k_e * 1e-6, res.c_e, "o", color="k", ms=7, ls="none")
    ax.set_title("worst case over clearances and speeds: O-ring preloads x silicone oils",
                 fontsize=9)
    fig_path = save_figure(fig, FIGS / "support_design_hardware.png")

    per_cst_1 = per_mu * Oil.silicone(1).viscosity
    _, fit_t, below_t, above_t = grade_of(res.c_e)
    _, fit_s, below_s, above_s = grade_of(spd["res"].c_e)
    rank_paper_tol = r_tol["order"].index(paper_key) + 1
    rank_paper_speed = r_speed["order"].index(paper_key) + 1
    kr, cr = tol["ridge"]
    out = ["## 4. Translation to hardware: an O-ring and a damper oil", "",
           "The designed k_e is the stiffness of the O-ring support; the paper set it by "
           "the O-ring preload and estimated it from a static deflection test: 0.04, 0.14 "
           "and 0.38 N/µm (Table 3). The designed c_e is the damping of the squeeze film "
           "of section 4.3 (radius 3.8 mm, length 4.3 mm, radial clearance 100 µm, open "
           "ends), which is proportional to the oil's dynamic viscosity: "
           f"`SqueezeFilmDamper(...).damping() / oil.viscosity` = {per_mu:.4g} N s/m per "
           f"Pa s (finite-length Reynolds solution, full film; the short-damper closed form "
           f"gives {per_mu_short:.4g}). For 1 cSt silicone (density "
           f"{SILICONE_GRADES[1]:g} kg/m³) that is {per_cst_1:.3f} N s/m; the paper "
           f"quotes 0.78 N s/m for 1 cSt (section 4.3), the short-damper closed form's "
           f"{per_mu_short * Oil.silicone(1).viscosity:.3f}. The kinematic viscosity is "
           "μ / ρ with the densities of `SILICONE_GRADES` (interpolated between grades).",
           ""]
    out += table(["design", "k_e [N/µm]", "c_e [N s/m]", "μ [mPa s]", "silicone [cSt]",
                  "nearest grades [cSt]", "cSt at the paper's 0.78 N s/m per cSt"],
                 rows) + [""]
    out += [f"The purchasable supports: the three preloads of Table 3 and an O-ring of the "
            f"designed stiffness, each with one of the {len(grades)} silicone grades of "
            f"`SILICONE_GRADES` or no oil ({r_tol['n_options']} combinations, "
            "`SupportHardware`), ranked by `rank_hardware` at every operating point of a "
            "design and listed by the worst of them (a stronger test than at the "
            "worst-case speed alone; the O-rings' own damping is not modelled). Over the "
            f"five speeds, nominal clearance ({r_speed['secs']:.2f} s):", ""]
    hdr = ["rank", "stiffness", "oil", "c_e [N s/m]", "worst ζ", "worst at"]
    out += table(hdr, r_speed["rows"]) + [""]
    out += [f"Over the three clearances and three speeds ({r_tol['secs']:.2f} s):", ""]
    out += table(hdr, r_tol["rows"]) + [""]
    out += [f"![Hardware on the worst-case map]({fig_path})", ""]

    zp_c, zp_f = z_paper_speed
    out += ["### Does stabkit agree with the paper's choice?", "",
            f"The paper settled on k_e ≈ 0.04 N/µm with 22 cSt mineral oil, later 20 cSt "
            f"silicone (section 4.4), and ran stably to 1.2 million rpm. In the damper "
            f"above 20 cSt silicone gives c_e = {c_paper:.3g} N s/m.", "",
            f"- **Nominal clearance, speed range.** stabkit asks for k_e = "
            f"{nu(spd['res'].k_e)} N/µm and c_e = {spd['res'].c_e:.3g} N s/m "
            f"({fit_s:.3g} cSt silicone, between the {below_s:g} and {above_s:g} cSt "
            f"grades): worst ζ = {spd['res'].value:.4f}. The paper's support gives "
            f"ζ ≥ {zp_c[spd['inside']].min():.4f} over the range (frequency-dependent film: "
            f"{zp_f[spd['inside']].min():.4f}), rank {rank_paper_speed} of the purchasable "
            f"options; the best purchasable one there is {r_speed['order'][0][0]} with "
            f"{r_speed['order'][0][1]} (worst ζ = "
            f"{r_speed['worst'][r_speed['order'][0]]:.4f}; with a preload of Table 3: "
            f"{r_speed['best_preload'][0]} with {r_speed['best_preload'][1]}, "
            f"{r_speed['worst'][r_speed['best_preload']]:.4f}). stabkit agrees that the "
            "paper's support is stable over the whole range, as observed, but not that "
            "it is the best for a 10 µm "
            f"bearing: {spd['res'].k_e / PAPER_KE:.2g} times the stiffness and "
            f"{spd['res'].c_e / c_paper:.2g} times the damping would give more margin.",
            f"- **With the clearance tolerance.** Over 8-12 µm and the speed range the "
            f"optimum moves to k_e = {nu(res.k_e)} N/µm, {res.k_e / PAPER_KE:.2f} times the "
            f"paper's 0.04 N/µm, with c_e = {res.c_e:.3g} N s/m ({fit_t:.3g} cSt, between "
            f"{below_t:g} and {above_t:g} cSt): worst ζ = {res.value:.4f}, reached at "
            f"{tol['worst_words']}. Among the purchasable combinations the paper's "
            f"0.04 N/µm with 20 cSt ranks {rank_paper_tol} (worst ζ = "
            f"{r_tol['worst'][paper_key]:.4f}); the {fit_t:.3g} cSt in between is not a "
            "grade of the table, and the best purchasable combination keeps only "
            f"{r_tol['worst'][r_tol['order'][0]] / res.value * 100:.0f} % of the optimum's "
            "worst-case damping ratio: a viscosity between the grades (a blend, or another "
            "oil) is worth more than the choice of preload. The worst case is flat in k_e "
            "(within 0.01 of the best grid value "
            f"from {nu(kr[0])} to {nu(kr[1])} N/µm, with c_e chosen for each) and narrower "
            f"in c_e ({cr[0]:.3g} to {cr[1]:.3g} N s/m). "
            + ("Here stabkit agrees with the paper's choice of stiffness and, among the "
               "grades on offer, of the oil." if rank_paper_tol == 1 and
               kr[0] <= PAPER_KE <= kr[1] else
               "The paper's stiffness lies "
               f"{'inside' if kr[0] <= PAPER_KE <= kr[1] else 'outside'} "
               "that flat range; its oil is not the best grade on offer here."), "",
            "Why the numbers should not be read too closely:", "",
            "- The paper did not optimise a model: it tuned preload and oil by the "
            "threshold speed in run-ups to 600 000 rpm (Table 3). At 0.04 N/µm no "
            "threshold was seen with any oil (nor without oil), so the experiment could "
            "not rank the oils at that stiffness; 22 cSt was kept because it was best at "
            "0.14 N/µm. Its choice is a stable support, not a measured optimum.",
            "- The model leaves out the O-rings' own damping, which the paper found large "
            "enough to stabilise the rotor at 0.04 N/µm without oil; with it, the oil has "
            "less of the designed c_e to supply. The O-ring stiffness is a static "
            "estimate of a visco-elastic "
            "element whose dynamic stiffness is higher.",
            "- The damper coefficient carries a factor of two: the full (2π) film gives "
            "the value used here, a cavitated (π) film half of it, which would double the "
            "viscosity needed.",
            "- The objective is the least damping ratio of the linear model with constant "
            "film coefficients at half-synchronous whirl; the paper's criterion is the "
            "onset of subsynchronous whirl (ζ > 0), which every support in the stable "
            "region of the map meets.", ""]
    return out, dict(per_mu=per_mu, c_paper=c_paper, r_speed=r_speed, r_tol=r_tol)


def timings(nom: dict, spd: dict, tol: dict, total: float) -> list[str]:
    def row(name: str, secs: float, target: float | None) -> list[str]:
        if target is None:
            return [name, f"{secs:.2f}", "-", "-"]
        return [name, f"{secs:.2f}", f"{target:g}", "yes" if secs <= target else "no"]

    rows = [row("nominal, wide box (1 point; the first call, compiling the SDPs)", nom["t"],
                TARGET_NOMINAL),
            row("nominal, rules' box (1 point)", nom["t_rules"], TARGET_NOMINAL),
            row("robust, 5 speeds", spd["t"], TARGET_ROBUST),
            row("robust, 5 speeds, back-off 1e-2", spd["t_b"], TARGET_ROBUST),
            row("robust, 5 speeds, frequency-dependent films", spd["t_f"], TARGET_ROBUST),
            row("robust, 3 clearances", tol["t_c"], None),
            row(f"robust, 3 clearances x {len(TOL_SPEEDS_RPM)} speeds (9 points)",
                tol["t_cs"], None),
            row("the same, back-off 1e-2", tol["t_cs_b"], None)]
    return (["## 5. Timings", "",
             "Wall time of each `design_support_si` call on this machine (2 cores, one BLAS "
             "thread), the films solved beforehand; the benchmark targets are 10 s for a "
             "nominal design and 30 s for a robust one over five operating points.", ""]
            + table(["design", "time [s]", "target [s]", "met"], rows)
            + ["", f"Films: {spd['t_films']:.2f} s for the five speeds, "
               f"{tol['t_films']:.2f} s for the tolerance grid. The whole script ran in "
               f"{total:.0f} s.", ""])


# ----------------------------------------------------------------------------- main

def main() -> None:
    t0 = time.perf_counter()
    design = load_design(bundled_example("spindle"))
    study = Study(design)
    system = study.system()
    speed_system = study.speed_system
    doc = ["# Support design for the seed's spindle", "",
           "Generated by `python scripts/make_support_design.py`: every number and figure "
           "below is computed by that script from stabkit, except the seed paper's values "
           "(Waumans et al., J. Micromech. Microeng. 21 (2011) 104014: Table 2, Table 3, "
           "sections 3.2, 4.3 and 4.4), which it quotes. The method is that of "
           "`stabkit.optimize` (convex steps on the whirl polynomial with certificates, "
           "see DESIGN.md section 5 and the module's docstring); ζ is the damping ratio "
           "of the least-stable mode, -Re s / |s|.", ""]
    t = time.perf_counter()
    out, nom = nominal(design, system)
    doc += out
    print(f"  nominal: {time.perf_counter() - t:.1f} s")
    t = time.perf_counter()
    out, spd = speed_range(speed_system, nom["res"])
    doc += out
    print(f"  speed range: {time.perf_counter() - t:.1f} s")
    t = time.perf_counter()
    out, tol = tolerance(speed_system)
    doc += out
    print(f"  tolerance: {time.perf_counter() - t:.1f} s")
    t = time.perf_counter()
    out, _ = hardware(nom, spd, tol)
    doc += out
    print(f"  hardware: {time.perf_counter() - t:.1f} s")
    doc += timings(nom, spd, tol, time.perf_counter() - t0)
    write_page(OUT, "\n".join(doc) + "\n")
    print(f"total {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    with threadpool_limits(limits=1, user_api="blas"):
        main()
