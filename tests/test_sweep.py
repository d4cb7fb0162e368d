"""Design sweeps (stabkit.sweep and ``stabkit sweep``): the --vary option read in the
field's design-file unit, the full grid and the Latin hypercube of points, the nominal point
of a grid giving the nominal design's outcome, and the command's table and map."""

import numpy as np
import pytest

from stabkit.cli import main
from stabkit.design import parse_design
from stabkit.errors import InputError
from stabkit.examples import bundled_example
from stabkit.parallel import Engine
from stabkit.sweep import sweep, varied_field
from stabkit.tolerance import sample_outcome


@pytest.fixture(scope="module")
def design():
    text = bundled_example("spindle").read_text().replace("[bearing]", "[bearing]\ngrid = [96, 6]", 1)
    return parse_design(text)


def test_vary_reads_the_field_in_its_design_file_unit():
    v = varied_field("support.stiffness=0.02:0.5:3")
    np.testing.assert_allclose(v.values, [2e4, 2.6e5, 5e5])
    assert v.unit == "N/um" and not v.log
    w = varied_field("support.damping=2:200:3:log")
    np.testing.assert_allclose(w.values, [2.0, 20.0, 200.0])
    assert w.log


@pytest.mark.parametrize("text, match", [
    ("support.stiffnes=1:2:3", "naming a single physical field"),
    ("bearing.type=1:2:3", "naming a single physical field"),
    ("support.stiffness=1:2", "start:stop:count"),
    ("support.stiffness=a:2:3", "numbers in N/um"),
    ("support.stiffness=1:2:1", "count must be 2 to 1000"),
    ("support.damping=0:2:3:log", "log spacing needs start and stop above 0"),
])
def test_a_wrong_vary_is_one_sentence(text, match):
    with pytest.raises(InputError, match=match):
        varied_field(text)


def test_the_grid_holds_every_combination_and_its_nominal_point_is_the_design(design):
    """A 2 x 2 grid through the design's own support (0.04 N/um, 17 N s/m): every pair once,
    and the outcome at the design's point is the design's."""
    fields = [varied_field("support.stiffness=0.04:0.12:2"),
              varied_field("support.damping=17:34:2")]
    s = sweep(design, fields, engine=Engine(workers=0))
    assert s.plan == "full factorial" and s.points.shape == (4, 2)
    assert {tuple(p) for p in s.points} == {(a, b) for a in (4e4, 1.2e5) for b in (17.0, 34.0)}
    k = next(i for i, p in enumerate(s.points) if tuple(p) == (4e4, 17.0))
    nominal = sample_outcome(design)
    assert s.outcomes[k].damping_ratio == pytest.approx(nominal.damping_ratio, rel=1e-12)
    assert s.best() == int(np.nanargmax([o.damping_ratio for o in s.outcomes]))


def test_a_latin_hypercube_puts_one_point_in_each_stratum(design):
    fields = [varied_field("support.stiffness=0.02:0.5:2"),
              varied_field("support.damping=2:40:2")]
    s = sweep(design, fields, latin=4, seed=2, engine=Engine(workers=0))
    assert s.plan == "Latin hypercube" and s.points.shape == (4, 2)
    for j, (lo, hi) in enumerate(((2e4, 5e5), (2.0, 40.0))):
        strata = np.floor((s.points[:, j] - lo) / (hi - lo) * 4)
        assert sorted(strata) == [0, 1, 2, 3]


def test_the_command_writes_the_table_and_the_map(design, tmp_path, capsys):
    path = tmp_path / "spindle.toml"
    path.write_text(design.toml(), encoding="utf-8")
    out = tmp_path / "sweep"
    assert main(["--quiet", "sweep", str(path), "--vary", "support.stiffness=0.02:0.2:2",
                 "--vary", "support.damping=5:40:2:log", "--workers", "0", "-o",
                 str(out)]) == 0
    assert "4 points (full factorial)" in capsys.readouterr().out
    assert (out / "sweep.csv").read_text().count("\n") == 5
    assert (out / "map.png").stat().st_size > 0


def test_points_are_shown_in_the_fields_units_whichever_way_they_run(design):
    """A range given downwards (and a temperature-like offset unit would be the same: the
    conversion is affine) shows the values as given, not in SI."""
    fields = [varied_field("support.stiffness=0.2:0.04:2")]
    s = sweep(design, fields, engine=Engine(workers=0))
    np.testing.assert_allclose(s.shown_points[:, 0], [0.2, 0.04])
