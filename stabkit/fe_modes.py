"""Complex modes and Campbell diagrams of the finite-element rotor of :mod:`stabkit.fe`.

The modes are the eigenvalues and eigenvectors of the state matrix of
M q'' + (C + Omega G) q' + K q = 0, the rotor on linear bearings (:class:`LinearBearing`)
or constraints; each is labelled forward or backward whirl from the translations of all
nodes.

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of Rotating
   Machines, Cambridge University Press (2010), sections 5.8-5.9: complex modes, whirl
   direction and Campbell diagrams of FE rotors.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .campbell import CampbellDiagram
from .errors import InputError, finite, shown
from .fe import COORDINATES, FERotor, LinearBearing, state_matrix
from .fe_films import RotorOnFilms
from .stability import Mode, damping_ratio
from .threads import one_blas_thread

__all__ = ["FECampbell", "FEMode", "FEModes", "fe_campbell", "fe_rotor_modes", "modes_on_films",
           "state_space_modes",
           "structure_modes"]

_RPM = 30 / np.pi


def fe_rotor_modes(rotor: FERotor, speed: float = 0.0, bearings: Sequence[LinearBearing] = (),
                   pinned: Sequence[int] = (), clamped: Sequence[int] = (),
                   count: int | None = None) -> FEModes:
    """Complex modes at shaft speed ``speed`` [rad/s].

    Without bearings or constraints the rotor is free-free: its first modes are the
    rigid-body ones, at (numerically) zero frequency at rest; at speed the forward
    conical one becomes the nutation at Omega I_p / I_d of the rigid rotor.

    Parameters
    ----------
    rotor : FERotor
        The rotor.
    speed : float
        Shaft speed Omega [rad/s].
    bearings : sequence of LinearBearing
        Springs and dampers at nodes.
    pinned : sequence of int
        Nodes whose translations are fixed (rotations free).
    clamped : sequence of int
        Nodes with all four coordinates fixed.
    count : int, optional
        Keep only the ``count`` oscillating modes of lowest natural frequency (as a Campbell
        diagram does); every mode by default.

    Returns
    -------
    FEModes
        Modes with Im(s) >= 0 in order of natural frequency |s|.
    """
    omega = finite("speed", speed, "rad/s")
    m, free, bearing_nodes = rotor.supported(bearings, pinned, clamped)
    return structure_modes(rotor, omega, m.M, m.C + omega * m.G, m.K, free, bearing_nodes,
                           rotor.node_indices(pinned, "pinned"),
                           rotor.node_indices(clamped, "clamped"), count)


def fe_campbell(rotor: FERotor, speeds, bearings: Sequence[LinearBearing] | Callable = (),
                pinned: Sequence[int] = (), clamped: Sequence[int] = (),
                count: int = 8) -> FECampbell:
    """The ``count`` oscillating modes of lowest natural frequency at each speed.

    Parameters
    ----------
    rotor : FERotor
        The rotor.
    speeds : array_like
        Increasing, non-negative speeds [rad/s].
    bearings : sequence of LinearBearing, or callable
        Springs and dampers, as for :func:`fe_rotor_modes`, or a function speed [rad/s] ->
        bearings for films that change with speed.
    pinned, clamped
        Constraints, as for :func:`fe_rotor_modes`.
    count : int
        Number of modes kept at each speed (NaN where fewer oscillate).

    Returns
    -------
    FECampbell
    """
    w = np.asarray(speeds, dtype=float)
    if w.ndim != 1 or w.size < 2 or not np.all(np.isfinite(w)) or np.any(w < 0) \
            or np.any(np.diff(w) <= 0):
        raise InputError("speeds must be at least two finite, non-negative, increasing "
                         "values [rad/s].")
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < 1:
        raise InputError(f"count must be a positive integer, got {shown(count)}.")
    with one_blas_thread():             # entered once for the loop
        if callable(bearings):
            modes = [fe_rotor_modes(rotor, speed, bearings(speed), pinned, clamped, count)
                     for speed in w]
        else:                           # the same matrices at every speed
            m, free, bearing_nodes = rotor.supported(bearings, pinned, clamped)
            modes = [structure_modes(rotor, speed, m.M, m.C + speed * m.G, m.K, free,
                                     bearing_nodes, count=count) for speed in w]
    return FECampbell.from_modes(w, modes, count)


def structure_modes(rotor: FERotor, speed: float, M, D, K, free=None,
                    bearing_nodes: tuple[int, ...] = (), pinned: tuple[int, ...] = (),
                    clamped: tuple[int, ...] = (), count: int | None = None) -> FEModes:
    """Complex modes of M q'' + D q' + K q = 0 for a rotor's structure.

    Parameters
    ----------
    rotor : FERotor
        The rotor, whose coordinates come first in q (the shapes are of those).
    speed : float
        Shaft speed [rad/s] (recorded; D holds C + Omega G).
    M, D, K : ndarray (n, n)
        Matrices of the rotor (n = rotor.n_dof) or of the rotor and further bodies after
        its coordinates, such as floating bushes (n > rotor.n_dof), bearings included.
    free : ndarray of int, optional
        The coordinates not held at zero; all by default.
    bearing_nodes, pinned, clamped : tuple of int
        The supports, recorded in the result.
    count : int, optional
        Keep only the ``count`` oscillating modes of lowest natural frequency; every mode
        by default.

    Returns
    -------
    FEModes
        Modes with Im(s) >= 0 in order of natural frequency |s|.
    """
    n = M.shape[0]
    free = np.arange(n) if free is None else np.asarray(free)
    sub = np.ix_(free, free)
    Mf, Df, Kf = M[sub], D[sub], K[sub]
    with one_blas_thread():             # small dense problems: one thread is fastest
        A = state_matrix(Mf, Df, Kf)
        V = None
        if count is None:
            w, V = np.linalg.eig(A)
        else:                           # the few vectors kept from their eigenvalues
            w = np.linalg.eigvals(A)
            if _repeated(w, _kept(w, count)[0]):     # no one vector: as eig chooses
                w, V = np.linalg.eig(A)
        keep, tol = _kept(w, count)
        shapes = np.zeros((keep.size, n), dtype=complex)
        shapes[:, free] = (V[:free.size, keep].T if V is not None else
                           [_null_vector(Mf, Df, Kf, w[k]) for k in keep])
    names = [f"n{j}_{c}" for j in range(rotor.n_nodes) for c in "xy"]
    modes = [_fe_mode(complex(w[k]), q[:rotor.n_dof].reshape(-1, 4), tol, names)
             for k, q in zip(keep, shapes, strict=True)]
    return FEModes(rotor, speed, modes, w, bearing_nodes, pinned, clamped)


def _null_vector(M: np.ndarray, D: np.ndarray, K: np.ndarray, s: complex) -> np.ndarray:
    """q with (s^2 M + s D + K) q = 0 at an eigenvalue s [rad/s] of the structure: two
    steps of inverse iteration (s is exact to round-off, so each step multiplies the other
    modes' parts by |s - s_true| / |s_j - s|, far below round-off)."""
    Q = (s * s) * M + s * D + K
    lu = sla.lu_factor(Q, check_finite=False)
    q = sla.lu_solve(lu, np.linspace(1.0, 2.0, Q.shape[0]), check_finite=False)
    q = sla.lu_solve(lu, q / np.abs(q).max(), check_finite=False)
    return q / np.abs(q).max()


def _repeated(w: np.ndarray, keep: np.ndarray) -> bool:
    """True when an eigenvalue of ``keep`` lies within 1e-6 of its size of another one
    (a repeated eigenvalue, such as a whirl pair at rest, or too close for
    :func:`_null_vector`)."""
    for k in keep:
        d = np.abs(w - w[k])
        d[k] = np.inf
        if d.min() <= 1e-6 * abs(w[k]):
            return True
    return False


def _kept(w: np.ndarray, count: int | None) -> tuple[np.ndarray, float]:
    """Indices of the eigenvalues with Im(s) >= 0 in order of |s| (only the first
    ``count`` oscillating ones when given), and the tolerance on Im(s) [rad/s] below which
    a mode does not oscillate."""
    tol = 1e-12 * max(np.abs(w).max(), 1.0)
    keep = np.flatnonzero(w.imag >= -tol)
    keep = keep[np.lexsort((np.abs(w[keep].imag), np.abs(w[keep])))]
    if count is not None:
        keep = keep[np.abs(w[keep].imag) > tol][:count]
    return keep, tol


def _whirl(shape: np.ndarray) -> str:
    """Forward or backward from the translations (x, y) of all nodes."""
    x, y = shape[:, 0], shape[:, 1]
    fwd, bwd = np.sum(np.abs(x + 1j * y) ** 2), np.sum(np.abs(x - 1j * y) ** 2)
    return "forward" if fwd >= bwd else "backward"


def _fe_mode(s: complex, shape: np.ndarray, tol: float, names: list[str]) -> FEMode:
    """An FEMode from an eigenvalue and its displacement amplitudes (n_nodes, 4);
    ``names`` label the translations (x, y) of the nodes in order."""
    is_real = abs(s.imag) <= tol
    if is_real:
        s = complex(s.real, 0.0)
    trans = shape[:, :2]
    big = trans.flat[np.argmax(np.abs(trans))]
    shape = shape / (big if abs(big) > 0 else 1.0)
    whirl = "none" if is_real else _whirl(shape)
    amps = dict(zip(names, shape[:, :2].ravel().tolist(), strict=True))
    logdec = np.inf if is_real else float(-2 * np.pi * s.real / s.imag)
    mode = Mode(s, abs(s), abs(s.imag), float(damping_ratio(s)), logdec, whirl, amps)
    return FEMode(mode, shape)


@dataclass(frozen=True, eq=False)
class FEMode:
    """One mode of the FE rotor.

    Attributes
    ----------
    mode : Mode
        Eigenvalue, frequencies, damping and whirl (from the translations of all nodes).
    shape : ndarray (n_nodes, 4), complex
        Amplitudes of (x, y, theta_x, theta_y) at each node, scaled so that the largest
        translation is 1.
    """

    mode: Mode
    shape: np.ndarray

    @property
    def frequency(self) -> float:
        """Damped natural frequency [Hz]."""
        return self.mode.damped_freq / (2 * np.pi)

    def deflection(self) -> np.ndarray:
        """Real deflection of the dominant whirl component at each node [-].

        (x + i y) for a forward mode, (x - i y) for a backward one, phase-aligned to its
        largest value and normalised to 1 there.
        """
        x, y = self.shape[:, 0], self.shape[:, 1]
        w = x - 1j * y if self.mode.whirl == "backward" else x + 1j * y
        return (w / w[np.argmax(np.abs(w))]).real


@dataclass(frozen=True, eq=False)
class FEModes:
    """Modes of an FE rotor at one speed.

    Attributes
    ----------
    rotor : FERotor
        The rotor.
    speed : float
        Shaft speed [rad/s].
    modes : list of FEMode
        Modes with Im(s) >= 0, in order of natural frequency |s| (heavily damped modes,
        such as the high modes under stiffness-proportional damping, come late); only the
        lowest oscillating ones when built with a ``count``.
    eigenvalues : ndarray
        Every eigenvalue of the state matrix, conjugates included [rad/s].
    bearing_nodes, pinned, clamped : tuple of int
        The supports used.
    """

    rotor: FERotor
    speed: float
    modes: list[FEMode]
    eigenvalues: np.ndarray
    bearing_nodes: tuple[int, ...] = ()
    pinned: tuple[int, ...] = ()
    clamped: tuple[int, ...] = ()

    @property
    def frequencies(self) -> np.ndarray:
        """Damped natural frequencies of :attr:`modes` [Hz]."""
        return np.array([m.frequency for m in self.modes])

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        return {"speed": self.speed, "bearing_nodes": list(self.bearing_nodes),
                "pinned": list(self.pinned), "clamped": list(self.clamped),
                "modes": [m.mode.to_dict() for m in self.modes]}

    def plot(self, ax=None, count: int = 4, skip_rigid: bool = True):
        """Mode shapes along the shaft (:meth:`FEMode.deflection` at the nodes).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; a new figure by default.
        count : int
            Largest number of modes drawn.
        skip_rigid : bool
            Leave out the modes below 1e-6 of the highest frequency (rigid-body modes of a
            free-free rotor).

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6.5, 4))
        z = self.rotor.shaft.nodes * 1e3
        top = max((m.mode.natural_freq for m in self.modes), default=0.0)
        modes = [m for m in self.modes
                 if not skip_rigid or m.mode.natural_freq > 1e-6 * top][:count]
        styles, markers = ["-", "--", "-.", ":"], ["o", "s", "^", "v", "D", "x"]
        for k, m in enumerate(modes):
            ax.plot(z, m.deflection(), color="k", ls=styles[k % 4], marker=markers[k % 6],
                    ms=3, label=f"{m.frequency:.4g} Hz, {m.mode.whirl}, "
                                f"ζ={m.mode.damping_ratio:.3g}")
        marks = [("bearings", self.bearing_nodes, "^"), ("pinned", self.pinned, "^"),
                 ("clamped", self.clamped, "s")]
        for label, nodes, marker in marks:
            if nodes:
                ax.plot(z[list(nodes)], np.zeros(len(nodes)), marker, color="0.4", ms=9,
                        ls="none", label=label)
        if self.rotor.disks:
            dz = z[[d.node for d in self.rotor.disks]]
            ax.plot(dz, np.zeros(dz.size), "|", color="k", ms=25, mew=3, ls="none",
                    label="disks")
        ax.axhline(0, color="0.6", lw=0.8)
        ax.set_xlabel("axial position z [mm]")
        ax.set_ylabel("normalised deflection [-]")
        ax.set_title(f"FE rotor modes at {self.speed * _RPM:.6g} rpm")
        ax.legend(fontsize=7)
        return ax


@dataclass(frozen=True, eq=False)
class FECampbell:
    """The lowest oscillating modes of an FE rotor against speed.

    Attributes
    ----------
    speeds : ndarray (n,)
        Speeds [rad/s].
    eigenvalues : ndarray (n, m), complex
        Eigenvalues with Im(s) > 0 of lowest |s| at each speed, in that order (NaN where
        fewer modes oscillate) [rad/s].
    whirl : ndarray (n, m) of str
        "forward" or "backward" for each ("none" in the NaN places).
    """

    speeds: np.ndarray
    eigenvalues: np.ndarray
    whirl: np.ndarray

    @classmethod
    def from_modes(cls, speeds, modes: Sequence[FEModes], count: int = 8) -> FECampbell:
        """The ``count`` oscillating modes of lowest natural frequency of each FEModes
        (which need hold no more: see the ``count`` of :func:`structure_modes`).

        Parameters
        ----------
        speeds : ndarray (n,)
            Speeds [rad/s].
        modes : sequence of FEModes
            The modes at each speed.
        count : int
            Modes kept at each speed (NaN where fewer oscillate).
        """
        s = np.full((len(speeds), count), np.nan + 0j)
        whirl = np.full((len(speeds), count), "none", dtype=object)
        for i, at in enumerate(modes):
            osc = [m for m in at.modes if m.mode.whirl != "none"][:count]
            s[i, :len(osc)] = [m.mode.eigenvalue for m in osc]
            whirl[i, :len(osc)] = [m.mode.whirl for m in osc]
        return cls(np.asarray(speeds, dtype=float), s, whirl)

    @property
    def frequencies(self) -> np.ndarray:
        """Damped natural frequencies [Hz]."""
        return self.eigenvalues.imag / (2 * np.pi)

    @property
    def diagram(self) -> CampbellDiagram:
        """The same data as a :class:`~stabkit.campbell.CampbellDiagram` (coloured by
        damping, root locus)."""
        return CampbellDiagram(self.speeds, self.eigenvalues)

    def critical_speeds(self, whirl: str = "forward",
                        damping_ratio_max: float | None = None) -> np.ndarray:
        """Speeds at which a mode's damped frequency equals the speed (1x) [rad/s].

        Found by linear interpolation between the speeds where f - Omega changes sign, on a
        mode of the given whirl at both ends of the interval.

        Parameters
        ----------
        whirl : {"forward", "backward"}
            Whirl direction of the modes.
        damping_ratio_max : float, optional
            Keep only crossings of modes whose damping ratio is below this at both ends
            (e.g. 0.2: an amplification factor 1 / (2 zeta) of at least 2.5, below which
            API 684 counts a mode as critically damped); all by default.
        """
        if whirl not in ("forward", "backward"):
            raise InputError(f"whirl must be 'forward' or 'backward', got {whirl!r}.")
        d = self.eigenvalues.imag - self.speeds[:, None]
        same = (self.whirl[:-1] == whirl) & (self.whirl[1:] == whirl)
        if damping_ratio_max is not None:
            zeta = -self.eigenvalues.real / np.abs(self.eigenvalues)
            light = np.where(np.isfinite(zeta), zeta, np.inf) < damping_ratio_max
            same &= light[:-1] & light[1:]
        i, k = np.nonzero(same & (np.sign(d[:-1]) != np.sign(d[1:])))
        w0, w1 = self.speeds[i], self.speeds[i + 1]
        return np.sort(w0 - d[i, k] * (w1 - w0) / (d[i + 1, k] - d[i, k]))

    def to_dict(self) -> dict:
        """Plain-Python form for JSON; a frequency is None where fewer modes oscillate (its
        whirl is "none")."""
        f = self.frequencies
        return {"speeds_rpm": (self.speeds * _RPM).tolist(),
                "frequencies_Hz": np.where(np.isfinite(f), f, None).tolist(),
                "whirl": self.whirl.tolist(),
                "critical_speeds_rpm": (self.critical_speeds() * _RPM).tolist()}

    def plot(self, ax=None):
        """Frequencies against speed: forward whirl solid triangles up, backward open
        triangles down, the 1x line and the forward critical speeds.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6.5, 4.5))
        rpm = self.speeds * _RPM
        f = self.frequencies
        for k in range(f.shape[1]):
            ax.plot(rpm, f[:, k], color="0.7", lw=0.8, zorder=1)
        x = np.broadcast_to(rpm[:, None], f.shape)
        fwd, bwd = self.whirl == "forward", self.whirl == "backward"
        ax.plot(x[fwd], f[fwd], "^", color="k", ms=4, ls="none", label="forward whirl")
        ax.plot(x[bwd], f[bwd], "v", mfc="none", color="k", ms=4, ls="none",
                label="backward whirl")
        ax.plot(rpm, rpm / 60, "k--", lw=0.8, label="1x")
        crit = self.critical_speeds()
        if crit.size:
            ax.plot(crit * _RPM, crit / (2 * np.pi), "o", mfc="none", color="k", ms=9,
                    ls="none", label="critical speeds (forward)")
        ax.set_ylim(0, 1.1 * np.nanmax(f) if np.isfinite(f).any() else 1.0)
        ax.set_xlabel("speed [rpm]")
        ax.set_ylabel("damped natural frequency [Hz]")
        ax.set_title("Campbell diagram of the FE rotor")
        ax.legend(fontsize=8, loc="upper left")
        return ax


