"""The lobed-bearing study of Viana, Alves and Machado (2022) for docs/validation.md.

The rotor of :mod:`stabkit.examples.viana2022` (FE shaft, disk, journal sleeves) on two
elliptical or three-lobe bearings, preload 0.25 and 0.8, at 15, 30, 35, 45 and 60 Hz: the
first critical speed, the Sommerfeld numbers, the orbits at bearing 1 (the paper's Figs.
5 to 8) and the full-spectrum peaks of the linear and nonlinear models against the paper's
Tables 1 to 4 (stabkit/validation/data/viana2022_full_spectrum.csv); and, from the linear model only, the
critical speed of the alternatives the paper leaves open and the settled +1x amplitude
against speed, which explain the 35 Hz runs. Nothing is tuned.

Run by ``python scripts/make_validation.py`` (``--only-lobed`` rewrites this section).
"""

from __future__ import annotations

import csv
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from ..viana import first_critical, forward_1x, forward_modes, sommerfeld

DATA = Path(__file__).resolve().parents[1] / "data" / "viana2022_full_spectrum.csv"
HEADING = "## The lobed-bearing rotor of Viana et al. (2022): orbits and full spectra"
CASES = (("elliptical", 0.25, 1), ("elliptical", 0.8, 2), ("three_lobe", 0.25, 3),
         ("three_lobe", 0.8, 4))
SPEEDS = (15.0, 30.0, 35.0, 45.0, 60.0)
ORDERS = (-3, -2, -1, 1, 2, 3)
DURATION = 2.0          # simulated time of each run [s]; the second half is the orbit
NODE = 2                # bearing 1 (the paper's node 3)
PAPER_CRITICAL = 37.0   # the paper's first critical speed, "about 37 Hz" [Hz]
PAPER_READING = (36.5, 37.5)   # "about 37 Hz" read as this interval [Hz]
VARIANTS = {"chosen": "chosen (unequal elements, sleeves)",
            "no_sleeves": "without the journal sleeves",
            "equal": "18 equal elements (544 mm span), sleeves"}
SWEEP = np.unique(np.round(np.concatenate([np.arange(12.0, 62.01, 0.5),
                                           np.arange(33.0, 38.01, 0.025)]), 3))
"""Speeds of the settled linear response [Hz]: 0.5 Hz steps, 0.025 Hz about the critical."""


def paper_table() -> dict:
    """(bearing, preload, speed, model) -> {order: amplitude [m] or None}."""
    out = {}
    with DATA.open() as fh:
        rows = [r for r in csv.reader(fh) if r and not r[0].startswith("#")]
    for r in rows:
        key = (r[1], float(r[2]), float(r[3]), r[4])
        out[key] = {o: (float(v) if v else None) for o, v in zip(ORDERS, r[5:], strict=True)}
    return out


def _model(variant: str, kind: str, preload: float, speed: float):
    """TransientModel of a rotor variant (:data:`VARIANTS`) on two equal bearings.

    Parameters
    ----------
    variant : {"chosen", "no_sleeves", "equal"}
        The rotor of :func:`stabkit.examples.viana2022.rotor`, the same without its journal
        sleeves, or the same disk and sleeves on 18 equal elements (0.7 m; disk at node
        index 6, bearings at 2 and 16).
    kind, preload :
        Bearing (:func:`stabkit.examples.viana2022.bearing`).
    speed : float
        Shaft speed [Hz].
    """
    from ...examples import viana2022
    from ...fe import FERotor
    from ...fe_films import TRANSIENT_GRID
    from ...transient import TransientModel

    if variant == "chosen":
        return viana2022.model(kind, preload, speed_hz=speed)
    if variant == "no_sleeves":
        r = viana2022.rotor(sleeves=False)
    else:
        chosen = viana2022.rotor()
        r = FERotor.uniform(chosen.shaft.nodes[-1], viana2022.SHAFT_DIAMETER, 18,
                            disks=chosen.disks, alpha=chosen.alpha, beta=chosen.beta,
                            material=viana2022.STEEL_1020)
    b = viana2022.bearing(kind, preload)
    return TransientModel(r, 2 * np.pi * speed, {j: b for j in viana2022.BEARING_NODES},
                          viana2022.static_force(r), (viana2022.UNBALANCE,), TRANSIENT_GRID)


