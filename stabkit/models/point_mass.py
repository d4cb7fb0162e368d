"""The rotor mass on one bearing: rigidly mounted, or on a bush and a flexible support.

:func:`control.interconnect` joins the blocks of :mod:`stabkit.models.blocks` by their
signal names into

* the rigidly supported rotor (seed paper eqs. 2 and 4): rotor mass on the film, and
* the rotor on a flexible, damped support (seed eq. 14): rotor mass, film, bush mass and
  support in series, film -> bush -> support -> ground.

The interconnected models take the external force on the rotor (``Fx_ext``, ``Fy_ext``,
e.g. unbalance) as input and give the rotor and bush displacements as outputs, so frequency
responses come out of the same model as the eigenvalues.

References
----------
.. [1] T. Waumans, J. Peirs, F. Al-Bender, D. Reynaerts, "Aerodynamic journal bearing with a
   flexible, damped support operating at 7.2 million DN", J. Micromech. Microeng. 21 (2011)
   104014, eqs. 2, 4, 14-17 (seed document 002).
.. [2] python-control, ``interconnect``: https://python-control.readthedocs.io
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import control as ct
import numpy as np

from ..errors import InputError, matrix2
from ..errors import positive as _positive
from ..film.coefficients import FilmCoefficients
from ..film.impedance import RationalImpedance
from ..limits import support_stiffness_matrix
from .blocks import (MOTION, any_film_block, bush_block, bush_links, link, rotor_block,
                     support_block)

__all__ = ["rigid_support_model", "flexible_support_model", "RotorBearingSystem",
           "DimensionlessGroups"]

_EXT_IN = ["rotor.Fx_ext", "rotor.Fy_ext"]


def rigid_support_model(mass: float, film: FilmCoefficients | RationalImpedance
                        ) -> ct.StateSpace:
    """Rotor on a rigidly mounted film, seed eqs. 2 and 4.

    Parameters
    ----------
    mass : float
        Rotor mass per bearing m [kg].
    film : FilmCoefficients or RationalImpedance
        Film stiffness and damping, or a frequency-dependent film model.

    Returns
    -------
    control.StateSpace
        States ``rotor_x, rotor_y, rotor_vx, rotor_vy`` (and the film's); inputs
        ``Fx_ext, Fy_ext`` [N]; outputs ``x, y`` (rotor displacement) [m].

    Examples
    --------
    The rigid rotor on its film: four states (x, y and their velocities).

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> rigid_support_model(3.335e-3, film).nstates
    4
    """
    rotor = rotor_block(mass)
    fb = any_film_block(film, relative=False)
    connections = (link("film", "rotor", MOTION)
                   + link("rotor", "film", [("Fx_film", "Fx"), ("Fy_film", "Fy")]))
    return ct.interconnect([rotor, fb], connections=connections, inplist=_EXT_IN,
                           inputs=["Fx_ext", "Fy_ext"], outlist=["rotor.x", "rotor.y"],
                           outputs=["x", "y"], name="rigid_support")


def _flexible_support_parts(mass: float, film: FilmCoefficients | RationalImpedance,
                            bush_mass: float, support_stiffness, support_damping
                            ) -> tuple[list[ct.StateSpace], list[list[str]]]:
    """Blocks and connections of rotor, film, bush and support in series (seed eq. 14)."""
    blocks = [rotor_block(mass), any_film_block(film, relative=True), bush_block(bush_mass),
              support_block(support_stiffness, support_damping)]
    connections = (link("film", "rotor", MOTION)
                   + link("rotor", "film", [("Fx_film", "Fx"), ("Fy_film", "Fy")])
                   + bush_links("film", "bush", "support"))
    return blocks, connections


def flexible_support_model(mass: float, film: FilmCoefficients | RationalImpedance,
                           bush_mass: float,
                           support_stiffness, support_damping) -> ct.StateSpace:
    """Rotor on a flexible, damped support, seed eq. 14.

    Parameters
    ----------
    mass : float
        Rotor mass per bearing m [kg].
    film : FilmCoefficients
        Film stiffness and damping between journal and bush.
    bush_mass : float
        Bush mass m_b [kg].
    support_stiffness : float or array_like (2, 2)
        Support stiffness k_e [N/m].
    support_damping : float or array_like (2, 2)
        Support damping c_e [N s/m].

    Returns
    -------
    control.StateSpace
        States ``rotor_*`` and ``bush_*``; inputs ``Fx_ext, Fy_ext`` [N]; outputs ``x, y``
        (rotor) and ``xb, yb`` (bush) [m].

    Examples
    --------
    With the bush on a flexible, damped support: eight states.

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> flexible_support_model(3.335e-3, film, 0.74e-3, 0.04e6, 17.0).nstates
    8
    """
    blocks, connections = _flexible_support_parts(mass, film, bush_mass, support_stiffness,
                                                  support_damping)
    return ct.interconnect(blocks, connections=connections, inplist=_EXT_IN,
                           inputs=["Fx_ext", "Fy_ext"],
                           outlist=["rotor.x", "rotor.y", "bush.x", "bush.y"],
                           outputs=["x", "y", "xb", "yb"], name="flexible_support")


@dataclass(frozen=True)
class DimensionlessGroups:
    """The five groups of the seed paper, eqs. 15-16.

    Attributes
    ----------
    kappa : float
        Cross-coupling ratio k_ij / k_ii [-].
    zeta_n : float
        Film damping ratio c_ii / (2 m omega_n), omega_n = sqrt(k_ii / m) [-].
    M_b : float or None
        Bush mass ratio m_b / m [-]; None for a rigid support.
    K_e : float or None
        Support stiffness ratio k_e / k_ii [-]; None with C_e when the support is still to
        be chosen (a map over it, say).
    C_e : float or None
        Support damping ratio c_e / c_ii [-].

    Examples
    --------
    The seed paper's groups of a rotor of 3.335 g on that film:

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> g = DimensionlessGroups.from_si(3.335e-3, film)
    >>> round(g.kappa, 4), round(g.zeta_n, 4)
    (0.1631, 0.0378)
    """

    kappa: float
    zeta_n: float
    M_b: float | None = None
    K_e: float | None = None
    C_e: float | None = None

    def __post_init__(self) -> None:
        if not np.isfinite(self.kappa):
            raise InputError(f"kappa must be finite, got {self.kappa}.")
        _positive("zeta_n", self.zeta_n)
        for name in ("kappa", "zeta_n", "M_b", "K_e", "C_e"):
            v = getattr(self, name)
            if v is not None:
                object.__setattr__(self, name, float(v))
        if self.M_b is None and (self.K_e is not None or self.C_e is not None):
            raise InputError("K_e and C_e need a bush mass ratio M_b.")
        if (self.K_e is None) != (self.C_e is None):
            raise InputError("K_e and C_e must be given together.")
        if self.M_b is not None:
            _positive("M_b", self.M_b)
        for name in ("K_e", "C_e"):
            v = getattr(self, name)
            if v is not None and (not np.isfinite(v) or v < 0):
                raise InputError(f"{name} must be a finite non-negative number, got {v}.")

    @property
    def rigid_support(self) -> bool:
        """True when no support groups are given."""
        return self.M_b is None

    @classmethod
    def from_si(cls, mass: float, film: FilmCoefficients, bush_mass: float | None = None,
                support_stiffness: float | None = None,
                support_damping: float | None = None) -> "DimensionlessGroups":
        """Groups of a dimensional system (eqs. 15-16).

        Parameters
        ----------
        mass : float
            Rotor mass per bearing [kg].
        film : FilmCoefficients
            Film coefficients; k_ii, k_ij, c_ii are their direct and skew parts.
        bush_mass, support_stiffness, support_damping : float, optional
            m_b [kg], isotropic k_e [N/m] and c_e [N s/m].
        """
        m = _positive("rotor mass", mass)
        k = _positive("film direct stiffness k_ii", film.k_direct)
        c = _positive("film direct damping c_ii", film.c_direct)
        omega_n = np.sqrt(k / m)
        groups = dict(kappa=film.k_cross / k, zeta_n=c / (2.0 * m * omega_n))
        if bush_mass is not None:
            groups.update(M_b=bush_mass / m)
            if (support_stiffness is None) != (support_damping is None):
                raise InputError("support stiffness and damping must be given together.")
            if support_stiffness is not None:
                groups.update(K_e=support_stiffness / k, C_e=support_damping / c)
        return cls(**groups)

    def to_si(self, mass: float, k_direct: float) -> dict[str, float]:
        """Dimensional values for a rotor mass and film direct stiffness (eqs. 15-16).

        Parameters
        ----------
        mass : float
            Rotor mass per bearing m [kg].
        k_direct : float
            Film direct stiffness k_ii [N/m].

        Returns
        -------
        dict
            ``k_direct, k_cross`` [N/m], ``c_direct`` [N s/m], ``omega_n`` [rad/s] and, for
            a flexible support, ``bush_mass`` [kg], ``support_stiffness`` [N/m],
            ``support_damping`` [N s/m].
        """
        m = _positive("rotor mass", mass)
        k = _positive("k_direct", k_direct)
        omega_n = np.sqrt(k / m)
        c = 2.0 * self.zeta_n * m * omega_n
        out = dict(k_direct=k, k_cross=self.kappa * k, c_direct=c, omega_n=omega_n)
        if self.M_b is not None:
            out.update(bush_mass=self.M_b * m)
        if self.K_e is not None:
            out.update(support_stiffness=self.K_e * k, support_damping=self.C_e * c)
        return out

    def with_support(self, K_e: float, C_e: float) -> "DimensionlessGroups":
        """The same rotor, film and bush with another support (K_e, C_e)."""
        return replace(self, K_e=K_e, C_e=C_e)


@dataclass(frozen=True)
class RotorBearingSystem:
    """Rotor mass on one bearing: film, and optionally a bush on a flexible support.

    Parameters
    ----------
    rotor_mass : float
        Rotor mass per bearing m [kg].
    film : FilmCoefficients
        Film stiffness and damping.
    bush_mass : float, optional
        Bush mass m_b [kg]; None for a rigidly mounted bearing.
    support_stiffness : float, array_like (2, 2) or RationalImpedance, optional
        Support stiffness k_e [N/m], or a frequency-dependent one (an elastomer's fitted
        complex stiffness; its static part A0 enters the dimensionless groups).
    support_damping : float or array_like (2, 2), optional
        Support damping c_e [N s/m].
    film_model : RationalImpedance, optional
        Frequency-dependent film model; when given, :meth:`model` uses it instead of the
        constant ``film`` coefficients (which still define the dimensionless groups).

    Examples
    --------
    >>> from stabkit import FilmCoefficients, RotorBearingSystem, modal_analysis
    >>> film = FilmCoefficients.isotropic(0.472e6, 0.077e6, 3.0)
    >>> system = RotorBearingSystem(3.335e-3, film, 0.74e-3, 0.04e6, 17.0)
    >>> modal_analysis(system.model()).stable
    True
    """

    rotor_mass: float
    film: FilmCoefficients
    bush_mass: float | None = None
    support_stiffness: np.ndarray | None = None
    support_damping: np.ndarray | None = None
    film_model: RationalImpedance | None = None

    def __post_init__(self) -> None:
        _positive("rotor mass", self.rotor_mass)
        parts = (self.bush_mass, self.support_stiffness, self.support_damping)
        if any(p is None for p in parts) and not all(p is None for p in parts):
            raise InputError("bush_mass, support_stiffness and support_damping must be given "
                             "together (or none of them for a rigid support).")
        if self.bush_mass is not None:
            _positive("bush mass", self.bush_mass)
            if not isinstance(self.support_stiffness, RationalImpedance):
                object.__setattr__(self, "support_stiffness",
                                   support_stiffness_matrix(self.support_stiffness))
            object.__setattr__(self, "support_damping",
                               matrix2("support damping", self.support_damping))

    @property
    def rigid_support(self) -> bool:
        """True for a rigidly mounted bearing."""
        return self.bush_mass is None

    @property
    def omega_n(self) -> float:
        """Natural frequency of the rotor on the rigidly mounted film sqrt(k_ii/m) [rad/s]."""
        return float(np.sqrt(self.film.k_direct / self.rotor_mass))

    @property
    def _model_film(self) -> FilmCoefficients | RationalImpedance:
        """The film of the models: the frequency-dependent one if given."""
        return self.film_model if self.film_model is not None else self.film

    def model(self) -> ct.StateSpace:
        """The interconnected python-control model (seed eq. 4 or eq. 14)."""
        if self.rigid_support:
            return rigid_support_model(self.rotor_mass, self._model_film)
        return flexible_support_model(self.rotor_mass, self._model_film, self.bush_mass,
                                      self.support_stiffness, self.support_damping)

    def open_support_model(self) -> ct.StateSpace:
        """The model of :meth:`model` with its support cut open.

        The support is zero; the force of a support on the bush is the input, and the bush
        motion that drives a support the output. Closing the loop with a static support
        block S (:func:`stabkit.models.support_block`) gives the state matrix of the
        supported model, A = A_o + B_o D_S C_o, affine in the support.

        Returns
        -------
        control.StateSpace
            The states of :meth:`model`; inputs ``Fx_support, Fy_support`` [N]; outputs
            ``xb, yb`` [m] and ``vxb, vyb`` [m/s] of the bush.

        Raises
        ------
        InputError
            If the system is rigidly mounted.

        Examples
        --------
        >>> film = FilmCoefficients.isotropic(0.472e6, 0.077e6, 3.0)
        >>> system = RotorBearingSystem(3.335e-3, film, 0.74e-3, 0.04e6, 17.0)
        >>> system.open_support_model().output_labels
        ['xb', 'yb', 'vxb', 'vyb']
        """
        if self.rigid_support:
            raise InputError("open_support_model needs a bush mass: this system is rigidly "
                             "mounted.")
        blocks, connections = _flexible_support_parts(self.rotor_mass, self._model_film,
                                                      self.bush_mass, 0.0, 0.0)
        return ct.interconnect(blocks, connections=connections,
                               inplist=["bush.Fx_support", "bush.Fy_support"],
                               inputs=["Fx_support", "Fy_support"],
                               outlist=["bush.x", "bush.y", "bush.vx", "bush.vy"],
                               outputs=["xb", "yb", "vxb", "vyb"], ignore_inputs=_EXT_IN,
                               name="open_support")

    def rigidly_supported(self) -> "RotorBearingSystem":
        """The same rotor and film with the bush mounted rigidly."""
        return RotorBearingSystem(self.rotor_mass, self.film, film_model=self.film_model)

    def with_support(self, stiffness, damping) -> "RotorBearingSystem":
        """The same rotor, film and bush on another support."""
        if self.rigid_support:
            raise InputError("with_support needs a bush mass: this system is rigidly mounted.")
        return replace(self, support_stiffness=stiffness, support_damping=damping)

    def groups(self) -> DimensionlessGroups:
        """Dimensionless groups (eqs. 15-16); an anisotropic support uses its mean diagonal."""
        if self.rigid_support:
            return DimensionlessGroups.from_si(self.rotor_mass, self.film)
        k = self.support_stiffness
        if isinstance(k, RationalImpedance):     # the static stiffness of the fitted model
            k = k.A0
        return DimensionlessGroups.from_si(
            self.rotor_mass, self.film, self.bush_mass,
            0.5 * np.trace(k), 0.5 * np.trace(self.support_damping))

    @classmethod
    def from_groups(cls, groups: DimensionlessGroups, rotor_mass: float = 1.0,
                    k_direct: float = 1.0) -> "RotorBearingSystem":
        """Dimensional system from the groups of eq. 17 (cross-coupled damping zero).

        With the defaults (m = 1, k_ii = 1) time is measured in 1/omega_n, which is the
        normalised form tau = omega_n t of eq. 17. Without K_e and C_e the support is zero
        (to be set with :meth:`with_support`).
        """
        si = groups.to_si(rotor_mass, k_direct)
        film = FilmCoefficients.isotropic(si["k_direct"], si["k_cross"], si["c_direct"])
        if groups.rigid_support:
            return cls(rotor_mass, film)
        return cls(rotor_mass, film, si["bush_mass"], si.get("support_stiffness", 0.0),
                   si.get("support_damping", 0.0))
