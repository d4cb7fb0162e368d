"""The spindle model of seed 002 (stabkit.examples.waumans2011): its inputs against the
paper, its fits against their own definition. The comparisons with the paper's values
(Table 3 row by row, the film stiffness, the damper) are the cases of
stabkit.validation.waumans, asserted by tests/test_validation.py."""

import numpy as np
import pytest

from stabkit import validation
from stabkit.examples import waumans2011 as w
from stabkit.fluids import SILICONE_GRADES
from stabkit.study import Study


@pytest.fixture(scope="module")
def spindle():
    return w.Spindle()


def test_every_table3_row_is_a_case():
    ids = {c.id for c in validation.cases()}
    for k_e, cst, rpm, _ in w.TABLE3:
        slug = f"waumans2011/table3/ke{k_e:g}-{'dry' if cst is None else f'{cst:g}cSt'}"
        assert f"{slug}/whirl" in ids
        assert (f"{slug}/threshold" in ids) == (rpm is not None)


def test_silicone_density_interpolates_the_grades():
    for cst, rho in SILICONE_GRADES.items():
        assert w.silicone_density(cst) == pytest.approx(rho, rel=1e-12)
    lo, hi = sorted(SILICONE_GRADES)[:2]
    mid = w.silicone_density(np.sqrt(lo * hi))
    assert mid == pytest.approx((SILICONE_GRADES[lo] + SILICONE_GRADES[hi]) / 2, rel=1e-12)


def test_rows_follow_table3_and_damping_scales_with_viscosity(spindle):
    rows = spindle.rows()
    assert [(r.k_e / 1e6, r.cst, r.measured, r.measured_hz) for r in rows] == w.TABLE3
    for r in rows:
        mu = spindle.air.viscosity if r.oil is None else r.oil.viscosity
        assert r.c_e == pytest.approx(spindle.per_mu * mu, rel=1e-12)
        assert r.c_short > r.c_e          # the short form neglects the end leakage
    assert rows[4].label == "0.14 N/um with 1 cSt"


def test_bearing_is_the_bundled_spindle():
    from stabkit.design import load_design
    from stabkit.examples import __path__ as examples

    design = load_design(f"{examples[0]}/spindle.toml")
    speed = 150_000 * w.RPM
    ours = w.bearing().coefficients(speed, 0.5 * speed, eccentricity=(0.0, 0.0))
    theirs = Study(design).bearing.coefficients(speed, 0.5 * speed, eccentricity=(0.0, 0.0))
    assert np.allclose(ours.K, theirs.K, rtol=1e-12)
    assert np.allclose(ours.C, theirs.C, rtol=1e-12)


def test_roots_in_grid_brackets_each_sign_change():
    roots = w.roots_in_grid(lambda x: np.cos(x), np.linspace(0.0, 10.0, 21))
    assert [s for _, s in roots] == [1, -1, 1]
    assert np.allclose([x for x, _ in roots], [np.pi / 2, 3 * np.pi / 2, 5 * np.pi / 2])


def test_damping_fit_puts_the_onset_at_the_measurement(spindle):
    """A FIT: the total damping of the 0.14 N/um dry row whose first onset is the measured
    120 540 rpm; more damping than the air damper, and no valid fit is claimed where the
    check finds another onset."""
    row = spindle.rows()[3]
    fit = w.fit_damping(spindle, row)
    c, side, check = fit.under()
    assert side == 1 and c > row.c_e
    assert check.speed / w.RPM == pytest.approx(row.measured, rel=1e-4)
    again = spindle.threshold(spindle.system(row.k_e, c))
    assert again.speed == pytest.approx(check.speed, rel=1e-9)
    assert all(abs(ch.speed / w.RPM / row.measured - 1) < 1e-4 for _, _, ch in fit.valid())


def test_stable_window_ends_are_neutral(spindle):
    """Inside the window the model is stable over the test range, just outside it is not."""
    win = w.stable_window(spindle, 0.04e6)
    assert win.checked and 0 < win.low < win.high
    for c in (win.low * 0.98, win.high * 1.02):
        assert not spindle.threshold(spindle.system(0.04e6, c)).stable_range
    assert not win.nose.stable_range
