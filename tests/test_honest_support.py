"""A design that no support in the rules' box stabilises gets that answer, in words an
engineer can act on, the same in the report and the optimiser (issue 14)."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from stabkit.design import load_design
from stabkit.report import build_report
from stabkit.study import Study

TURBO = Path(__file__).parent / "data" / "turbocharger.toml"


@pytest.fixture(scope="module")
def result():
    return Study(load_design(TURBO)).run(["check", "optimize"])


def test_the_optimiser_finds_no_stabilising_support_in_the_box(result):
    assert result.optimize.status.startswith("not stabilisable")
    assert np.all(np.abs(result.optimize.damping) <= 1)


def test_the_report_says_so_with_a_growth_rate_and_a_damping_ratio(result):
    """Was: "least-stable damping ratio -1.75e+03, certified >= -1.75e+03", a decay rate
    printed as a damping ratio."""
    rec = build_report(result).data["recommendation"]
    text = rec["summary"]
    assert text.startswith("None within the rules' box stabilises the rotor")
    growth = float(re.search(r"growth rate of ([\d.e+]+) 1/s", text).group(1))
    assert growth == pytest.approx(-np.min(result.optimize.decay_rate), rel=1e-3)
    zeta = float(re.search(r"least-stable damping ratio (-?[\d.]+)\)", text).group(1))
    assert -1 <= zeta < 0 and zeta == pytest.approx(np.min(result.optimize.damping), abs=5e-3)
    assert rec["zeta"] == pytest.approx(zeta, abs=5e-3) and rec["certified"] is None
    K, C, z = result.check.map.optimum
    assert f"damping ratio of {z:.3g} at K_e = {K:.3g}, C_e = {C:.3g}" in text
    assert "the rules do not allow" in text
    groups = result.check.groups
    assert text.endswith(f"The design has K_e = {groups.K_e:.3g}, C_e = {groups.C_e:.3g}.")
    for number in re.findall(r"damping ratio (?:of )?(-?[\d.e+-]+)", text):
        assert -1 <= float(number) <= 1


def test_the_optimiser_prints_a_growth_rate_not_a_decay_rate_as_a_damping_ratio(capsys):
    """Was: "least-stable damping ratio -0.2704, certified >= -1750": a decay-rate
    certificate printed as a bound on the damping ratio."""
    from stabkit.cli import main

    assert main(["--quiet", "optimize", str(TURBO), "--within-rules"]) == 1
    out = capsys.readouterr().out
    assert re.search(r"growth rate [\d.]+ 1/s \(certified decay rate >= -[\d.]+ 1/s\)", out)
    assert "no support within the rules' box stabilises the rotor" in out
    for number in re.findall(r"damping ratio (-?[\d.e+-]+)", out):
        assert -1 <= float(number) <= 1


def test_check_optimize_map_and_report_give_one_verdict(result, capsys, tmp_path):
    """Was: the report printed a decay rate as a damping ratio, optimize said "not
    stabilisable", and check only that a support outside the box reaches 0.0815: three
    commands, three stories. Now each prints the report's sentence."""
    from stabkit.cli import main

    sentence = build_report(result).data["recommendation"]["summary"]
    assert main(["--quiet", "check", str(TURBO)]) == 1
    check = capsys.readouterr().out
    assert main(["--quiet", "optimize", str(TURBO), "--within-rules"]) == 1
    optimize = capsys.readouterr().out
    assert main(["--quiet", "map", str(TURBO), "-o", str(tmp_path / "map.png")]) == 0
    map_ = capsys.readouterr().out
    assert f"best support: {sentence}\n" in check
    assert f"verdict: {sentence}\n" in optimize
    assert f"best support: {sentence}\n" in map_
    assert main(["--quiet", "check", str(TURBO), "--format", "json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["support_advice"]["summary"] == sentence
    assert data["support_advice"]["stabilised"] is False


def test_a_stable_design_gets_no_unasked_advice(capsys):
    from stabkit.cli import main
    from stabkit.examples import bundled_example

    assert main(["--quiet", "check", str(bundled_example("spindle_film_given"))]) == 0
    assert "best support:" not in capsys.readouterr().out
