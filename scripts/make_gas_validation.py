"""Write docs/validation-gas.md and the figures of docs/figures/gas/.

Run:  PYTHONPATH=. python scripts/make_gas_validation.py

The studies are :mod:`stabkit.validation.studies.gas`; the page is stored in
stabkit/validation/results.json and written from it. Deterministic: it prints what it writes,
and the wall time of each section.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from threadpoolctl import threadpool_limits  # noqa: E402

from docs_output import DOCS, save_figure, store_page  # noqa: E402

from stabkit.validation.studies import gas  # noqa: E402


def main() -> None:
    t0 = time.perf_counter()
    store_page("validation-gas.md",
               gas.blocks(lambda fig, name: save_figure(fig, DOCS / "figures" / "gas" / name)))
    print(f"total {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    # One BLAS thread: the gas solver's sparse LU (SuperLU calls BLAS) is several times
    # slower with threads competing on a loaded machine; the results do not change.
    with threadpool_limits(limits=1, user_api="blas"):
        main()
