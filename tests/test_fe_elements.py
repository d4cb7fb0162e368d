"""FE section properties between the limits the textbook tables give."""

import pytest

from stabkit.fe import cowper_shear_coefficient


def test_cowper_shear_coefficient_of_a_thick_tube():
    """Cowper (1966) table 1, hollow circle with m = d_i / d_o = 0.5, nu = 0.3:
    6 (1 + nu)(1 + m^2)^2 / ((7 + 6 nu)(1 + m^2)^2 + (20 + 12 nu) m^2)
    = 12.1875 / 19.65 (worked by hand)."""
    assert cowper_shear_coefficient(0.3, 0.5) == pytest.approx(12.1875 / 19.65, rel=1e-14)
