"""Seeded mutated design files through the command line (tests/fuzz_designs.py): every
case ends with a documented exit status, no traceback, a field named in every input error,
strict JSON and within its time; 300 cases here, 5,000 or more with the script."""

from fuzz_designs import run, summary


def test_three_hundred_mutated_designs(tmp_path):
    outcomes = run(300, tmp_path, seed=2026)
    bad = [o for o in outcomes if o.problems]
    assert not bad, summary(outcomes)
    assert {o.status for o in outcomes} >= {0, 2}
