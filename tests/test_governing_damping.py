"""One damping number for a design, from its fullest model, and a threshold search that
does not step over an unstable band (issue 14, item 4)."""

from pathlib import Path

import numpy as np
import pytest

from stabkit import FilmCoefficients, RotorBearingSystem, threshold_speed
from stabkit.cli import main
from stabkit.design import load_design, parse_design
from stabkit.examples import bundled_example
from stabkit.stability import modal_analysis
from stabkit.study import Study

TURBO = Path(__file__).parent / "data" / "turbocharger.toml"


def coarse_spindle() -> Study:
    """The bundled gas spindle on a coarse grid (a quick impedance fit)."""
    text = bundled_example("spindle").read_text().replace(
        'groove_width = "36 deg"', 'groove_width = "36 deg"\ngrid = [48, 6]')
    return Study(parse_design(text))


def test_a_gas_design_is_judged_by_its_film_solved_over_frequency():
    """Was: 0.3676 in the threshold, 0.3427 in the check's stability row and the map,
    with no word on which governs."""
    study = coarse_spindle()
    chk = study.check()
    over_frequency = modal_analysis(study.speed_system.at(study.design.speed).model())
    constant = modal_analysis(study.system().model())
    assert chk.zeta_design == pytest.approx(over_frequency.least_stable.damping_ratio,
                                            rel=1e-12)
    assert chk.zeta_constant_coefficients == pytest.approx(
        constant.least_stable.damping_ratio, rel=1e-12)
    assert abs(chk.zeta_design - chk.zeta_constant_coefficients) > 1e-3   # two models
    row = next(r for r in chk.results if r.rule == "stability")
    assert row.value == chk.zeta_design and "solved over frequency" in row.note
    assert any(f"gives {chk.zeta_constant_coefficients:.4g}" in n for n in chk.notes)
    # the map marker carries the design's number, the map's own value labelled as such
    labels = chk.plot().get_legend_handles_labels()[1]
    design = next(lab for lab in labels if lab.startswith("design"))
    assert f"ζ = {chk.zeta_design:.3f}" in design
    assert f"{chk.zeta_constant_coefficients:.3f} on this map" in design


def test_a_flexible_design_is_judged_by_its_fe_model():
    """Was: the rules' stability row of the bundled flexible rotor said 0.76 (the point
    mass on one film) where the FE rotor has 0.004."""
    study = Study(load_design(bundled_example("viana2022")))
    chk = study.check()
    fe = min(m.mode.damping_ratio for m in study.modes().flexible.modes)
    row = next(r for r in chk.results if r.rule == "stability")
    assert row.value == pytest.approx(fe, rel=1e-9)
    assert "flexible rotor (FE)" in row.note
    assert chk.zeta_constant_coefficients > 0.5 > 0.01 > fe     # the two models differ


def test_an_oil_or_given_film_has_one_model():
    chk = Study(load_design(bundled_example("spindle_film_given"))).check()
    assert chk.governing is None and chk.zeta_design == chk.zeta_constant_coefficients


def island(width: float):
    """A point mass on a film whose cross-coupling has a bump over speed: unstable where
    k_ij > c_ii omega_n = 2e5 N/m, between 1407 and 1599 rad/s for width 0.1."""
    def at(w: float) -> RotorBearingSystem:
        k_cross = 1.8e5 + 3e4 * np.exp(-(np.log(w / 1500.0) / width) ** 2)
        return RotorBearingSystem(1.0, FilmCoefficients.isotropic(1e6, k_cross, 200.0))
    return at


def test_the_threshold_search_finds_an_unstable_band_between_its_grid_speeds():
    """Was: an 8-speed grid (step 93 %) stepped over the unstable band 1407-1599 rad/s and
    reported the range stable."""
    t = threshold_speed(island(0.1), (100.0, 1e4))
    # the band's lower edge: 3e4 exp(-(ln(w/1500)/0.1)^2) = 2e4
    edge = 1500.0 * np.exp(-0.1 * np.sqrt(np.log(1.5)))
    assert not t.stable_range
    assert t.speed == pytest.approx(edge, rel=1e-5)
    assert t.refined > 0 and "refined by" in t.search_line()


def test_a_stable_near_zero_peak_is_searched_to_the_stated_resolution():
    """A bump that stays below the threshold (k_ij peaks at 1.99e5 N/m < 2e5 N/m): no onset,
    and the result says how finely the search looked there."""
    def at(w: float) -> RotorBearingSystem:
        k_cross = 1.8e5 + 1.9e4 * np.exp(-(np.log(w / 1500.0) / 0.1) ** 2)
        return RotorBearingSystem(1.0, FilmCoefficients.isotropic(1e6, k_cross, 200.0))
    t = threshold_speed(at, (100.0, 1e4), resolution=0.01)
    assert t.stable_range and t.resolution is not None and t.resolution <= 0.01
    assert "step of" in t.search_line() and t.search_dict()["resolution"] == t.resolution


def test_a_well_damped_design_is_not_refined():
    def at(w: float) -> RotorBearingSystem:
        return RotorBearingSystem(1.0, FilmCoefficients.isotropic(1e6, 0.5 * 200.0 * w, 200.0))
    t = threshold_speed(at, (100.0, 1e4))
    assert t.refined == 0 and t.resolution is None
    assert t.speed == pytest.approx(2000.0, rel=1e-6)


def test_unstable_from_the_lowest_speed_names_the_field_in_rpm(tmp_path, capsys):
    """Was: "the system is already unstable at the lowest speed 2617.99 rad/s" (no field,
    rad/s)."""
    text = TURBO.read_text().replace('speed = "150000 rpm"', 'speed = "150000 rpm"\n'
                                     'speed_range = ["30000 rpm", "300000 rpm"]')
    design = tmp_path / "turbo.toml"
    design.write_text(text)
    assert main(["--quiet", "threshold", str(design), "-o", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("stabkit: error: operating.speed_range: ")
    assert "30,000 rpm" in err and "rad/s" not in err
