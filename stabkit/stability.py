"""Modes, the least-stable mode and the stability criteria of a rotor on fluid films.

* :func:`modal_analysis`: every mode of a python-control model: eigenvalue, natural and
  damped frequency, damping ratio, logarithmic decrement, forward or backward whirl from
  the mode shape.
* :func:`rigid_support_criterion`: |kappa| <= 2 zeta_n (seed eq. 12) and its dimensional form
  |k_ij| <= sqrt(k_ii/m) c_ii (seed eq. 13).
* :func:`rigid_rotor_threshold`: threshold whirl frequency and critical mass of a rigid rotor
  on a general eight-coefficient film (handbook eqs. 56-58, generalised).

References
----------
.. [1] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, eqs. 5-13 (seed 002).
.. [2] J. W. Lund, "Self-excited, stationary whirl orbits of a journal in a sleeve bearing",
   PhD thesis, Rensselaer Polytechnic Institute, 1966; the general threshold of a rigid
   rotor on an eight-coefficient film.
.. [3] D. E. Sneck, J. H. Vohr, "Hydrodynamic lubrication", CRC Handbook of Lubrication,
   Vol. II (1983), eqs. 56-58 (seed 000).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import control as ct
import numpy as np

from .errors import InputError, SearchRangeError
from .film.coefficients import FilmCoefficients
from .progress import counter
from .roots import damping_ratio

__all__ = ["Mode", "ModalAnalysis", "modal_analysis", "damping_ratio",
           "RigidSupportCriterion", "rigid_support_criterion",
           "RigidRotorThreshold", "rigid_rotor_threshold", "WhirlConsistentMode",
           "whirl_consistent_mode", "NEAR_ZERO_DAMPING", "SEARCH_RESOLUTION", "ThresholdSpeed",
           "threshold_speed"]


@dataclass(frozen=True)
class Mode:
    """One mode (a complex-conjugate pair, or one real eigenvalue).

    Attributes
    ----------
    eigenvalue : complex
        Eigenvalue s with Im(s) >= 0 [rad/s, or 1/time unit of the model].
    natural_freq : float
        |s| [rad/s].
    damped_freq : float
        Im(s) [rad/s].
    damping_ratio : float
        -Re(s)/|s| [-]; negative for an unstable mode.
    log_decrement : float
        -2 pi Re(s)/Im(s) [-]; inf for a non-oscillating mode.
    whirl : str
        "forward" (in the direction of rotation, x -> y), "backward", or "none" for a real
        eigenvalue.
    shape : dict
        Complex amplitude of each displacement state in the mode, normalised to a largest
        amplitude of 1.
    time_unit : str
        Unit of the eigenvalue and frequencies ("rad/s", or "omega_n" for a normalised
        model).

    Examples
    --------
    >>> film = FilmCoefficients.isotropic(k_direct=1e6, k_cross=0.0, c_direct=200.0)
    >>> mode = modal_analysis(rigid_support_model(1.0, film)).least_stable
    >>> round(mode.damping_ratio, 6), round(mode.natural_freq, 3)
    (0.1, 1000.0)
    """

    eigenvalue: complex
    natural_freq: float
    damped_freq: float
    damping_ratio: float
    log_decrement: float
    whirl: str
    shape: dict = field(repr=False)
    time_unit: str = "rad/s"

    def __str__(self) -> str:
        kind = f"{self.whirl} whirl" if self.whirl != "none" else "non-oscillating mode"
        freq = (f"{self.damped_freq / (2 * np.pi):.5g} Hz" if self.time_unit == "rad/s"
                else f"{self.damped_freq:.5g} {self.time_unit}")
        return (f"{kind} at {freq}, damping ratio {self.damping_ratio:.4g}, "
                f"log decrement {self.log_decrement:.4g}")

    def to_dict(self) -> dict:
        """Plain-Python form for JSON; ``overdamped`` is True for a non-oscillating mode (a
        real eigenvalue, no damped frequency), whose log decrement is infinite (null in strict
        JSON)."""
        return {"eigenvalue": [self.eigenvalue.real, self.eigenvalue.imag],
                "natural_freq": self.natural_freq, "damped_freq": self.damped_freq,
                "damping_ratio": self.damping_ratio, "log_decrement": self.log_decrement,
                "overdamped": self.damped_freq == 0, "whirl": self.whirl}


@dataclass(frozen=True)
class ModalAnalysis:
    """All modes of a model, sorted by damping ratio (least stable first).

    Attributes
    ----------
    modes : list of Mode
    eigenvalues : ndarray
        Every eigenvalue of the state matrix, including conjugates.
    time_unit : str
        What the frequencies are measured in ("rad/s", or "omega_n" for a normalised model).

    Examples
    --------
    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> modes = modal_analysis(rigid_support_model(3.335e-3, film))
    >>> modes.stable, modes.least_stable.whirl
    (False, 'forward')
    """

    modes: list[Mode]
    eigenvalues: np.ndarray
    time_unit: str = "rad/s"

    @property
    def least_stable(self) -> Mode:
        """The mode with the lowest damping ratio."""
        return self.modes[0]

    @property
    def stable(self) -> bool:
        """True when every eigenvalue lies in the open left half-plane."""
        return bool(np.all(self.eigenvalues.real < 0))

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        return {"stable": self.stable, "time_unit": self.time_unit,
                "modes": [m.to_dict() for m in self.modes]}

    def plot(self, ax=None):
        """Eigenvalues in the complex plane with lines of constant damping ratio.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(5.5, 4.5))
        hz = self.time_unit == "rad/s"
        scale = 1.0 / (2 * np.pi) if hz else 1.0
        s = np.array([m.eigenvalue for m in self.modes]) * scale
        for whirl, marker in (("forward", "x"), ("backward", "+"), ("none", "o")):
            pts = s[[m.whirl == whirl for m in self.modes]]
            if pts.size:
                ax.plot(pts.real, pts.imag, marker, color="k", ms=8, ls="none",
                        label=f"{whirl} whirl" if whirl != "none" else "non-oscillating")
        ax.plot(s.real, -s.imag, ".", color="0.6", ms=4, ls="none", label="conjugates")
        r = 1.1 * max(np.abs(s).max(), 1e-12)
        for z in (0.05, 0.1, 0.2, 0.5):
            t = np.arccos(z)
            ax.plot([0, -r * np.cos(t)], [0, r * np.sin(t)], ":", color="0.5", lw=0.8)
            ax.annotate(f"ζ={z:g}", (-r * np.cos(t), r * np.sin(t)), fontsize=7,
                        color="0.4")
        ax.axvline(0, color="k", lw=0.8)
        unit = "Hz" if hz else self.time_unit
        ax.set_xlabel(f"real part{' / 2π' if hz else ''} [{unit}]")
        ax.set_ylabel(f"imaginary part{' / 2π' if hz else ''} [{unit}]")
        ax.set_title(f"least-stable ζ = {self.least_stable.damping_ratio:.4g}")
        ax.legend(fontsize=8, loc="lower left")
        return ax


