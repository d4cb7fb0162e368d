"""Regenerate every generated page of docs/: the validation pages, the support-design page
and the design-file reference.

Run:  python scripts/make_docs.py

Each page's own script can be run alone; this one runs them all in turn (about 15 to 25
minutes on a 2-core machine, most of it the oil- and gas-film grid studies and Table 3),
so that the numbers on every page come from the code as it is.
"""

from __future__ import annotations

import runpy
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCRIPTS = ["make_design_reference.py", "make_validation.py", "make_film_validation.py",
           "make_gas_validation.py", "make_support_design.py", "make_validation_results.py"]


def main() -> None:
    sys.path.insert(0, str(HERE))
    for name in SCRIPTS:
        t0 = time.perf_counter()
        print(f"== {name}", flush=True)
        argv, sys.argv = sys.argv, [str(HERE / name)]
        try:
            runpy.run_path(str(HERE / name), run_name="__main__")
        except SystemExit as exit_:
            if exit_.code not in (None, 0):
                raise
        finally:
            sys.argv = argv
        print(f"== {name}: {time.perf_counter() - t0:.0f} s", flush=True)


if __name__ == "__main__":
    main()
