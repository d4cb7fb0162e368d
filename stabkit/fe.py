"""Finite-element rotor: Timoshenko shaft elements, rigid disks and bearings at nodes.

Coordinates
-----------
The shaft runs along z with nodes j = 0, 1, ..., N (numbered from 0) at axial positions
z_0 < z_1 < ... < z_N [m]. Each node has four degrees of freedom, in this order,

    q_j = (x_j, y_j, theta_x_j, theta_y_j),

the translations x, y [m] and the small rotations theta_x, theta_y [rad] about the x and y
axes, as for the rigid rotor of :mod:`stabkit.rotor`: the shaft turns from x towards y, a
rigid section moves by u(z) = x + z theta_y, v(z) = y - z theta_x, so the slopes of the
deflected shaft are du/dz = theta_y and dv/dz = -theta_x. The global vector is node-major,
q = (q_0, q_1, ..., q_N), index 4 j + k.

Equations of motion
-------------------
At shaft speed Omega [rad/s]

    M q'' + (C + Omega G) q' + K q = f,

with M, K the mass and stiffness of shaft and disks, G the (skew-symmetric) gyroscopic
matrix, C = alpha M + beta K proportional (Rayleigh) damping, and f the applied forces: the
film force at a bearing f = -K_b q - C_b q' (the convention of
:mod:`stabkit.film.coefficients`), unbalance, weight. With this sign forward whirl
(x -> y) stiffens with speed, as in :mod:`stabkit.rotor`.

Shaft elements
--------------
Each bending plane is a Timoshenko beam: in the xz plane the deflection w = x and the
section rotation psi = theta_y, in the yz plane w = y and psi = -theta_x. The element of
length L has cubic deflection and quadratic rotation shape functions that satisfy the
homogeneous Timoshenko equations ("interdependent interpolation"), which gives the
classical stiffness, translational-mass and rotary-inertia matrices with the shear parameter

    Phi = 12 E I / (kappa G A L^2),

kappa the shear coefficient of a (hollow) circular section (Cowper 1966). Phi = 0 and no
rotary inertia give the Euler-Bernoulli element (``shear_deformation=False,
rotary_inertia=False``). The gyroscopic matrix of the spinning element is that of its rotary
inertia with the polar density rho I_p = 2 rho I. Disks are rigid: mass m on both
translations, diametral inertia I_d on both rotations, polar inertia I_p in G.

Supports, models
----------------
Bearings are linear springs and dampers at nodes (:class:`LinearBearing`, from
:class:`~stabkit.film.coefficients.FilmCoefficients` or 2x2 matrices); ``pinned`` nodes
have their translations fixed, ``clamped`` nodes all four coordinates.
The matrices are those of the hardware: :func:`stabkit.models.fe_rotor_model` is the
rotor as a python-control block with the forces at chosen nodes as inputs and their motions
as outputs, optionally reduced (Craig-Bampton), :func:`stabkit.models.fe_rotor_bearing_model`
joins it to the film, bush and support blocks at each bearing, and :mod:`stabkit.fe_modes`
gives the rotor's complex modes and Campbell diagram.

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of Rotating
   Machines, Cambridge University Press (2010), ch. 5: finite-element rotor models
   (Timoshenko shaft elements, disks, gyroscopic matrices, proportional damping) and the
   worked examples of section 5.9.
.. [2] H. D. Nelson, "A finite rotating shaft element using Timoshenko beam theory",
   J. Mech. Des. 102 (1980) 793-803.
.. [3] J. S. Przemieniecki, Theory of Matrix Structural Analysis, McGraw-Hill (1968):
   stiffness and consistent mass of the beam element with shear deformation and rotary
   inertia.
.. [4] Z. Friedman, J. B. Kosmatka, "An improved two-node Timoshenko beam finite element",
   Comput. Struct. 47 (1993) 473-481: the shape functions behind these matrices.
.. [5] G. R. Cowper, "The shear coefficient in Timoshenko's beam theory", J. Appl. Mech. 33
   (1966) 335-340.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .errors import InputError, finite, matrix2, shown
from .errors import positive as _positive
from .film.coefficients import FilmCoefficients

__all__ = ["COORDINATES", "STEEL", "Disk", "FEMatrices", "FERotor", "LinearBearing",
           "Material", "Shaft", "Unbalance", "beam_element", "cowper_shear_coefficient",
           "node_index", "plane_indices", "state_matrix"]

#: The coordinates of a node, in their order in the global vector.
COORDINATES = ("x", "y", "theta_x", "theta_y")
_GRAVITY = 9.80665


@dataclass(frozen=True)
class Material:
    """Isotropic, linearly elastic material of a shaft.

    Parameters
    ----------
    youngs_modulus : float
        Young's modulus E [Pa].
    density : float
        Density rho [kg/m^3].
    shear_modulus : float, optional
        Shear modulus G [Pa]; give it or ``poisson_ratio``.
    poisson_ratio : float, optional
        Poisson's ratio nu [-], in (-1, 0.5); G = E / (2 (1 + nu)).

    Examples
    --------
    >>> from stabkit.fe import Material
    >>> round(Material(211e9, 7810, shear_modulus=81.2e9).poisson_ratio, 4)
    0.2993
    """

    youngs_modulus: float
    density: float
    shear_modulus: float | None = None
    poisson_ratio: float | None = None

    def __post_init__(self) -> None:
        E = _positive("Young's modulus", self.youngs_modulus, "Pa")
        object.__setattr__(self, "youngs_modulus", E)
        object.__setattr__(self, "density", _positive("density", self.density, "kg/m^3"))
        if (self.shear_modulus is None) == (self.poisson_ratio is None):
            raise InputError("give the material's shear modulus or its Poisson's ratio "
                             "(one of them).")
        if self.shear_modulus is not None:
            G = _positive("shear modulus", self.shear_modulus, "Pa")
            nu = E / (2 * G) - 1
        else:
            nu = finite("Poisson's ratio", self.poisson_ratio, "-")
            G = E / (2 * (1 + nu))
        if not -1 < nu < 0.5:
            raise InputError(f"Poisson's ratio must lie in (-1, 0.5), got {nu:.6g} (from "
                             f"E = {E:.6g} Pa and G = {G:.6g} Pa).")
        object.__setattr__(self, "shear_modulus", float(G))
        object.__setattr__(self, "poisson_ratio", float(nu))


STEEL = Material(211e9, 7810.0, shear_modulus=81.2e9)
"""The steel of Friswell et al. (2010), section 5.9: E = 211 GPa, G = 81.2 GPa,
rho = 7810 kg/m^3."""


def _per_element(name: str, value, n: int) -> np.ndarray:
    """One finite value per element from a scalar or an array of length n."""
    a = np.broadcast_to(np.asarray(value, dtype=float), (n,)) if np.ndim(value) == 0 \
        else np.asarray(value, dtype=float)
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise InputError(f"{name} must be a finite number or one per element ({n}), got "
                         f"{shown(value)}.")
    return a.copy()


def cowper_shear_coefficient(poisson_ratio, diameter_ratio) -> np.ndarray:
    """Shear coefficient kappa of a hollow circular section (Cowper 1966) [-].

    kappa = 6 (1 + nu) (1 + a^2)^2 / ((7 + 6 nu) (1 + a^2)^2 + (20 + 12 nu) a^2),
    a = d_i / d_o; 6 (1 + nu) / (7 + 6 nu) for a solid section.

    Parameters
    ----------
    poisson_ratio : float or ndarray
        nu [-].
    diameter_ratio : float or ndarray
        Inner over outer diameter d_i / d_o [-].

    References
    ----------
    .. [1] G. R. Cowper, J. Appl. Mech. 33 (1966) 335-340, table 1 (thin-walled and solid
       circular tubes).
    """
    nu, a2 = np.asarray(poisson_ratio, float), np.asarray(diameter_ratio, float) ** 2
    r = (1 + a2) ** 2
    return 6 * (1 + nu) * r / ((7 + 6 * nu) * r + (20 + 12 * nu) * a2)


@dataclass(frozen=True, eq=False)
class Shaft:
    """Shaft of beam elements between consecutive nodes.

    Parameters
    ----------
    nodes : array_like (N + 1,)
        Axial positions of the nodes z_0 < ... < z_N [m]; element e joins nodes e and e + 1.
    outer_diameter : float or array_like (N,)
        Outer diameter of each element [m].
    inner_diameter : float or array_like (N,)
        Inner (bore) diameter of each element [m], 0 for a solid shaft.
    material : Material or sequence of Material
        One material for the shaft or one per element; :data:`STEEL` by default.
    shear_deformation : bool
        Timoshenko shear flexibility (shear parameter Phi); False for Euler-Bernoulli
        bending.
    rotary_inertia : bool
        Rotary inertia of the sections and their gyroscopic coupling; False for the
        Euler-Bernoulli (translational mass only) element.

    Examples
    --------
    >>> shaft = Shaft.uniform(0.7, 0.03, 6)
    >>> shaft.n_elements, round(shaft.mass, 4)
    (6, 3.8644)
    """

    nodes: np.ndarray
    outer_diameter: np.ndarray
    inner_diameter: np.ndarray = 0.0
    material: Material | tuple[Material, ...] = STEEL
    shear_deformation: bool = True
    rotary_inertia: bool = True

    def __post_init__(self) -> None:
        z = np.asarray(self.nodes, dtype=float)
        if z.ndim != 1 or z.size < 2 or not np.all(np.isfinite(z)):
            raise InputError(f"shaft nodes must be at least two finite axial positions [m], "
                             f"got {shown(self.nodes)}.")
        if np.any(np.diff(z) <= 0):
            raise InputError("shaft nodes must be strictly increasing axial positions [m].")
        n = z.size - 1
        do = _per_element("outer diameter", self.outer_diameter, n)
        di = _per_element("inner diameter", self.inner_diameter, n)
        if np.any(do <= 0):
            raise InputError(f"outer diameters must be positive [m], got {do.min():.6g} m.")
        if np.any(di < 0) or np.any(di >= do):
            raise InputError("inner diameters must lie in [0, outer diameter) [m].")
        materials = (self.material,) * n if isinstance(self.material, Material) \
            else tuple(self.material)
        if len(materials) != n or not all(isinstance(m, Material) for m in materials):
            raise InputError(f"material must be a Material or one Material per element "
                             f"({n}).")
        for name, value in (("nodes", z), ("outer_diameter", do), ("inner_diameter", di),
                            ("material", materials)):
            object.__setattr__(self, name, value)

    @classmethod
    def uniform(cls, length: float, diameter: float, elements: int, *,
                inner_diameter: float = 0.0, material: Material = STEEL, start: float = 0.0,
                shear_deformation: bool = True, rotary_inertia: bool = True) -> Shaft:
        """A uniform shaft of equal elements.

        Parameters
        ----------
        length : float
            Shaft length [m].
        diameter : float
            Outer diameter [m].
        elements : int
            Number of elements N (N + 1 nodes).
        inner_diameter : float
            Bore diameter [m].
        material : Material
            Shaft material.
        start : float
            Axial position of node 0 [m].
        shear_deformation, rotary_inertia : bool
            Element theory (see the class).
        """
        L = _positive("shaft length", length, "m")
        if isinstance(elements, bool) or not isinstance(elements, (int, np.integer)) \
                or elements < 1:
            raise InputError(f"number of elements must be a positive integer, got "
                             f"{shown(elements)}.")
        nodes = finite("shaft start", start, "m") + np.linspace(0.0, L, int(elements) + 1)
        return cls(nodes, diameter, inner_diameter, material, shear_deformation,
                   rotary_inertia)

    @property
    def n_elements(self) -> int:
        """Number of elements N."""
        return self.nodes.size - 1

    @property
    def lengths(self) -> np.ndarray:
        """Element lengths [m]."""
        return np.diff(self.nodes)

    @property
    def areas(self) -> np.ndarray:
        """Cross-section areas A = pi (d_o^2 - d_i^2)/4 [m^2]."""
        return np.pi * (self.outer_diameter**2 - self.inner_diameter**2) / 4

    @property
    def second_moments(self) -> np.ndarray:
        """Second moments of area I = pi (d_o^4 - d_i^4)/64 [m^4]."""
        return np.pi * (self.outer_diameter**4 - self.inner_diameter**4) / 64

    def _property(self, name: str) -> np.ndarray:
        return np.array([getattr(m, name) for m in self.material])

    @property
    def shear_coefficients(self) -> np.ndarray:
        """Cowper's shear coefficient kappa of each element [-]."""
        return cowper_shear_coefficient(self._property("poisson_ratio"),
                                        self.inner_diameter / self.outer_diameter)

    @property
    def shear_parameters(self) -> np.ndarray:
        """Phi = 12 E I / (kappa G A L^2) of each element [-]; 0 without shear deformation."""
        if not self.shear_deformation:
            return np.zeros(self.n_elements)
        EI = self._property("youngs_modulus") * self.second_moments
        kGA = self.shear_coefficients * self._property("shear_modulus") * self.areas
        return 12 * EI / (kGA * self.lengths**2)

    @property
    def masses_per_length(self) -> np.ndarray:
        """rho A of each element [kg/m]."""
        return self._property("density") * self.areas

    @property
    def mass(self) -> float:
        """Shaft mass [kg]."""
        return float(np.sum(self.masses_per_length * self.lengths))

    def element_matrices(self) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """(K, M_t, M_r) of each element in one bending plane, see :func:`beam_element`."""
        EI = self._property("youngs_modulus") * self.second_moments
        rho_i = self._property("density") * self.second_moments * self.rotary_inertia
        return [beam_element(*args) for args in zip(self.lengths, EI, self.masses_per_length,
                                                    rho_i, self.shear_parameters,
                                                    strict=True)]


