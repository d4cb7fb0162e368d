"""The state matrix of a rotor on a flexible, damped support, affine in the support.

The python-control model of rotor, film, bush and support is built once; its state matrix
is affine in the support stiffness and damping,

    A(k_e, c_e) = A0 + k_e A1 + c_e A2,

which the model with its support cut open gives exactly: A0 is its state matrix, A1 and A2
close its loop with a support of unit stiffness and of unit damping. For an isotropic film
and support the state matrix commutes with the rotation of every (x, y) pair, and the whirl
coordinate z = x + i y reduces it to a complex 4x4 matrix A_c whose spectrum and its
conjugate make the real 8x8 one. Since k_e and c_e enter only the bush row of A_c, its
characteristic polynomial is affine as well,

    p(s) = p0(s) + k_e p1(s) + c_e p2(s),

so many supports are one batched quartic solve (:func:`stabkit.roots.monic_roots`).
Anisotropic systems fall back to batched eigenvalues of the 8x8 matrices. Maps, root loci
and the support optimiser evaluate supports through this structure.

References
----------
.. [1] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, section 3.1, eq. 17 and
   Fig. 4 (seed 002).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..roots import BLOCK_SIZE, damping_ratio, monic_roots
from .blocks import support_block
from .point_mass import RotorBearingSystem

__all__ = ["AffineSupportModel", "whirl_polynomials"]


@dataclass(frozen=True)
class AffineSupportModel:
    """State matrix of a rotor-film-bush-support model as an affine function of (k_e, c_e).

    Build it with :meth:`from_system`; evaluate many supports at once with
    :meth:`eigenvalues` or :meth:`least_stable_damping`.

    Attributes
    ----------
    A0, A1, A2 : ndarray
        A(k_e, c_e) = A0 + k_e A1 + c_e A2 (k_e [N/m], c_e [N s/m]).
    state_labels : list of str
        State names of the python-control model.
    whirl_poly : ndarray or None
        (3, 5) complex coefficients of p0, p1, p2 (highest power first) of the whirl
        polynomial when the system is isotropic, else None.
    """

    A0: np.ndarray
    A1: np.ndarray
    A2: np.ndarray
    state_labels: list[str]
    whirl_poly: np.ndarray | None = field(default=None)

    @classmethod
    def from_system(cls, system: RotorBearingSystem) -> "AffineSupportModel":
        """Extract the affine structure from the model of ``system`` with its support cut
        open (:meth:`RotorBearingSystem.open_support_model`).

        A0 is its state matrix. A support block is static (force D_S times the bush
        motion) and the bush motion does not feed through from the support force, so the
        support closes the loop exactly as A0 + B_o D_S C_o: A1 and A2 are B_o D_S C_o for
        the support blocks of unit stiffness and of unit damping.

        Parameters
        ----------
        system : RotorBearingSystem
            A system with a bush; its own support values are not used.

        Raises
        ------
        InputError
            If the system is rigidly supported.
        """
        if system.rigid_support:
            raise InputError("an iso-damping map needs a bush and support, the system is "
                             "rigidly mounted.")
        plant = system.open_support_model()
        A0 = np.asarray(plant.A, dtype=float)
        A1, A2 = (plant.B @ support_block(k, c).D @ plant.C for k, c in ((1.0, 0.0),
                                                                         (0.0, 1.0)))
        labels = list(plant.state_labels)
        return cls(A0, A1, A2, labels, whirl_polynomials(labels, (A0, A1, A2)))

    @property
    def isotropic(self) -> bool:
        """True when the whirl-coordinate reduction applies."""
        return self.whirl_poly is not None

    def state_matrix(self, k_e: float, c_e: float) -> np.ndarray:
        """State matrix A0 + k_e A1 + c_e A2 of one support.

        Parameters
        ----------
        k_e, c_e : float
            Support stiffness [N/m] and damping [N s/m].

        Returns
        -------
        ndarray, shape (8, 8)
            State matrix [1/s, 1/s^2] in the order of :attr:`state_labels`.
        """
        return self.A0 + k_e * self.A1 + c_e * self.A2

    def eigenvalues(self, k_e, c_e) -> np.ndarray:
        """Eigenvalues for arrays of supports.

        Parameters
        ----------
        k_e, c_e : array_like
            Support stiffness [N/m] and damping [N s/m], broadcast together.

        Returns
        -------
        ndarray, shape (..., 8)
            All eigenvalues [rad/s] (for an isotropic system: the four roots of the whirl
            polynomial followed by their conjugates).
        """
        k, c = np.broadcast_arrays(np.asarray(k_e, float), np.asarray(c_e, float))
        shape = k.shape
        k, c = k.ravel(), c.ravel()
        if self.isotropic:
            r = self._whirl_roots(k, c).T
            w = np.concatenate([r, r.conj()], axis=1)
        else:
            A = (self.A0[None] + k[:, None, None] * self.A1[None]
                 + c[:, None, None] * self.A2[None])
            w = np.linalg.eigvals(A)
        return w.reshape(shape + (w.shape[-1],))

    def least_stable_damping(self, k_e, c_e) -> np.ndarray:
        """Least-stable damping ratio min(-Re s/|s|) for arrays of supports [-]."""
        k, c = np.broadcast_arrays(np.asarray(k_e, float), np.asarray(c_e, float))
        if self.isotropic:
            # block by block: the coefficients, roots and damping of a block stay in cache
            k, c, shape = k.ravel(), c.ravel(), k.shape
            zeta = np.empty(k.shape)
            for start in range(0, k.size, BLOCK_SIZE):
                b = slice(start, start + BLOCK_SIZE)
                zeta[b] = damping_ratio(self._whirl_roots(k[b], c[b])).min(axis=0)
            return zeta.reshape(shape)
        return damping_ratio(self.eigenvalues(k, c)).min(axis=-1)

    def _whirl_roots(self, k: np.ndarray, c: np.ndarray) -> np.ndarray:
        """Roots (n, N) of the whirl polynomial for supports k [N/m], c [N s/m] of shape (N,).

        p0 is monic and p1, p2 have a lower degree, so every support's polynomial is monic:
        the rows below the leading 1 go to the root kernel as they are.
        """
        p0, p1, p2 = (w[1:, None] for w in self.whirl_poly)
        return monic_roots(p0 + k * p1 + c * p2)


def whirl_polynomials(labels: list[str], mats: tuple[np.ndarray, ...]) -> np.ndarray | None:
    """Whirl-coordinate characteristic polynomials of (A0, A1, A2), or None if anisotropic.

    A block [[a, b], [-b, a]] acting on (x, y) is multiplication by a - i b acting on
    z = x + i y, so A_c = A[x, x] - i A[x, y] over the x- and y-type states. p0 is the
    characteristic polynomial det(s I - A_c) of A0 (monic); p1 and p2 are differences of
    two monic ones (leading coefficient exactly 0).
    """
    index = {n: i for i, n in enumerate(labels)}
    xs = [i for n, i in index.items() if n.endswith("x") and n[:-1] + "y" in index]
    ys = [index[labels[i][:-1] + "y"] for i in xs]
    if 2 * len(xs) != len(labels):
        return None
    blocks = []
    for A in mats:
        axx, axy = A[np.ix_(xs, xs)], A[np.ix_(xs, ys)]
        ayx, ayy = A[np.ix_(ys, xs)], A[np.ix_(ys, ys)]
        scale = max(np.abs(A).max(), 1e-300)
        if not (np.allclose(axx, ayy, atol=1e-12 * scale)
                and np.allclose(axy, -ayx, atol=1e-12 * scale)):
            return None
        blocks.append(axx - 1j * axy)
    c0 = np.poly(blocks[0])
    c1 = np.poly(blocks[0] + blocks[1]) - c0
    c2 = np.poly(blocks[0] + blocks[2]) - c0
    return np.array([c0, c1, c2])