def _displacement_pairs(state_labels: list[str]) -> list[tuple[int, int]]:
    """(index of x, index of y) for every station with displacement states ``*x``, ``*y``.

    Velocity states (``*vx``, ``*vy``) are left out.
    """
    index = {name: i for i, name in enumerate(state_labels)}
    return [(i, index[name[:-1] + "y"]) for name, i in index.items()
            if name.endswith("x") and not name[:-1].endswith("v")
            and name[:-1] + "y" in index]


def modal_analysis(model: ct.StateSpace | np.ndarray, time_unit: str = "rad/s",
                   state_labels: list[str] | None = None) -> ModalAnalysis:
    """Every mode of a linear model.

    Parameters
    ----------
    model : control.StateSpace or ndarray
        The model (or its state matrix A).
    time_unit : str
        Unit of the eigenvalues: "rad/s" for SI models, "omega_n" for the dimensionless
        model of seed eq. 17.
    state_labels : list of str, optional
        State names when ``model`` is a bare matrix (the ``*_x``/``*_y`` names give the whirl
        direction).

    Returns
    -------
    ModalAnalysis
        Modes sorted by damping ratio, least stable first.

    Notes
    -----
    A mode with eigenvalue s (Im s > 0) and displacement amplitudes (x, y) at a station
    decomposes into a forward circular orbit of radius |x + i y|/2 and a backward one of
    radius |x - i y|/2; the mode is called forward when the forward radii dominate (sum of
    squares over the stations).

    Examples
    --------
    The undamped point mass on a spring: one pair of modes at sqrt(k/m).

    >>> film = FilmCoefficients.isotropic(k_direct=1e6, k_cross=0.0, c_direct=0.0)
    >>> modes = modal_analysis(rigid_support_model(1.0, film))
    >>> [round(m.natural_freq, 6) for m in modes.modes]
    [1000.0, 1000.0]
    >>> abs(round(modes.least_stable.damping_ratio, 12))
    0.0
    """
    if isinstance(model, ct.StateSpace):
        A = np.asarray(model.A, dtype=float)
        labels = list(model.state_labels)
    else:
        A = np.asarray(model, dtype=float)
        labels = state_labels or [f"s{i}" for i in range(A.shape[0])]
    if A.ndim != 2 or A.shape[0] != A.shape[1] or A.shape[0] == 0:
        raise InputError(f"model state matrix must be square and non-empty, got {A.shape}.")
    w, V = np.linalg.eig(A)
    pairs = _displacement_pairs(labels)
    scale = np.abs(w).max() if np.abs(w).max() > 0 else 1.0
    modes = []
    for k in np.flatnonzero(w.imag >= -1e-12 * scale):
        s = complex(w[k])
        is_real = abs(s.imag) <= 1e-12 * scale
        if is_real:
            s = complex(s.real, 0.0)
        elif s.imag < 0:
            continue
        v = V[:, k]
        amps = {labels[n]: v[n] for pair in pairs for n in pair}
        big = max((abs(a) for a in amps.values()), default=1.0) or 1.0
        shape = {n: complex(a / big) for n, a in amps.items()}
        if is_real or not pairs:
            whirl = "none"
        else:
            fwd = sum(abs(v[i] + 1j * v[j]) ** 2 for i, j in pairs)
            bwd = sum(abs(v[i] - 1j * v[j]) ** 2 for i, j in pairs)
            whirl = "forward" if fwd >= bwd else "backward"
        zeta = float(damping_ratio(s))
        logdec = float(-2 * np.pi * s.real / s.imag) if not is_real else np.inf
        modes.append(Mode(s, abs(s), abs(s.imag), zeta, logdec, whirl, shape, time_unit))
    modes.sort(key=lambda m: (m.damping_ratio, m.natural_freq))
    return ModalAnalysis(modes, w, time_unit)


