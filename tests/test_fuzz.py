"""Seeded mutated design files through the command line (tests/fuzz_designs.py): every
case ends with a documented exit status, no traceback, a field named in every input error,
strict JSON, within its time and its memory; 300 cases here, 5,000 or more with the
script. The limits themselves are checked with commands that break them."""

import os
import signal
import time

import numpy as np

from stabkit import cli

from fuzz_designs import ADDRESS_SPACE, MEMORY, run, run_case, summary


def test_three_hundred_mutated_designs(tmp_path):
    outcomes = run(300, tmp_path, seed=2026)
    bad = [o for o in outcomes if o.problems]
    assert not bad, summary(outcomes)
    assert {o.status for o in outcomes} >= {0, 2}
    assert all(0 < o.peak_bytes <= MEMORY and not o.over_limit for o in outcomes)


def test_a_case_over_its_memory_is_a_problem(tmp_path):
    def allocate(argv):                       # 1.28e9 B = 1.19 GiB, every page written
        ones = np.ones(160_000_000)
        return cli.main(argv) + int(ones.sum() != ones.size)

    outcome = run_case(0, tmp_path, function=allocate)
    assert outcome.status in (0, 2)
    assert outcome.over_limit
    assert outcome.peak_bytes > MEMORY
    assert outcome.problems == [f"peak memory {outcome.peak_bytes / 2**20:.0f} MiB over 1024 MiB"]


def test_a_case_over_its_time_is_killed(tmp_path):
    t0 = time.perf_counter()
    outcome = run_case(0, tmp_path, function=lambda argv: time.sleep(30), seconds=1)
    assert time.perf_counter() - t0 < 10
    assert outcome.status is None
    assert outcome.over_limit
    assert outcome.problems == ["over 1 s: killed"]


def test_a_child_killed_by_a_signal_is_a_problem(tmp_path):
    # as by the kernel's out-of-memory killer
    outcome = run_case(0, tmp_path, function=lambda argv: os.kill(os.getpid(), signal.SIGKILL))
    assert outcome.status is None
    assert not outcome.over_limit
    assert outcome.problems == ["killed by SIGKILL"]


def test_an_allocation_past_the_address_space_raises_memory_error(tmp_path):
    def reserve(argv):                        # untouched pages: address space, not memory
        return np.empty(ADDRESS_SPACE + (1 << 30), dtype=np.uint8).size

    outcome = run_case(0, tmp_path, function=reserve)
    assert not outcome.over_limit
    assert len(outcome.problems) == 1
    assert outcome.problems[0].startswith("raised MemoryError")
