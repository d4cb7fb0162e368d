"""Exceptions raised by stabkit.

Two kinds of failure are kept apart: what the user can put right (:class:`InputError`)
and what a numerical method could not do (:class:`ConvergenceError`).
"""

from __future__ import annotations

import math
from numbers import Integral, Real
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:           # numpy is imported where it is used: the CLI's light path
    import numpy as np      # (--help, an invalid option) does not need it

__all__ = ["InputError", "SearchRangeError", "ConvergenceError", "CapacityExceeded", "JournalContact", "finite", "matrix2", "non_negative",
           "positive", "shown"]


class InputError(ValueError):
    """A value given by the user is invalid.

    The message is one sentence that names the field, the value and the allowed range or
    unit, so that the command-line interface can print it as it is.

    Examples
    --------
    Every value a user can get wrong is refused in one sentence naming it:

    >>> Oil(viscosity=-1.0)
    Traceback (most recent call last):
    ...
    stabkit.errors.InputError: oil viscosity must be a finite positive number [Pa s], got -1.0.
    """


class SearchRangeError(InputError):
    """A search range that cannot hold the answer asked for, such as a threshold search
    whose lowest speed is already unstable; the caller that knows the range's field names
    it.

    Examples
    --------
    >>> issubclass(SearchRangeError, InputError)
    True
    """


class ConvergenceError(RuntimeError):
    """An iterative method stopped without meeting its tolerance.

    Parameters
    ----------
    message : str
        What did not converge.
    residual : float
        Residual at the last iterate.
    iterations : int
        Number of iterations carried out.
    last_iterate : Any, optional
        The last iterate, for inspection.

    Examples
    --------
    A solver that does not converge says so, with its residual and iterations:

    >>> err = ConvergenceError("Newton did not converge", residual=1e-3, iterations=50)
    >>> err.residual, err.iterations
    (0.001, 50)
    """

    def __init__(self, message: str, residual: float, iterations: int,
                 last_iterate: Any = None) -> None:
        super().__init__(f"{message} (residual {residual:.3g} after {iterations} iterations)")
        self.message = message
        self.residual = residual
        self.iterations = iterations
        self.last_iterate = last_iterate


    def at(self, context: str) -> ConvergenceError:
        """The same failure with where it happened in front of its message (e.g. the
        speed, or the design-file field most likely responsible).

        Examples
        --------
        >>> err = ConvergenceError("no equilibrium", residual=0.3, iterations=12)
        >>> str(err.at("at 150 rpm"))
        'at 150 rpm: no equilibrium (residual 0.3 after 12 iterations)'
        """
        return ConvergenceError(f"{context}: {self.message}", self.residual, self.iterations,
                                self.last_iterate)


class CapacityExceeded(ConvergenceError):
    """A static load larger than the film carries before its journal reaches the wall: no
    equilibrium exists, so this is an answer about the design (the load is too large for
    the bearing), not a failure of the method.

    Examples
    --------
    >>> err = CapacityExceeded("the film cannot carry 5e+06 N", residual=0.9, iterations=8)
    >>> isinstance(err, ConvergenceError)
    True
    """


class JournalContact(RuntimeError):
    """A journal came closer to its bore than the contact limit during a time integration.

    Not a failure of the method: the rotor's motion is outside what a full fluid film
    carries, and the run stops there.

    Parameters
    ----------
    time : float
        Time of the step [s].
    node : int
        Bearing node (from 0).
    film_thickness : float
        Minimum film thickness at that step [m].
    limit : float
        Contact limit [m].

    Examples
    --------
    Raised when a journal comes closer to its bore than the contact limit:

    >>> issubclass(JournalContact, ConvergenceError) or issubclass(JournalContact, Exception)
    True
    """

    def __init__(self, time: float, node: int, film_thickness: float, limit: float) -> None:
        super().__init__(f"the journal at node {node} touches its bore at t = {time:.6g} s: "
                         f"minimum film thickness {film_thickness * 1e6:.3g} um, below the "
                         f"contact limit of {limit * 1e6:.3g} um.")
        self.time = time
        self.node = node
        self.film_thickness = film_thickness
        self.limit = limit


