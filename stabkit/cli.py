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
    stabkit tolerance [DESIGN] [-n N] [--seed S] [--qmc] [--scheduler ADDRESS | --workers K]
                      [-o DIR]          tolerance study of the design's [tolerance] on Dask:
                                        probability of whirl below the top speed, rules,
                                        percentiles, sensitivities; exit 0 when no sample
                                        whirls below the top speed, 1 when one does
    stabkit sweep [DESIGN] --vary section.key=start:stop:count[:log] ... [--lhs N]
                  [--scheduler ADDRESS | --workers K] [-o DIR]
                                        onset, damping and rules over a grid (or a Latin
                                        hypercube) of design fields; a map where two vary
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
import os
import sys
import warnings
from pathlib import Path

from .errors import ConvergenceError, InputError, JournalContact

__all__ = ["EXIT_STATUSES", "main"]

EXIT_STATUSES = """\
exit status:
  0    pass: every rule passes, stable at the design speed, a support found
  1    fail: a rule fails, unstable at the design speed, no support found
  2    invalid input: the design file (a load above what the film can carry included),
       an option, or an output path that cannot be written (one line naming it)
  3    a solver could not answer: an equilibrium not found, no convergence or out of
       memory (one line: the residual, the speed and the field most likely responsible)
  4    an internal error: one line naming the command and the design; please report it
       (--debug shows the traceback)
  130  interrupted (Ctrl-C)
A closed pipe (stabkit check | head -1) ends the command silently with status 0."""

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
    if command in ("report", "threshold", "tolerance", "sweep"):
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
    tl = sub.add_parser("tolerance", help="tolerance study: the probability that a built "
                        "rotor whirls, from the design's [tolerance] (samples run on Dask)")
    tl.add_argument("design", nargs="?", help=help_design)
    tl.add_argument("-n", "--samples", type=int, default=200, help="number of samples "
                    "(default 200)")
    tl.add_argument("--seed", type=int, default=0, help="seed of the samples (default 0): "
                    "the same seed gives the same samples and results")
    tl.add_argument("--qmc", action="store_true", help="scrambled Sobol points instead of "
                    "plain Monte Carlo")
    where = tl.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler "
                       "(tcp://host:port; default $STABKIT_SCHEDULER, else a local cluster)")
    where.add_argument("--workers", type=int, help="worker processes of the local cluster "
                       "(default the core count; 0 runs in this process)")
    tl.add_argument("-o", "--output", default="tolerance", help="folder for samples.csv, "
                    "summary.json, tornado.png, damping.png and worst-*.toml, created when "
                    "its parent exists; its chunks/ keeps the finished samples, from which "
                    "the same command resumes (default: ./tolerance)")
    tl.add_argument("--json", action="store_true", help="print the summary as JSON")
    sw = sub.add_parser("sweep", help="onset speed, damping and design rules over a grid of "
                        "design fields (samples run on Dask)")
    sw.add_argument("design", nargs="?", help=help_design)
    sw.add_argument("--vary", action="append", default=[], metavar="FIELD=START:STOP:COUNT",
                    help="a field and its values in its design-file unit, e.g. "
                    "support.stiffness=0.02:0.5:20 (N/um); add :log for log spacing; "
                    "repeat for more fields")
    sw.add_argument("--lhs", type=int, help="a Latin hypercube of this many points over the "
                    "fields' ranges instead of the full grid")
    sw.add_argument("--seed", type=int, default=0, help="seed of the Latin hypercube")
    where = sw.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler")
    where.add_argument("--workers", type=int, help="worker processes of the local cluster "
                       "(0 runs in this process)")
    sw.add_argument("-o", "--output", default="sweep", help="folder for sweep.csv (and "
                    "map.png where two fields vary on a grid), created when its parent "
                    "exists (default: ./sweep)")
    r = sub.add_parser("report", help="write the stability-threshold report (HTML and JSON)")
    r.add_argument("design", nargs="?", help=help_design)
    r.add_argument("-o", "--output", default="report", help="folder for report.html and "
                   "report.json, created when its parent exists (default: ./report)")
    return p


def _failure(exc: Exception, command: str, design: str) -> tuple[int, str]:
    """The exit status and the message for an exception that ended ``command``."""
    if isinstance(exc, InputError):
        return 2, f"error: {exc}"
    if isinstance(exc, OSError) and exc.filename:      # a file it could not read or write
        return 2, f"error: {exc.strerror}: {exc.filename}"
    if isinstance(exc, (FileNotFoundError, IsADirectoryError, PermissionError)):
        return 2, f"error: {exc}"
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
    status, or, with ``--debug``, propagates with its traceback. The arguments are parsed
    before the numerical modules are imported, so that ``--help`` and an invalid option
    answer at once and Ctrl-C at any moment ends in "interrupted".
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
        _check_output(args.command, getattr(args, "output", None))
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always" if not args.debug else "default")
            from .design import load_design
            from .examples import bundled_example

            design = load_design(bundled_example() if args.design is None else args.design)
            name = design.name
            from .commands import run_command      # the numerical modules, once the design
            from .progress import show_progress    # is known to be valid
            from .study import Study

            show_progress(not args.quiet)
            status = run_command(args, Study(design))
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
    as one ``note:`` line each on stderr, the first of each kind and a count of the others
    (the same caveat at other speeds); numerical warnings of the libraries are not shown
    (``--debug`` shows every warning as Python does)."""
    kinds: dict[type, list[str]] = {}
    for w in caught:
        text = _one_line(str(w.message))
        if issubclass(w.category, UserWarning) and w.category.__module__.startswith(
                "stabkit") and text not in kinds.setdefault(w.category, []):
            kinds[w.category].append(text)
    for kind, texts in kinds.items():
        if texts:
            print(f"stabkit: note: {texts[0]}", file=sys.stderr)
        if len(texts) > 1:
            print(f"stabkit: note: {len(texts) - 1} more notes of this kind "
                  f"({kind.__name__}) for other speeds or positions; --debug shows each.",
                  file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
