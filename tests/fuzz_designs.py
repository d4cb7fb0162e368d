"""Mutated design files through the command line, each case in a forked child process.

Run:  PYTHONPATH=. python tests/fuzz_designs.py [N]     (N cases, 300 by default; the tests
run 300 of them, tests/test_fuzz.py)

Each case takes a bundled design, applies one seeded mutation (a deleted key, a value of
the wrong type, zero, negative, NaN, inf, huge or tiny numbers, wrong or unknown units, odd
unicode, a misspelled or duplicated key, broken TOML, binary or empty content) and runs one
command on it through :func:`stabkit.cli.main`, in a child process forked from this one
(which has stabkit's command and numerical modules imported, so a fork costs
milliseconds; with copy-on-write a case takes about 20 ms instead of 8 ms in-process): the
child captures stdout and stderr, sends them back through a pipe and exits. A case passes when

* the exit status is one of the documented ones (0, 1, 2, 3, 4);
* nothing on stderr is a traceback;
* an exit-2 message names what to fix (a ``section.key`` field, a ``[section]``, the design
  file or its TOML);
* JSON output parses strictly (no NaN, Infinity);
* it ends within :data:`SECONDS` seconds: a child still running then is killed;
* its peak resident memory (the child's ``ru_maxrss`` from :func:`os.wait4`: the pages it
  touches, its share of the interpreter and the loaded modules included) is at most
  :data:`MEMORY` bytes;
* the child ends with its outcome sent: one killed by a signal (a segmentation fault, or
  SIGKILL from the kernel's out-of-memory killer) or exiting without it is a problem.

As a backstop against a runaway allocation the child's address space may grow by at most
:data:`ADDRESS_SPACE` bytes (``RLIMIT_AS``, set in the child only): far more than a case
needs (numpy and its BLAS reserve much more virtual than resident memory, a whole child
maps at most about 0.5 GiB in 5,000 cases), so it breaks no normal case; an allocation
past it raises MemoryError in the case, reported as such.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import pickle
import random
import re
import resource
import select
import signal
import time
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from stabkit import cli, commands, report

#: Modules loaded here, before the children fork, so that no case pays for their import.
PRELOADED = (commands, report)

EXAMPLES = ("spindle_film_given", "oil_two_axial_groove", "rule_violation", "spindle")
COMMANDS = (["check"], ["check", "--format", "json"], ["check", "--format", "junit"],
            ["modes"], ["modes", "--json"], ["map", "-o", "{folder}/case{case}.png"],
            ["optimize", "--json"])
EXIT_CODES = {0, 1, 2, 3, 4}
SECONDS = 60.0
MEMORY = 1 << 30
ADDRESS_SPACE = 4 << 30
FIELD = re.compile(r"([a-z_]+(\[\d+\])?\.[a-z_]+|\[[a-z_]+\]|design file|TOML|"
                   r"^stabkit: error: [a-z_]+:)", re.M)
NUMBERS = ("0", "-1", "nan", "inf", "-inf", "1e308", "1e-300", "5e-324", "1e30", "1e-30")
UNITS = ("kg", "furlong", "rpm", "N/um", "mm", "Pa s", "deg", "", "um um", "1/min")
ODD = ("$x$", "\x1b[31mred\x1b[0m", "\u202eevil", "tab\there", "nul\x00byte", "é µ ∞",
       "a" * 5000, "line\nbreak")
MIB = 1 << 20


@dataclass
class Outcome:
    """One case: what was run and what came out."""

    case: int
    example: str
    mutation: str
    command: list[str]
    status: int | None
    seconds: float
    peak_bytes: int
    over_limit: bool
    problems: list[str]


@dataclass
class Captured:
    """What a command gave in the child process."""

    status: int | None
    stdout: str
    stderr: str
    error: str | None


@dataclass
class Child:
    """How the child process of a case ended."""

    captured: Captured | None                 # what it sent back, None when nothing
    seconds: float                            # from the fork to its end [s]
    peak_bytes: int                           # peak resident memory [B]
    killed: bool                              # killed at the time limit
    lost: str | None                          # why it sent nothing, when not killed


def _flatten(data: dict, prefix: str = "") -> list[tuple[str, ...]]:
    """Paths (section, key) of the scalar and list values of a parsed design."""
    out = []
    for key, value in data.items():
        if isinstance(value, dict):
            out += [(key, *p) for p in _flatten(value)]
        elif isinstance(value, list) and value and isinstance(value[0], dict):
            for i, entry in enumerate(value):
                out += [(key, str(i), *p) for p in _flatten(entry)]
        else:
            out.append((key,))
    return out


def _line_of(text: str, path: tuple[str, ...]) -> int | None:
    """Index of the line that sets the last key of ``path`` in its section."""
    lines = text.split("\n")
    section = None
    target = ".".join(p for p in path[:-1] if not p.isdigit())
    for i, line in enumerate(lines):
        s = line.strip()
        if s.startswith("["):
            section = s.strip("[]").strip()
        elif section == target and re.match(rf"{re.escape(path[-1])}\s*=", s):
            return i
    return None


def mutate(text: str, rng: random.Random) -> tuple[str, str]:
    """One mutation of a design file's text, and its description."""
    kind = rng.choice(["delete", "number", "unit", "type", "odd", "misspell", "duplicate",
                       "truncate", "binary", "empty", "section", "nested", "magnitude",
                       "magnitude", "magnitude"])
    data = tomllib.loads(text)
    paths = [p for p in _flatten(data) if _line_of(text, p) is not None]
    lines = text.split("\n")
    if kind == "magnitude":
        quantities = [p for p in paths if re.search(r'=\s*"[-+.\deE]+ ', lines[_line_of(text, p)])]
        if quantities:
            path = rng.choice(quantities)
            i = _line_of(text, path)
            lines[i] = re.sub(r'"[-+.\deE]+ ', f'"{rng.choice(NUMBERS)} ', lines[i], count=1)
            return "\n".join(lines), f"magnitude {'.'.join(path)}"
        kind = "number"
    if kind in ("delete", "number", "unit", "type", "odd", "misspell", "duplicate") and paths:
        path = rng.choice(paths)
        i = _line_of(text, path)
        key = path[-1]
        if kind == "delete":
            del lines[i]
        elif kind == "number":
            lines[i] = f"{key} = {rng.choice(NUMBERS)}"
        elif kind == "unit":
            lines[i] = f'{key} = "{rng.choice(NUMBERS)} {rng.choice(UNITS)}"'.replace("  ", " ")
        elif kind == "type":
            lines[i] = f"{key} = " + rng.choice(["true", "[]", "{}", '"text"', "[1, 2, 3]",
                                                 "1979-05-27", "[[1], [2]]"])
        elif kind == "odd":
            lines[i] = f"{key} = {json.dumps(rng.choice(ODD))}"
        elif kind == "misspell":
            lines[i] = lines[i].replace(key, key[:-1] + "x" if len(key) > 1 else "zz", 1)
        else:
            lines.insert(i, lines[i])
        return "\n".join(lines), f"{kind} {'.'.join(path)}"
    if kind == "truncate":
        return text[: rng.randrange(max(len(text), 1))], kind
    if kind == "binary":
        return bytes(rng.randrange(256) for _ in range(200)).decode("latin-1"), kind
    if kind == "section":
        return text + f"\n[{rng.choice(['rotr', 'bearing', 'map', 'x y'])}]\nmass = 1\n", kind
    if kind == "nested":
        return text.replace("[design]", "nest = " + "[" * 2000 + "]" * 2000 + "\n[design]"
                            , 1), kind
    return "", kind


