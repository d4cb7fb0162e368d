"""The study of a design (stabkit.study): the design-point film, the rigid or flexible
system, the analyses and their one result, which pickles and is strict JSON."""

import json
import math
import pickle
import subprocess
import sys

import numpy as np
import pytest

from stabkit.design import load_design, parse_design
from stabkit.errors import InputError
from stabkit.examples import bundled_example
from stabkit.flexible import FlexibleSpeedSystem
from stabkit.speed import SpeedDependentSystem
from stabkit.study import ANALYSES, Study, StudyResult, run
from stabkit.textout import jsonable
from stabkit.threshold import ThresholdSummary


@pytest.fixture(scope="module")
def oil():
    """The rigidly mounted oil rotor: check and threshold take about a second."""
    return Study(load_design(bundled_example("oil_two_axial_groove")))


@pytest.fixture(scope="module")
def oil_result(oil):
    return oil.run()


def coarse_rotor() -> str:
    """The bundled flexible rotor of Viana et al. on a 48 x 6 film grid, no nonlinear
    check."""
    text = bundled_example("viana2022").read_text()
    text = text.replace("preload = 0.25", "preload = 0.25\ngrid = [48, 6]")
    return text[:text.index("[nonlinear_check]")]


def test_the_analyses_that_apply(oil, oil_result):
    assert oil.applicable() == ("check", "threshold")
    assert isinstance(oil_result, StudyResult)
    assert oil_result.check is not None and isinstance(oil_result.threshold, ThresholdSummary)
    assert oil_result.modes is None and oil_result.optimize is None
    spindle = Study(load_design(bundled_example("spindle_film_given")))
    assert spindle.applicable() == ("check", "map", "optimize")
    assert Study(parse_design(coarse_rotor())).applicable() == ("check", "threshold")
    assert set(ANALYSES) >= set(spindle.applicable())


def test_the_film_is_solved_once_and_shared(oil, oil_result):
    """The point mass, the threshold's speed system and the result use the one solve."""
    point = oil.point
    assert oil.point is point and oil_result.point is point
    assert oil.speed_system.bearing is point.bearing is oil.bearing
    assert oil.system().film is point.film
    assert oil_result.design_dict["equilibrium"]["eccentricity_ratio"] == pytest.approx(
        point.equilibrium.eccentricity_ratio, rel=0, abs=0)


def test_result_pickles(oil_result):
    """A result goes to another process and back unchanged."""
    back = pickle.loads(pickle.dumps(oil_result))
    assert json.dumps(back.to_dict(), allow_nan=False) == json.dumps(
        oil_result.to_dict(), allow_nan=False)
    assert back.threshold.threshold.speed == oil_result.threshold.threshold.speed
    supported = Study(load_design(bundled_example("spindle_film_given"))).run()
    assert supported.map is not None and supported.optimize is not None
    back = pickle.loads(pickle.dumps(supported))
    assert json.dumps(back.to_dict(), allow_nan=False) == json.dumps(
        supported.to_dict(), allow_nan=False)


def test_result_is_strict_json(oil_result):
    data = json.loads(json.dumps(oil_result.to_dict(), allow_nan=False))
    assert data["design"]["name"] == oil_result.design.name
    assert data["check"]["passed"] is True
    # the only values not known as numbers: the log decrements of the non-oscillating
    # (real) modes of the rigid model, infinite
    assert data["unknown"] and all(u["path"].endswith("/log_decrement")
                                   and u["reason"] == "not a finite number (inf)"
                                   for u in data["unknown"])
    assert data["threshold"]["onset_speed_rpm"] == pytest.approx(
        oil_result.threshold.threshold.speed * 30 / math.pi)
    films = data["films_over_speed"]
    assert len(films["speeds"]) == len(films["films"]) > 10 and films["whirl_ratio"] is None


def test_a_value_that_cannot_be_known_is_none_with_the_reason():
    unknown = []
    out = jsonable({"a": [1.0, float("nan")], "b": {"c": float("inf")}}, unknown)
    assert out == {"a": [1.0, None], "b": {"c": None}}
    assert unknown == [{"path": "/a[1]", "reason": "not a finite number (nan)"},
                       {"path": "/b/c", "reason": "not a finite number (inf)"}]
    json.dumps(out, allow_nan=False)


def test_importing_the_study_draws_nothing():
    """stabkit imports no matplotlib of its own when the study is imported (python-control
    0.10 imports matplotlib.pyplot itself, so the check names who imported it)."""
    code = """if True:
        import sys, traceback
        importers = []
        class Spy:
            def find_spec(self, name, path=None, target=None):
                if name.split(".")[0] == "matplotlib" and not importers:
                    frames = [f.filename for f in traceback.extract_stack()[:-1]
                              if not f.filename.startswith("<frozen")]
                    importers.append(frames[-1])
                return None
        sys.meta_path.insert(0, Spy())
        import stabkit.study
        print(importers[0] if importers else "none")
    """
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert "stabkit" not in out.replace(sys.prefix, ""), out


