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


def sharp_edges(mesh: Mesh) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The mesh's edges (E, 2) uint32 (vertex pairs, smaller first, sorted),
    whether each is sharp (E,) bool: its faces share no smoothing bit (every
    face's mask ANDed), or one of them has mask 0 (a border edge is not), and
    each face's edges (M, 3) int64 as indices into them (corner a-b, b-c, c-a).
    What a viewer that smooths across unsharp edges needs; it differs from
    smooth_normals only where groups meet at a vertex through other faces."""
    f = np.asarray(mesh.faces, dtype=np.int64)
    s = np.asarray(mesh.smoothing, dtype=np.uint32)
    if not len(f):
        return np.zeros((0, 2), np.uint32), np.zeros(0, bool), np.zeros((0, 3), np.int64)
    pairs = np.stack([f, np.roll(f, -1, axis=1)], axis=2).reshape(-1, 2)   # face-major: a-b, b-c, c-a
    pairs.sort(axis=1)
    key = pairs[:, 0] * (int(f.max()) + 1) + pairs[:, 1]
    order = np.argsort(key, kind="stable")
    skey, masks = key[order], np.repeat(s, 3)[order]
    start = np.flatnonzero(np.r_[True, skey[1:] != skey[:-1]])
    shared = np.bitwise_and.reduceat(masks, start)
    count = np.diff(np.r_[start, len(skey)])
    flat = np.minimum.reduceat(masks, start) == 0
    face_edges = np.empty(len(key), np.int64)
    face_edges[order] = np.cumsum(np.r_[True, skey[1:] != skey[:-1]]) - 1
    edges = pairs[order][start].astype(np.uint32)
    return edges, (count > 1) & ((shared == 0) | flat), face_edges.reshape(-1, 3)


def sharp_face_edges(mesh: Mesh) -> np.ndarray:
    """(M, 3) bool: whether each face's edge a-b, b-c, c-a is sharp, by sharp_edges'
    rule; a mesh whose faces all share one nonzero mask has none (not sorted)."""
    s = np.asarray(mesh.smoothing)
    if len(s) and s[0] != 0 and np.all(s == s[0]):
        return np.zeros((len(s), 3), bool)
    _, sharp, face_edges = sharp_edges(mesh)
    return sharp[face_edges]