@dataclass(frozen=True)
class RigidSupportCriterion:
    """The rigid-support stability criterion of the seed paper.

    Attributes
    ----------
    kappa : float
        k_ij / k_ii [-].
    zeta_n : float
        c_ii / (2 m omega_n) [-].
    margin : float
        2 zeta_n - |kappa| [-]: positive when stable (eq. 12; a negative kappa drives the
        backward whirl mode, which goes unstable at kappa = -2 zeta_n).
    k_cross : float or None
        |k_ij| [N/m] of the dimensional form (eq. 13).
    k_cross_limit : float or None
        sqrt(k_ii/m) c_ii [N/m], the right-hand side of eq. 13.

    Examples
    --------
    >>> crit = rigid_support_criterion(kappa=0.1, zeta_n=0.06)
    >>> crit.stable, round(crit.margin, 12)
    (True, 0.02)
    """

    kappa: float
    zeta_n: float
    margin: float
    k_cross: float | None = None
    k_cross_limit: float | None = None

    @property
    def stable(self) -> bool:
        """True when |kappa| < 2 zeta_n (eq. 12; equality is the neutral state)."""
        return self.margin > 0


def rigid_support_criterion(mass: float | None = None, film: FilmCoefficients | None = None,
                            *, kappa: float | None = None,
                            zeta_n: float | None = None) -> RigidSupportCriterion:
    """|kappa| <= 2 zeta_n (seed eq. 12), or |k_ij| <= sqrt(k_ii/m) c_ii (eq. 13).

    Give either ``mass`` and ``film`` (dimensional form) or ``kappa`` and ``zeta_n``.

    Parameters
    ----------
    mass : float, optional
        Rotor mass per bearing [kg].
    film : FilmCoefficients, optional
        Film coefficients (direct and skew parts are used; cross-coupled damping is
        neglected as in eq. 9).
    kappa, zeta_n : float, optional
        The dimensionless groups of eq. 15.

    Returns
    -------
    RigidSupportCriterion

    Examples
    --------
    kappa <= 2 zeta_n (seed eq. 12): this film's cross-coupling is too strong for the
    rotor on a rigid support.

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> crit = rigid_support_criterion(3.335e-3, film)
    >>> crit.stable, round(crit.margin, 4)
    (False, -0.0875)
    """
    from .models import DimensionlessGroups

    if film is not None:
        if mass is None:
            raise InputError("rigid_support_criterion needs the rotor mass with the film.")
        g = DimensionlessGroups.from_si(mass, film)
        limit = np.sqrt(film.k_direct / mass) * film.c_direct
        return RigidSupportCriterion(g.kappa, g.zeta_n, 2 * g.zeta_n - abs(g.kappa),
                                     abs(film.k_cross), float(limit))
    if kappa is None or zeta_n is None:
        raise InputError("rigid_support_criterion needs (mass, film) or (kappa, zeta_n).")
    g = DimensionlessGroups(kappa, zeta_n)
    return RigidSupportCriterion(g.kappa, g.zeta_n, 2 * g.zeta_n - abs(g.kappa))