def beam_element(length: float, bending_stiffness: float, mass_per_length: float,
                 rotary_inertia_per_length: float, shear_parameter: float
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Timoshenko beam element in one bending plane.

    Degrees of freedom (w_1, psi_1, w_2, psi_2): deflection [m] and section rotation [rad]
    at the two ends, psi = dw/dz for Euler-Bernoulli bending.

    Parameters
    ----------
    length : float
        Element length L [m].
    bending_stiffness : float
        E I [N m^2].
    mass_per_length : float
        rho A [kg/m].
    rotary_inertia_per_length : float
        rho I [kg m]; 0 to leave out rotary inertia.
    shear_parameter : float
        Phi = 12 E I / (kappa G A L^2) [-]; 0 for Euler-Bernoulli bending.

    Returns
    -------
    K : ndarray (4, 4)
        Stiffness [N/m, N, N m].
    M_t : ndarray (4, 4)
        Translational (consistent) mass [kg, kg m, kg m^2].
    M_r : ndarray (4, 4)
        Rotary inertia [kg, kg m, kg m^2]; the spinning element's gyroscopic matrix in one
        plane is (I_p / I) M_r = 2 M_r.

    References
    ----------
    .. [1] J. S. Przemieniecki, Theory of Matrix Structural Analysis (1968).
    .. [2] Friswell et al., Dynamics of Rotating Machines (2010), ch. 5.
    .. [3] Z. Friedman, J. B. Kosmatka, Comput. Struct. 47 (1993) 473-481.
    """
    L, phi = length, shear_parameter
    k = bending_stiffness / ((1 + phi) * L**3)
    K = k * np.array([[12, 6 * L, -12, 6 * L],
                      [6 * L, (4 + phi) * L**2, -6 * L, (2 - phi) * L**2],
                      [-12, -6 * L, 12, -6 * L],
                      [6 * L, (2 - phi) * L**2, -6 * L, (4 + phi) * L**2]])
    m1 = 13 / 35 + 7 * phi / 10 + phi**2 / 3
    m2 = (11 / 210 + 11 * phi / 120 + phi**2 / 24) * L
    m3 = 9 / 70 + 3 * phi / 10 + phi**2 / 6
    m4 = (13 / 420 + 3 * phi / 40 + phi**2 / 24) * L
    m5 = (1 / 105 + phi / 60 + phi**2 / 120) * L**2
    m6 = (1 / 140 + phi / 60 + phi**2 / 120) * L**2
    Mt = mass_per_length * L / (1 + phi) ** 2 * np.array([[m1, m2, m3, -m4],
                                                          [m2, m5, m4, -m6],
                                                          [m3, m4, m1, -m2],
                                                          [-m4, -m6, -m2, m5]])
    r1 = 6 / 5
    r2 = (1 / 10 - phi / 2) * L
    r3 = (2 / 15 + phi / 6 + phi**2 / 3) * L**2
    r4 = (-1 / 30 - phi / 6 + phi**2 / 6) * L**2
    Mr = rotary_inertia_per_length / ((1 + phi) ** 2 * L) * np.array([[r1, r2, -r1, r2],
                                                                      [r2, r3, -r2, r4],
                                                                      [-r1, -r2, r1, -r2],
                                                                      [r2, r4, -r2, r3]])
    return K, Mt, Mr


def node_index(value, n_nodes: int, what: str) -> int:
    """A node index, or an InputError naming ``what`` (e.g. "bearing") and the valid range."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise InputError(f"{what} node must be an integer node index, got {shown(value)}.")
    if not 0 <= value < n_nodes:
        raise InputError(f"{what} at node {value}, which does not exist: the rotor has "
                         f"nodes 0 to {n_nodes - 1}.")
    return int(value)


@dataclass(frozen=True)
class Disk:
    """Rigid disk at a node.

    Parameters
    ----------
    node : int
        Node index (from 0).
    mass : float
        Mass m [kg].
    polar_inertia : float
        Polar moment of inertia I_p about the shaft axis [kg m^2]; 0 <= I_p <= 2 I_d.
    diametral_inertia : float
        Diametral moment of inertia I_d about a diameter through its centre [kg m^2].

    Examples
    --------
    A steel disk of 200 mm diameter and 30 mm thickness on a 30 mm shaft:

    >>> d = Disk.from_geometry(2, 0.2, 0.03, inner_diameter=0.03)
    >>> round(d.mass, 3)
    7.195
    """

    node: int
    mass: float
    polar_inertia: float
    diametral_inertia: float

    def __post_init__(self) -> None:
        if isinstance(self.node, bool) or not isinstance(self.node, (int, np.integer)) \
                or self.node < 0:
            raise InputError(f"disk node must be a non-negative integer, got {shown(self.node)}.")
        object.__setattr__(self, "mass", _positive("disk mass", self.mass, "kg"))
        idia = finite("disk diametral inertia", self.diametral_inertia, "kg m^2")
        ip = finite("disk polar inertia", self.polar_inertia, "kg m^2")
        if idia < 0 or not 0 <= ip <= 2 * idia:
            raise InputError(f"disk inertias must satisfy 0 <= I_p <= 2 I_d (an axially "
                             f"symmetric body), got I_p = {ip:.6g}, I_d = {idia:.6g} kg m^2.")
        object.__setattr__(self, "polar_inertia", ip)
        object.__setattr__(self, "diametral_inertia", idia)

    @classmethod
    def from_geometry(cls, node: int, outer_diameter: float, thickness: float,
                      inner_diameter: float = 0.0, density: float = STEEL.density) -> Disk:
        """Uniform annular disk: m = rho pi (D^2 - d^2) t / 4, I_p = m (D^2 + d^2)/8,
        I_d = I_p / 2 + m t^2 / 12.

        Parameters
        ----------
        node : int
            Node index.
        outer_diameter : float
            Outer diameter D [m].
        thickness : float
            Axial thickness t [m].
        inner_diameter : float
            Bore d [m]; the shaft's diameter when the shaft's own mass inside the disk is
            already in the shaft elements.
        density : float
            Density [kg/m^3], steel (7810) by default.
        """
        D = _positive("disk outer diameter", outer_diameter, "m")
        t = _positive("disk thickness", thickness, "m")
        d = finite("disk inner diameter", inner_diameter, "m")
        if not 0 <= d < D:
            raise InputError(f"disk inner diameter must lie in [0, {D:.6g}) m, got {d:.6g}.")
        m = _positive("density", density, "kg/m^3") * np.pi * (D**2 - d**2) * t / 4
        ip = m * (D**2 + d**2) / 8
        return cls(node, m, ip, ip / 2 + m * t**2 / 12)


@dataclass(frozen=True, eq=False)
class LinearBearing:
    """Linear spring and damper between a node's translations and ground.

    The force on the shaft is f = -K (x, y) - C (x', y') (the film convention).

    Parameters
    ----------
    node : int
        Node index.
    stiffness : float or array_like (2, 2)
        K [N/m]; a number for an isotropic bearing. A direct term may be negative, as an
        oil film's is for some bores and loads (the cross terms then hold it).
    damping : float or array_like (2, 2)
        C [N s/m], with a non-negative diagonal.

    Examples
    --------
    >>> b = LinearBearing(0, stiffness=1e7, damping=100.0)
    >>> b.stiffness
    array([[10000000.,        0.],
           [       0., 10000000.]])
    """

    node: int
    stiffness: np.ndarray
    damping: np.ndarray = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "stiffness", matrix2("bearing stiffness", self.stiffness,
                                                       nonnegative_diagonal=False))
        object.__setattr__(self, "damping", matrix2("bearing damping", self.damping))

    @classmethod
    def from_film(cls, node: int, film: FilmCoefficients) -> LinearBearing:
        """The film's stiffness and damping at a node."""
        if not isinstance(film, FilmCoefficients):
            raise InputError(f"film must be FilmCoefficients, got {type(film).__name__}.")
        return cls(node, film.K, film.C)


