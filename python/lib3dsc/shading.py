"""Shading facts of a Scene by the scene layer's rules: smoothing-group
normals and a map's UV transform."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

import numpy as np

from . import _lib3dsc
from ._scene import Map, Mesh


# The colour of faces without a material (or with one named, never defined), 0..1.
NO_MATERIAL_COLOR: Tuple[float, float, float] = tuple(c / 255.0 for c in _lib3dsc._NO_MATERIAL_COLOR)  # type: ignore


@dataclass
class SmoothNormals:
    """A mesh's smoothing-group normals: one normal per (vertex, group)."""
    point_source: np.ndarray    # (P,) uint32: the mesh vertex each point copies (0..N-1 first, in order)
    normals: np.ndarray         # (P, 3) float32 unit (0 for unused vertices, degenerate faces)
    corners: np.ndarray         # (M, 3) uint32: the point of each face corner


def smooth_normals(mesh: Mesh) -> SmoothNormals:
    """The normals 3D Studio shades mesh with: at each vertex the faces sharing
    a smoothing bit (directly or through other faces there) get the area-
    weighted mean of their face normals; a face with mask 0 is faceted.  On
    the mesh's points and faces as they are (a placed mesh gives placed normals)."""
    d = _lib3dsc._smooth_normals(np.ascontiguousarray(mesh.points, np.float32),
                                 np.ascontiguousarray(mesh.faces, np.uint32),
                                 np.ascontiguousarray(mesh.smoothing, np.uint32))
    return SmoothNormals(**d)


def uv_transform(map: Map) -> Tuple[float, float, float, float, float, float]:
    """The map's scale, rotation and offset as (u, v) -> (u', v'): row-major 2x3,
    u' = m[0] u + m[1] v + m[2], v' = m[3] u + m[4] v + m[5]
    (T(offset) R(rotation) S(scale), rotation counter-clockwise)."""
    return _lib3dsc._map_uv_transform(map.u_scale, map.v_scale, map.u_offset, map.v_offset, map.rotation)
