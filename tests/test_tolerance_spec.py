"""The design-file side of tolerance studies: the [tolerance] section (each distribution and
each mistake), the samples of stabkit.sampling.draw against the exact distributions, and
the design of one sample (Design.varied), written as a design file (Design.toml) that
reads back to the same design."""

from __future__ import annotations

import dataclasses
import importlib.util
import math
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from stabkit.design import Tolerance, load_design, parse_design
from stabkit.errors import InputError
from stabkit.examples import bundled_example
from stabkit.fluids import Gas
from stabkit.sampling import draw, inverse_cdf
from stabkit.schema import SCHEMA, convert, tolerable
from stabkit.tomlfile import dumps

ROOT = Path(__file__).resolve().parents[1]
SPINDLE = bundled_example("spindle").read_text(encoding="utf-8")
OIL = bundled_example("oil_two_axial_groove").read_text(encoding="utf-8")
RIGID = SPINDLE.split("[bush]")[0]


def toleranced(*entries: str, text: str = SPINDLE):
    """The design of ``text`` with a [tolerance] of the given lines."""
    return parse_design(text + "\n[tolerance]\n" + "\n".join(entries) + "\n")


def one(entry: str, text: str = SPINDLE) -> Tolerance:
    (tolerance,) = toleranced(entry, text=text).tolerances
    return tolerance


def error(*entries: str, text: str = SPINDLE) -> str:
    """The one-line message of the InputError that the [tolerance] entries raise."""
    with pytest.raises(InputError) as info:
        toleranced(*entries, text=text)
    message = str(info.value)
    assert "\n" not in message
    return message


def approx(value: float):
    return pytest.approx(value, rel=1e-14, abs=0.0)


# --- the forms ----------------------------------------------------------------------------

def test_tol_symmetric_is_uniform_about_the_nominal_value():
    for text in ('"+/-2 um"', '"±2 um"', '"+- 2 um"', '"+/-0.002 mm"'):
        t = one(f"bearing.clearance = {{ tol = {text} }}")
        assert (t.field, t.distribution, t.sigma, t.unit) == (
            "bearing.clearance", "uniform", None, "um")
        assert (t.nominal, t.low, t.high) == (approx(10e-6), approx(8e-6), approx(12e-6))


def test_tol_asymmetric_gives_plus_then_minus():
    t = one('bearing.amplitude = { tol = "+0.5/-1 um" }')
    assert (t.distribution, t.low, t.high) == ("uniform", approx(4e-6), approx(5.5e-6))
    t = one('bearing.amplitude = { tol = "+0/-1 um" }')
    assert (t.low, t.high) == (approx(4e-6), approx(5e-6))


def test_tol_of_a_temperature_is_an_interval():
    """5 degC of tolerance are 5 K, not 278.15 K."""
    t = one('lubricant.temperature = { tol = "+/-5 degC" }')
    assert (t.nominal, t.low, t.high, t.unit) == (approx(293.15), approx(288.15),
                                                 approx(298.15), "degC")


def test_tol_of_a_plain_number_and_of_a_default():
    t = one('operating.whirl_ratio = { tol = "+/-0.05" }')
    assert (t.low, t.high, t.unit) == (approx(0.45), approx(0.55), "")
    # groove_width is left out of the spindle: the wave bearing's default, 36 deg
    t = one('bearing.groove_width = { tol = "+/-2 deg" }')
    assert (t.nominal, t.low, t.high) == (approx(math.radians(36)), approx(math.radians(34)),
                                         approx(math.radians(38)))


def test_low_and_high_are_uniform_in_the_users_units():
    t = one('support.damping = { low = "12 N s/m", high = "20 N s/m" }')
    assert (t.distribution, t.nominal, t.low, t.high) == ("uniform", 17.0, 12.0, 20.0)
    t = one('lubricant.temperature = { low = "10 degC", high = "40 degC" }')
    assert (t.low, t.high) == (approx(283.15), approx(313.15))


def test_factor_is_log_uniform_on_the_nominal_value_times_the_factors():
    t = one("support.stiffness = { factor = [0.5, 3] }")
    assert (t.distribution, t.nominal, t.low, t.high, t.unit) == (
        "log-uniform", 4e4, approx(2e4), approx(1.2e5), "N/um")


