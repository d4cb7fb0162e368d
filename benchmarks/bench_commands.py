"""Process wall time of the ``stabkit`` command: what a user waits for in a shell or a CI job.

Run:  python benchmarks/bench_commands.py [--tree DIR] [--repeats N] [--no-viana]

Each figure is the median of N runs (3 by default; 1 for the viana2022 report) of a fresh
``python`` process, its start-up and imports included, with stabkit taken from DIR (this
repository by default) on ``PYTHONPATH``, so that two trees can be measured in one session
against the same calibration:

* ``python -c "import stabkit"`` (target <= 0.4 s);
* ``stabkit --help`` and ``stabkit check`` of an invalid design (targets <= 0.6 s);
* ``stabkit threshold`` of the bundled spindle (target <= 0.8 s);
* ``stabkit report`` of the bundled spindle (target <= 3 s) and of
  ``stabkit/examples/viana2022.toml`` (target <= 25 s);
* ``python -c "import control"``: python-control's own import, which every command that
  builds a model pays (the floor of the last three figures).

The calibration figure (the python-control per-point loop of ``bench_map.py``, about
2.65 ms per point on an idle machine) is printed beside them.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from bench_map import calibration_line

HERE = Path(__file__).resolve().parent


def wall(argv: list[str], tree: Path, repeats: int, cwd: Path) -> float:
    """Median wall time [s] of ``repeats`` runs of ``argv`` with ``tree`` first on the path."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        subprocess.run(argv, env=env, cwd=cwd, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=False)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tree", type=Path, default=HERE.parent,
                        help="the stabkit source tree to measure (default: this repository)")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--no-viana", action="store_true",
                        help="leave out the viana2022 report (about a minute)")
    args = parser.parse_args()
    tree = args.tree.resolve()
    examples = tree / "stabkit" / "examples"
    py, cli = sys.executable, [sys.executable, "-m", "stabkit.cli", "--quiet"]
    where = "" if tree == HERE.parent else f"; tree {tree}"
    print(f"stabkit commands, process wall time (median of {args.repeats}){where}")
    print(f"  {calibration_line(100)}")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        rows = [
            ("python -c 'import stabkit'", [py, "-c", "import stabkit"], 0.4, args.repeats),
            ("python -c 'import control'", [py, "-c", "import control"], None, args.repeats),
            ("stabkit --help", [*cli, "--help"], 0.6, args.repeats),
            ("stabkit check invalid.toml", [*cli, "check", str(examples / "invalid.toml")],
             0.6, args.repeats),
            ("stabkit threshold (spindle)", [*cli, "threshold", str(examples / "spindle.toml"),
                                             "-o", str(out)], 0.8, args.repeats),
            ("stabkit report (spindle)", [*cli, "report", str(examples / "spindle.toml"),
                                          "-o", str(out / "spindle")], 3.0, args.repeats),
        ]
        if not args.no_viana:
            rows.append(("stabkit report (viana2022)",
                         [*cli, "report", str(examples / "viana2022.toml"), "-o",
                          str(out / "viana")], 25.0, 1))
        for label, argv, target, repeats in rows:
            t = wall(argv, tree, repeats, out)
            goal = f"(target <= {target:g} s)" if target is not None else "(the import floor)"
            print(f"  {label:<30} {t:7.2f} s  {goal}")


if __name__ == "__main__":
    main()