def _run(args) -> dict:
    """One case at one speed, linear and nonlinear, started on the linear steady orbit
    (runs in a worker process)."""
    from ...progress import show_progress

    show_progress(False)
    kind, preload, speed = args
    model = _model("chosen", kind, preload, speed)
    out = {"kind": kind, "preload": preload, "speed": speed,
           "harmonic": dict(zip((-1, 1), forward_1x(model), strict=True))}
    for linear in (True, False):
        t0 = time.perf_counter()
        res = model.simulate(DURATION, linear=linear, start="harmonic")
        orbit = res.orbit(NODE)
        name = "linear" if linear else "nonlinear"
        out[name] = {"peaks": orbit.spectrum().peaks(ORDERS),
                     "periodicity": orbit.periodicity,
                     "window": orbit.time[-1] - orbit.time[0] + res.dt,
                     "step_error": res.step_error,
                     "x": orbit.x, "y": orbit.y, "elapsed": time.perf_counter() - t0}
    return out


def _critical(variant: str, kind: str, preload: float) -> float:
    """First forward critical speed [Hz] of a rotor variant (:func:`first_critical`)."""
    return first_critical(lambda f: _model(variant, kind, preload, f))


def _linear(args) -> dict:
    """The linear study of one bearing (runs in a worker process): for each rotor variant
    the critical speed, the lightly damped forward modes within 20 % of it (the first
    bending mode, split by the bearings' anisotropy), the settled +1x amplitude at 35 Hz
    and at the paper's ratio of 35 Hz to its critical speed (also with the critical speeds
    of :data:`PAPER_READING`); the chosen rotor's +1x amplitude over :data:`SWEEP`."""
    kind, preload = args
    out = {"kind": kind, "preload": preload, "sweep": np.array(
        [forward_1x(_model("chosen", kind, preload, f))[1] for f in SWEEP])}
    for variant in VARIANTS:
        crit = _critical(variant, kind, preload)
        same_ratio = crit * SPEEDS[2] / PAPER_CRITICAL
        modes = forward_modes(_model(variant, kind, preload, crit))
        out[variant] = {"critical": crit, "modes": modes[modes[:, 0] < 1.2 * crit],
                        "reading": [forward_1x(_model(variant, kind, preload,
                                                       crit * SPEEDS[2] / p))[1]
                                    for p in PAPER_READING],
                        "at_35": forward_1x(_model(variant, kind, preload, SPEEDS[2]))[1],
                        "same_ratio": same_ratio,
                        "at_ratio": forward_1x(_model(variant, kind, preload,
                                                       same_ratio))[1]}
    return out


def _fmt(v) -> str:
    return "–" if v is None else f"{v:.3g}"


