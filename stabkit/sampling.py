"""Samples of the distributions of a design's ``[tolerance]``.

:func:`draw` gives the values of N samples of the toleranced fields [SI]: uniform numbers in
[0, 1), from plain Monte Carlo (numpy's ``Generator(PCG64(seed))``) or a scrambled Sobol
sequence (``scipy.stats.qmc.Sobol``), mapped through the inverse CDF of each distribution
(:func:`inverse_cdf`). The samples are a function of the tolerances, N and the seed alone,
the same bit for bit on every run, so that a study split into chunks of samples gives the
same samples wherever the chunks run. :meth:`stabkit.design.Design.varied` gives the design
of one sample.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import numpy as np

from .design import Tolerance
from .errors import InputError

__all__ = ["draw", "inverse_cdf"]


def inverse_cdf(tolerance: Tolerance, u: np.ndarray) -> np.ndarray:
    """Values of a toleranced field at probabilities ``u`` of its distribution.

    Parameters
    ----------
    tolerance : Tolerance
        The distribution.
    u : numpy.ndarray
        Probabilities in [0, 1].

    Returns
    -------
    numpy.ndarray
        x with P(X <= x) = u [SI]: low + u (high - low) for a uniform distribution,
        low (high/low)^u for a log-uniform one, and for a normal one truncated to
        [low, high] ``scipy.stats.truncnorm.ppf`` with the standardised bounds
        (low - nominal)/sigma and (high - nominal)/sigma.

    Examples
    --------
    >>> from stabkit.design import Tolerance
    >>> t = Tolerance("support.stiffness", "log-uniform", 4e4, 2e4, 1.2e5)
    >>> inverse_cdf(t, np.array([0.0, 1.0])).round(6)
    array([ 20000., 120000.])
    """
    u = np.asarray(u, dtype=float)
    low, high = tolerance.low, tolerance.high
    if tolerance.distribution == "uniform":
        return low + u * (high - low)
    if tolerance.distribution == "log-uniform":
        return np.exp(math.log(low) + u * (math.log(high) - math.log(low)))
    from scipy.stats import truncnorm

    mean, sigma = tolerance.nominal, tolerance.sigma
    return truncnorm.ppf(u, (low - mean) / sigma, (high - mean) / sigma, loc=mean,
                         scale=sigma)


def _unit_samples(n: int, k: int, seed: int, qmc: bool) -> np.ndarray:
    """(n, k) numbers in [0, 1): Monte Carlo, or scrambled Sobol points."""
    if not qmc:
        return np.random.Generator(np.random.PCG64(seed)).random((n, k))
    from scipy.stats import qmc as quasi

    sampler = quasi.Sobol(d=k, scramble=True, seed=seed)
    with warnings.catch_warnings():    # any n is allowed; a power of 2 keeps the balance
        warnings.filterwarnings("ignore", message="The balance properties of Sobol")
        return sampler.random(n)


def draw(tolerances: Sequence[Tolerance], n: int, seed: int, qmc: bool = False
         ) -> np.ndarray:
    """N samples of the toleranced fields, the same bit for bit for the same seed.

    Parameters
    ----------
    tolerances : sequence of Tolerance
        The distributions, :attr:`stabkit.design.Design.tolerances`.
    n : int
        Number of samples, >= 1.
    seed : int
        Seed of the generator, >= 0.
    qmc : bool
        False for plain Monte Carlo (``numpy.random.Generator(PCG64(seed)).random``),
        True for scrambled Sobol points (``scipy.stats.qmc.Sobol(d=k, scramble=True,
        seed=seed)``), whose balance is best when n is a power of 2.

    Returns
    -------
    numpy.ndarray
        (n, k) values [SI]: row i is sample i, column j the field of ``tolerances[j]``.

    Raises
    ------
    InputError
        Without tolerances, for n < 1 or a negative seed.

    Examples
    --------
    >>> from stabkit.design import Tolerance
    >>> t = Tolerance("bearing.clearance", "uniform", 10e-6, 8e-6, 12e-6)
    >>> x = draw([t], 1024, seed=1, qmc=True)
    >>> x.shape, bool(x.min() >= 8e-6 and x.max() <= 12e-6)
    ((1024, 1), True)
    >>> bool(np.array_equal(x, draw([t], 1024, seed=1, qmc=True)))
    True
    """
    if not tolerances:
        raise InputError("tolerance: the design has no [tolerance]; give a distribution "
                         'for at least one field, e.g. bearing.clearance = '
                         '{ tol = "+/-2 um" }.')
    if not (isinstance(n, int) and n >= 1):
        raise InputError(f"samples: {n!r} is not a number of samples; expected an integer "
                         f">= 1.")
    if not (isinstance(seed, int) and seed >= 0):
        raise InputError(f"seed: {seed!r} is not a seed; expected an integer >= 0.")
    u = _unit_samples(n, len(tolerances), seed, qmc)
    return np.column_stack([inverse_cdf(t, u[:, j]) for j, t in enumerate(tolerances)])
