"""Compute every validation case of stabkit.validation into stabkit/validation/results.json
and write the validation pages of docs/ from that file.

Run:  PYTHONPATH=. python scripts/make_validation_results.py

The cases take a few seconds; the pages' study sections are the ones stored by
scripts/make_validation.py, make_film_validation.py and make_gas_validation.py (rerun those
after a change to the studies).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from docs_output import DOCS, write_page  # noqa: E402

from stabkit.validation import results  # noqa: E402
from stabkit.validation.render import render_pages  # noqa: E402


def main() -> None:
    t0 = time.perf_counter()
    data = results.load()
    data["cases"] = results.compute_cases()
    results.save(data)
    n_miss = sum(not e["passes"] for e in data["cases"].values())
    print(f"{len(data['cases'])} cases ({n_miss} known misses) in "
          f"{time.perf_counter() - t0:.1f} s")
    for name, text in render_pages(data).items():
        write_page(DOCS / name, text)


if __name__ == "__main__":
    main()