def _response_figure(lin: dict, paper: dict, figs_dir: Path, save) -> str:
    """Settled linear +1x amplitude at bearing 1 against speed, one panel per bearing,
    with the paper's linear +1x values; returns the figure's file name."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(11, 8), sharex=True, sharey=True,
                             constrained_layout=True)
    for ax, (kind, preload, table) in zip(axes.ravel(), CASES, strict=True):
        r = lin[(kind, preload)]
        crit = r["chosen"]["critical"]
        ax.semilogy(SWEEP, r["sweep"] * 1e6, "k-", lw=1.0, label="stabkit, settled linear")
        ax.semilogy(SWEEP * PAPER_CRITICAL / crit, r["sweep"] * 1e6, "k:", lw=1.0,
                    label=f"stabkit, speed scaled by {PAPER_CRITICAL:g} / {crit:.1f}")
        ax.semilogy(SPEEDS, [paper[(kind, preload, s, "linear")][1] * 1e6 for s in SPEEDS],
                    "ro", label="paper, linear")
        ax.axvline(crit, color="0.6", lw=0.8)
        ax.axvline(PAPER_CRITICAL, color="r", lw=0.8, ls="--")
        ax.set_title(f"Table {table}: {kind.replace('_', '-')}, preload {preload:g}",
                     fontsize=10)
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("speed [Hz]")
    for ax in axes[:, 0]:
        ax.set_ylabel("+1x amplitude at bearing 1 [µm]")
    fig.suptitle("Settled linear +1x amplitude at bearing 1 (grey: stabkit's first forward "
                 "critical speed; red dashed: the paper's)", fontsize=10)
    path = figs_dir / "viana2022_response.png"
    save(fig, path)
    plt.close(fig)
    return path.name


def _why_35(lin: dict, paper: dict, figs_dir: Path, save) -> list[str]:
    """The subsection that explains the 35 Hz runs from the linear model."""
    s35 = SPEEDS[2]
    rows = [("| bearing | rotor | first forward critical speed | lightly damped forward "
            "modes there (damping ratio) | "
            f"{s35:g} Hz / critical speed | +1x at {s35:g} Hz / paper | speed at "
            f"{s35:g} / {PAPER_CRITICAL:g} of the critical speed | +1x there / paper |"),
            "|---|---|---|---|---|---|---|---|"]
    for kind, preload, _ in CASES:
        ref = paper[(kind, preload, s35, "linear")][1]
        for variant, label in VARIANTS.items():
            v = lin[(kind, preload)][variant]
            modes = ", ".join(f"{f:.1f} Hz ({z:.4f})" for f, z in v["modes"])
            rows.append(f"| {kind.replace('_', '-')} {preload:g} | {label} | "
                        f"{v['critical']:.1f} Hz | {modes} | {s35 / v['critical']:.2f} | "
                        f"{v['at_35'] / ref:.2f} | {v['same_ratio']:.1f} Hz | "
                        f"{v['at_ratio'] / ref:.2f} |")
    base = lin[("elliptical", 0.25)]
    c = base["chosen"]
    ref = paper[("elliptical", 0.25, s35, "linear")][1]
    crits = {v: base[v]["critical"] for v in VARIANTS}
    at_ratio = [lin[(k, p)]["chosen"]["at_ratio"] / paper[(k, p, s35, "linear")][1]
                for k, p, _ in CASES]
    at_35 = [lin[(k, p)]["chosen"]["at_35"] / paper[(k, p, s35, "linear")][1]
             for k, p, _ in CASES]
    reading = [a / paper[(k, p, s35, "linear")][1] for k, p, _ in CASES
               for a in lin[(k, p)]["chosen"]["reading"]]
    away = [np.interp(s, SWEEP, lin[(k, p)]["sweep"]) / paper[(k, p, s, "linear")][1]
            for k, p, _ in CASES for s in SPEEDS if s != s35]
    inside = "within" if min(away) <= min(at_ratio) <= max(at_ratio) <= max(away) \
        else "outside"
    name = _response_figure(lin, paper, figs_dir, save)
    return [
        f"### The {s35:g} Hz runs", "",
        (f"At {s35:g} Hz the settled linear +1x amplitude is {min(at_35):.2f} to "
        f"{max(at_35):.2f} times the paper's, for the four bearings. The run is at the "
        "first forward critical speed, where the amplitude depends most on the open "
        "choices of the model. Critical speed on the elliptical bearings (preload 0.25) "
        "of the chosen rotor: "
        f"{crits['chosen']:.1f} Hz; without the journal sleeves: "
        f"{crits['no_sleeves']:.1f} Hz ({crits['no_sleeves'] - crits['chosen']:+.3f} Hz); "
        "on 18 equal elements with the sleeves (bearings 544 mm apart): "
        f"{crits['equal']:.1f} Hz ({crits['equal'] - crits['chosen']:+.1f} Hz); the "
        f"paper: about {PAPER_CRITICAL:g} Hz."), "",
        (f"**At {s35:g} Hz the chosen rotor runs at {s35 / c['critical']:.2f} of its "
        f"critical speed, the paper's at {s35 / PAPER_CRITICAL:.2f}; at "
        f"{s35 / PAPER_CRITICAL:.2f} of its critical speed ({c['same_ratio']:.1f} Hz) the "
        f"model's +1x amplitude at bearing 1 is {c['at_ratio'] * 1e6:.1f} µm, "
        f"{c['at_ratio'] / ref:.2f} times the paper's {ref * 1e6:.1f} µm at {s35:g} Hz** "
        f"(at {s35:g} Hz: {c['at_35'] * 1e6:.1f} µm, {c['at_35'] / ref:.2f} times). Over "
        f"the four bearings the ratio at the same fraction of the critical speed is "
        f"{min(at_ratio):.2f} to {max(at_ratio):.2f}. The unbalance is not rescaled: "
        "for an unbalance m e the response of a mode of modal mass M at the ratio r of "
        "speed to natural frequency is (m e / M) r^2 |H(r)|, which does not depend on "
        "where the natural frequency lies, so the comparison at equal r needs no factor "
        "(speed)^2. Each amplitude is the settled linear orbit "
        "(`TransientModel.harmonic_response`, eight coefficients at that speed's "
        "equilibrium); no time integration."), "",
        (f"What remains: the paper gives its critical speed as about {PAPER_CRITICAL:g} Hz, "
         f"and read as {PAPER_READING[0]:g} to {PAPER_READING[1]:g} Hz it puts the ratio at "
         f"{min(reading):.2f} to {max(reading):.2f} over the four bearings, because the "
         "amplitude changes steeply with speed this close to the critical speed (figure "
         "below). Away from it, at "
         + ", ".join(f"{s:g}" for s in SPEEDS if s != s35)
         + f" Hz, the settled linear +1x is {min(away):.2f} to {max(away):.2f} times the "
         f"paper's; the {s35:g} Hz ratio at the paper's fraction of the critical speed, "
         f"{min(at_ratio):.2f} to {max(at_ratio):.2f}, lies {inside} that spread. Of the "
         "open choices, the node layout moves the "
         f"critical speed by {crits['equal'] - crits['chosen']:+.1f} Hz, the sleeves by "
         f"{crits['no_sleeves'] - crits['chosen']:+.3f} Hz."), "",
        *rows, "",
        f"![Settled linear +1x amplitude at bearing 1](figures/{name})", ""]


def section(figs_dir: Path, save) -> list[str]:
    """The markdown of the section (figures saved into ``figs_dir`` with ``save``)."""
    import matplotlib.pyplot as plt

    t0 = time.perf_counter()
    paper = paper_table()
    jobs = [(k, p, s) for k, p, _ in CASES for s in SPEEDS]
    with ProcessPoolExecutor(max_workers=2) as pool:
        linear_jobs = pool.map(_linear, [(k, p) for k, p, _ in CASES])
        results = list(pool.map(_run, jobs))
        lin = {(r["kind"], r["preload"]): r for r in linear_jobs}
    t_runs = time.perf_counter() - t0
    by = {(r["kind"], r["preload"], r["speed"]): r for r in results}
    per = {m: [r[m]["periodicity"] for r in results] for m in ("linear", "nonlinear")}
    check = [abs(r["linear"]["peaks"][1] / r["harmonic"][1] - 1) for r in results]
    step = max(r["linear"]["step_error"] for r in results)
    window = [r[m]["window"] for r in results for m in ("linear", "nonlinear")]
    span = (f"{min(window):.3g}" if np.ptp(window) < 1e-9
            else f"{min(window):.3g} to {max(window):.3g}")
    out = [HEADING, "",
           ("Seed document 001 (Viana, Alves and Machado, Appl. Sci. 12 (2022) 3215), sections "
           "3.1 and 3.2: the rotor of `stabkit.examples.viana2022` (18 Timoshenko elements, "
           "disk at node 7, bearings at nodes 3 and 17 as the paper counts them; the node "
           "spacing and journal sleeves the paper leaves open are chosen and documented in "
           "that module) on two elliptical or three-lobe bearings, 3 g x 37 mm unbalance and "
           f"200 N on the disk. Each run integrates {DURATION:g} s (Newmark, average "
           "acceleration; the nonlinear model solves the Reynolds equation with the squeeze "
           "term at both bearings in every Newton iteration, the linear one uses the eight "
           "coefficients at the equilibrium); the orbit is the second half of the record "
           f"(the last {span} s, whole revolutions), the full "
           "spectrum its DFT of x + i y (forward orders positive). The paper integrates "
           "20 s and plots the last second. Nothing is tuned."), "",
           ("**Start on the linear steady orbit.** The first bending mode of this rotor is "
           "lightly damped (damping ratios in the last table below), so a run started "
           "from rest carries its free vibration for several seconds. Each run therefore "
           "starts from the static equilibrium plus the discrete steady unbalance orbit of "
           "the linear model (`simulate(..., start=\"harmonic\")`): exact for the linear "
           "model, which is periodic from its first step, and near for the nonlinear one, "
           "whose orbit differs from it only by the films' nonlinearity. The 'orbit "
           "periodicity' column is the change of the orbit over its last revolution, "
           "relative to its size: "
           f"{min(per['linear']):.1e} to {max(per['linear']):.1e} for the linear runs, "
           f"{min(per['nonlinear']):.1e} to {max(per['nonlinear']):.1e} for the nonlinear "
           "ones. The last column is the settled linear orbit from the frequency response "
           "about the same equilibrium (`TransientModel.harmonic_response`), an independent "
           "check of the linear run: their +1x amplitudes differ by at most "
           f"{max(check):.1e} (relative), the error of the time step's discrete orbit "
           f"(`TransientResult.step_error`, at most {step:.1e} here)."), ""]
    crit = lin[("elliptical", 0.25)]["chosen"]["critical"]
    out += [f"First forward critical speed on the elliptical bearings (preload 0.25), "
            f"where the first lightly damped forward whirl frequency (the shaft's first "
            f"bending mode; eight coefficients at each speed's equilibrium) equals the "
            f"speed: **{crit:.1f} Hz** (paper: about {PAPER_CRITICAL:g} Hz). "
            "Sommerfeld number S = mu N L D (R/c)^2 / W of bearing 1 under its static "
            "reaction: " + ", ".join(f"{sommerfeld(f)['S']:.3g} at {f:g} Hz"
                                     for f in (15.0, 60.0))
            + " (paper: from about 0.049 to 0.2 over 15 to 60 Hz).", ""]
    for kind, preload, table in CASES:
        name = f"{kind.replace('_', '-')} bearing, preload {preload:g}"
        out += [f"### Table {table}: {name}", "",
                "| speed | model | " + " | ".join(f"{o:+d}x stabkit / paper" for o in ORDERS)
                + " | orbit periodicity | settled linear -1x, +1x |",
                "|---|---|" + "---|" * len(ORDERS) + "---|---|"]
        for s in SPEEDS:
            r = by[(kind, preload, s)]
            for model in ("linear", "nonlinear"):
                ours = r[model]["peaks"]
                ref = paper[(kind, preload, s, model)]
                cells = []
                for o in ORDERS:
                    mine = ours.get(o)
                    mine = mine if mine is not None and mine > 1e-3 * max(
                        v for v in ours.values() if v is not None) else None
                    cells.append(f"{_fmt(mine)} / {_fmt(ref[o])}")
                settled = (f"{_fmt(r['harmonic'][-1])}, {_fmt(r['harmonic'][1])}"
                           if model == "linear" else "")
                out.append(f"| {s:g} Hz | {model} | " + " | ".join(cells)
                           + f" | {r[model]['periodicity']:.1e} | {settled} |")
        out.append("")
        ratios = {m: [by[(kind, preload, s)][m]["peaks"][1]
                      / paper[(kind, preload, s, m)][1] for s in SPEEDS]
                  for m in ("linear", "nonlinear")}
        out += ["Forward 1x amplitude, stabkit over the paper: "
                + "; ".join(f"{m} " + ", ".join(f"{v:.2f}" for v in ratios[m])
                            for m in ratios)
                + " at " + ", ".join(f"{s:g}" for s in SPEEDS) + " Hz.", ""]
        fig, axes = plt.subplots(1, 2, figsize=(11, 5))
        for ax, model in zip(axes, ("linear", "nonlinear"), strict=True):
            for s in SPEEDS:
                r = by[(kind, preload, s)][model]
                ax.plot(np.asarray(r["x"]) * 1e6, np.asarray(r["y"]) * 1e6, lw=0.9,
                        label=f"{s:g} Hz")
            ax.set_aspect("equal", adjustable="box")
            ax.set_xlabel("x [µm]")
            ax.set_title(f"{model}")
        axes[0].set_ylabel("y [µm]")
        axes[1].legend(fontsize=8)
        fig.suptitle(f"Orbits at bearing 1, {name} (paper Fig. {table + 4})", fontsize=10)
        path = figs_dir / f"viana2022_orbits_{kind}_{preload:g}.png"
        save(fig, path)
        plt.close(fig)
        out += [f"![Orbits at bearing 1, {name}](figures/{path.name})", ""]
    out += _why_35(lin, paper, figs_dir, save)
    nl = [r["nonlinear"]["elapsed"] / DURATION for r in results]
    out += [(f"Wall time per simulated second, nonlinear: {min(nl):.0f} to {max(nl):.0f} s "
            f"(median {np.median(nl):.0f} s); all {2 * len(results)} runs and the linear "
            f"study: {t_runs:.0f} s on two worker processes."), ""]
    return out
