"""Physical limits of the inputs, in one place, so that the design-file schema, the hardware
and the models refuse the same values with the same words."""

from __future__ import annotations

import numpy as np

from .errors import InputError, matrix2

__all__ = ["FILM_STORAGE", "MAX_FILM_MEMORY", "MAX_SUPPORT_STIFFNESS", "check_film_grid",
           "film_memory", "support_stiffness_matrix"]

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


#: Largest estimated memory of one film solve [bytes] (:func:`film_memory`): 2 GiB, so that a
#: design runs on an ordinary workstation; a larger grid is refused before it is solved.
MAX_FILM_MEMORY = 2 * 2 ** 30


#: What a film solve holds at its peak, oil and gas (:func:`film_memory`): bands of
#: 2 n_z + 1 doubles and vectors of single doubles, per cell.
FILM_STORAGE = {"oil": (1.5, 100.0), "gas": (16.0, 0.0)}


def film_memory(grid, gas: bool = False) -> float:
    """Estimated peak memory of a film solve on ``grid`` [bytes].

    The film's matrix has n = n_theta n_z unknowns and a band of about 2 n_z + 1 (the
    zig-zag order of the oil film; the gas film's columns in the order of rotation from a
    groove, or folded where no groove cuts the ring); a solve holds some such bands and some
    vectors of doubles per cell (:data:`FILM_STORAGE`), 8 n (bands (2 n_z + 1) + vectors)
    bytes. The peak of traced allocations of an oil equilibrium with its coefficients
    measured 8 n (1.2 (2 n_z + 1) + 55 to 86) bytes on grids of 4,500 to 45,000 cells (the
    factor of the pressurised cells, the right-hand sides and the film's fields), that of a
    gas film's coefficients at one whirl frequency 15.2 to 15.7 bands on grids of 2,500 to
    20,000 (its Newton Jacobian and the complex perturbation, 16 bytes a value; at the 17
    whirl ratios of a rational fit 12.4 to 13.6).

    Parameters
    ----------
    grid : (int, int)
        Cells around the circumference and over half the length.
    gas : bool
        A gas film (else an oil film).
    """
    n_theta, n_z = (int(n) for n in grid)
    bands, vectors = FILM_STORAGE["gas" if gas else "oil"]
    return 8.0 * n_theta * n_z * (bands * (2 * n_z + 1) + vectors)


def check_film_grid(name: str, grid, gas: bool = False) -> None:
    """Refuse a film grid whose solve would need more than :data:`MAX_FILM_MEMORY`.

    Parameters
    ----------
    name : str
        The grid's field, for the message (e.g. "bearing.grid").
    grid : (int, int)
        Cells around the circumference and over half the length.
    gas : bool
        A gas film (else an oil film).

    Raises
    ------
    InputError
        Naming the field, the memory needed and a grid of the same n_theta that fits.
    """
    need = film_memory(grid, gas)
    if need <= MAX_FILM_MEMORY:
        return
    n_theta, n_z = (int(n) for n in grid)
    fit = n_z
    while fit > 1 and film_memory((n_theta, fit), gas) > MAX_FILM_MEMORY:
        fit = int(fit * 0.9)
    raise InputError(f"{name}: [{n_theta}, {n_z}] needs about {need / 2 ** 30:.3g} GiB for one "
                     f"film solve, more than the {MAX_FILM_MEMORY / 2 ** 30:g} GiB allowed; "
                     f"expected a smaller grid, e.g. [{n_theta}, {fit}].")