@dataclass(frozen=True)
class RigidRotorThreshold:
    """Threshold of instability of a rigid rotor on an eight-coefficient film.

    Attributes
    ----------
    k_equivalent : float
        Effective stiffness K_eq = M_c nu^2 at the threshold [N/m].
    whirl_freq : float
        Whirl frequency nu at the threshold [rad/s]; nan when there is none.
    critical_mass : float
        Rotor mass per bearing at which the system is neutrally stable [kg]; inf when the
        film is stable for every mass, 0 when it is unstable for every mass.
    whirl_ratio : float or None
        nu / omega when the film's speed is known [-].
    dimensionless_critical_mass : float or None
        omega sqrt(c M_c / W), the handbook's dimensionless critical mass (Fig. 15), when
        ``load`` and ``clearance`` are given [-]; its square is Lund's M_c c omega^2 / W.

    Examples
    --------
    The whirl frequency is k_cross / c_direct and the critical mass k_direct / whirl^2:

    >>> t = rigid_rotor_threshold(FilmCoefficients.isotropic(1e6, 1e5, 100.0))
    >>> t.whirl_freq, t.critical_mass, t.stable(0.5), t.stable(2.0)
    (1000.0, 1.0, True, False)
    """

    k_equivalent: float
    whirl_freq: float
    critical_mass: float
    whirl_ratio: float | None = None
    dimensionless_critical_mass: float | None = None

    def stable(self, mass: float) -> bool:
        """True when a rotor mass per bearing ``mass`` [kg] is below the critical mass."""
        return mass < self.critical_mass