def test_the_rigid_and_flexible_switch(oil):
    """A point mass has a speed system and the modes of the rigid model; a shaft has the
    flexible rotor on its bearings and its FE modes; each refuses the other's system."""
    assert not oil.flexible
    assert isinstance(oil.speed_system, SpeedDependentSystem)
    modes = oil.modes()
    assert modes.rigid is not None and modes.supported is None and modes.flexible is None
    with pytest.raises(InputError, match=r"^\[shaft\]: the design has no flexible rotor"):
        oil.flexible_system
    with pytest.raises(InputError, match=r"^\[shaft\]: .*to integrate in time"):
        oil.transient_model(oil.design.speed)
    flexible = Study(parse_design(coarse_rotor()))
    assert flexible.flexible
    system = flexible.flexible_system
    assert isinstance(system, FlexibleSpeedSystem)
    assert set(system.bearings) == set(flexible.design.bearing_nodes)
    assert system.film_grid == (48, 6) and system.bush_mass is None
    modes = flexible.modes()
    assert modes.rigid is None and len(modes.flexible.modes) == 8
    json.dumps(jsonable(modes.to_dict()), allow_nan=False)


def test_a_film_design_has_no_threshold():
    study = Study(load_design(bundled_example("spindle_film_given")))
    assert study.bearing is None and study.film is study.design.film
    with pytest.raises(InputError, match="a threshold speed needs a \\[bearing\\]"):
        study.run(["threshold"])


def test_an_unknown_analysis_is_an_input_error(oil):
    with pytest.raises(InputError, match="unknown analysis 'stress'"):
        oil.run(["check", "stress"])
    with pytest.raises(InputError, match="unknown analysis 'stress'"):
        oil.run(["check"], stress={})


OIL = """\
[design]
name = "test oil rotor"

[rotor]
mass = "400 kg"

[operating]
speed = "3000 rpm"
load = "2000 kN"

[bearing]
type = "two_axial_groove"
length = "50 mm"
diameter = "100 mm"
clearance = "100 um"
grid = [36, 4]

[lubricant]
iso_vg = 32
"""


def test_a_load_the_bearing_cannot_carry_fails_in_the_study_not_in_the_file():
    """The file reads (nothing is solved); the study names the load's field."""
    design = parse_design(OIL)
    with pytest.raises(InputError) as info:
        run(design, ["check"])
    message = str(info.value)
    assert message.startswith('operating.load: the bearing finds no static equilibrium '
                              'under "2000 kN" at 3000 rpm'), message
    assert "\n" not in message


def test_the_load_of_a_flexible_rotor_is_named_as_shaft():
    """A flexible rotor's load comes from its static force: a disk force the bearings
    cannot carry is named as the shaft's, with the mean bearing load in words."""
    text = coarse_rotor().replace('force = "200 N"', 'force = "2000 kN"')
    assert text != coarse_rotor()
    study = Study(parse_design(text))
    with pytest.raises(InputError) as info:
        study.point
    assert str(info.value).startswith("shaft: the bearing finds no static equilibrium under "
                                      "the rotor's mean bearing load "), str(info.value)


def test_a_study_of_a_design_built_in_python():
    """A Design of value objects made in Python studies as the same design read from a
    file: the oil rotor's bearing as a BearingSpec, solved by the study."""
    from stabkit.design import BearingSpec, Design
    from stabkit.film.geometry import BearingGeometry
    from stabkit.fluids import Oil

    read = Study(parse_design(OIL.replace('"2000 kN"', '"2 kN"')))
    spec = BearingSpec("two_axial_groove",
                       BearingGeometry.axial_groove(0.05, 0.1, read.design.bearing.geometry
                                                    .clearance),
                       Oil.iso_vg(32), grid=(36, 4))
    design = Design(name="test oil rotor", description="", rotor_mass=400.0, bearings=1,
                    speed=3000 * math.pi / 30, whirl_ratio=None, film=None, bush_mass=None,
                    support_stiffness=None, support_damping=None, map_K_e=(0.01, 10.0),
                    map_C_e=(0.1, 100.0), map_points=200, rules={}, source="python",
                    bearing=spec, load=2000.0, load_text='"2 kN"')
    made = Study(design)
    assert made.equilibrium.eccentricity_ratio == pytest.approx(
        read.equilibrium.eccentricity_ratio, rel=1e-12)
    assert made.run(["check"]).check.zeta_design == pytest.approx(
        read.run(["check"]).check.zeta_design, rel=1e-12)


@pytest.mark.parametrize("name", ["oil_two_axial_groove", "spindle", "viana2022"])
def test_onset_is_the_threshold_search_without_its_campbell_diagram(name):
    """Study.onset runs the search of Study.threshold alone: the same onset, evaluations
    and verdict."""
    study = Study(load_design(bundled_example(name)))
    full = study.threshold(campbell_points=2).threshold
    alone = Study(load_design(bundled_example(name))).onset()
    assert alone.stable_range == full.stable_range
    assert alone.evaluations == full.evaluations
    assert (np.isnan(alone.speed) and np.isnan(full.speed)) or alone.speed == full.speed
