"""Tolerance studies (stabkit.tolerance and ``stabkit tolerance``): a local Dask cluster
gives the samples and outcomes of the serial run bit for bit, the worst samples' design
files reproduce them, a sample that cannot be solved is counted with its reason, and a run
resumes from its finished chunks."""

import json
import math

import numpy as np
import pytest

from dask_processes import scheduler_and_worker
from stabkit.cli import main
from stabkit.design import parse_design
from stabkit.errors import InputError
from stabkit.examples import bundled_example
from stabkit.parallel import Engine
from stabkit.tolerance import evaluate, sample_outcome, tolerance_study

TOLERANCE = """
[tolerance]
bearing.clearance = { tol = "+/-2 um" }
support.stiffness = { factor = [0.5, 3] }
"""


@pytest.fixture(scope="module")
def design():
    """The bundled spindle with its clearance and O-ring stiffness toleranced, on a coarse
    film grid (a short study)."""
    text = bundled_example("spindle").read_text().replace("[bearing]", "[bearing]\ngrid = [96, 6]", 1)
    return parse_design(text + TOLERANCE)


@pytest.fixture(scope="module")
def serial(design):
    return tolerance_study(design, 6, seed=3, engine=Engine(workers=0), chunk_size=2)


def same(a, b) -> bool:
    """Two outcomes equal bit for bit (NaN equal to NaN)."""
    def eq(x, y):
        return x == y or (math.isnan(x) and math.isnan(y))
    return (eq(a.onset_speed, b.onset_speed) and eq(a.damping_ratio, b.damping_ratio)
            and a.rules_failed == b.rules_failed and a.failure == b.failure)


def test_a_local_cluster_gives_the_serial_samples_and_outcomes(design, serial):
    cluster = tolerance_study(design, 6, seed=3, engine=Engine(workers=2), chunk_size=2)
    assert cluster.engine == "a local Dask cluster of 2 worker processes"
    assert cluster.values.tobytes() == serial.values.tobytes()
    assert all(same(a, b) for a, b in zip(serial.outcomes, cluster.outcomes, strict=True))
    assert cluster.to_dict()["instability_below_top_speed"] == \
        serial.to_dict()["instability_below_top_speed"]


def test_a_cluster_reached_by_address_gives_the_serial_samples_and_outcomes(design, serial,
                                                                           tmp_path):
    with scheduler_and_worker(tmp_path) as address:
        engine = Engine(scheduler=address)
        remote = tolerance_study(design, 6, seed=3, engine=engine, chunk_size=2)
    assert remote.engine == f"the Dask cluster at {address}"
    assert remote.values.tobytes() == serial.values.tobytes()
    assert all(same(a, b) for a, b in zip(serial.outcomes, remote.outcomes, strict=True))


def test_each_outcome_is_that_of_its_sample_design(design, serial):
    """A sample's outcome is the outcome of its design on its own (evaluate is pure), and
    the written design file of the worst sample reproduces it exactly."""
    for i in (0, 5):
        assert same(sample_outcome(serial.sample_design(i)), serial.outcomes[i])
    worst = int(serial.summary.worst(1)[0])
    assert serial.outcomes[worst].damping_ratio == min(o.damping_ratio
                                                        for o in serial.outcomes)
    text = serial.sample_design(worst).toml()
    assert same(sample_outcome(parse_design(text)), serial.outcomes[worst])


def test_a_sample_that_cannot_be_solved_is_counted_with_its_reason(design):
    """A clearance the schema refuses (negative) is a failed sample naming its field, not a
    dropped one."""
    out = evaluate(design, ("bearing.clearance",), np.array([[-1e-6], [10e-6]]))
    assert math.isnan(out[0].damping_ratio) and "bearing.clearance" in out[0].failure
    assert out[1].failure is None and out[1].damping_ratio > 0


def test_a_design_without_tolerance_is_refused():
    with pytest.raises(InputError, match="needs a \\[tolerance\\] section"):
        tolerance_study(parse_design(bundled_example("spindle").read_text()), 4,
                        engine=Engine(workers=0))


def test_the_command_writes_its_files_and_resumes_from_its_chunks(design, tmp_path, capsys):
    path = tmp_path / "spindle.toml"
    path.write_text(design.toml(), encoding="utf-8")
    out = tmp_path / "study"
    args = ["--quiet", "tolerance", str(path), "-n", "4", "--workers", "0", "-o", str(out),
            "--json"]
    assert main(args) in (0, 1)
    first = json.loads(capsys.readouterr().out)
    names = sorted(p.name for p in out.iterdir())
    assert {"samples.csv", "summary.json", "tornado.png", "damping.png",
            "worst-1.toml", "chunks"} <= set(names)
    kept = sorted(p.name for p in (out / "chunks").iterdir())
    assert kept and all(k.endswith(".pickle") for k in kept)
    assert main(args) in (0, 1)                         # resumed from the kept chunks
    again = json.loads(capsys.readouterr().out)
    assert again["damping_ratio"] == first["damping_ratio"]
    assert sorted(p.name for p in (out / "chunks").iterdir()) == kept
