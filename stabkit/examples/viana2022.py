"""The rotor of Viana, Alves and Machado (2022) on its lobed oil bearings (seed 001).

Section 3 of the paper: an SAE 1020 steel shaft (E = 200 GPa, nu = 0.3, 7800 kg/m^3),
700 mm long, 15 mm in diameter, 18 Timoshenko elements (19 nodes); two oil bearings at its
nodes 3 and 17 (0-based 2 and 16 here), "approximately 580 mm" apart, 20 mm long, 31 mm
bore, 90 um radial (lobe) clearance, ISO VG 32 at 40 C (mu = 2.7622e-2 Pa s); a disk of
94.7 mm diameter and 47 mm length at node 7 (0-based 6), 200 mm from bearing 1; an unbalance
of 3 g at 37 mm on the disk; a static force of 200 N on the disk node; structural damping
alpha = 0, beta = 1.5e-5 s. Elliptical and three-lobe bores, preload 0.25 and 0.8.

Choices the paper leaves open (all made here, in this module only)
------------------------------------------------------------------
* **Node positions.** The paper's distances (bearings 580 mm apart, the disk 200 mm from
  bearing 1) do not fit 18 equal elements (544 mm and 156 mm), so the elements are unequal:
  two of 30 mm to bearing 1, four of 50 mm to the disk, ten of 38 mm to bearing 2, two of
  30 mm to the end (:data:`NODES`): 60 mm overhangs, the layout symmetric about mid-span.
* **Journal sleeves.** A 31 mm journal on a 15 mm shaft needs a sleeve: a rigid steel ring
  31 mm x 20 mm on the shaft at each bearing node (:func:`journal_sleeve`, 0.09 kg each),
  adding mass and inertia but no stiffness.
* **Disk.** Steel at the shaft's 7800 kg/m^3, bored to the shaft diameter (the shaft inside
  it is in the elements).
* **Static force.** The 200 N act downwards (-y, with the weight).
* **Lobes.** :meth:`BearingGeometry.elliptical` / :meth:`~BearingGeometry.three_lobe`: the
  first lobe at the bottom, lobes meeting without grooves (the paper shows none).

References
----------
.. [1] C. A. A. Viana, D. S. Alves, T. H. Machado, "Linear and nonlinear performance analysis
   of hydrodynamic journal bearings with different geometries", Appl. Sci. 12 (2022) 3215,
   section 3 and Fig. 2.
"""

from __future__ import annotations

import numpy as np

from ..bearing import JournalBearing
from ..errors import InputError
from ..fe import Disk, FERotor, Material, Shaft, Unbalance
from ..film.geometry import BearingGeometry
from ..fluids import Oil
from ..fe_films import TRANSIENT_GRID
from ..transient import TransientModel

__all__ = ["BEARING_NODES", "DISK_NODE", "NODES", "OIL", "STEEL_1020", "UNBALANCE",
           "bearing", "journal_sleeve", "model", "rotor", "static_force"]

STEEL_1020 = Material(2.0e11, 7800.0, poisson_ratio=0.3)
"""SAE 1020 steel of the paper: E = 200 GPa, nu = 0.3, rho = 7800 kg/m^3."""

NODES = np.concatenate([np.linspace(0.0, 0.060, 3), np.linspace(0.060, 0.260, 5)[1:],
                        np.linspace(0.260, 0.640, 11)[1:], np.linspace(0.640, 0.700, 3)[1:]])
"""Axial node positions [m] (19 nodes; module docstring)."""

BEARING_NODES = (2, 16)
DISK_NODE = 6
SHAFT_DIAMETER = 0.015
JOURNAL = {"length": 0.020, "diameter": 0.031, "clearance": 90e-6}
OIL = Oil(2.7622e-2, 863.0, name="ISO VG 32 at 40 C")
"""ISO VG 32 at 40 C: mu = 2.7622e-2 Pa s (the paper); density 863 kg/m^3 (32 cSt)."""

UNBALANCE = Unbalance(DISK_NODE, 3e-3 * 37e-3)
"""3 g at 37 mm on the disk [kg m]."""

STATIC_FORCE = 200.0
BETA = 1.5e-5


def journal_sleeve(node: int) -> Disk:
    """Rigid steel sleeve, 31 mm x 20 mm on the 15 mm shaft, at a bearing node."""
    return Disk.from_geometry(node, JOURNAL["diameter"], JOURNAL["length"],
                              inner_diameter=SHAFT_DIAMETER, density=STEEL_1020.density)


def rotor(sleeves: bool = True) -> FERotor:
    """The paper's FE rotor (module docstring), with or without the journal sleeves."""
    shaft = Shaft(NODES, SHAFT_DIAMETER, material=STEEL_1020)
    disks = [Disk.from_geometry(DISK_NODE, 0.0947, 0.047, inner_diameter=SHAFT_DIAMETER,
                                density=STEEL_1020.density)]
    if sleeves:
        disks += [journal_sleeve(j) for j in BEARING_NODES]
    return FERotor(shaft, tuple(disks), alpha=0.0, beta=BETA)


def bearing(kind: str = "elliptical", preload: float = 0.25) -> JournalBearing:
    """One of the paper's bearings.

    Parameters
    ----------
    kind : {"elliptical", "three_lobe"}
        Bore.
    preload : float
        Preload m [-] (0.25 and 0.8 in the paper).
    """
    makers = {"elliptical": BearingGeometry.elliptical,
              "three_lobe": BearingGeometry.three_lobe}
    if kind not in makers:
        raise InputError(f"bearing kind must be one of {sorted(makers)}, got {kind!r}.")
    return JournalBearing(makers[kind](preload=preload, **JOURNAL), OIL)


def static_force(r: FERotor) -> np.ndarray:
    """Weight of the rotor plus the paper's 200 N downwards on the disk node [N, N m]."""
    return r.gravity_force() + r.point_force(DISK_NODE, fy=-STATIC_FORCE)


def model(kind: str = "elliptical", preload: float = 0.25, speed_hz: float = 35.0,
          grid: tuple[int, int] | None = TRANSIENT_GRID) -> TransientModel:
    """The paper's rotor on two equal bearings at a speed, ready for :meth:`simulate`.

    Parameters
    ----------
    kind, preload :
        Bearing (:func:`bearing`).
    speed_hz : float
        Shaft speed [Hz] (15, 30, 35, 45 and 60 Hz in the paper).
    grid : (int, int) or None
        Film grid of the transient (:data:`~stabkit.fe_films.TRANSIENT_GRID`).
    """
    r = rotor()
    b = bearing(kind, preload)
    return TransientModel(r, 2 * np.pi * speed_hz, {j: b for j in BEARING_NODES},
                          static_force(r), (UNBALANCE,), grid)
