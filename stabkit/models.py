"""python-control state-space models of the rotor, fluid film, bearing bush and support.

Each physical element is a :class:`control.StateSpace` block with named states, inputs and
outputs; :func:`control.interconnect` joins them by those names into

* the rigidly supported rotor (seed paper eqs. 2 and 4): rotor mass on the film, and
* the rotor on a flexible, damped support (seed eq. 14): rotor mass, film, bush mass and
  support in series, film -> bush -> support -> ground.

Signals (SI units): displacements ``x``, ``y`` [m], velocities ``vx``, ``vy`` [m/s],
forces ``Fx``, ``Fy`` [N]. The film force on the journal is f = -K q - C q_dot with q the
journal motion relative to the bush (:mod:`stabkit.film.coefficients`); the bush receives the
opposite force. The interconnected models take the external force on the rotor
(``Fx_ext``, ``Fy_ext``, e.g. unbalance) as input and give the rotor and bush displacements
as outputs, so frequency responses come out of the same model as the eigenvalues.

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

from .errors import InputError
from .errors import positive as _positive
from .film.coefficients import FilmCoefficients
from .film.impedance import RationalImpedance

__all__ = [
    "rotor_block", "film_block", "impedance_film_block", "bush_block", "support_block",
    "rigid_support_model", "flexible_support_model",
    "RotorBearingSystem", "DimensionlessGroups",
]

_XY = ("x", "y")


def _matrix2(name: str, value, nonnegative_diagonal: bool = True) -> np.ndarray:
    """A 2x2 matrix from a scalar (isotropic) or a 2x2 array_like."""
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


#: Stiffest support accepted [N/m]: a 100 mm steel cube in compression, E A / L = 2e10 N/m,
#: is five times softer; anything stiffer is a rigid mount (leave the bush out).
MAX_SUPPORT_STIFFNESS = 1e11


def _support_stiffness(value) -> np.ndarray:
    k = _matrix2("support stiffness", value)
    if np.abs(k).max() > MAX_SUPPORT_STIFFNESS:
        raise InputError(f"support stiffness {np.abs(k).max():.3g} N/m is stiffer than any "
                         f"physical support (at most {MAX_SUPPORT_STIFFNESS:.0e} N/m); for a "
                         "rigid mount leave out the bush and support.")
    return k


def _mass_block(mass: float, name: str, force_inputs: list[str]) -> ct.StateSpace:
    """Point mass moving in x and y, driven by the sum of its force inputs."""
    n_in = len(force_inputs)
    A = np.zeros((4, 4))
    A[0, 2] = A[1, 3] = 1.0
    B = np.zeros((4, 2 * n_in))
    for k in range(n_in):
        B[2, 2 * k] = B[3, 2 * k + 1] = 1.0 / mass
    inputs = [f"F{d}_{src}" for src in force_inputs for d in _XY]
    return ct.ss(A, B, np.eye(4), np.zeros((4, 2 * n_in)), name=name,
                 states=["x", "y", "vx", "vy"], inputs=inputs,
                 outputs=["x", "y", "vx", "vy"])


def rotor_block(mass: float, name: str = "rotor") -> ct.StateSpace:
    """Rotor mass carried by one bearing, seed eqs. 2 and 14a-b.

    Parameters
    ----------
    mass : float
        Rotor mass per bearing m [kg].
    name : str
        Block name.

    Returns
    -------
    control.StateSpace
        States ``x, y, vx, vy``; inputs ``Fx_film, Fy_film`` (film force on the journal)
        and ``Fx_ext, Fy_ext`` (external force, e.g. unbalance) [N]; outputs the states.
    """
    return _mass_block(_positive("rotor mass", mass), name, ["film", "ext"])


def bush_block(mass: float, name: str = "bush") -> ct.StateSpace:
    """Floating bearing bush, seed eq. 14c-d.

    Parameters
    ----------
    mass : float
        Bush mass m_b [kg].
    name : str
        Block name.

    Returns
    -------
    control.StateSpace
        States ``x, y, vx, vy`` (absolute bush motion x_b, y_b); inputs ``Fx_film, Fy_film``
        (film reaction on the bush) and ``Fx_support, Fy_support`` [N]; outputs the states.
    """
    return _mass_block(_positive("bush mass", mass), name, ["film", "support"])


def film_block(film: FilmCoefficients, relative: bool = True,
               name: str = "film") -> ct.StateSpace:
    """Fluid film as a static block: forces from relative displacement and velocity.

    Parameters
    ----------
    film : FilmCoefficients
        Stiffness K [N/m] and damping C [N s/m], any anisotropic 2x2 pair.
    relative : bool
        If True the film sits between journal and bush (inputs of both); if False the bush is
        rigidly mounted and only the journal motion enters.
    name : str
        Block name.

    Returns
    -------
    control.StateSpace
        No states. Inputs ``x, y, vx, vy`` of the journal (and ``xb, yb, vxb, vyb`` of the
        bush when ``relative``); outputs ``Fx, Fy`` on the journal and, when ``relative``,
        ``Fbx, Fby`` = -(Fx, Fy) on the bush [N].
    """
    KC = np.hstack([film.K, film.C])          # f = -[K C] [q; q_dot]
    inputs = ["x", "y", "vx", "vy"]
    outputs = ["Fx", "Fy"]
    if relative:
        D = np.vstack([np.hstack([-KC, KC]), np.hstack([KC, -KC])])
        inputs += ["xb", "yb", "vxb", "vyb"]
        outputs += ["Fbx", "Fby"]
    else:
        D = -KC
    return ct.ss(np.zeros((0, 0)), np.zeros((0, D.shape[1])), np.zeros((D.shape[0], 0)), D,
                 name=name, inputs=inputs, outputs=outputs)


def impedance_film_block(film: RationalImpedance, relative: bool = True,
                         name: str = "film") -> ct.StateSpace:
    """Frequency-dependent film (a fitted rational impedance) as a dynamic block.

    Same signals as :func:`film_block`; the states are those of the Maxwell elements
    (:meth:`RationalImpedance.state_space`), so eigenvalues hold at every frequency.

    Parameters
    ----------
    film : RationalImpedance
        Fitted impedance Z(s) of the film [N/m].
    relative : bool
        Film between journal and bush (True) or on a rigid mount (False).
    name : str
        Block name.
    """
    Am, Bm, Cm, Dm = film.state_space()
    n = Am.shape[0]
    inputs = ["x", "y", "vx", "vy"] + (["xb", "yb", "vxb", "vyb"] if relative else [])
    # q = (x - xb, y - yb); velocities are not needed by the model
    Q = np.zeros((2, len(inputs)))
    Q[:, :2] = np.eye(2)
    if relative:
        Q[:, 4:6] = -np.eye(2)
    B = Bm @ Q
    C = Cm if n else np.zeros((2, 0))
    D = Dm @ Q
    outputs = ["Fx", "Fy"]
    if relative:
        C = np.vstack([C, -C])
        D = np.vstack([D, -D])
        outputs += ["Fbx", "Fby"]
    return ct.ss(Am, B, C, D, name=name, inputs=inputs, outputs=outputs,
                 states=[f"v{k // 2}{'xy'[k % 2]}" for k in range(n)])


def support_block(stiffness, damping, name: str = "support") -> ct.StateSpace:
    """Support of the bush on ground (O-rings, squeeze film), seed eq. 14c-d.

    Parameters
    ----------
    stiffness : float, array_like (2, 2) or RationalImpedance
        Support stiffness k_e [N/m], a number for an isotropic support, or a
        frequency-dependent one (an elastomer's fitted complex stiffness, see
        :meth:`stabkit.support.Elastomer.state_space_model`), whose states join the model.
    damping : float or array_like (2, 2)
        Support damping c_e in parallel (e.g. the squeeze film) [N s/m].
    name : str
        Block name.

    Returns
    -------
    control.StateSpace
        Inputs ``x, y, vx, vy`` of the bush; outputs ``Fx, Fy`` on the bush [N]; states
        only for a frequency-dependent stiffness.
    """
    c = _matrix2("support damping", damping)
    if isinstance(stiffness, RationalImpedance):
        Am, Bm, Cm, Dm = stiffness.state_space()
        n = Am.shape[0]
        B = np.hstack([Bm, np.zeros((n, 2))])
        D = np.hstack([Dm, -c])
        return ct.ss(Am, B, Cm if n else np.zeros((2, 0)), D, name=name,
                     inputs=["x", "y", "vx", "vy"], outputs=["Fx", "Fy"],
                     states=[f"v{k // 2}{'xy'[k % 2]}" for k in range(n)])
    k = _support_stiffness(stiffness)
    D = -np.hstack([k, c])
    return ct.ss(np.zeros((0, 0)), np.zeros((0, 4)), np.zeros((2, 0)), D, name=name,
                 inputs=["x", "y", "vx", "vy"], outputs=["Fx", "Fy"])


def _link(dst: str, src: str, signals: list[tuple[str, str]]) -> list[list[str]]:
    return [[f"{dst}.{a}", f"{src}.{b}"] for a, b in signals]


_MOTION = [("x", "x"), ("y", "y"), ("vx", "vx"), ("vy", "vy")]


def _bush_links(film: str, bush: str, support: str) -> list[list[str]]:
    """Connections of a film (relative form) to its bush and of the bush to its support,
    by block name."""
    return (_link(film, bush, [("xb", "x"), ("yb", "y"), ("vxb", "vx"), ("vyb", "vy")])
            + _link(bush, film, [("Fx_film", "Fbx"), ("Fy_film", "Fby")])
            + _link(support, bush, _MOTION)
            + _link(bush, support, [("Fx_support", "Fx"), ("Fy_support", "Fy")]))
_EXT_IN = ["rotor.Fx_ext", "rotor.Fy_ext"]


def _film(film: FilmCoefficients | RationalImpedance, relative: bool) -> ct.StateSpace:
    if isinstance(film, RationalImpedance):
        return impedance_film_block(film, relative)
    return film_block(film, relative)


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
    """
    rotor = rotor_block(mass)
    fb = _film(film, relative=False)
    connections = (_link("film", "rotor", _MOTION)
                   + _link("rotor", "film", [("Fx_film", "Fx"), ("Fy_film", "Fy")]))
    return ct.interconnect([rotor, fb], connections=connections, inplist=_EXT_IN,
                           inputs=["Fx_ext", "Fy_ext"], outlist=["rotor.x", "rotor.y"],
                           outputs=["x", "y"], name="rigid_support")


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
    """
    blocks = [rotor_block(mass), _film(film, relative=True), bush_block(bush_mass),
              support_block(support_stiffness, support_damping)]
    connections = (_link("film", "rotor", _MOTION)
                   + _link("rotor", "film", [("Fx_film", "Fx"), ("Fy_film", "Fy")])
                   + _bush_links("film", "bush", "support"))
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
                                   _support_stiffness(self.support_stiffness))
            object.__setattr__(self, "support_damping",
                               _matrix2("support damping", self.support_damping))

    @property
    def rigid_support(self) -> bool:
        """True for a rigidly mounted bearing."""
        return self.bush_mass is None

    @property
    def omega_n(self) -> float:
        """Natural frequency of the rotor on the rigidly mounted film sqrt(k_ii/m) [rad/s]."""
        return float(np.sqrt(self.film.k_direct / self.rotor_mass))

    def model(self) -> ct.StateSpace:
        """The interconnected python-control model (seed eq. 4 or eq. 14)."""
        film = self.film_model if self.film_model is not None else self.film
        if self.rigid_support:
            return rigid_support_model(self.rotor_mass, film)
        return flexible_support_model(self.rotor_mass, film, self.bush_mass,
                                      self.support_stiffness, self.support_damping)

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