def rigid_rotor_threshold(film: FilmCoefficients, load: float | None = None,
                          clearance: float | None = None) -> RigidRotorThreshold:
    """Threshold whirl frequency and critical mass for all eight coefficients.

    At the threshold the rotor whirls at s = i nu, so det(K + i nu C - M nu^2 I) = 0.
    The imaginary part gives the effective stiffness

        K_eq = (K_xx C_yy + K_yy C_xx - K_xy C_yx - K_yx C_xy) / (C_xx + C_yy),

    the real part the whirl frequency

        nu^2 = [(K_xx - K_eq)(K_yy - K_eq) - K_xy K_yx] / (C_xx C_yy - C_xy C_yx),

    and M_c = K_eq / nu^2. With K_xy = -K_yx = k_ij, C = c_ii I this gives nu = k_ij/c_ii
    and M_c = k_ii c_ii^2 / k_ij^2, the seed's eq. 13, which is also what the handbook's
    one-point force balance (eqs. 56-58) gives for such a film. For anisotropic films the
    handbook's balance is only an estimate (its own caveat); this is the exact threshold.

    Parameters
    ----------
    film : FilmCoefficients
        Film coefficients [N/m, N s/m].
    load : float, optional
        Static load W on the bearing [N], for the dimensionless critical mass.
    clearance : float, optional
        Radial clearance c [m], for the dimensionless critical mass.

    Returns
    -------
    RigidRotorThreshold

    Examples
    --------
    The mass at which a rigid rotor on an isotropic film reaches the threshold: the
    whirl frequency is k_cross / c_direct and m_crit = k_direct / whirl_freq**2.

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> t = rigid_rotor_threshold(film)
    >>> round(t.whirl_freq, 3), round(t.critical_mass * 1e3, 4)
    (25666.667, 0.7165)
    """
    K, C = film.K, film.C
    trace_c = C[0, 0] + C[1, 1]
    det_c = C[0, 0] * C[1, 1] - C[0, 1] * C[1, 0]
    if trace_c <= 0 or det_c <= 0:
        raise InputError("film damping C needs a positive trace and determinant for a "
                         f"threshold, got {C.tolist()}.")
    k_eq = (K[0, 0] * C[1, 1] + K[1, 1] * C[0, 0] - K[0, 1] * C[1, 0]
            - K[1, 0] * C[0, 1]) / trace_c
    nu2 = ((K[0, 0] - k_eq) * (K[1, 1] - k_eq) - K[0, 1] * K[1, 0]) / det_c
    if nu2 <= 0:
        # no neutral crossing at a real frequency: no mass makes the rotor unstable
        nu, m_c = np.nan, (np.inf if k_eq > 0 else 0.0)
    else:
        nu = float(np.sqrt(nu2))
        m_c = max(k_eq / nu2, 0.0)
    ratio = nu / film.speed if film.speed else None
    mc_bar = None
    if load is not None and clearance is not None and film.speed:
        mc_bar = float(film.speed * np.sqrt(clearance * m_c / load))
    return RigidRotorThreshold(float(k_eq), nu, float(m_c), ratio, mc_bar)


@dataclass(frozen=True)
class WhirlConsistentMode:
    """The least-stable mode of a film evaluated at its own whirl frequency.

    Attributes
    ----------
    mode : Mode
        The least-stable mode, with film coefficients taken at its damped frequency.
    whirl_freq : float
        That frequency [rad/s].
    iterations : int
        Fixed-point iterations.
    """

    mode: Mode
    whirl_freq: float
    iterations: int


def whirl_consistent_mode(system_at, whirl_freq: float, tol: float = 1e-8,
                          max_iterations: int = 100) -> WhirlConsistentMode:
    """Least-stable mode with frequency-dependent film coefficients, by iteration.

    The coefficients are evaluated at a whirl frequency, the least-stable mode of the model
    gives a new frequency, and so on until the two agree (the classical way of using
    frequency-dependent gas-film coefficients; the rational film model of
    :mod:`stabkit.film.impedance` avoids the iteration).

    Parameters
    ----------
    system_at : callable
        whirl frequency [rad/s] -> RotorBearingSystem with the film at that frequency.
    whirl_freq : float
        Starting frequency [rad/s].
    tol : float
        Relative change of the frequency at which to stop.
    max_iterations : int
        Limit on iterations.

    Raises
    ------
    ConvergenceError
        When the frequency does not settle.

    Examples
    --------
    The mode whose frequency equals the whirl frequency at which the (frequency-dependent)
    film was evaluated, by fixed-point iteration:

    >>> def system_at(whirl_freq):
    ...     film = FilmCoefficients.isotropic(k_direct=1e6 + 0.1 * whirl_freq, k_cross=0.0,
    ...                                       c_direct=100.0)
    ...     return RotorBearingSystem(1.0, film)
    >>> w = whirl_consistent_mode(system_at, 1000.0)
    >>> bool(abs(w.mode.damped_freq - w.whirl_freq) < 1e-6 * w.whirl_freq)
    True
    """
    from .errors import ConvergenceError

    nu = float(whirl_freq)
    change = np.inf
    for it in range(1, max_iterations + 1):
        mode = modal_analysis(system_at(nu).model()).least_stable
        new = mode.damped_freq
        change = abs(new - nu) / max(abs(new), 1e-300)
        nu = new
        if change < tol:
            return WhirlConsistentMode(mode, nu, it)
    raise ConvergenceError("whirl frequency did not settle", change, max_iterations, nu)


#: Damping ratio below which a local maximum of the growth rate over speed is searched
#: more finely by :func:`threshold_speed` [-].
NEAR_ZERO_DAMPING = 0.02

