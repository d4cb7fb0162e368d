"""Error messages write the values they refuse as a user types them: no numpy repr
(``np.float64(0.0)``, ``array([...])``) reaches a message."""

from __future__ import annotations

import numpy as np
import pytest

from stabkit.errors import InputError, finite, non_negative, positive, shown


def _message(call, *args, **kwargs) -> str:
    with pytest.raises(InputError) as info:
        call(*args, **kwargs)
    text = str(info.value)
    assert "np." not in text and "array(" not in text, text
    return text


def test_numbers_are_written_as_typed():
    assert shown(np.float64(0.0)) == "0.0"
    assert shown(np.int64(12)) == "12"
    assert shown(np.float32(0.25)) == "0.25"
    assert shown(0.1 + 0.2) == "0.3"
    assert shown(-3.5e-9) == "-3.5e-09"
    assert shown(np.float64(np.inf)) == "inf"
    assert shown(np.True_) == "True"
    assert shown(True) == "True"


def test_a_float_given_for_an_integer_shows_as_a_float():
    assert shown(2.0) == "2.0"
    assert shown(2) == "2"


def test_arrays_and_sequences_are_written_as_lists_and_tuples():
    assert shown(np.array([1.0, 2.5])) == "[1.0, 2.5]"
    assert shown(np.array([[1, 2], [3, 4]])) == "[[1, 2], [3, 4]]"
    assert shown([np.float64(0.5), np.int64(3)]) == "[0.5, 3]"
    assert shown((np.int64(10), 2)) == "(10, 2)"
    assert shown((np.float64(1.0),)) == "(1.0,)"


def test_strings_and_other_values_keep_their_repr():
    assert shown("open") == "'open'"
    assert shown(None) == "None"
    assert shown(np.str_("open")) == "'open'"


@pytest.mark.parametrize("check", [positive, non_negative, finite])
def test_the_checks_write_numpy_values_plainly(check):
    text = _message(check, "x", np.float64(np.nan), "m")
    assert text.endswith("got nan.")


def test_positive_writes_a_numpy_zero_as_zero():
    assert "got 0.0." in _message(positive, "radius", np.float64(0.0), "m")


def test_non_negative_writes_a_numpy_negative_plainly():
    assert "got -2.0." in _message(non_negative, "speed", np.float64(-2.0), "rad/s")


def test_a_numpy_array_is_written_as_a_list():
    from stabkit.fe import Shaft

    text = _message(Shaft, np.array([0.0, np.nan]), 0.03)
    assert "got [0.0, nan]." in text


def test_damper_and_eccentricity_messages_have_no_numpy_repr():
    from stabkit.film.load_frame import eccentricity_array
    from stabkit.fluids import Oil
    from stabkit.support import SqueezeFilmDamper

    text = _message(SqueezeFilmDamper, np.float64(-3.8e-3), 4.3e-3, 100e-6, Oil.silicone(1))
    assert "got -0.0038." in text
    assert "got 1.2." in _message(eccentricity_array, np.array([0.2, 1.2]))


def test_an_integer_count_given_as_numpy_float_is_shown_as_a_float():
    from stabkit.fe_modes import fe_campbell
    from stabkit.fe import FERotor, Shaft

    rotor = FERotor(Shaft.uniform(0.7, 0.03, 4))
    assert "got 4.0." in _message(fe_campbell, rotor, [0.0, 10.0], count=np.float64(4.0))


def test_a_numpy_integer_support_stiffness_is_accepted():
    from stabkit.fluids import Oil
    from stabkit.support import SqueezeFilmDamper, SupportHardware

    sfd = SqueezeFilmDamper(3.8e-3, 4.3e-3, 100e-6, Oil.silicone(1))
    hw = SupportHardware({"light preload": np.int64(40000)}, sfd, {})
    assert hw.stiffness["light preload"] == 40000


def test_the_film_damping_ratio_of_the_groups_is_shown_plainly():
    """Issue 14: "zeta_n ... got np.float64(0.0)"."""
    from stabkit.models import DimensionlessGroups

    assert _message(DimensionlessGroups, 0.1, np.float64(0.0)).endswith("got 0.0.")


def test_a_film_table_without_direct_stiffness_is_named_by_its_field():
    """Issue 14: "film direct stiffness k_ii must be a finite positive number, got 0.0."
    where the user wrote film.K."""
    from stabkit.design import parse_design
    from stabkit.examples import bundled_example
    from stabkit.study import Study

    text = bundled_example("spindle_film_given").read_text(encoding="utf-8")
    for line in text.splitlines():
        if line.startswith(("k_direct = ", "k_cross = ")):
            text = text.replace(line + "\n", "")
    text = text.replace('c_direct = "3 N s/m"',
                        'K = [["0 N/um", "0.1 N/um"], ["-0.05 N/um", "0 N/um"]]\n'
                        'C = [["3 N s/m", "0.2 N s/m"], ["0.2 N s/m", "2 N s/m"]]')
    assert _message(lambda: Study(parse_design(text)).check()).startswith("film.K: ")
