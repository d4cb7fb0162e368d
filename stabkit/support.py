"""Squeeze-film damper of a flexible bearing support: damping and fluid inertia.

A squeeze-film damper is a journal bearing whose journal does not turn: the outer race of a
rolling bearing (or a bushing) orbits in a thin oil-filled annulus and the squeeze pressure
of the film damps it. Its damping comes from the incompressible Reynolds equation of
:mod:`stabkit.film.incompressible` at speed 0 (the same discrete solver as the journal
bearings, no second one); the classical short- and long-damper closed forms are given beside
it, and so is the added mass of the film's temporal inertia.

Notation: R journal (damper) radius, L length, c radial clearance, mu dynamic viscosity, rho
density, e the journal displacement, eps = e / c, x = L / (2 R).

References
----------
.. [1] L. San Andres, "Squeeze film dampers: operation, models and technical issues",
   Modern Lubrication Theory, Notes 13, Texas A&M University (2010): short and long SFD
   force coefficients of the 2 pi and pi films, added mass of the short damper.
.. [2] J. M. Vance, Rotordynamics of Turbomachinery, Wiley (1988), ch. 6.
.. [3] F. Reinhardt, J. W. Lund, "The influence of fluid inertia on the dynamic properties
   of journal bearings", J. Lubr. Technol. 97 (1975) 159-167.
.. [4] Seed paper 002, section 4.3: damper R = 3.8 mm, L = 4.3 mm, c = 100 um with 1 cSt oil
   gives "an equivalent damping of 0.78 N s/m" (our :meth:`SqueezeFilmDamper.short_damping`
   gives 0.776 N s/m; the finite-length solution 0.689 N s/m).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import InputError, shown
from .fluids import Oil

__all__ = ["SqueezeFilmDamper", "Elastomer", "HardwareOption", "SupportHardware"]

_ENDS = ("open", "sealed")
_FILMS = ("full", "cavitated")


@dataclass(frozen=True)
class SqueezeFilmDamper:
    """A plain (ungrooved, without feed holes) squeeze-film damper.

    Parameters
    ----------
    radius : float
        Damper (journal) radius R [m].
    length : float
        Film length L [m].
    clearance : float
        Radial clearance c [m], with c / R < 0.05.
    oil : Oil
        Lubricant at the film temperature (viscosity mu, density rho).
    ends : {"open", "sealed"}
        "open": ambient pressure at both ends (the short-damper condition, solved by the
        finite-length Reynolds equation); "sealed": no axial flow, the damper acts as an
        infinitely long one (the long-bearing closed form, see :meth:`damping`).
    film : {"full", "cavitated"}
        "full": the 2 pi film (pressurised damper, nothing cavitates); "cavitated": the
        pi film convention of squeeze-film dampers, half of the full-film coefficients
        (see :meth:`damping`).

    Raises
    ------
    InputError
        For a non-positive or non-finite dimension, c / R >= 0.05, an unknown ``ends`` or
        ``film``, or an ``oil`` that is not an :class:`~stabkit.fluids.Oil`.

    Examples
    --------
    Damping of a short open-ended squeeze film (seed 002, eq. 15):

    >>> sfd = SqueezeFilmDamper(3.8e-3, 4.3e-3, 100e-6, Oil.silicone(1))
    >>> bool(sfd.damping() > 0)
    True
    """

    radius: float
    length: float
    clearance: float
    oil: Oil
    ends: str = "open"
    film: str = "full"

    def __post_init__(self) -> None:
        for name in ("radius", "length", "clearance"):
            v = getattr(self, name)
            try:
                f = float(v)
            except (TypeError, ValueError):
                raise InputError(f"damper {name} must be a finite positive number [m], "
                                 f"got {shown(v)}.") from None
            if isinstance(v, bool) or not (np.isfinite(f) and f > 0):
                raise InputError(f"damper {name} must be a finite positive number [m], "
                                 f"got {shown(v)}.")
            object.__setattr__(self, name, f)
        if self.clearance >= 0.05 * self.radius:
            raise InputError(f"damper clearance {self.clearance:.3g} m is not small against "
                             f"the radius {self.radius:.3g} m (c/R must be below 0.05).")
        if not isinstance(self.oil, Oil):
            raise InputError(f"damper oil must be a stabkit.fluids.Oil, got {shown(self.oil)}.")
        if self.ends not in _ENDS:
            raise InputError(f"damper ends must be one of 'open', 'sealed', got "
                             f"{self.ends!r}.")
        if self.film not in _FILMS:
            raise InputError(f"damper film must be one of 'full', 'cavitated', got "
                             f"{self.film!r}.")

    # ------------------------------------------------------------------ helpers
    @property
    def _film_factor(self) -> float:
        """1 for the 2 pi film, 1/2 for the pi film."""
        return 1.0 if self.film == "full" else 0.5

    @property
    def _viscous_scale(self) -> float:
        """mu R L^3 / c^3 [N s/m]."""
        return self.oil.viscosity * self.radius * self.length ** 3 / self.clearance ** 3

    @staticmethod
    def _eccentricity(eps: float) -> float:
        try:
            e = float(eps)
        except (TypeError, ValueError):
            raise InputError(f"damper eccentricity ratio must be in [0, 1), got "
                             f"{shown(eps)}.") from None
        if not (np.isfinite(e) and 0 <= e < 1):
            raise InputError(f"damper eccentricity ratio must be in [0, 1), got {shown(eps)}.")
        return e

    # ------------------------------------------------------------------ closed forms
    def short_damping(self, eccentricity: float = 0.0) -> float:
        """Direct (radial) damping of the short open-ended damper [N s/m].

        Derivation. Without rotation the short-bearing Reynolds equation is
        d/dz (h^3 / (12 mu) dp/dz) = dh/dt. With ambient pressure at z = +-L/2,

            p = (6 mu / h^3) (dh/dt) (z^2 - L^2/4).

        For a journal at (e, 0) moving radially, h = c (1 - eps cos theta) and
        dh/dt = -e_dot cos theta, so p = 6 mu e_dot cos theta (L^2/4 - z^2) / h^3 and the
        radial force F = -int int p cos theta R dtheta dz (with int (L^2/4 - z^2) dz = L^3/6)
        is -C e_dot with

            C = (mu R L^3 / c^3) int_0^{2 pi} cos^2 theta / (1 - eps cos theta)^3 dtheta
              = (mu R L^3 / c^3) pi (1 + 2 eps^2) / (1 - eps^2)^(5/2),

        which is pi mu R L^3 / c^3 for the centred damper. The pi film (``film =
        "cavitated"``) takes half (the integrand is even about theta = 0, so half the
        circumference carries half of it) [1].

        Parameters
        ----------
        eccentricity : float
            Static eccentricity ratio eps in [0, 1) [-].
        """
        eps = self._eccentricity(eccentricity)
        shape = np.pi * (1 + 2 * eps ** 2) / (1 - eps ** 2) ** 2.5
        return float(self._film_factor * self._viscous_scale * shape)

    def short_damping_tangential(self, eccentricity: float = 0.0) -> float:
        """Direct tangential damping of the short open-ended damper [N s/m]:
        (mu R L^3 / c^3) int sin^2 theta / (1 - eps cos theta)^3 dtheta
        = (mu R L^3 / c^3) pi / (1 - eps^2)^(3/2) for the 2 pi film (half for the pi
        film); equal to :meth:`short_damping` when centred."""
        eps = self._eccentricity(eccentricity)
        return float(self._film_factor * self._viscous_scale * np.pi / (1 - eps ** 2) ** 1.5)

    def long_damping(self) -> float:
        """Damping of the centred long (sealed-end) damper, full length L [N s/m].

        Derivation. With no axial flow the Reynolds equation is
        (1 / R^2) d/dtheta (h^3 dp/dtheta) = 12 mu dh/dt. Centred, h = c, and moving with
        e_dot along x, dh/dt = -e_dot cos theta, so

            p = 12 mu R^2 e_dot cos theta / c^3,

        and F_x = -int p cos theta R L dtheta = -12 pi mu R^3 L e_dot / c^3:

            C = 12 pi mu R^3 L / c^3.

        Only the centred damper is given (eccentric long-damper coefficients are not
        implemented). The pi film takes half.
        """
        mu, R, L, c = self.oil.viscosity, self.radius, self.length, self.clearance
        return float(self._film_factor * 12 * np.pi * mu * R ** 3 * L / c ** 3)

    def finite_damping(self) -> float:
        """Exact damping of the centred open-ended damper of finite length [N s/m].

        Centred (h = c, dh/dt = -e_dot cos theta) the Reynolds equation
        (c^3 / (12 mu)) (d2p/dz2 + (1/R^2) d2p/dtheta2) = dh/dt with p(+-L/2) = 0 has the
        solution p = 12 mu R^2 e_dot cos theta f(z) / c^3 with
        f(z) = 1 - cosh(z/R) / cosh(x) (x = L / (2 R)), and integrating -p cos theta gives

            C = 12 pi mu R^3 L / c^3 (1 - tanh(x) / x),

        which tends to :meth:`short_damping` (1 - tanh(x)/x ~ x^2/3) as L/D -> 0 and to
        :meth:`long_damping` as L/D grows. It checks the numerical solution of
        :meth:`damping`. The pi film takes half.
        """
        x = self.length / (2 * self.radius)
        return float(self.long_damping() * (1 - np.tanh(x) / x))

    # ------------------------------------------------------------------ Reynolds solver
    def damping(self, eccentricity: float = 0.0, grid: tuple[int, int] = (72, 12)) -> float:
        """Direct (radial) damping from the Reynolds equation [N s/m].

        Open ends: :func:`stabkit.film.incompressible.coefficients_at` on a plain bore of
        length L and diameter 2 R at speed 0 with the journal at (eps, 0), ambient pressure
        at both ends (the :class:`~stabkit.film.incompressible.ReynoldsProblem` default),
        and C_xx of its linear perturbation: the small-motion radial damping about a static
        eccentric position (at speed 0 the static film has no pressure, nothing cavitates,
        and the perturbation is the full 2 pi film). It is second order in the grid.

        Sealed ends: the solver holds a fixed pressure at the bearing ends, and has no
        zero-flow end condition, so a sealed damper is not solved with it; it is given by
        the long-bearing closed form :meth:`long_damping` (centred only; an eccentric
        sealed damper raises InputError).

        Cavitated (pi) film: a centred journal at speed 0 carries no static pressure, so the
        Swift-Stieber condition does not act on the linear perturbation and the solver
        always returns the full film. Real dampers cavitate (or ingest air) over the half of
        the orbit where the gap opens; the pi-film convention of squeeze-film dampers [1]
        keeps the pressure on the half where it is positive, and for the centred damper
        (and the short eccentric one, whose integrand is even) that is exactly half the
        full-film value, which is what is returned.

        Parameters
        ----------
        eccentricity : float
            Static eccentricity ratio eps in [0, 1) [-].
        grid : (int, int)
            Cells around the circumference and over half the length.
        """
        eps = self._eccentricity(eccentricity)
        if self.ends == "sealed":
            if eps != 0:
                raise InputError(f"damper eccentricity ratio must be 0 for sealed ends "
                                 f"(long-damper closed form), got {shown(eccentricity)}.")
            return self.long_damping()
        from .film.geometry import BearingGeometry
        from .film.incompressible import ReynoldsProblem, coefficients_at

        n_theta, n_z = (int(n) for n in grid)
        geometry = BearingGeometry.plain(self.length, 2 * self.radius, self.clearance)
        problem = ReynoldsProblem(geometry, self.oil.viscosity, 0.0, n_theta, n_z)
        _, _, C = coefficients_at(problem, eps, 0.0)
        return float(self._film_factor * C[0, 0])

    # ------------------------------------------------------------------ fluid inertia
    def squeeze_reynolds_number(self, frequency: float) -> float:
        """Squeeze-film Reynolds number Re_s = rho omega c^2 / mu [-].

        Parameters
        ----------
        frequency : float
            Whirl (vibration) frequency omega [rad/s], >= 0.
        """
        w = float(frequency)
        if not (np.isfinite(w) and w >= 0):
            raise InputError(f"squeeze frequency must be finite and >= 0, got "
                             f"{shown(frequency)} rad/s.")
        return float(self.oil.density * w * self.clearance ** 2 / self.oil.viscosity)

    def added_mass(self) -> float:
        """Added (fluid-inertia) mass of the short open-ended centred damper [kg].

        m_a = pi rho R L^3 / (12 c) for the 2 pi film (half for the pi film), the classical
        short-damper value [1].

        Derivation (bulk-flow, temporal inertia only). The axial momentum of the film,
        averaged over its thickness, -h dp/dz = 12 mu q / h + rho dq/dt, with the short-film
        continuity dq/dz = -dh/dt (q = -z dh/dt), adds to the viscous pressure

            p_I = (rho / (2 h)) (d2h/dt2) (z^2 - L^2/4),

        and with d2h/dt2 = -e_ddot cos theta, h = c, the force -m_a e_ddot with
        m_a = pi rho R L^3 / (12 c).

        Caveats: the force is -C e_dot - m_a e_ddot only while Re_s
        (:meth:`squeeze_reynolds_number`) stays below about 10; beyond that the velocity
        profile is no longer parabolic and the coefficients depend on Re_s. The first-order
        perturbation of the parabolic profile (Reinhardt and Lund [3]) weights the inertia
        term by 6/5, i.e. gives 1.2 times this value; convective inertia, eccentricity and
        finite length (which lowers it, as for the damping) are not included.
        """
        rho, R, L, c = self.oil.density, self.radius, self.length, self.clearance
        return float(self._film_factor * np.pi * rho * R * L ** 3 / (12 * c))


@dataclass(frozen=True)
class Elastomer:
    """Elastomer support (O-rings) as a complex stiffness k(nu) (1 + i eta(nu)).

    A frequency-independent loss factor is not causal and has no exact state-space form; for
    the eigenvalue analysis the impedance is fitted over the frequency range that matters by
    the rational spring / Maxwell-element model of :mod:`stabkit.film.impedance`
    (:meth:`state_space_model`), which then joins the python-control model as states. By the
    Kramers-Kronig relations a constant eta needs a storage stiffness that grows with the
    logarithm of frequency, about (2 eta / pi) k per e-fold; with k held constant the fit
    can only be good over a narrow band (its ``fit_error`` says how good), so give measured
    k(nu), eta(nu) tables for wide bands.

    Parameters
    ----------
    stiffness : float
        Storage stiffness k [N/m] (at every frequency, unless a table is given).
    loss_factor : float
        Loss factor eta = k'' / k' [-], >= 0.
    frequencies : tuple of float, optional
        Frequencies of a measured table [rad/s], increasing; with it ``stiffness_table``
        and ``loss_table`` give k and eta there (log-linear interpolation, constant outside).
    stiffness_table, loss_table : tuple of float, optional
        The table [N/m], [-].

    References
    ----------
    .. [1] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, sections 3.2 and 4.3
       (seed 002): nitrile O-rings whose "complex visco-elastic behaviour" sets the support
       stiffness and part of its damping.
    .. [2] J. D. Ferry, Viscoelastic Properties of Polymers, Wiley (1980): complex modulus and
       loss factor.

    Examples
    --------
    An O-ring as a spring with a loss factor: k (1 + i eta).

    >>> ring = Elastomer(0.04e6, loss_factor=0.3)
    >>> complex(ring.impedance(1000.0))
    (40000+12000j)
    """

    stiffness: float
    loss_factor: float = 0.0
    frequencies: tuple | None = None
    stiffness_table: tuple | None = None
    loss_table: tuple | None = None

    def __post_init__(self) -> None:
        k = float(self.stiffness)
        if not (np.isfinite(k) and k > 0):
            raise InputError(f"elastomer stiffness must be a finite positive number, got "
                             f"{self.stiffness} N/m.")
        if not (np.isfinite(self.loss_factor) and self.loss_factor >= 0):
            raise InputError(f"elastomer loss factor must be finite and >= 0, got "
                             f"{self.loss_factor}.")
        tables = (self.frequencies, self.stiffness_table, self.loss_table)
        if any(t is not None for t in tables):
            if any(t is None for t in tables):
                raise InputError("an elastomer table needs frequencies, stiffness_table and "
                                 "loss_table together.")
            f, ks, es = (np.asarray(t, dtype=float) for t in tables)
            if not (f.ndim == 1 and f.size >= 2 and f.shape == ks.shape == es.shape
                    and np.all(np.diff(f) > 0) and f[0] > 0 and np.all(ks > 0)
                    and np.all(es >= 0)):
                raise InputError("elastomer table must have increasing positive frequencies "
                                 "and positive stiffness, non-negative loss factors, all of "
                                 "one length >= 2.")

    def impedance(self, nu) -> np.ndarray:
        """k(nu) (1 + i eta(nu)) at whirl frequencies nu > 0 [N/m]."""
        nu = np.asarray(nu, dtype=float)
        if self.frequencies is None:
            k, eta = np.full(nu.shape, float(self.stiffness)), np.full(nu.shape,
                                                                      self.loss_factor)
        else:
            lf = np.log(np.asarray(self.frequencies, dtype=float))
            x = np.log(np.clip(nu, 1e-300, None))
            k = np.interp(x, lf, np.asarray(self.stiffness_table, dtype=float))
            eta = np.interp(x, lf, np.asarray(self.loss_table, dtype=float))
        return k * (1 + 1j * eta)

    def state_space_model(self, frequency_range, points: int = 24,
                          elements_per_decade: int = 3):
        """Passive rational fit of the impedance over a range of whirl frequencies.

        The rates p_k are log-spaced from a decade below to a decade above the range and the
        spring and Maxwell-element stiffnesses are fitted by non-negative least squares, so
        that every element is a real spring and dashpot: the support stays passive and adds
        no spurious (non-physical) instability to the model. The fit is made in the band
        only: its static stiffness A0 can come out well below the in-band storage stiffness
        (even zero), so below the band the model is not the elastomer (give a table reaching
        down to the static stiffness when the static deflection matters).

        Parameters
        ----------
        frequency_range : (float, float)
            Whirl frequencies [rad/s], 0 < lo < hi: the band of the modes of interest.
        points : int
            Log-spaced fitting frequencies.
        elements_per_decade : int
            Maxwell elements per decade of rates.

        Returns
        -------
        RationalImpedance
            Isotropic 2x2 model; its ``fit_error`` (largest error over the largest |Z| in
            the range) says how good it is.
        """
        from scipy.optimize import nnls

        from .film.impedance import RationalImpedance

        lo, hi = (float(v) for v in frequency_range)
        if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
            raise InputError(f"frequency range must be two finite numbers 0 < lo < hi in "
                             f"rad/s, got {frequency_range}.")
        nu = np.geomspace(lo, hi, int(points))
        z = self.impedance(nu)
        decades = np.log10(hi / lo) + 2
        poles = np.geomspace(lo / 10, hi * 10, int(np.ceil(elements_per_decade * decades)) + 1)
        s_ = 1j * nu[:, None]
        M = np.hstack([np.ones((nu.size, 1)), s_ / (s_ + poles[None, :])])
        coef, _ = nnls(np.vstack([M.real, M.imag]), np.concatenate([z.real, z.imag]))
        keep = coef[1:] > 0
        fit = M @ coef
        err = float(np.abs(fit - z).max() / np.abs(z).max())
        eye = np.eye(2)
        return RationalImpedance(coef[0] * eye, coef[1:][keep][:, None, None] * eye[None],
                                 poles[keep], nu, err)


@dataclass(frozen=True)
class HardwareOption:
    """One support that can be built: an elastomer stiffness and a damper oil.

    Attributes
    ----------
    stiffness_label, oil_label : str
        Names of the choices ("O-ring preload 2", "silicone 20 cSt").
    stiffness : float
        Support stiffness k_e [N/m].
    damping : float
        Support damping c_e [N s/m].
    """

    stiffness_label: str
    oil_label: str
    stiffness: float
    damping: float


@dataclass(frozen=True)
class SupportHardware:
    """The supports a workshop can build: elastomer stiffnesses (O-ring preloads) and the
    oils on offer for one squeeze-film damper.

    Parameters
    ----------
    stiffness : dict of str to float
        Name -> support stiffness k_e [N/m] (e.g. one per O-ring preload, from a static
        deflection test).
    damper : SqueezeFilmDamper
        The damper; its own oil is replaced by each of ``oils``.
    oils : dict of str to Oil
        Name -> oil. The damper without oil (c_e = 0) is always an option, "no oil".

    Examples
    --------
    >>> from stabkit.fluids import Oil
    >>> sfd = SqueezeFilmDamper(3.8e-3, 4.3e-3, 100e-6, Oil.silicone(1))
    >>> hw = SupportHardware({"light preload": 0.04e6}, sfd, {"1 cSt": Oil.silicone(1)})
    >>> [round(o.damping, 3) for o in hw.options()]
    [0.0, 0.69]
    """

    stiffness: dict
    damper: SqueezeFilmDamper
    oils: dict

    def __post_init__(self) -> None:
        if not self.stiffness:
            raise InputError("support hardware needs at least one stiffness option.")
        for name, k in self.stiffness.items():
            v = float(k) if isinstance(k, (int, float, np.integer)) else np.nan
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"support stiffness option {name!r} must be a finite "
                                 f"positive number [N/m], got {shown(k)}.")
        if not isinstance(self.damper, SqueezeFilmDamper):
            raise InputError(f"damper must be a SqueezeFilmDamper, got {shown(self.damper)}.")
        for name, oil in self.oils.items():
            if not isinstance(oil, Oil):
                raise InputError(f"oil option {name!r} must be a stabkit.fluids.Oil, got "
                                 f"{shown(oil)}.")

    def damping(self) -> dict:
        """Oil name -> damper damping c_e with that oil [N s/m] (finite-length Reynolds
        solution, :meth:`SqueezeFilmDamper.damping`), "no oil" first with 0."""
        out = {"no oil": 0.0}
        if self.oils:      # the damping is proportional to the viscosity: one solve
            per_viscosity = self.damper.damping() / self.damper.oil.viscosity
            out.update({name: per_viscosity * oil.viscosity
                        for name, oil in self.oils.items()})
        return out

    def options(self) -> list[HardwareOption]:
        """Every combination of a stiffness and an oil."""
        damping = self.damping()
        return [HardwareOption(ks, oil, float(k), c) for ks, k in self.stiffness.items()
                for oil, c in damping.items()]