#: Relative speed step to which :func:`threshold_speed` refines near a local maximum of
#: the growth rate [-].
SEARCH_RESOLUTION = 0.01


@dataclass(frozen=True)
class ThresholdSpeed:
    """Onset speed of instability.

    Attributes
    ----------
    speed : float
        Threshold (onset) speed [rad/s]; nan when the system is stable over the whole range.
    whirl_freq : float
        Damped frequency of the critical mode there [rad/s].
    mode : Mode or None
        The critical mode at the threshold.
    bracket : (float, float)
        Speeds between which the root was found [rad/s].
    evaluations : int
        Model evaluations (grid, refinement and root finding).
    stable_range : bool
        True when no onset was found in the range (the system is stable throughout).
    grid_step : float
        Relative step of the starting grid, b/a - 1 of neighbouring speeds [-].
    resolution : float or None
        Relative speed step reached near the local maxima of the growth rate whose damping
        ratio came below ``near`` (below the onset, or over the range) [-]: an unstable
        band narrower than this next to them could be missed. None when the damping ratio
        stayed above ``near`` at every local maximum searched, where an unstable band
        narrower than ``grid_step`` that leaves the growth rate at the grid speeds that far
        from zero could be missed.
    near : float
        The damping ratio below which a local maximum of the growth rate was refined [-].
    refined : int
        Speeds the refinement added to the starting grid.

    Examples
    --------
    >>> ThresholdSpeed(2000.0, 1000.0, None, (1900.0, 2100.0), 10).whirl_ratio
    0.5
    """

    speed: float
    whirl_freq: float
    mode: Mode | None
    bracket: tuple[float, float]
    evaluations: int
    stable_range: bool = False
    grid_step: float = float("nan")
    resolution: float | None = None
    near: float = NEAR_ZERO_DAMPING
    refined: int = 0

    @property
    def whirl_ratio(self) -> float:
        """whirl_freq / speed at the threshold [-]."""
        return self.whirl_freq / self.speed if self.speed else np.nan

    def search_line(self) -> str:
        """How finely the search looked, in words."""
        head = (f"search: {self.evaluations} model evaluations from a grid of step "
                f"{100 * self.grid_step:.0f} %")
        peaks = (f"beside the local maxima of the growth rate whose damping ratio came "
                 f"below {self.near:g}")
        if self.resolution is not None:
            return (f"{head}, refined by {self.refined} speeds to a step of "
                    f"{100 * self.resolution:.2g} % {peaks}")
        if self.refined:
            return f"{head}, refined by {self.refined} speeds {peaks}, which found the onset"
        return (f"{head}; the least-stable damping ratio stayed above {self.near:g} at "
                f"every local maximum of the growth rate, so the grid was not refined")

    def search_dict(self) -> dict:
        """The search's resolution for JSON."""
        return {"evaluations": self.evaluations, "grid_step": self.grid_step,
                "refined": self.refined, "resolution": self.resolution,
                "near_zero_damping": self.near}