@dataclass(frozen=True, eq=False)
class FEMatrices:
    """Assembled matrices of M q'' + (C + Omega G) q' + K q = f (module docstring).

    Attributes
    ----------
    M : ndarray (n, n)
        Mass [kg, kg m, kg m^2].
    K : ndarray (n, n)
        Stiffness [N/m, N, N m].
    G : ndarray (n, n)
        Gyroscopic matrix per unit speed, skew-symmetric [kg m^2].
    C : ndarray (n, n)
        Damping alpha M + beta K [N s/m, ...].
    """

    M: np.ndarray
    K: np.ndarray
    G: np.ndarray
    C: np.ndarray


def plane_indices(n_nodes: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(ia, sa, ib, sb): global index and sign of the planar dofs (w_0, psi_0, w_1, ...) of
    the xz plane (x, theta_y) and of the yz plane (y, -theta_x)."""
    j = np.repeat(4 * np.arange(n_nodes), 2)
    ia = j + np.tile([0, 3], n_nodes)
    ib = j + np.tile([1, 2], n_nodes)
    return ia, np.ones(2 * n_nodes), ib, np.tile([1.0, -1.0], n_nodes)


def state_matrix(M: np.ndarray, D: np.ndarray, K: np.ndarray) -> np.ndarray:
    """A of M q'' + D q' + K q = 0 for the state (q, q')."""
    n = M.shape[0]
    MinvKD = np.linalg.solve(M, np.hstack([K, D]))
    return np.block([[np.zeros((n, n)), np.eye(n)], [-MinvKD[:, :n], -MinvKD[:, n:]]])


@dataclass(frozen=True, eq=False)
class FERotor:
    """Finite-element rotor: a shaft of Timoshenko elements with rigid disks at nodes.

    Parameters
    ----------
    shaft : Shaft
        Shaft elements.
    disks : sequence of Disk
        Rigid disks at nodes.
    alpha : float
        Mass-proportional damping alpha [1/s] of C = alpha M + beta K.
    beta : float
        Stiffness-proportional damping beta [s].

    Examples
    --------
    >>> from stabkit.fe import Disk, FERotor
    >>> rotor = FERotor.uniform(0.7, 0.015, 18, disks=[Disk.from_geometry(6, 0.0947, 0.047)])
    >>> rotor.n_nodes, rotor.n_dof
    (19, 76)
    """

    shaft: Shaft
    disks: tuple[Disk, ...] = ()
    alpha: float = 0.0
    beta: float = 0.0

    def __post_init__(self) -> None:
        if not isinstance(self.shaft, Shaft):
            raise InputError(f"shaft must be a Shaft, got {type(self.shaft).__name__}.")
        disks = tuple(self.disks)
        for d in disks:
            if not isinstance(d, Disk):
                raise InputError(f"disks must be Disk objects, got {type(d).__name__}.")
            node_index(d.node, self.n_nodes, "disk")
        object.__setattr__(self, "disks", disks)
        for name, unit in (("alpha", "1/s"), ("beta", "s")):
            v = finite(f"damping {name}", getattr(self, name), unit)
            if v < 0:
                raise InputError(f"damping {name} must be non-negative [{unit}], got {v}.")
            object.__setattr__(self, name, v)

    @classmethod
    def uniform(cls, length: float, diameter: float, elements: int, *,
                disks: Sequence[Disk] = (), alpha: float = 0.0, beta: float = 0.0,
                **shaft) -> FERotor:
        """Rotor on a uniform shaft of equal elements (nodes 0 to ``elements``).

        Parameters
        ----------
        length, diameter : float
            Shaft length and outer diameter [m].
        elements : int
            Number of elements.
        disks : sequence of Disk
            Disks at nodes.
        alpha, beta : float
            Proportional damping [1/s], [s].
        **shaft
            ``inner_diameter``, ``material``, ``start``, ``shear_deformation``,
            ``rotary_inertia`` of :meth:`Shaft.uniform`.
        """
        return cls(Shaft.uniform(length, diameter, elements, **shaft), tuple(disks), alpha,
                   beta)

    @property
    def n_nodes(self) -> int:
        """Number of nodes N + 1."""
        return self.shaft.nodes.size

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom 4 (N + 1)."""
        return 4 * self.n_nodes

    @property
    def mass(self) -> float:
        """Total mass of shaft and disks [kg]."""
        return self.shaft.mass + sum(d.mass for d in self.disks)

    def dof(self, node: int, coordinate: str) -> int:
        """Global index of ``coordinate`` ("x", "y", "theta_x", "theta_y") at ``node``."""
        if coordinate not in COORDINATES:
            raise InputError(f"coordinate must be one of {COORDINATES}, got {coordinate!r}.")
        return 4 * node_index(node, self.n_nodes, "coordinate") + COORDINATES.index(coordinate)

    def node_indices(self, nodes, what: str) -> tuple[int, ...]:
        """Distinct valid node indices, or an InputError naming ``what`` (e.g. "pinned")."""
        out = tuple(node_index(n, self.n_nodes, what) for n in np.atleast_1d(
            np.asarray(nodes, dtype=object)).tolist())
        if len(set(out)) != len(out):
            raise InputError(f"{what} nodes must be distinct, got {list(out)}.")
        return out

    @cached_property
    def planar_matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(K, M, G) in one bending plane, dofs (w_0, psi_0, w_1, psi_1, ...)."""
        n = 2 * self.n_nodes
        K, M, G = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        for e, (Ke, Mt, Mr) in enumerate(self.shaft.element_matrices()):
            s = slice(2 * e, 2 * e + 4)
            K[s, s] += Ke
            M[s, s] += Mt + Mr
            G[s, s] += 2 * Mr                 # polar rho I_p = 2 rho I of a circular section
        for d in self.disks:
            w, psi = 2 * d.node, 2 * d.node + 1
            M[w, w] += d.mass
            M[psi, psi] += d.diametral_inertia
            G[psi, psi] += d.polar_inertia
        return K, M, G

    def assemble(self) -> FEMatrices:
        """M, K, G and C = alpha M + beta K of shaft and disks (no bearings).

        The bending planes share the planar matrices: K = S_a^T K_p S_a + S_b^T K_p S_b
        (M likewise) and G = S_a^T G_p S_b - S_b^T G_p S_a, with S_a, S_b the signed maps
        from q to the planar dofs (x, theta_y) and (y, -theta_x).
        """
        Kp, Mp, Gp = self.planar_matrices
        ia, sa, ib, sb = plane_indices(self.n_nodes)
        n = self.n_dof
        K, M, G = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        for idx, sgn in ((ia, sa), (ib, sb)):
            K[np.ix_(idx, idx)] += Kp * np.outer(sgn, sgn)
            M[np.ix_(idx, idx)] += Mp * np.outer(sgn, sgn)
        G[np.ix_(ia, ib)] += Gp * np.outer(sa, sb)
        G[np.ix_(ib, ia)] -= Gp * np.outer(sb, sa)
        return FEMatrices(M, K, G, self.alpha * M + self.beta * K)

    def supported(self, bearings: Sequence[LinearBearing] = (), pinned: Sequence[int] = (),
                  clamped: Sequence[int] = ()
                  ) -> tuple[FEMatrices, np.ndarray, tuple[int, ...]]:
        """The matrices with bearings added, the free dofs and the bearing nodes.

        Parameters
        ----------
        bearings : sequence of LinearBearing
            Springs and dampers at nodes, added to K and C.
        pinned : sequence of int
            Nodes whose translations are fixed (rotations free).
        clamped : sequence of int
            Nodes with all four coordinates fixed.

        Returns
        -------
        (FEMatrices, ndarray of int, tuple of int)
            M, K, G, C with the bearings; the coordinates that are not fixed; the nodes of
            the bearings.
        """
        m = self.assemble()
        K, C = m.K.copy(), m.C.copy()
        nodes = []
        for b in bearings:
            if not isinstance(b, LinearBearing):
                raise InputError(f"bearings must be LinearBearing objects, got "
                                 f"{type(b).__name__}.")
            j = node_index(b.node, self.n_nodes, "bearing")
            xy = slice(4 * j, 4 * j + 2)
            K[xy, xy] += b.stiffness
            C[xy, xy] += b.damping
            nodes.append(j)
        fixed = [4 * j + k for j in self.node_indices(pinned, "pinned") for k in (0, 1)]
        fixed += [4 * j + k for j in self.node_indices(clamped, "clamped") for k in range(4)]
        free = np.setdiff1d(np.arange(self.n_dof), fixed)
        return FEMatrices(m.M, K, m.G, C), free, tuple(nodes)

    def unbalance_force(self, node: int, magnitude: float, speed: float,
                        phase: float = 0.0) -> np.ndarray:
        """Phasor of the unbalance force at a node, m e Omega^2 turning with the shaft.

        The force is Re(F e^{i Omega t}): F_x = m e Omega^2 e^{i phase}, F_y = -i F_x, a
        force turning from x towards y, along x at t = 0 when ``phase`` = 0.

        Parameters
        ----------
        node : int
            Node of the unbalance.
        magnitude : float
            Unbalance m e [kg m].
        speed : float
            Shaft speed Omega [rad/s].
        phase : float
            Angle of the unbalance from x at t = 0 [rad].

        Returns
        -------
        ndarray (n_dof,), complex
            Force phasor [N].
        """
        j = node_index(node, self.n_nodes, "unbalance")
        me = finite("unbalance", magnitude, "kg m")
        omega = finite("speed", speed, "rad/s")
        f = np.zeros(self.n_dof, dtype=complex)
        f[4 * j] = me * omega**2 * np.exp(1j * finite("unbalance phase", phase, "rad"))
        f[4 * j + 1] = -1j * f[4 * j]
        return f

    def gravity_force(self, acceleration: float = _GRAVITY,
                      direction: tuple[float, float] = (0.0, -1.0)) -> np.ndarray:
        """Weight of shaft and disks as consistent nodal forces and moments.

        A shaft element of weight per length q carries (q L/2, q L^2/12) at its first node
        and (q L/2, -q L^2/12) at its second (deflection, rotation in its plane).

        Parameters
        ----------
        acceleration : float
            Gravitational acceleration [m/s^2].
        direction : (float, float)
            Direction of gravity in the (x, y) plane; -y by default.

        Returns
        -------
        ndarray (n_dof,)
            Forces [N] and moments [N m].
        """
        g = finite("gravitational acceleration", acceleration, "m/s^2")
        d = np.asarray(direction, dtype=float)
        if d.shape != (2,) or not np.all(np.isfinite(d)) or not np.linalg.norm(d) > 0:
            raise InputError(f"gravity direction must be a non-zero (x, y) pair, got "
                             f"{shown(direction)}.")
        d = d / np.linalg.norm(d)
        q, L = g * self.shaft.masses_per_length, self.shaft.lengths
        planar = np.zeros(2 * self.n_nodes)
        for e in range(self.shaft.n_elements):
            planar[2 * e:2 * e + 4] += q[e] * np.array([L[e] / 2, L[e]**2 / 12, L[e] / 2,
                                                        -L[e]**2 / 12])
        for disk in self.disks:
            planar[2 * disk.node] += g * disk.mass
        ia, sa, ib, sb = plane_indices(self.n_nodes)
        f = np.zeros(self.n_dof)
        f[ia] += d[0] * sa * planar
        f[ib] += d[1] * sb * planar
        return f

    def point_force(self, node: int, fx: float = 0.0, fy: float = 0.0, mx: float = 0.0,
                    my: float = 0.0) -> np.ndarray:
        """A force (fx, fy) [N] and moment (mx, my) [N m] at a node, as a global vector."""
        f = np.zeros(self.n_dof)
        j = node_index(node, self.n_nodes, "force")
        f[4 * j:4 * j + 4] = [finite(n, v, u) for n, v, u in
                              (("fx", fx, "N"), ("fy", fy, "N"), ("mx", mx, "N m"),
                               ("my", my, "N m"))]
        return f

    def _force(self, force) -> np.ndarray:
        f = np.asarray(force)
        if f.shape != (self.n_dof,) or not np.all(np.isfinite(f)):
            raise InputError(f"force must be a finite vector of length {self.n_dof} (four "
                             f"per node), got shape {f.shape}.")
        return f

    def static_deflection(self, force, bearings: Sequence[LinearBearing] = (),
                          pinned: Sequence[int] = (), clamped: Sequence[int] = ()
                          ) -> np.ndarray:
        """Static deflection K q = f on the supports.

        Parameters
        ----------
        force : ndarray (n_dof,)
            Applied forces [N] and moments [N m] (e.g. :meth:`gravity_force`).
        bearings, pinned, clamped
            Supports, as for :meth:`supported`; they must hold the rotor.

        Returns
        -------
        ndarray (n_nodes, 4)
            (x, y, theta_x, theta_y) of each node [m, rad].
        """
        f = self._force(force).astype(float)
        m, free, _ = self.supported(bearings, pinned, clamped)
        K = m.K[np.ix_(free, free)]
        if np.linalg.cond(K) > 1e13:
            raise InputError("the supports do not hold the rotor (its stiffness matrix is "
                             "singular): add bearings, pinned or clamped nodes.")
        q = np.zeros(self.n_dof)
        q[free] = np.linalg.solve(K, f[free])
        return q.reshape(-1, 4)

    def harmonic_response(self, force, speed: float, frequency: float | None = None,
                          bearings: Sequence[LinearBearing] = (), pinned: Sequence[int] = (),
                          clamped: Sequence[int] = ()) -> np.ndarray:
        """Steady response to a harmonic force Re(F e^{i w t}).

        Solves (K + i w (C + Omega G) - w^2 M) Q = F; with the default frequency w = Omega
        it is the unbalance response to :meth:`unbalance_force`.

        Parameters
        ----------
        force : ndarray (n_dof,), complex
            Force phasor F [N, N m].
        speed : float
            Shaft speed Omega [rad/s].
        frequency : float, optional
            Excitation frequency w [rad/s]; the speed by default.
        bearings, pinned, clamped
            Supports, as for :meth:`supported`.

        Returns
        -------
        ndarray (n_nodes, 4), complex
            Phasors Q of (x, y, theta_x, theta_y) at each node [m, rad].
        """
        f = self._force(force)
        omega = finite("speed", speed, "rad/s")
        w = omega if frequency is None else finite("frequency", frequency, "rad/s")
        m, free, _ = self.supported(bearings, pinned, clamped)
        Z = m.K + 1j * w * (m.C + omega * m.G) - w**2 * m.M
        q = np.zeros(self.n_dof, dtype=complex)
        q[free] = np.linalg.solve(Z[np.ix_(free, free)], f[free])
        return q.reshape(-1, 4)


@dataclass(frozen=True)
class Unbalance:
    """An unbalance m e at a node, turning with the shaft.

    Parameters
    ----------
    node : int
        Node.
    magnitude : float
        m e [kg m] (e.g. 3 g at 37 mm: 1.11e-4 kg m).
    phase : float
        Angle from x at t = 0 [rad].

    Examples
    --------
    3 g at 37 mm on node 2:

    >>> Unbalance(2, 3e-3 * 37e-3).magnitude
    0.000111
    """

    node: int
    magnitude: float
    phase: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "magnitude", _positive("unbalance", self.magnitude,
                                                        "kg m"))
        if not np.isfinite(self.phase):
            raise InputError(f"unbalance phase must be finite [rad], got {shown(self.phase)}.")
