"""The ``stabkit`` command.

    stabkit check [DESIGN] [--format text|json|junit]
                                        design rules and damping; exit 0 pass, 1 fail
    stabkit map   [DESIGN] -o FILE.png  iso-damping map of the support
    stabkit modes [DESIGN]              modes on the support and on a rigid mount
    stabkit optimize [DESIGN] [--robust] [--json]
                                        best support, certified; exit 0 when found
    stabkit report [DESIGN] [-o DIR]    HTML and JSON stability-threshold report
    stabkit threshold [DESIGN] [-o DIR] onset speed, whirl frequency, critical mode, margin;
                                        writes campbell.png and root_locus.png; exit 0 when
                                        stable at the design speed, 1 when not
    stabkit --quiet ...                 no progress bars
    stabkit --debug ...                 an error ends with its traceback, not one line

Without DESIGN the bundled example (the spindle of Waumans et al. 2011, its gas film solved
from the wave bearing) is used. Each command reads the design, runs its
:class:`~stabkit.study.Study` and prints the result; a design with a [bearing] has its oil or
gas film solved by the study, and check and modes then print the equilibrium found
(eccentricity ratio and attitude angle) when there is a load. An empty DESIGN (``""``, as
from an unset shell variable) is invalid input, never the bundled example.

Every command checks its output path before it computes, and ends with one of the exit
statuses of :data:`EXIT_STATUSES`; a failure prints one line on stderr, and a traceback
only with ``--debug``.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import warnings
from pathlib import Path

from .design import load_design
from .errors import ConvergenceError, InputError, JournalContact
from .examples import bundled_example
from .files import replacing, save_figure
from .progress import show_progress
from .rules import DesignCheck
from .study import FLEXIBLE_MODES, Study
from .support_advice import MAP_RANGE, RULES_BOX, SupportAdvice, support_advice
from .textout import clean_text, strict_json

__all__ = ["EXIT_STATUSES", "main"]

EXIT_STATUSES = """\
exit status:
  0    pass: every rule passes, stable at the design speed, a support found
  1    fail: a rule fails, unstable at the design speed, no support found
  2    invalid input: the design file, an option or an output path (one line naming it)
  3    a solver could not answer: no equilibrium, no convergence or out of memory
       (one line; the residual and the iterations of a method that did not converge)
  4    an internal error: one line naming the command and the design; please report it
       (--debug shows the traceback)
  130  interrupted (Ctrl-C)
