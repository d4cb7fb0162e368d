"""Finite-volume grid on the bore: cells in (theta, zeta = z/R) and their faces.

Each lubricated segment of :meth:`BearingGeometry.segments` is divided into equal cells, so
groove edges and lobe junctions always fall on cell faces. Circumferential faces join
neighbouring cells, or join a cell to a fixed-pressure segment (a Dirichlet face half a cell
away). Axially the grid covers half the bearing, 0 <= zeta <= L/D, with symmetry at the
mid-plane and the end pressure at zeta = L/D.

Unknowns are numbered k = i * n_z + j (i circumferential, j axial).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..errors import InputError
from .geometry import TWO_PI, BearingGeometry

__all__ = ["MAX_GRID_CELLS", "Mesh", "build_mesh"]

#: Most cells of a film grid in one direction (around the circumference, or over half the
#: length) that a design file may ask for.
MAX_GRID_CELLS = 1000


@dataclass(frozen=True)
class Mesh:
    """Cells and faces of the grid.

    Attributes
    ----------
    theta, dtheta : ndarray (n_theta,)
        Cell centres and widths [rad].
    lobe : ndarray (n_theta,) of int
        Lobe of each cell column.
    west, east : ndarray (n_theta,) of int
        Index of each cell's west and east circumferential face.
    face_theta : ndarray (n_faces,)
        Angle of each circumferential face [rad].
    face_left, face_right : ndarray (n_faces,) of int
        Cell before and after the face (in the direction of rotation), -1 for a fixed-pressure
        side.
    face_pressure : ndarray (n_faces,)
        Pressure of the fixed side of a Dirichlet face above ambient [Pa].
    face_distance : ndarray (n_faces,)
        Distance between the centres on either side (half a cell for Dirichlet faces) [rad].
    zeta, dzeta : ndarray (n_z,)
        Axial cell centres and widths [-] (zeta = z/R, 0 at the mid-plane).
    """

    theta: np.ndarray
    dtheta: np.ndarray
    lobe: np.ndarray
    west: np.ndarray
    east: np.ndarray
    face_theta: np.ndarray
    face_left: np.ndarray
    face_right: np.ndarray
    face_pressure: np.ndarray
    face_distance: np.ndarray
    zeta: np.ndarray
    dzeta: np.ndarray

    @property
    def n_theta(self) -> int:
        """Number of circumferential cells."""
        return self.theta.size

    @property
    def n_z(self) -> int:
        """Number of axial cells (half the bearing)."""
        return self.zeta.size

    @property
    def size(self) -> int:
        """Number of unknowns."""
        return self.n_theta * self.n_z

    @cached_property
    def cell_trig(self) -> tuple[np.ndarray, np.ndarray]:
        """Integrals of cos(theta) and sin(theta) over each cell's width [-]."""
        tw, te = self.face_theta[self.west], self.face_theta[self.east]
        te = np.where(te < tw, te + 2 * np.pi, te)
        return np.sin(te) - np.sin(tw), np.cos(tw) - np.cos(te)

    @property
    def zeta_end(self) -> float:
        """Axial coordinate of the bearing end, L/D [-]."""
        return float(self.zeta[-1] + 0.5 * self.dzeta[-1])


def build_mesh(geometry: BearingGeometry, n_theta: int, n_z: int, e_x: float = 0.0,
               e_y: float = 0.0) -> Mesh:
    """Grid for a bearing geometry.

    Parameters
    ----------
    geometry : BearingGeometry
        The bore.
    n_theta : int
        Target number of cells around the full circumference (each lubricated segment gets
        its share, at least 4).
    n_z : int
        Axial cells over half the length.
    e_x, e_y : float
        Journal position (places the feed line of a bore fed at its largest film).

    Returns
    -------
    Mesh
    """
    if int(n_theta) != n_theta or n_theta < 8:
        raise InputError(f"n_theta must be an integer >= 8, got {n_theta}.")
    if int(n_z) != n_z or n_z < 2:
        raise InputError(f"n_z must be an integer >= 2, got {n_z}.")
    segs = geometry.segments(e_x, e_y)
    target = TWO_PI / n_theta
    theta, dtheta, lobe = [], [], []
    face_theta, left, right, pressure, distance = [], [], [], [], []
    n_cells = 0
    prev_cell, prev_width = -1, 0.0   # last cell of the previous lubricated segment
    prev_pressure = None      # pressure of the previous fixed segment, if one came last
    first_open_face = None    # face at angle 0 left without a cell before it (wrap-around)
    n_faces = 0
    last_end = 0.0
    for seg in segs:
        if seg.lobe < 0:
            if prev_cell >= 0:                      # close the open east face
                face_theta.append([seg.start])
                left.append([prev_cell])
                right.append([-1])
                pressure.append([seg.pressure])
                distance.append([0.5 * prev_width])
                n_faces += 1
            prev_cell, prev_pressure = -1, seg.pressure
            continue
        n = max(4, int(np.ceil((seg.end - seg.start) / target - 1e-9)))
        w = (seg.end - seg.start) / n
        k = np.arange(n)
        cells = n_cells + k
        theta.append(seg.start + (k + 0.5) * w)
        dtheta.append(np.full(n, w))
        lobe.append(np.full(n, seg.lobe))
        face_theta.append(seg.start + k * w)
        lft = cells - 1
        dist = np.full(n, w)
        prs = np.zeros(n)
        if prev_cell < 0:
            lft[0] = -1
            dist[0] = 0.5 * w
            prs[0] = prev_pressure if prev_pressure is not None else 0.0
            if prev_pressure is None:
                first_open_face = n_faces
        else:
            lft[0] = prev_cell
            dist[0] = 0.5 * (w + prev_width)
        left.append(lft)
        right.append(cells)
        pressure.append(prs)
        distance.append(dist)
        n_faces += n
        n_cells += n
        prev_cell, prev_width, prev_pressure = n_cells - 1, w, None
        last_end = seg.end
    theta, dtheta, lobe = (np.concatenate(x) for x in (theta, dtheta, lobe))
    face_theta, left, right, pressure, distance = (
        np.concatenate(x).astype(t) for x, t in ((face_theta, float), (left, int),
                                                  (right, int), (pressure, float),
                                                  (distance, float)))
    if prev_cell >= 0:                               # the last cell reaches 2 pi
        if first_open_face is not None:              # wrap onto the first cell
            f = first_open_face
            left[f] = prev_cell
            distance[f] = 0.5 * (prev_width + dtheta[right[f]])
        else:                       # a fixed segment follows the last lubricated one
            face_theta = np.append(face_theta, last_end)
            left = np.append(left, prev_cell)
            right = np.append(right, -1)
            pressure = np.append(pressure, segs[0].pressure)
            distance = np.append(distance, 0.5 * prev_width)
    left_a, right_a = np.asarray(left, dtype=int), np.asarray(right, dtype=int)
    faces = np.arange(left_a.size)
    west = np.full(len(theta), -1)
    east = np.full(len(theta), -1)
    west[right_a[right_a >= 0]] = faces[right_a >= 0]
    east[left_a[left_a >= 0]] = faces[left_a >= 0]
    if np.any(west < 0) or np.any(east < 0):
        raise RuntimeError("inconsistent mesh: every cell needs a west and an east face.")
    dz = geometry.length / geometry.diameter / n_z
    return Mesh(np.asarray(theta), np.asarray(dtheta), np.asarray(lobe, dtype=int), west,
                east, np.asarray(face_theta), left_a, right_a, np.asarray(pressure),
                np.asarray(distance), (np.arange(n_z) + 0.5) * dz, np.full(n_z, dz))
