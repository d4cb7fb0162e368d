"""What each ``stabkit`` command computes and prints, once :mod:`stabkit.cli` has parsed
its arguments and read the design.

:func:`run_command` runs the command on the design's :class:`~stabkit.study.Study`, prints
its result (text, JSON or JUnit XML) and writes its figures, and returns the exit status of
the answer: 0 pass or stable, 1 a rule fails or unstable. Failures propagate as exceptions,
which :func:`stabkit.cli.main` turns into one line and an exit status.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from .files import replacing, save_figure
from .rules import DesignCheck
from .study import FLEXIBLE_MODES, Study
from .support_advice import SupportAdvice
from .textout import clean_text, strict_json

__all__ = ["run_command"]

_STATUS_MARK = {"pass": "pass", "advice": "ADVICE", "fail": "FAIL", "off": "off", "n/a": "n/a"}


def _fmt(v) -> str:
    return "-" if v is None else f"{v:.4g}"


def _bearing_line(study: Study) -> str | None:
    """'bearing: two-axial-groove, eps = 0.584, attitude 44.7 deg', or None without a
    solved bearing."""
    eq = study.equilibrium
    if eq is None:
        return None
    kind = (study.design.bearing.type or study.bearing.geometry.name).replace("_", "-")
    return (f"bearing: {kind}, eps = {eq.eccentricity_ratio:.3g}, "
            f"attitude {math.degrees(eq.attitude_angle):.1f} deg")


def _bearing_json(study: Study) -> dict | None:
    """The solved bearing and its equilibrium for JSON output, or None."""
    if study.equilibrium is None:
        return None
    d = study.design_dict()
    return {"bearing": d["bearing"], "load": d["load"], "load_angle": d["load_angle"],
            "equilibrium": d["equilibrium"]}


def _print_check(chk: DesignCheck, bearing: str | None = None,
                 advice: SupportAdvice | None = None) -> None:
    print(f"design: {clean_text(chk.name)}")
    if bearing:
        print(bearing)
    width = max(len(r.rule) for r in chk.results)
    for r in chk.results:
        line = f"  {_STATUS_MARK[r.status]:<6} {r.rule:<{width}}  {_fmt(r.value):>9}  {r.limit}"
        print(clean_text(line + (f"  ({r.note})" if r.note else "")))
    for n in chk.notes:
        print(f"  note: {clean_text(n)}")
    if advice is not None:
        print(f"  best support: {advice.summary}")
    print("result: " + ("pass" if chk.passed else "FAIL"))


def _advice(study: Study) -> SupportAdvice | None:
    """Which support is best, for a design with a support that is not stable at its
    speed (the sentence of the report and of ``optimize --within-rules``)."""
    if study.design.rigid_support or study.check().design_damping.stable:
        return None
    return study.support_advice()


def _print_modes(title: str, modes) -> None:
    print(title)
    print("  eigenvalue [1/s]                 f_n [Hz]   f_d [Hz]   damping   log dec   whirl")
    for m in modes:
        s = m.eigenvalue
        print(f"  {s.real:>12.5g} {s.imag:>+12.5g}j   {m.natural_freq / 6.283185307:>9.5g}"
              f"  {m.damped_freq / 6.283185307:>9.5g}  {m.damping_ratio:>8.4f}"
              f"  {m.log_decrement:>8.4g}   {m.whirl}")


def _write_atomic(fig, path: Path) -> None:
    save_figure(fig, path, dpi=130, bbox_inches="tight")



def _optimize(study: Study, args) -> int:
    design = study.design
    speeds = study.operating_speeds(args.robust)
    best = study.optimize(robust=args.robust, within_rules=args.within_rules)
    exact = study.damping_over_frequency(best, speeds) if args.robust else None
    if args.output:
        import matplotlib
        matplotlib.use("Agg")
        ax = best.plot()
        ax.figure.suptitle(clean_text(design.name), fontsize=9, parse_math=False)
        _write_atomic(ax.figure, Path(args.output))
    rpm = 30 / math.pi
    if args.json:
        print(strict_json({"design": design.name, "speeds_rpm": (speeds * rpm).tolist(),
                           **best.to_dict()}))
    else:
        print(f"design: {clean_text(design.name)}")
        print(f"  status: {best.status}: {best.message}")
        print(f"  best support: k_e = {best.k_e * 1e-6:.4g} N/um, c_e = {best.c_e:.4g} N s/m "
              f"(K_e = {best.K_e:.4g}, C_e = {best.C_e:.4g} of the film at "
              f"{speeds[0] * rpm:,.0f} rpm)")
        stabilised = not best.status.startswith("not stabilisable")
        for i, (w, z, cz, dr) in enumerate(zip(speeds, best.damping, best.certified,
                                               best.decay_rate, strict=True)):
            line = f"  at {w * rpm:>11,.0f} rpm: least-stable damping ratio {z:.4g}, "
            line += (f"certified >= {cz:.4g}" if stabilised else
                     f"growth rate {-dr:.4g} 1/s (certified decay rate >= {cz:.4g} 1/s)")
            if exact is not None and exact[i] is not None:
                line += f"; {exact[i]:.4g} with the film solved over frequency"
            print(line)
        for cert in best.certificates:
            print(f"  certificate: {cert.kind}, level {cert.level:.4g}, "
                  f"{'verified' if cert.verified else 'NOT verified'}: {cert.scope}")
        if not args.robust:
            print(f"  verdict: {study.advice_on(best, args.within_rules).summary}")
        if not stabilised and args.within_rules:
            print("  note: no support within the rules' box stabilises the rotor; without "
                  "--within-rules the search covers the map's range (map.K_e, map.C_e).")
        print(f"  {best.iterations} iterations, {best.n_sdp} SDPs, {best.elapsed:.2f} s")
        if args.output:
            print(f"wrote {args.output}")
    return 0 if best.status == "ok" else 1


def _report(study: Study, folder: Path) -> int:
    from .report import build_report, write_report

    import matplotlib
    matplotlib.use("Agg")
    report = build_report(study.run())
    folder.mkdir(exist_ok=True)
    html_path, json_path = write_report(report, folder)
    print(f"design: {clean_text(study.design.name)}")
    for line in report.summary_lines():
        print(f"  {line}")
    print(f"wrote {html_path} and {json_path} ({report.data['elapsed_s']:.1f} s)")
    return 0 if report.data["check"]["passed"] else 1


def _tolerance(study: Study, args: argparse.Namespace) -> int:
    """The tolerance study of the design: its summary printed, its samples, figures and
    worst samples written into the output folder."""
    from .parallel import Engine
    from .tolerance import tolerance_study

    import matplotlib
    matplotlib.use("Agg")
    folder = Path(args.output)
    engine = Engine(scheduler=args.scheduler, workers=args.workers)
    folder.mkdir(exist_ok=True)
    result = tolerance_study(study.design, args.samples, args.seed, args.qmc, engine,
                             folder=folder / "chunks")
    written = [result.write_csv(folder / "samples.csv"),
               *result.write_worst(folder, min(5, result.summary.solved))]
    for name, ax in (("tornado.png", result.plot()),
                     ("damping.png", result.summary.plot_distribution())):
        ax.figure.suptitle(clean_text(study.design.name), fontsize=9, parse_math=False,
                           y=1.0, va="bottom")
        written.append(save_figure(ax.figure, folder / name, dpi=130, bbox_inches="tight"))
    summary = folder / "summary.json"
    with replacing(summary) as (tmp,):
        Path(tmp).write_text(strict_json(result.to_dict()) + "\n", encoding="utf-8")
    written.append(summary)
    if args.json:
        print(strict_json({**result.to_dict(), "files": [str(p) for p in written]}))
    else:
        print(f"design: {clean_text(study.design.name)}")
        for line in result.lines():
            print(f"  {line}")
        print(f"wrote {', '.join(str(p) for p in written)}")
    return 0 if result.summary.instability.count == 0 else 1


def _sweep(study: Study, args: argparse.Namespace) -> int:
    """A sweep of design fields: its table (and map) written, its summary printed."""
    from .parallel import Engine
    from .sweep import sweep, varied_field

    import matplotlib
    matplotlib.use("Agg")
    fields = [varied_field(text) for text in args.vary]
    engine = Engine(scheduler=args.scheduler, workers=args.workers)
    result = sweep(study.design, fields, args.lhs, args.seed, engine)
    folder = Path(args.output)
    folder.mkdir(exist_ok=True)
    written = [result.write_csv(folder / "sweep.csv")]
    if len(fields) == 2 and args.lhs is None:
        ax = result.plot()
        ax.figure.suptitle(clean_text(study.design.name), fontsize=9, parse_math=False)
        written.append(save_figure(ax.figure, folder / "map.png", dpi=130,
                                   bbox_inches="tight"))
    print(f"design: {clean_text(study.design.name)}")
    for line in result.lines():
        print(f"  {line}")
    print(f"wrote {', '.join(str(p) for p in written)}")
    return 0


def _threshold(study: Study, folder: Path, as_json: bool) -> int:
    design = study.design
    study.point         # a load the film cannot carry is refused first, as by check
    import matplotlib
    matplotlib.use("Agg")
    summary = study.threshold()
    if study.flexible:
        diagram = summary.diagram
        figures = {"campbell.png": summary.plot()}
    else:
        diagram = summary.campbell
        figures = {"campbell.png": diagram.plot()}
    figures["root_locus.png"] = diagram.root_locus().plot()
    with replacing(*(folder / name for name in figures)) as temps:   # the pair, or neither
        for tmp, ax in zip(temps, figures.values(), strict=True):
            ax.figure.suptitle(clean_text(design.name), fontsize=9, parse_math=False)
            ax.figure.savefig(tmp, format="png", dpi=130, bbox_inches="tight")
    if as_json:
        print(strict_json({"design": design.name, **summary.to_dict(),
                           "figures": [str(folder / n) for n in figures]}))
    else:
        print(f"design: {clean_text(design.name)}")
        for line in summary.lines():
            print(f"  {line}")
        print(f"wrote {', '.join(str(folder / n) for n in figures)}")
    return 0 if summary.stable_at_design_speed else 1


def run_command(args: argparse.Namespace, study: Study) -> int:
    """Run the command of ``args`` (parsed by :mod:`stabkit.cli`) on ``study`` and print
    its result; returns the exit status (0 or 1, see :data:`stabkit.cli.EXIT_STATUSES`)."""
    design = study.design
    if args.command == "check":
        chk = study.check()
        if args.format == "junit":
            print(chk.to_junit(), end="")
        elif args.json or args.format == "json":
            out = chk.to_dict()
            if study.equilibrium is not None:
                out["bearing"] = _bearing_json(study)
            advice = _advice(study)
            if advice is not None:
                out["support_advice"] = advice.to_dict()
            print(strict_json(out))
        else:
            _print_check(chk, _bearing_line(study), _advice(study))
        return 0 if chk.passed else 1
    if args.command == "map":
        iso, chk = study.map(), study.check()
        import matplotlib
        matplotlib.use("Agg")
        ax = chk.plot()
        ax.figure.suptitle(clean_text(design.name), fontsize=9, parse_math=False)
        _write_atomic(ax.figure, Path(args.output))
        K, C, z = iso.optimum
        there = ("" if chk.governing is None else
                 f" of {chk.governing.model} ({chk.zeta_constant_coefficients:.4g} on the map)")
        print(f"wrote {args.output}: least-stable damping ratio {chk.zeta_design:.4g} at the "
              f"design point{there}, {z:.4g} at the map optimum K_e = {K:.3g}, C_e = {C:.3g}")
        advice = _advice(study)
        if advice is not None:
            print(f"best support: {advice.summary}")
        return 0
    if args.command == "threshold":
        return _threshold(study, Path(args.output), args.json)
    if args.command == "report":
        return _report(study, Path(args.output))
    if args.command == "optimize":
        return _optimize(study, args)
    if args.command == "tolerance":
        return _tolerance(study, args)
    if args.command == "sweep":
        return _sweep(study, args)
    modes = study.modes()
    if study.flexible:
        return _flexible_modes(study, modes.flexible.modes, args.json)
    if args.json:
        out = {"design": design.name, "supported": None if modes.supported is None
               else modes.supported.to_dict(), "rigid": modes.rigid.to_dict()}
        if study.equilibrium is not None:
            out["bearing"] = _bearing_json(study)
        print(strict_json(out))
        return 0
    print(f"design: {clean_text(design.name)}")
    if study.equilibrium is not None:
        print(_bearing_line(study))
    if modes.supported is not None:
        _print_modes("on the flexible, damped support:", modes.supported.modes)
    _print_modes("on a rigid mount:", modes.rigid.modes)
    return 0


def _flexible_modes(study: Study, modes, as_json: bool) -> int:
    """The lowest modes of a flexible rotor on its films at the design speed."""
    design = study.design
    if as_json:
        print(strict_json({"design": design.name, "flexible": [
            {**m.mode.to_dict(), "frequency_Hz": m.frequency} for m in modes]}))
        return 0
    print(f"design: {clean_text(design.name)}")
    _print_modes(f"the flexible rotor on {study.flexible_system.film_model} at "
                 f"{design.speed * 30 / math.pi:,.0f} rpm ({FLEXIBLE_MODES} lowest modes):",
                 [m.mode for m in modes])
    return 0
