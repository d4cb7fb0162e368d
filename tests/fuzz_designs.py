"""Mutated design files through the command line, in-process.

Run:  PYTHONPATH=. python tests/fuzz_designs.py [N]     (N cases, 300 by default; the tests
run 300 of them, tests/test_fuzz.py)

Each case takes a bundled design, applies one seeded mutation (a deleted key, a value of
the wrong type, zero, negative, NaN, inf, huge or tiny numbers, wrong or unknown units, odd
unicode, a misspelled or duplicated key, broken TOML, binary or empty content) and runs one
command on it through :func:`stabkit.cli.main`. A case passes when

* the exit status is one of the documented ones (0, 1, 2, 3, 4);
* nothing on stderr is a traceback;
* an exit-2 message names what to fix (a ``section.key`` field, a ``[section]``, the design
  file or its TOML);
* JSON output parses strictly (no NaN, Infinity);
* it takes less than :data:`SECONDS` seconds.
"""

from __future__ import annotations

import contextlib
import io
import json
import random
import re
import time
import tomllib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

EXAMPLES = ("spindle_film_given", "oil_two_axial_groove", "rule_violation", "spindle")
COMMANDS = (["check"], ["check", "--format", "json"], ["check", "--format", "junit"],
            ["modes"], ["modes", "--json"])
EXIT_CODES = {0, 1, 2, 3, 4}
SECONDS = 60.0
FIELD = re.compile(r"([a-z_]+(\[\d+\])?\.[a-z_]+|\[[a-z_]+\]|design file|TOML|"
                   r"^stabkit: error: [a-z_]+:)", re.M)
NUMBERS = ("0", "-1", "nan", "inf", "-inf", "1e308", "1e-300", "5e-324", "1e30", "1e-30")
UNITS = ("kg", "furlong", "rpm", "N/um", "mm", "Pa s", "deg", "", "um um", "1/min")
ODD = ("$x$", "\x1b[31mred\x1b[0m", "\u202eevil", "tab\there", "nul\x00byte", "é µ ∞",
       "a" * 5000, "line\nbreak")


@dataclass
class Outcome:
    """One case: what was run and what came out."""

    case: int
    example: str
    mutation: str
    command: list[str]
    status: int | None
    seconds: float
    problems: list[str]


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


def run_case(case: int, folder: Path, seed: int = 0) -> Outcome:
    """Mutate, write, run one command in-process and judge the outcome."""
    from stabkit import cli
    from stabkit.progress import show_progress

    rng = random.Random(seed * 1_000_003 + case)
    example = rng.choice(EXAMPLES)
    text = (resources.files("stabkit.examples") / f"{example}.toml").read_text("utf-8")
    mutated, what = mutate(text, rng)
    path = folder / f"case{case}.toml"
    path.write_bytes(mutated.encode("utf-8", "surrogatepass"))
    command = [*rng.choice(COMMANDS)]
    argv = ["--quiet", command[0], str(path), *command[1:]]
    out, err = io.StringIO(), io.StringIO()
    t0 = time.perf_counter()
    status = None
    problems: list[str] = []
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            status = cli.main(argv)
    except SystemExit as exc:                 # argparse
        status = exc.code if isinstance(exc.code, int) else 2
    except BaseException as exc:              # noqa: BLE001 - a crash is what is looked for
        problems.append(f"raised {type(exc).__name__}: {str(exc)[:200]}")
    finally:
        show_progress(True)
    seconds = time.perf_counter() - t0
    stdout, stderr = out.getvalue(), err.getvalue()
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
    if seconds > SECONDS:
        problems.append(f"{seconds:.1f} s")
    return Outcome(case, example, what, command, status, seconds, problems)


def _refuse(name: str):
    raise ValueError(f"non-finite JSON constant {name}")


def run(cases: int, folder: Path, seed: int = 0) -> list[Outcome]:
    """Run ``cases`` seeded cases with design files in ``folder``."""
    return [run_case(i, folder, seed) for i in range(cases)]


def summary(outcomes: list[Outcome]) -> str:
    """Counts of the statuses and of the problems, and the first problem cases."""
    statuses = {}
    for o in outcomes:
        statuses[o.status] = statuses.get(o.status, 0) + 1
    bad = [o for o in outcomes if o.problems]
    lines = [f"{len(outcomes)} cases, {len(bad)} with problems; exit statuses "
             + ", ".join(f"{k}: {v}" for k, v in sorted(statuses.items(), key=str))
             + f"; slowest {max(o.seconds for o in outcomes):.2f} s"]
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