def make_case(case: int, folder: Path, seed: int = 0) -> tuple[str, str, list[str], list[str]]:
    """Write case ``case``'s mutated design in ``folder``; its example, mutation, command and
    the argument list that runs it."""
    rng = random.Random(seed * 1_000_003 + case)
    example = rng.choice(EXAMPLES)
    text = (resources.files("stabkit.examples") / f"{example}.toml").read_text("utf-8")
    mutated, what = mutate(text, rng)
    path = folder / f"case{case}.toml"
    path.write_bytes(mutated.encode("utf-8", "surrogatepass"))
    command = [a.format(folder=folder, case=case) for a in rng.choice(COMMANDS)]
    return example, what, command, ["--quiet", command[0], str(path), *command[1:]]


def capture(function: Callable[[list[str]], int], argv: list[str]) -> Captured:
    """``function(argv)`` with its stdout and stderr captured and its exception caught."""
    out, err = io.StringIO(), io.StringIO()
    status, error = None, None
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            status = function(argv)
    except SystemExit as exc:                 # argparse
        status = exc.code if isinstance(exc.code, int) else 2
    except BaseException as exc:              # noqa: BLE001 - a crash is what is looked for
        error = f"raised {type(exc).__name__}: {str(exc)[:200]}"
    return Captured(status, out.getvalue(), err.getvalue(), error)


def run_forked(function: Callable[[list[str]], int], argv: list[str], seconds: float) -> Child:
    """:func:`capture` of ``function(argv)`` in a forked child, killed after ``seconds`` [s]."""
    read, write = os.pipe()
    t0 = time.perf_counter()
    pid = os.fork()
    if pid == 0:                              # the child: run, send, exit
        os.close(read)
        code = 1
        try:
            limit_address_space()
            with os.fdopen(write, "wb") as pipe:
                pickle.dump(capture(function, argv), pipe)
            code = 0
        finally:
            os._exit(code)
    os.close(write)
    data, killed = bytearray(), False
    try:
        while True:
            left = t0 + seconds - time.perf_counter()
            if left <= 0 or not select.select([read], [], [], left)[0]:
                os.kill(pid, signal.SIGKILL)
                killed = True
                break
            chunk = os.read(read, 1 << 16)
            if not chunk:
                break
            data += chunk
    finally:
        os.close(read)
    _, status, usage = os.wait4(pid, 0)
    peak = usage.ru_maxrss * 1024             # KiB on Linux
    child = Child(None, time.perf_counter() - t0, peak, killed, None)
    if killed:
        return child
    if os.WIFSIGNALED(status):
        child.lost = f"killed by {signal.Signals(os.WTERMSIG(status)).name}"
    elif os.WEXITSTATUS(status) or not data:
        child.lost = f"exited with status {os.WEXITSTATUS(status)} and no outcome"
    else:
        child.captured = pickle.loads(data)
    return child