def test_sigma_is_normal_truncated_at_the_fields_range():
    t = one('rotor.mass = { sigma = "0.05 g" }')
    assert (t.distribution, t.nominal, t.sigma, t.low, t.high) == (
        "normal", approx(6.67e-3), approx(5e-5), 0.0, math.inf)
    t = one('lubricant.temperature = { sigma = "5 degC" }')     # 5 K, within -30..250 degC
    assert (t.sigma, t.low, t.high) == (approx(5.0), approx(243.15), approx(523.15))
    t = one("film.k_cross = { sigma = 1e4 }", text=SPINDLE.replace(
        SPINDLE[SPINDLE.index("[bearing]"):SPINDLE.index("[bush]")],
        '[film]\nk_direct = "0.472 N/um"\nk_cross = "0.077 N/um"\nc_direct = "3 N s/m"\n\n'))
    assert (t.sigma, t.low, t.high) == (1e4, -math.inf, math.inf)   # a bare number is SI


def test_an_unbounded_side_is_none_in_json():
    t = one('rotor.mass = { sigma = "0.05 g" }')
    assert t.to_dict() == {"field": "rotor.mass", "distribution": "normal",
                           "nominal": t.nominal, "low": 0.0, "high": None,
                           "sigma": t.sigma, "unit": "g"}


def test_entries_keep_their_order_and_the_oil_has_its_own_fields():
    design = toleranced('lubricant.temperature = { tol = "+/-3 degC" }',
                        'operating.load = { tol = "+/-0.5 kN" }',
                        'bearing.clearance = { sigma = "5 um" }',
                        text=OIL.replace('temperature = "40 degC"',
                                         'temperature = "40 degC"\nviscosity_100C = "5.4 cSt"'))
    assert [t.field for t in design.tolerances] == [
        "lubricant.temperature", "operating.load", "bearing.clearance"]
    assert (design.tolerances[1].low, design.tolerances[1].high) == (approx(4405.0),
                                                                     approx(5405.0))


