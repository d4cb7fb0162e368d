"""Support hardware at the limits of its inputs, and the elastomer fit as documented.

Each validated range is tried just inside and just outside its bound; the rational
elastomer fit is checked against what its docstring promises (rates log-spaced from a
decade below to a decade above the band, non-negative elements, the fitted frequencies,
the reported fit error).
"""

import numpy as np
import pytest

from stabkit import InputError
from stabkit.fluids import Oil
from stabkit.support import Elastomer, SqueezeFilmDamper, SupportHardware

OIL = Oil.silicone(20)
R, L, C = 0.02, 0.01, 100e-6


def damper(**kw):
    return SqueezeFilmDamper(kw.pop("radius", R), kw.pop("length", L),
                             kw.pop("clearance", C), kw.pop("oil", OIL), **kw)


def test_damper_clearance_limit():
    damper(clearance=0.0499 * R)
    with pytest.raises(InputError, match="c/R must be below 0.05"):
        damper(clearance=0.05 * R)


@pytest.mark.parametrize("eps", [1.0, 1.5, np.nan, np.inf, -0.1])
def test_damper_eccentricity_outside_range(eps):
    with pytest.raises(InputError, match="eccentricity ratio"):
        damper().short_damping(eps)


def test_damper_defaults_are_the_centred_damper():
    d = damper()
    assert d.short_damping_tangential() == d.short_damping_tangential(0.0)
    assert d.short_damping_tangential() == pytest.approx(d.short_damping(), rel=1e-14)


def test_squeeze_reynolds_number_range():
    d = damper()
    assert d.squeeze_reynolds_number(0.0) == 0.0
    # Re_s = rho omega c^2 / mu, linear in the frequency
    assert d.squeeze_reynolds_number(0.5) == pytest.approx(
        OIL.density * 0.5 * C ** 2 / OIL.viscosity, rel=1e-14)
    for bad in (-1.0, np.nan, np.inf):
        with pytest.raises(InputError, match="squeeze frequency"):
            d.squeeze_reynolds_number(bad)


def test_elastomer_ranges():
    Elastomer(0.5)                                     # any positive stiffness
    Elastomer(1e5, 0.0)
    for k in (0.0, -1.0, np.nan):
        with pytest.raises(InputError, match="stiffness"):
            Elastomer(k)
    for eta in (-0.1, np.nan):
        with pytest.raises(InputError, match="loss factor"):
            Elastomer(1e5, eta)


GOOD_TABLE = ((0.5, 1.2, 3.0), (1e5, 1.5e5, 2e5), (0.0, 0.1, 0.2))


@pytest.mark.parametrize("table", [
    ((1.0, 1.0, 3.0), GOOD_TABLE[1], GOOD_TABLE[2]),             # repeated frequency
    ((0.0, 1.2, 3.0), GOOD_TABLE[1], GOOD_TABLE[2]),             # zero frequency
    (GOOD_TABLE[0], (0.0, 1.5e5, 2e5), GOOD_TABLE[2]),           # zero stiffness
    (GOOD_TABLE[0], GOOD_TABLE[1], (-0.1, 0.1, 0.2)),            # negative loss
])
def test_elastomer_bad_tables(table):
    with pytest.raises(InputError, match="elastomer table"):
        Elastomer(1e5, frequencies=table[0], stiffness_table=table[1], loss_table=table[2])


def test_elastomer_table_below_one_rad_per_s():
    """Frequencies just inside the limits (below 1 rad/s, steps below 1 rad/s, stiffness
    below 1 N/m, zero loss) are a valid table; the interpolation is linear in log(nu)."""
    ring = Elastomer(1.0, frequencies=(0.1, 0.5, 1.0), stiffness_table=(0.2, 0.4, 0.6),
                     loss_table=(0.0, 0.0, 0.0))
    nu = np.sqrt(0.1 * 0.5)                            # half way in log
    assert ring.impedance(nu) == pytest.approx(0.3, rel=1e-14)
    assert ring.impedance(0.05) == pytest.approx(0.2, rel=1e-14)   # constant outside


def test_elastomer_fit_is_as_documented():
    """A small stiffness, so that the fitted elements are below 1 N/m (none may be lost)."""
    ring = Elastomer(5.0, 0.3)
    lo, hi = 20.0, 2000.0
    model = ring.state_space_model((lo, hi))
    np.testing.assert_allclose(model.frequencies, np.geomspace(lo, hi, 24), rtol=1e-14)
    # rates on the log grid from a decade below to a decade above: 3 per decade of 4
    rates = np.geomspace(lo / 10, hi * 10, int(np.ceil(3 * 4)) + 1)
    assert model.poles.size >= 1
    assert np.all(np.min(np.abs(model.poles[:, None] / rates[None, :] - 1), axis=1) < 1e-12)
    assert np.any((model.poles > lo) & (model.poles < hi))      # rates inside the band
    assert np.all(model.A[:, 0, 0] > 0) and model.A0[0, 0] >= 0        # passive
    Z = model(model.frequencies)
    assert Z.shape == (24, 2, 2)
    assert np.all(Z[:, 0, 1] == 0) and np.all(Z[:, 1, 0] == 0)
    np.testing.assert_array_equal(Z[:, 0, 0], Z[:, 1, 1])                # isotropic
    z = ring.impedance(model.frequencies)
    err = np.abs(Z[:, 0, 0] - z).max() / np.abs(z).max()
    assert err == pytest.approx(model.fit_error, rel=1e-9)


def test_elastomer_fit_range_limits():
    ring = Elastomer(1e5, 0.1)
    assert ring.state_space_model((0.5, 0.9)).frequencies[0] == pytest.approx(0.5)
    for rng in ((0.0, 10.0), (10.0, 10.0), (10.0, 1.0), (np.nan, 10.0)):
        with pytest.raises(InputError, match="frequency range"):
            ring.state_space_model(rng)


def test_hardware_stiffness_must_be_a_positive_number():
    d = damper()
    hw = SupportHardware({"soft": 0.5}, d, {"20 cSt": OIL})
    assert [(o.stiffness_label, o.oil_label) for o in hw.options()] == [
        ("soft", "no oil"), ("soft", "20 cSt")]
    for bad in (0.0, "1e6", None, np.nan):
        with pytest.raises(InputError, match="support stiffness option"):
            SupportHardware({"bad": bad}, d, {})
    with pytest.raises(InputError, match="at least one stiffness"):
        SupportHardware({}, d, {})
    with pytest.raises(InputError, match="damper must be a SqueezeFilmDamper"):
        SupportHardware({"ok": 1e5}, None, {})


def test_messages_name_the_input():
    with pytest.raises(InputError, match="damper radius must be a finite positive number"):
        damper(radius="wide")
    with pytest.raises(InputError, match="damper oil must be a stabkit.fluids.Oil"):
        damper(oil=0.02)
    with pytest.raises(InputError, match="damper eccentricity ratio must be in"):
        damper().short_damping("centred")
    with pytest.raises(InputError, match="an elastomer table needs frequencies, "
                       "stiffness_table and loss_table together"):
        Elastomer(1e5, frequencies=(1.0, 2.0))
    with pytest.raises(InputError, match="elastomer table must have increasing positive "
                       "frequencies and positive stiffness, non-negative loss factors"):
        Elastomer(1e5, frequencies=(2.0, 1.0), stiffness_table=(1.0, 1.0),
                  loss_table=(0.0, 0.0))
    with pytest.raises(InputError, match="support hardware needs at least one stiffness"):
        SupportHardware({}, damper(), {})