def limit_address_space() -> None:
    """Limit this process's address space to :data:`ADDRESS_SPACE` bytes more than it has
    (and no more than its hard limit)."""
    size = int(Path("/proc/self/statm").read_text().split()[0]) * resource.getpagesize()
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    limit = size + ADDRESS_SPACE
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))


def judge(captured: Captured, command: list[str]) -> list[str]:
    """The problems of what a command gave: a crash, an undocumented exit status, a
    traceback, an exit-2 message naming no field, JSON that is not strict."""
    status, stdout, stderr = captured.status, captured.stdout, captured.stderr
    problems = [captured.error] if captured.error else []
    if status is not None and status not in EXIT_CODES:
        problems.append(f"exit status {status}")
    if "Traceback (most recent call last)" in stderr:
        problems.append("traceback on stderr")
    if status == 2 and not FIELD.search(stderr):
        problems.append(f"exit-2 message names no field: {stderr.strip()[:200]!r}")
    if "--json" in command or "json" in command:
        if status in (0, 1):
            try:
                json.loads(stdout, parse_constant=_refuse)
            except ValueError as exc:
                problems.append(f"JSON not strict: {exc}")
    return problems


def run_case(case: int, folder: Path, seed: int = 0,
             function: Callable[[list[str]], int] = cli.main, seconds: float = SECONDS,
             memory: int = MEMORY) -> Outcome:
    """Mutate, write, run one command in a forked child and judge the outcome.

    Parameters
    ----------
    case, seed : int
        The case and the seed of the series; together they fix the mutation.
    folder : Path
        Where the mutated design file is written.
    function : callable
        What runs the command: ``function(argv)`` returns the exit status
        (:func:`stabkit.cli.main`; a test gives another to check the limits).
    seconds : float
        Time limit of the case [s]; a child still running then is killed.
    memory : int
        Limit of the case's peak resident memory [B].
    """
    example, what, command, argv = make_case(case, folder, seed)
    child = run_forked(function, argv, seconds)
    if child.killed:
        problems = [f"over {seconds:g} s: killed"]
    elif child.lost:
        problems = [child.lost]
    else:
        problems = judge(child.captured, command)
    if child.peak_bytes > memory:
        problems.append(f"peak memory {child.peak_bytes / MIB:.0f} MiB over "
                        f"{memory / MIB:.0f} MiB")
    return Outcome(case, example, what, command,
                   child.captured.status if child.captured else None, child.seconds,
                   child.peak_bytes, child.killed or child.peak_bytes > memory, problems)


def _refuse(name: str):
    raise ValueError(f"non-finite JSON constant {name}")


def run(cases: int, folder: Path, seed: int = 0) -> list[Outcome]:
    """Run ``cases`` seeded cases with design files in ``folder``."""
    return [run_case(i, folder, seed) for i in range(cases)]


def summary(outcomes: list[Outcome]) -> str:
    """Counts of the statuses and of the problems, the largest peak memory, the slowest
    case, the cases over their time or memory limit and the first problem cases."""
    statuses = {}
    for o in outcomes:
        statuses[o.status] = statuses.get(o.status, 0) + 1
    bad = [o for o in outcomes if o.problems]
    largest = max(outcomes, key=lambda o: o.peak_bytes)
    slowest = max(outcomes, key=lambda o: o.seconds)
    lines = [f"{len(outcomes)} cases, {len(bad)} with problems; exit statuses "
             + ", ".join(f"{k}: {v}" for k, v in sorted(statuses.items(), key=str))
             + f"; slowest {slowest.seconds:.2f} s",
             f"peak memory: largest {largest.peak_bytes / MIB:.0f} MiB (case {largest.case}); "
             f"slowest case {slowest.seconds:.1f} s (case {slowest.case}); "
             f"{sum(o.over_limit for o in outcomes)} cases over {SECONDS:g} s or "
             f"{MEMORY / (1 << 30):g} GiB"]
    for o in bad[:30]:
        lines.append(f"  case {o.case} ({o.example}, {o.mutation}, {' '.join(o.command)}): "
                     + "; ".join(o.problems))
    return "\n".join(lines)


if __name__ == "__main__":
    import sys
    import tempfile

    n = int(sys.argv[1]) if len(sys.argv) > 1 else 300
    with tempfile.TemporaryDirectory() as tmp:
        print(summary(run(n, Path(tmp))))
