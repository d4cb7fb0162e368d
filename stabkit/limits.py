"""Physical limits of the inputs, in one place, so that the design-file schema, the hardware
and the models refuse the same values with the same words."""

from __future__ import annotations

import numpy as np

from .errors import InputError, matrix2

__all__ = ["MAX_SUPPORT_STIFFNESS", "support_stiffness_matrix"]

#: Stiffest support accepted [N/m]: a 100 mm steel cube in compression, E A / L = 2e10 N/m,
#: is five times softer; anything stiffer is a rigid mount (leave the bush out).
MAX_SUPPORT_STIFFNESS = 1e11


def support_stiffness_matrix(value) -> np.ndarray:
    """The 2x2 support stiffness k_e [N/m] from a number or a 2x2 array_like.

    Raises
    ------
    InputError
        For a shape other than 2x2, a value that is not finite, a negative diagonal, or a
        term stiffer than :data:`MAX_SUPPORT_STIFFNESS`.
    """
    k = matrix2("support stiffness", value)
    if np.abs(k).max() > MAX_SUPPORT_STIFFNESS:
        raise InputError(f"support stiffness {np.abs(k).max():.3g} N/m is stiffer than any "
                         f"physical support (at most {MAX_SUPPORT_STIFFNESS:.0e} N/m); for a "
                         "rigid mount leave out the bush and support.")
    return k