def shown(value: Any) -> str:
    """``value`` written for a message the way a user types it, without numpy's reprs.

    An integer is written as it is, a real number with six significant digits (a whole
    number keeps its ``.0``, so that a float given for an integer shows as one), a numpy
    scalar as the Python value it holds, a numpy array as a list, a list or a tuple item by
    item, a string with quotes and anything else by its ``repr``.

    Parameters
    ----------
    value : Any
        The value given.

    Returns
    -------
    str
        The value as text.

    Examples
    --------
    >>> from stabkit.errors import shown
    >>> shown(np.float64(0.0)), shown(np.int64(3)), shown(1 / 3), shown(-2.5e-7)
    ('0.0', '3', '0.333333', '-2.5e-07')
    >>> shown(np.array([1, 2.5])), shown((np.float64(0.1), 2)), shown("open")
    ('[1.0, 2.5]', '(0.1, 2)', "'open'")
    """
    if hasattr(value, "dtype") and callable(getattr(value, "tolist", None)):
        value = value.tolist()          # a numpy scalar or array, as Python numbers
    if isinstance(value, bool):
        return repr(value)
    if isinstance(value, Integral):
        return str(int(value))
    if isinstance(value, Real):
        text = f"{float(value):.6g}"
        return f"{text}.0" if text.lstrip("-").isdigit() else text
    if isinstance(value, list):
        return f"[{', '.join(map(shown, value))}]"
    if isinstance(value, tuple):
        items = ", ".join(map(shown, value))
        return f"({items},)" if len(value) == 1 else f"({items})"
    return repr(value)


def _number(name: str, value: Any, what: str, where: str, accept, bools: bool) -> float:
    """``value`` as a float when ``accept`` holds for it (and, unless ``bools``, it is not
    a bool), else an InputError: "{name} must be a finite {what} number{where}, got ...".
    """
    try:
        v = float(value)
    except (TypeError, ValueError):
        v = math.nan
    if (isinstance(value, bool) and not bools) or not (math.isfinite(v) and accept(v)):
        raise InputError(f"{name} must be a finite {what}number{where}, got {shown(value)}.")
    return v


def positive(name: str, value: Any, unit: str = "") -> float:
    """``value`` as a float, or an InputError if it is not a finite positive number.

    Parameters
    ----------
    name : str
        What the value is, for the message.
    value : Any
        The value given.
    unit : str
        Its unit, for the message (e.g. "Pa s").
    """
    return _number(name, value, "positive ", f" [{unit}]" if unit else "", lambda v: v > 0,
                   bools=False)


def non_negative(name: str, value: Any, unit: str = "") -> float:
    """``value`` as a float, or an InputError if it is not a finite non-negative number.

    Parameters
    ----------
    name : str
        What the value is, for the message.
    value : Any
        The value given.
    unit : str
        Its unit, for the message (e.g. "rad/s").
    """
    return _number(name, value, "non-negative ", f" [{unit}]" if unit else "",
                   lambda v: v >= 0, bools=True)


def finite(name: str, value: Any, unit: str) -> float:
    """``value`` as a float, or an InputError if it is not a finite number.

    Parameters
    ----------
    name : str
        What the value is, for the message.
    value : Any
        The value given.
    unit : str
        Its unit, for the message (e.g. "rad/s").
    """
    return _number(name, value, "", f" [{unit}]", lambda v: True, bools=False)


def matrix2(name: str, value: Any, nonnegative_diagonal: bool = True) -> np.ndarray:
    """A 2x2 matrix from a scalar (isotropic) or a 2x2 array_like, or an InputError.

    Parameters
    ----------
    name : str
        What the matrix is, for the message.
    value : float or array_like (2, 2)
        The value given.
    nonnegative_diagonal : bool
        Refuse a negative diagonal term (a stiffness or damping that must not be negative).
    """
    import numpy as np

    a = np.asarray(value, dtype=float)
    if a.ndim == 0:
        a = a * np.eye(2)
    if a.shape != (2, 2):
        raise InputError(f"{name} must be a number or a 2x2 matrix, got shape {a.shape}.")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name} must be finite, got {a.tolist()}.")
    if nonnegative_diagonal and np.any(np.diag(a) < 0):
        raise InputError(f"{name} must have a non-negative diagonal, got {a.tolist()}.")
    return a