def test_the_documented_example_reads():
    spec = importlib.util.spec_from_file_location(
        "make_design_reference", ROOT / "scripts" / "make_design_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    design = parse_design(SPINDLE + "\n" + module.TOLERANCE_EXAMPLE)
    assert [t.field for t in design.tolerances] == [
        "bearing.clearance", "bearing.amplitude", "support.stiffness", "support.damping",
        "lubricant.temperature", "rotor.mass"]


def test_the_bundled_tolerance_example():
    design = load_design(bundled_example("spindle_tolerance"))
    clearance, stiffness = design.tolerances
    assert (clearance.field, clearance.distribution, clearance.low, clearance.high) == (
        "bearing.clearance", "uniform", approx(8e-6), approx(12e-6))
    assert (stiffness.field, stiffness.distribution, stiffness.low, stiffness.high) == (
        "support.stiffness", "log-uniform", approx(2e4), approx(1.2e5))
    nominal = load_design(bundled_example("spindle"))
    assert comparable(design.varied({}))["bearing"] == comparable(nominal)["bearing"]


def test_the_schema_examples_of_tolerance_are_valid():
    """The examples of the [tolerance] keys read against the fields they are written for."""
    oil = OIL.replace('iso_vg = 32                 # 32 cSt at 40 degC (ISO 3448)\n'
                      'temperature = "40 degC"\n', 'viscosity = "22 mPa s"\n')
    entries = {f.key: f.example for f in SCHEMA if f.section == "tolerance"}
    one(f'lubricant.viscosity = {{ low = "{entries["low"]}", high = "{entries["high"]}" }}',
        text=oil)
    one(f'bearing.clearance = {{ tol = "{entries["tol"]}" }}')
    one(f'bearing.clearance = {{ sigma = "{entries["sigma"]}" }}')
    one(f"support.stiffness = {{ factor = {entries['factor']} }}")


# --- the mistakes -------------------------------------------------------------------------

@pytest.mark.parametrize("entry, start, words", [
    ('bearing.type = { tol = "+/-1" }', "tolerance.bearing.type:", "only numbers can be"),
    ('bearing.waves = { tol = "+/-1" }', "tolerance.bearing.waves:", "is an integer"),
    ('operating.speed_range = { factor = [0.9, 1.1] }', "tolerance.operating.speed_range:",
     "is a pair"),
    ("map.points = { tol = \"+/-1\" }", "tolerance.map.points:", "a key of [map]"),
    ('rules.damping_ratio_min = { tol = "+/-0.01" }', "tolerance.rules.damping_ratio_min:",
     "a key of [rules]"),
    ('clearance = { tol = "+/-2 um" }', "tolerance.clearance:",
     "did you mean bearing.clearance?"),
    ('bearing.clearence = { tol = "+/-2 um" }', "tolerance.bearing.clearence:",
     'did you mean "clearance"?'),
    ('bearing.preload = { tol = "+/-0.1" }', "tolerance.bearing.preload:",
     "the design has no bearing.preload"),
    ('lubricant.viscosity = { tol = "+/-1 mPa s" }', "tolerance.lubricant.viscosity:",
     "the design has no"),
    ('bearing = "2 um"', "tolerance.bearing:", "is not a field"),
    ('bearing.clearance = "2 um"', "tolerance.bearing.clearance:", "is not a distribution"),
    ('bearing.clearance = { tol = "+/-2 um", sigma = "1 um" }', "tolerance.bearing.clearance:",
     "give one distribution"),
    ("bearing.clearance = {}", "tolerance.bearing.clearance:", "give one distribution"),
    ('bearing.clearance = { low = "8 um" }', "tolerance.bearing.clearance.high:",
     "required key is missing"),
    ('bearing.clearance = { tols = "+/-2 um" }', "tolerance.bearing.clearance.tols:",
     'did you mean "tol"?'),
    ('bearing.clearance = { tol = "2 um" }', "tolerance.bearing.clearance.tol:",
     "is not a tolerance"),
    ('bearing.clearance = { tol = "+/-0 um" }', "tolerance.bearing.clearance.tol:",
     "an empty band"),
    ('bearing.clearance = { tol = "+/-2 g" }', "tolerance.bearing.clearance.tol:",
     "a length is expected"),
    ('bearing.clearance = { tol = "+/-2" }', "tolerance.bearing.clearance.tol:", "no unit"),
    ('bearing.clearance = { tol = "+/-12 um" }', "tolerance.bearing.clearance.tol:",
     "spans -2 um to 22 um, outside the range of bearing.clearance"),
    ('bearing.groove_position = { tol = "+/-0.1" }', "tolerance.bearing.groove_position.tol:",
     "spans 0.9 to 1.1"),
    ('bearing.clearance = { tol = "+/-9.9999 um" }', "tolerance.bearing.clearance.tol:",
     "of magnitude 1e-09 m to 100 m"),
    ('bearing.clearance = { sigma = "0 um" }', "tolerance.bearing.clearance.sigma:",
     "is not positive"),
    ('bearing.clearance = { sigma = "-1 um" }', "tolerance.bearing.clearance.sigma:",
     "is not positive"),
    ('bearing.clearance = { sigma = "1 kg" }', "tolerance.bearing.clearance.sigma:",
     "a length is expected"),
    ('bearing.clearance = { low = "12 um", high = "8 um" }',
     "tolerance.bearing.clearance.high:", "is not above low"),
    ('bearing.clearance = { low = "-1 um", high = "8 um" }',
     "tolerance.bearing.clearance.low:", "is out of range"),
    ("support.stiffness = { factor = [0, 3] }", "tolerance.support.stiffness.factor[0]:",
     "out of range"),
    ("support.stiffness = { factor = [3, 0.5] }", "tolerance.support.stiffness.factor:",
     "not increasing"),
    ("support.stiffness = { factor = [2] }", "tolerance.support.stiffness.factor:",
     "is not a pair"),
    ("bearing.groove_position = { factor = [0.5, 1.5] }",
     "tolerance.bearing.groove_position.factor:", "outside the range"),
])
def test_each_mistake_is_one_sentence_naming_the_entry(entry, start, words):
    message = error(entry)
    assert message.startswith(start) and words in message, message


def test_a_table_of_support_stiffness_and_a_zero_nominal_are_refused():
    table = SPINDLE.replace('stiffness = "0.04 N/um"',
                            'stiffness = [["0.04 N/um", "0 N/um"], ["0 N/um", "0.04 N/um"]]')
    message = error("support.stiffness = { factor = [0.5, 3] }", text=table)
    assert message.startswith("tolerance.support.stiffness:") and "2x2 table" in message
    zero = SPINDLE.replace('damping = "17 N s/m"', 'damping = "0 N s/m"')
    message = error("support.damping = { factor = [0.5, 3] }", text=zero)
    assert message.startswith("tolerance.support.damping.factor:") and "not positive" in message


@pytest.mark.parametrize("text, entry, words", [
    (SPINDLE, 'bearing.clearance = { low = "4 um", high = "12 um" }',
     "invalid at 4 um, an end of the band (bearing.amplitude:"),
    (SPINDLE, 'bearing.clearance = { tol = "+/-2 um" }\nbearing.diameter = { factor = [0.01, 1] }',
     "tolerance.bearing.diameter: the design is invalid at 0.06 mm, an end of the band "
     "(bearing.clearance:"),
    (OIL, 'lubricant.temperature = { tol = "+/-5 degC" }',
     "invalid at 35 degC, an end of the band (lubricant.viscosity_100C: required"),
    (OIL, 'lubricant.temperature = { sigma = "5 degC" }',
     "invalid at 35 degC, one standard deviation from the nominal value"),
])
def test_a_distribution_whose_ends_make_the_design_invalid_is_refused(text, entry, words):
    """Relations between fields, each toleranced field at its ends and the others at their
    nominal values."""
    message = error(entry, text=text)
    assert message.startswith("tolerance.") and words in message, message


def test_a_disk_entry_is_refused():
    viana = bundled_example("viana2022").read_text(encoding="utf-8")
    message = error('disk.diameter = { tol = "+/-1 mm" }', text=viana)
    assert message.startswith("tolerance.disk.diameter:") and "[[disk]]" in message


def test_every_tolerable_field_is_a_single_physical_value():
    names = {f.name for f in SCHEMA if tolerable(f)}
    assert {"rotor.mass", "bearing.clearance", "bearing.amplitude", "support.stiffness",
            "support.damping", "lubricant.viscosity", "lubricant.temperature",
            "operating.speed", "bush.mass", "shaft.diameter", "bearing.length"} <= names
    assert not names & {"bearing.type", "bearing.waves", "operating.speed_range",
                        "shaft.nodes", "disk.diameter", "map.K_e", "design.name"}


# --- the samples --------------------------------------------------------------------------

UNIFORM = Tolerance("bearing.clearance", "uniform", 10e-6, 8e-6, 12e-6)
LOG = Tolerance("support.stiffness", "log-uniform", 4e4, 2e4, 1.2e5)
NORMAL = Tolerance("rotor.mass", "normal", 6.67e-3, 0.0, math.inf, 5e-3)   # cut at 0
HALF = Tolerance("bearing.groove_position", "normal", 1.0, 0.0, 1.0, 0.1)
FREE = Tolerance("film.k_cross", "normal", 7.7e4, -math.inf, math.inf, 1e4)
ALL = (UNIFORM, LOG, NORMAL, HALF, FREE)


def phi(z: np.ndarray) -> np.ndarray:
    """The standard normal CDF, (1 + erf(z / sqrt 2)) / 2."""
    return 0.5 * (1.0 + np.vectorize(math.erf)(np.asarray(z) / math.sqrt(2.0)))


def exact_cdf(t: Tolerance):
    """The CDF of a distribution, from its closed form."""
    if t.distribution == "uniform":
        return lambda x: np.clip((x - t.low) / (t.high - t.low), 0, 1)
    if t.distribution == "log-uniform":
        return lambda x: np.clip(np.log(x / t.low) / np.log(t.high / t.low), 0, 1)
    a = phi((t.low - t.nominal) / t.sigma)
    b = phi((t.high - t.nominal) / t.sigma)
    return lambda x: np.clip((phi((x - t.nominal) / t.sigma) - a) / (b - a), 0, 1)


@pytest.mark.parametrize("qmc", [False, True])
def test_draws_are_bitwise_reproducible_for_a_seed(qmc):
    x = draw(ALL, 1000, seed=20261218, qmc=qmc)
    assert x.shape == (1000, 5) and x.dtype == np.float64
    assert x.tobytes() == draw(ALL, 1000, seed=20261218, qmc=qmc).tobytes()
    assert not np.array_equal(x, draw(ALL, 1000, seed=20261219, qmc=qmc))


def test_monte_carlo_is_pcg64_through_the_inverse_cdfs():
    u = np.random.Generator(np.random.PCG64(7)).random((50, 2))
    x = draw((UNIFORM, LOG), 50, seed=7)
    np.testing.assert_allclose(x[:, 0], 8e-6 + u[:, 0] * 4e-6, rtol=1e-15)
    np.testing.assert_allclose(x[:, 1], 2e4 * 6.0 ** u[:, 1], rtol=1e-14)


@pytest.mark.parametrize("qmc", [False, True])
@pytest.mark.parametrize("column", range(len(ALL)), ids=[t.distribution + " " + t.field
                                                         for t in ALL])
def test_draws_follow_the_exact_distribution(qmc, column):
    """Kolmogorov-Smirnov against the closed-form CDF with a fixed seed, at the 1 % level;
    the same samples against the CDF shifted by 10 % of the band (0.3 sigma for a normal
    distribution) are rejected."""
    t = ALL[column]
    x = draw(ALL, 2000, seed=11, qmc=qmc)[:, column]
    assert stats.kstest(x, exact_cdf(t)).pvalue > 0.01
    shift = 0.3 * t.sigma if t.sigma else 0.1 * (t.high - t.low)
    shifted = exact_cdf(dataclasses.replace(t, nominal=t.nominal + shift,
                                            low=t.low + shift, high=t.high + shift))
    assert stats.kstest(x, shifted).pvalue < 1e-6


def test_sobol_points_of_a_unit_uniform_are_an_exact_net():
    """256 scrambled Sobol points in two dimensions are a (0, 8, 2)-net in base 2: every
    box of 2^j x 2^(8 - j) cells of the unit square holds exactly one point."""
    unit = Tolerance("a", "uniform", 0.5, 0.0, 1.0)
    x = draw((unit, unit), 256, seed=3, qmc=True)
    assert x.min() >= 0.0 and x.max() < 1.0
    for j in range(9):
        cells = np.floor(x[:, 0] * 2**j) * 2 ** (8 - j) + np.floor(x[:, 1] * 2 ** (8 - j))
        assert np.unique(cells).size == 256, j


def test_normal_draws_are_truncated_at_the_fields_limits():
    x = draw((NORMAL, HALF), 5000, seed=5)
    assert x[:, 0].min() > 0.0 and x[:, 1].max() <= 1.0 and x[:, 1].min() >= 0.0
    # half the normal about 1 lies below it: the mean of the cut normal is 1 - s sqrt(2/pi)
    # (to within the 0.0 bound, 10 sigma away)
    mean = 1.0 - 0.1 * math.sqrt(2.0 / math.pi)
    assert abs(x[:, 1].mean() - mean) < 4 * 0.1 * math.sqrt(1 - 2 / math.pi) / math.sqrt(5000)


def test_inverse_cdf_at_the_ends_of_the_band():
    np.testing.assert_allclose(inverse_cdf(LOG, np.array([0.0, 0.5, 1.0])),
                               [2e4, 2e4 * math.sqrt(6.0), 1.2e5], rtol=1e-14)
    assert inverse_cdf(HALF, np.array([1.0]))[0] == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("args, start", [
    (((), 10, 1), "tolerance:"), (((UNIFORM,), 0, 1), "samples:"),
    (((UNIFORM,), 10, -1), "seed:"), (((UNIFORM,), 2.5, 1), "samples:"),
])
def test_draw_refuses_what_cannot_be_drawn(args, start):
    with pytest.raises(InputError, match=f"^{start}"):
        draw(*args)


def test_sampling_imports_scipy_only_when_drawing_sobol_or_normal_points():
    code = ("import sys, stabkit, stabkit.design, stabkit.sampling; "
            "print('scipy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=ROOT)
    assert out.stdout.strip() == "False"


# --- the design of a sample ---------------------------------------------------------------

def comparable(design) -> dict:
    """Every SI field of a design but where it was read from."""
    d = design.to_dict()
    d.pop("source")
    return {**d, "tolerances": [t.to_dict() for t in design.tolerances],
            "load_text": design.load_text, "speed_range": design.speed_range,
            "operating_range": design.operating_range}


def test_varied_sets_the_values_of_a_sample():
    design = toleranced('bearing.clearance = { tol = "+/-2 um" }',
                        "support.stiffness = { factor = [0.5, 3] }",
                        'lubricant.temperature = { sigma = "5 degC" }')
    sample = design.varied({"bearing.clearance": 9.5e-6, "support.stiffness": 7.3e4,
                            "lubricant.temperature": 301.0})
    assert sample.bearing.geometry.clearance == 9.5e-6
    assert np.array_equal(sample.support_stiffness, 7.3e4 * np.eye(2))
    assert sample.bearing.fluid.viscosity == Gas.air(301.0).viscosity   # Sutherland's law
    assert sample.tolerances == () and design.bearing.geometry.clearance == approx(10e-6)
    assert sample.rotor_mass == design.rotor_mass and sample.source == design.source


def test_varied_and_toml_reproduce_every_sample_exactly():
    spec = importlib.util.spec_from_file_location(
        "make_design_reference", ROOT / "scripts" / "make_design_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    design = parse_design(SPINDLE + "\n" + module.TOLERANCE_EXAMPLE)
    fields = [t.field for t in design.tolerances]
    for row in draw(design.tolerances, 16, seed=2, qmc=True):
        sample = design.varied(dict(zip(fields, row)))
        again = parse_design(sample.toml())
        assert comparable(again) == comparable(sample)
        assert again.bearing.geometry == sample.bearing.geometry
        assert again.bearing.fluid == sample.bearing.fluid
        assert again.bearing.geometry.clearance == row[0]
        assert again.rotor_mass == row[5]


@pytest.mark.parametrize("name", ["spindle", "spindle_film_given", "oil_two_axial_groove",
                                  "viana2022", "lobed_elliptical", "spindle_tolerance"])
def test_toml_of_a_design_file_reads_back_to_the_same_design(name):
    design = load_design(bundled_example(name))
    again = parse_design(design.toml())
    assert comparable(again) == comparable(design)
    assert again.file_table == design.file_table


def test_toml_keeps_the_tolerances():
    design = toleranced('bearing.clearance = { tol = "+0.5/-1 um" }',
                        "support.stiffness = { factor = [0.5, 3] }")
    again = parse_design(design.toml())
    assert again.tolerances == design.tolerances


@pytest.mark.parametrize("values, start, words", [
    ({"bearing.clearance": 4e-4}, "bearing.clearance:", "below 0.05 D"),
    ({"bearing.amplitude": 11e-6}, "bearing.amplitude:", "below the clearance"),
    ({"rotor.mass": -1e-3}, "rotor.mass:", "out of range"),
    ({"bearing.clearance": math.nan}, "bearing.clearance:", "not finite"),
    ({"bearing.type": 1.0}, "bearing.type:", "not a field that can be varied"),
    ({"rotor.mas": 1.0}, "rotor.mas:", "not a field that can be varied"),
    ({"rotor.mass": "7 g"}, "rotor.mass:", "is not a number"),
])
def test_an_impossible_sample_names_its_field(values, start, words):
    design = toleranced('bearing.clearance = { tol = "+/-2 um" }')
    with pytest.raises(InputError) as info:
        design.varied(values)
    message = str(info.value)
    assert message.startswith(start) and words in message and "\n" not in message, message


def test_varied_needs_the_section_and_a_design_file():
    rigid = parse_design(RIGID)
    with pytest.raises(InputError, match=r"^bush.mass: the design has no \[bush\]"):
        rigid.varied({"bush.mass": 1e-3})
    built = dataclasses.replace(rigid, file_table=None)
    with pytest.raises(ValueError, match="built in Python"):
        built.varied({"rotor.mass": 1e-3})
    with pytest.raises(ValueError, match="built in Python"):
        built.toml()


def test_toml_writer_round_trips_strings_keys_and_numbers():
    table = {"design": {"name": 'a "quoted" \\ name\twith ü and\nnew line', "n": 3,
                        "x": 0.1 + 0.2, "tiny": 5e-324, "big": 1.7976931348623157e308,
                        "flag": True, "list": [1, "2 um", [0.5, 3.0]]},
             "tolerance": {"bearing": {"clearance": {"low": 8e-6, "high": 1.2e-05}},
                           "odd key": {"x y": {"tol": "±2 um"}}},
             "disk": [{"node": 1, "diameter": "90 mm"}, {"node": 2, "diameter": 0.09}]}
    assert tomllib.loads(dumps(table)) == table


def test_convert_reads_what_varied_writes():
    """The SI number written for a sample is read back as the same float."""
    field = next(f for f in SCHEMA if f.name == "bearing.clearance")
    for value in (9.5e-6, 0.1 + 0.2, 1e-5 / 3):
        assert convert(field, tomllib.loads(dumps({"v": value}))["v"]) == value