def modes_on_films(system: RotorOnFilms, count: int | None = None) -> FEModes:
    """Modes of the linear model of a rotor on its films: the rotor (and its bushes on their
    supports) on the films' eight coefficients at the static equilibrium
    (:func:`structure_modes`; without bushes the same as :func:`fe_rotor_modes` on
    :meth:`RotorOnFilms.linear_bearings`).

    Parameters
    ----------
    system : RotorOnFilms
        The rotor on its films at one speed.
    count : int, optional
        Keep only the ``count`` oscillating modes of lowest natural frequency; every mode
        by default.

    Returns
    -------
    FEModes
    """
    return structure_modes(system.rotor, system.speed, *system.linear_matrices,
                           bearing_nodes=system.bearing_nodes, count=count)


def state_space_modes(rotor: FERotor, speed: float, model, bearing_nodes: tuple[int, ...] = (),
                      count: int | None = None) -> FEModes:
    """Modes of a python-control model of the FE rotor whose states include the rotor's
    displacements (``rotor_n<j>_x`` ... ``rotor_n<j>_theta_y``, the full model of
    :func:`stabkit.models.fe_rotor_bearing_model`), with the shapes of those.

    For films whose coefficients depend on frequency (a fitted gas-film impedance, whose
    states join the model) there are no constant M, C, K: the eigenvalues of the state
    matrix hold at every frequency, and each mode's shape is the rotor part of its
    eigenvector. The film's own states add real (relaxation) eigenvalues, kept as modes
    that do not whirl.

    Parameters
    ----------
    rotor : FERotor
        The rotor of the model.
    speed : float
        Shaft speed [rad/s] (recorded).
    model : control.StateSpace
        The model, with the rotor's displacement states by name.
    bearing_nodes : tuple of int
        The bearing nodes, recorded in the result.
    count : int, optional
        Keep only the ``count`` oscillating modes of lowest natural frequency; every mode
        by default.

    Returns
    -------
    FEModes
        Modes with Im(s) >= 0 in order of natural frequency |s|.
    """
    labels = list(model.state_labels)
    try:
        rows = [labels.index(f"rotor_n{j}_{c}") for j in range(rotor.n_nodes)
                for c in COORDINATES]
    except ValueError:
        raise InputError("the model has no rotor displacement states by name (a modal "
                         "reduction hides them): build it with modal=None.") from None
    with one_blas_thread():
        w, V = np.linalg.eig(np.asarray(model.A, dtype=float))
    keep, tol = _kept(w, count)
    names = [f"n{j}_{c}" for j in range(rotor.n_nodes) for c in "xy"]
    modes = [_fe_mode(complex(w[k]), V[rows, k].reshape(-1, 4), tol, names) for k in keep]
    return FEModes(rotor, speed, modes, w, tuple(bearing_nodes), (), ())
