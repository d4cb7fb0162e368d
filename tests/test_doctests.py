"""The Examples sections of the docstrings run as doctests: every public entry point of
``stabkit`` shows how it is called, and the example still gives what it says.

The examples run as a user would type them after ``import numpy as np`` and
``from stabkit import *``; other imports are written in the examples.
"""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import numpy as np
import pytest

import stabkit

MODULES = sorted(m.name for m in pkgutil.walk_packages(stabkit.__path__, "stabkit."))
GLOBALS = {"np": np, **{name: getattr(stabkit, name) for name in stabkit.__all__}}


@pytest.mark.parametrize("name", MODULES)
def test_examples_of_module(name):
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    with np.printoptions(precision=4, suppress=True, legacy="1.25"):
        for test in finder.find(module, name, extraglobs=GLOBALS):
            runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples failed in {name}"


def test_every_public_entry_point_has_an_example():
    lacking = [name for name in stabkit.__all__ if callable(getattr(stabkit, name))
               and ">>>" not in (getattr(stabkit, name).__doc__ or "")]
    assert not lacking, f"public names without an Examples doctest: {lacking}"
