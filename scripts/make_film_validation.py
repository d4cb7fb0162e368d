"""Write docs/validation-film.md and the figures of docs/figures/film/.

Run:  PYTHONPATH=. python scripts/make_film_validation.py

The studies are :mod:`stabkit.validation.studies.film`, the case tables the cases of
:mod:`stabkit.validation.film`; the page is stored in stabkit/validation/results.json and
written from it. Deterministic: it prints what it writes, and the wall time.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from docs_output import DOCS, save_figure, store_page  # noqa: E402

from stabkit.validation.studies import film  # noqa: E402


def main() -> None:
    t0 = time.perf_counter()
    store_page("validation-film.md",
               film.blocks(lambda fig, name: save_figure(fig, DOCS / "figures" / "film" / name)))
    print(f"total {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