A closed pipe (stabkit check | head -1) ends the command silently with status 0."""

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


def _check_output(command: str, output: str | None) -> None:
    """Refuse, before anything is computed, an output path the command could not write.

    report and threshold write into a folder (report creates it when its parent exists),
    map and optimize write one image file (optimize only with ``-o``).

    Raises
    ------
    InputError
        Naming the option ``-o``: an empty path, a file where a folder is expected, a folder
        where a file is expected, a folder that does not exist or is not writable, an image
        name without a .png, .pdf or .svg suffix.
    """
    if output is None:
        return
    where = f'option -o "{output}"'
    if not output:
        raise InputError("option -o: an empty path was given.")
    path = Path(output)
    if command in ("report", "threshold"):
        if path.exists() and not path.is_dir():
            raise InputError(f"{where}: is a file, not a folder.")
        if command == "threshold" and not path.is_dir():
            raise InputError(f"{where}: the folder does not exist.")
        folder = path if path.is_dir() else path.parent
        if not folder.is_dir():
            raise InputError(f"{where}: its parent folder {folder} does not exist.")
    else:
        if path.suffix.lower() not in (".png", ".pdf", ".svg"):
            raise InputError(f"{where}: use a .png, .pdf or .svg name.")
        if path.is_dir():
            raise InputError(f"{where}: is a folder, not an image file.")
        folder = path.parent
        if not folder.is_dir():
            raise InputError(f"{where}: the folder {folder} does not exist.")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError(f"{where}: the folder {folder} is not writable.")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2
        raise InputError(f"{message} (see stabkit --help).")


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="stabkit", description="Stability of rotors on fluid-film bearings.",
                epilog=EXIT_STATUSES, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-q", "--quiet", action="store_true",
                   help="no progress bars (they are shown only on a terminal anyway)")
    p.add_argument("--debug", action="store_true",
                   help="let an error end with its Python traceback instead of one line")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    help_design = "design file (TOML); default: the bundled spindle example"
    c = sub.add_parser("check", help="check the support design rules and the damping")
    c.add_argument("design", nargs="?", help=help_design)
    c.add_argument("--format", choices=("text", "json", "junit"), default="text",
                   help="output: text (default), json, or junit (JUnit XML for CI)")
    c.add_argument("--json", action="store_true", help="the same as --format json")
    m = sub.add_parser("map", help="draw the iso-damping map of the support")
    m.add_argument("design", nargs="?", help=help_design)
    m.add_argument("-o", "--output", required=True, help="image file (.png, .pdf, .svg)")
    d = sub.add_parser("modes", help="list the modes on the support and on a rigid mount")
    d.add_argument("design", nargs="?", help=help_design)
    d.add_argument("--json", action="store_true", help="print the result as JSON")
    t = sub.add_parser("threshold", help="onset speed of instability, whirl frequency, "
                       "critical mode and margin; Campbell diagram and root locus")
    t.add_argument("design", nargs="?", help=help_design)
    t.add_argument("-o", "--output", default=".", help="folder for campbell.png and "
                   "root_locus.png (default: the current folder)")
    t.add_argument("--json", action="store_true", help="print the result as JSON")
    o = sub.add_parser("optimize", help="the best support stiffness and damping, certified "
                       "(convex optimisation with cvxpy and Clarabel)")
    o.add_argument("design", nargs="?", help=help_design)
    o.add_argument("--robust", action="store_true", help="one support for five speeds across "
                   "operating.operating_range (default 0.8 to 1.2 times the speed)")
    o.add_argument("--within-rules", action="store_true", help="search only the rules' box "
                   "(K_e up to its limit, C_e in its range) instead of the map's range")
    o.add_argument("-o", "--output", help="image of the design path on the iso-damping map "
                   "(.png, .pdf, .svg)")
    o.add_argument("--json", action="store_true", help="print the result as JSON")
    r = sub.add_parser("report", help="write the stability-threshold report (HTML and JSON)")
    r.add_argument("design", nargs="?", help=help_design)
    r.add_argument("-o", "--output", default="report", help="folder for report.html and "
                   "report.json, created when its parent exists (default: ./report)")
    return p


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
            advice = support_advice(study.check(), best,
                                    RULES_BOX if args.within_rules else MAP_RANGE)
            print(f"  verdict: {advice.summary}")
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


def _run(args: argparse.Namespace, study: Study) -> int:
    """Run the command of ``args`` on ``study``; returns the exit status (0 or 1)."""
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


def _failure(exc: Exception, command: str, design: str) -> tuple[int, str]:
    """The exit status and the message for an exception that ended ``command``."""
    if isinstance(exc, InputError):
        return 2, f"error: {exc}"
    if isinstance(exc, (FileNotFoundError, IsADirectoryError, PermissionError)):
        return 2, f"error: {exc.strerror}: {exc.filename}" if exc.filename else f"error: {exc}"
    if isinstance(exc, (ConvergenceError, JournalContact)):
        return 3, f"the solver could not answer: {exc}"
    if isinstance(exc, MemoryError):
        return 3, f"the solver could not answer: out of memory ({exc or 'no detail given'})"
    return 4, (f'internal error in {command} on design "{design}": {type(exc).__name__}: '
               f"{exc}; please report it (run with --debug for the traceback)")


def _one_line(text: str) -> str:
    """``text`` with its line breaks escaped, so that a message stays on one line."""
    return text.replace("\r", "\\r").replace("\n", "\\n")


def _silence_stdout() -> None:
    """Point stdout at the null device, so that the interpreter's flush at exit does not
    raise again on a closed pipe (the Python documentation's note on SIGPIPE)."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):    # not a file (e.g. captured in a test)
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``stabkit`` command; returns the exit status (see
    :data:`EXIT_STATUSES`).

    Output that the terminal's encoding cannot show is escaped (``\\xb5`` for "µ" on an
    ASCII stdout), never an error. Every exception ends in one line on stderr and its exit
    status, or, with ``--debug``, propagates with its traceback.
    """
    for stream in (sys.stdout, sys.stderr):
        if hasattr(stream, "reconfigure"):
            stream.reconfigure(errors="backslashreplace")
    try:
        args = _parser().parse_args(argv)
    except InputError as exc:
        print(f"stabkit: error: {_one_line(str(exc))}", file=sys.stderr)
        return 2
    name = args.design if args.design is not None else "the bundled example"
    caught: list = []
    try:
        show_progress(not args.quiet)
        _check_output(args.command, getattr(args, "output", None))
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always" if not args.debug else "default")
            design = load_design(bundled_example() if args.design is None else args.design)
            name = design.name
            status = _run(args, Study(design))
        _print_notes(caught)
        sys.stdout.flush()              # a closed pipe raises here, not at the exit
        return status
    except BrokenPipeError:             # the reader has gone (stabkit check | head -1)
        _silence_stdout()
        return 0
    except KeyboardInterrupt:
        if args.debug:
            raise
        print("stabkit: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:
        if args.debug:
            raise
        _print_notes(caught)
        status, message = _failure(exc, args.command, name)
        print(f"stabkit: {_one_line(message)}", file=sys.stderr)
        return status


def _print_notes(caught: list) -> None:
    """stabkit's own warnings (physics caveats, such as a film leaving the laminar regime)
    as one ``note:`` line each on stderr; numerical warnings of the libraries are not
    shown (``--debug`` shows every warning as Python does)."""
    seen = set()
    for w in caught:
        text = _one_line(str(w.message))
        if issubclass(w.category, UserWarning) and w.category.__module__.startswith(
                "stabkit") and text not in seen:
            seen.add(text)
            print(f"stabkit: note: {text}", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