def threshold_speed(system_at, speeds, points: int = 8, xtol: float = 1e-7, *,
                    near: float = NEAR_ZERO_DAMPING, resolution: float = SEARCH_RESOLUTION,
                    max_refinements: int = 40) -> ThresholdSpeed:
    """Lowest speed at which the least-stable mode loses its damping.

    The growth rate max Re(s) of the model is evaluated on ``points`` log-spaced speeds of
    the range. Where the growth rate has a local maximum over these speeds with a
    least-stable damping ratio below ``near`` (it comes close to zero), the intervals on
    either side are bisected (in log speed) until they are narrower than ``resolution``,
    so that an unstable band between two grid speeds is not missed. The first interval in
    which the growth rate changes sign is refined by Brent's method on the same growth
    rate, so the result does not depend on the starting grid beyond which interval it
    picks.

    Parameters
    ----------
    system_at : callable
        speed [rad/s] -> RotorBearingSystem (the film evaluated at that speed).
    speeds : (float, float)
        Range of speeds to search [rad/s], 0 < lo < hi.
    points : int
        Speeds of the starting grid (>= 2).
    xtol : float
        Relative tolerance on the threshold speed.
    near : float
        Least-stable damping ratio below which a local maximum of the growth rate is
        refined [-].
    resolution : float
        Relative speed step to refine to [-].
    max_refinements : int
        Largest number of speeds added by the refinement; the resolution reached is stated
        in the result.

    Returns
    -------
    ThresholdSpeed

    Raises
    ------
    SearchRangeError
        When the system is already unstable at the lowest speed of the range.

    Examples
    --------
    The speed at which a system of speed-dependent coefficients becomes unstable:

    >>> def system_at(speed):
    ...     film = FilmCoefficients.isotropic(k_direct=1e6, k_cross=0.5 * 200.0 * speed,
    ...                                       c_direct=200.0)
    ...     return RotorBearingSystem(1.0, film)
    >>> t = threshold_speed(system_at, (100.0, 10000.0))
    >>> round(t.speed, 3), round(t.whirl_ratio, 6)
    (2000.0, 0.5)
    """
    from scipy.optimize import brentq

    lo, hi = (float(v) for v in speeds)
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise InputError(f"speed range must be two finite numbers 0 < lo < hi in rad/s, "
                         f"got {speeds}.")
    if int(points) != points or points < 2:
        raise InputError(f"points must be an integer >= 2, got {points}.")
    count = [0]
    with counter("threshold search", unit="speed") as bar:
        def least(w: float) -> tuple[float, float]:
            """Growth rate [1/s] and damping ratio of the eigenvalue of largest real part."""
            count[0] += 1
            bar.update()
            s = np.linalg.eigvals(np.asarray(system_at(w).model().A))
            top = s[np.argmax(s.real)]
            return float(top.real), float(-top.real / abs(top)) if top != 0 else 0.0

        grid = list(np.geomspace(lo, hi, int(points)))
        values = [least(w) for w in grid]
        if values[0][0] > 0:
            raise SearchRangeError(f"the system is already unstable at the lowest speed "
                             f"{lo * 30 / np.pi:,.6g} rpm (growth rate {values[0][0]:.4g} "
                             f"1/s); start the search lower.")
        step = float(grid[1] / grid[0] - 1)
        for refinement in range(int(max_refinements) + 1):
            g = [v[0] for v in values]
            onset = next((i for i in range(len(g) - 1) if g[i] <= 0 < g[i + 1]), None)
            peaks = _near_zero_peaks(values, len(g) - 1 if onset is None else onset, near)
            beside = {i: [j for j in (i - 1, i) if 0 <= j < len(g) - 1
                          and (onset is None or j < onset)] for i in peaks}
            wide = [(g[i], j) for i in peaks for j in beside[i]
                    if grid[j + 1] / grid[j] - 1 > resolution]
            if not wide or refinement == max_refinements:
                break
            # the interval beside the highest peak (the nearest to instability), the wider
            # of its two
            _, j = max(wide, key=lambda p: (p[0], grid[p[1] + 1] / grid[p[1]]))
            w = float(np.sqrt(grid[j] * grid[j + 1]))
            grid.insert(j + 1, w)
            values.insert(j + 1, least(w))
        steps = [grid[j + 1] / grid[j] - 1 for i in peaks for j in beside[i]]
        search = dict(grid_step=step, resolution=float(max(steps)) if steps else None,
                      near=near, refined=len(grid) - int(points))
        if onset is not None:
            a, b = grid[onset], grid[onset + 1]
            w = brentq(lambda v: least(v)[0], a, b, xtol=xtol * a,
                       rtol=4 * np.finfo(float).eps)
            mode = modal_analysis(system_at(w).model()).least_stable
            return ThresholdSpeed(float(w), mode.damped_freq, mode, (float(a), float(b)),
                                  count[0], **search)
    return ThresholdSpeed(np.nan, np.nan, None, (lo, hi), count[0], stable_range=True,
                          **search)


def _near_zero_peaks(values: list[tuple[float, float]], top: int, near: float) -> list[int]:
    """Indices up to ``top`` of the local maxima of the growth rate (higher than a
    neighbour, not lower than either) whose damping ratio is below ``near``."""
    g = [v[0] for v in values]
    out = []
    for i in range(top + 1):
        below = [g[j] for j in (i - 1, i + 1) if 0 <= j < len(g)]
        if all(g[i] >= b for b in below) and any(g[i] > b for b in below) \
                and values[i][1] < near:
            out.append(i)
    return out
