"""The objects lib3dsc.read returns, made from the native module's dicts."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np


class Error(ValueError):
    """A file lib3dsc cannot read (or a scene it cannot write).

    code: the core's status code (negative); offset: the byte offset where the
    problem was found; chunk_path: the ids of the open chunks, root first;
    scene: from a lenient read, the Scene of what was read before the damage
    (else None).
    """

    scene: Optional["Scene"] = None

    def __init__(self, message: str, code: int = 0, offset: int = 0, chunk_path: Tuple[int, ...] = ()):
        super().__init__(message)
        self.message = message
        self.code = code
        self.offset = offset
        self.chunk_path = tuple(chunk_path)

    @classmethod
    def from_dict(cls, d: dict) -> "Error":
        return cls(d["message"], d["code"], d["offset"], tuple(d["chunk_path"]))


class ParseWarning(UserWarning):
    """A damaged part that lenient reading skipped (one per scene warning)."""


@dataclass
class Mesh:
    """One mesh: as stored, or one drawing of it by the keyframer."""
    name: str
    points: np.ndarray          # (N, 3) float32
    faces: np.ndarray           # (M, 3) uint32
    uv: Optional[np.ndarray]    # (N, 2) float32 or None
    face_material: np.ndarray   # (M,) int32: index into Scene.materials, -1 none
    smoothing: np.ndarray       # (M,) uint32 smoothing-group masks
    edge_flags: np.ndarray      # (M,) uint16 face flags as stored
    matrix: np.ndarray          # (4, 4) float64: the mesh matrix (as stored) or the drawn transform
    mesh_index: int = 0         # the stored mesh drawn
    node: int = -1              # index into Scene.nodes drawing it; -1 as stored
    instance: str = ""          # the node's INSTANCE_NAME
    mirrored: bool = False      # the transform mirrors: faces were rewound
    hidden: bool = False        # OBJ_HIDDEN set on the stored mesh

    def __repr__(self) -> str:
        return f"<Mesh {self.name!r}: {len(self.points)} points, {len(self.faces)} faces>"


@dataclass
class Map:
    chunk_id: int
    kind: str                   # "texture1", "bump", ...
    file_name: str
    amount: float
    u_scale: float
    v_scale: float
    u_offset: float
    v_offset: float
    rotation: float             # degrees
    tiling: int


@dataclass
class Material:
    name: str
    defined: bool               # False: only named by a face list
    ambient: Tuple[float, float, float]
    diffuse: Tuple[float, float, float]
    specular: Tuple[float, float, float]
    shininess: float
    shininess_strength: float
    transparency: float
    self_illum: float
    two_sided: bool
    shading: int
    maps: List[Map] = field(default_factory=list)

    @classmethod
    def plain(cls, name: str) -> "Material":
        """A grey material of that name, for writing arrays that only name materials."""
        return cls(name=name, defined=True, ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.8, 0.8),
                   specular=(0.0, 0.0, 0.0), shininess=0.0, shininess_strength=0.0, transparency=0.0,
                   self_illum=0.0, two_sided=False, shading=3)


@dataclass
class Light:
    name: str
    position: Tuple[float, float, float]
    color: Tuple[float, float, float]
    multiplier: float
    off: bool
    spot: bool
    target: Tuple[float, float, float]
    hotspot: float
    falloff: float


@dataclass
class Camera:
    name: str
    position: Tuple[float, float, float]
    target: Tuple[float, float, float]
    roll: float
    lens: float
    near_range: float
    far_range: float


@dataclass
class Track:
    chunk_id: int               # 0xB020 position ... 0xB029 hide
    flags: int
    frames: np.ndarray          # (K,) uint32
    values: np.ndarray          # (K, 4) float32: see lib3dsc_key
    morph_names: List[str]      # morph tracks: one per key
    # per key: which of TCB/ease were stored (LIB3DSC_KEY_*), tension continuity bias, ease_to ease_from
    spline_flags: np.ndarray = field(default_factory=lambda: np.zeros(0, np.uint16))   # (K,) uint16
    tcb: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.float32))      # (K, 3) float32
    ease: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.float32))     # (K, 2) float32


@dataclass
class Node:
    chunk_id: int               # 0xB002 object, 0xB003 camera, ...
    id: int                     # NODE_ID, -1 if absent
    parent: int                 # NODE_HDR parent as stored, -1 none
    name: str
    instance: str
    flags1: int
    flags2: int
    pivot: Tuple[float, float, float]
    bbox: Optional[Tuple[float, ...]]
    tracks: List[Track]


@dataclass
class Scene:
    """Everything lib3dsc.read found in one file."""
    meshes: List[Mesh]
    materials: List[Material]
    cameras: List[Camera]
    lights: List[Light]
    nodes: List[Node]
    frames: Optional[Tuple[int, int]]   # KFSEG start, end
    current_frame: Optional[float]      # KFCURTIME in frames
    frame: float                        # the time placed at (keyframer)
    placement: str
    version: int
    mesh_version: int
    master_scale: float
    warnings: List[str]
    warning_count: int

    def __repr__(self) -> str:
        v = sum(len(m.points) for m in self.meshes)
        f = sum(len(m.faces) for m in self.meshes)
        return (f"<lib3dsc.Scene: {len(self.meshes)} meshes ({self.placement}), {v} points, {f} faces, "
                f"{len(self.materials)} materials, {len(self.cameras)} cameras, {len(self.lights)} lights, "
                f"{len(self.nodes)} nodes, {len(self.warnings)} warnings>")


def scene_from_dict(d: dict, placement: str) -> Scene:
    return Scene(
        meshes=[Mesh(**m) for m in d["meshes"]],
        materials=[Material(**{**m, "maps": [Map(**x) for x in m["maps"]]}) for m in d["materials"]],
        cameras=[Camera(**c) for c in d["cameras"]],
        lights=[Light(**x) for x in d["lights"]],
        nodes=[Node(**{**n, "tracks": [Track(**t) for t in n["tracks"]]}) for n in d["nodes"]],
        frames=d["frames"], current_frame=d["current_frame"], frame=d["frame"], placement=placement,
        version=d["version"], mesh_version=d["mesh_version"], master_scale=d["master_scale"],
        warnings=list(d["warnings"]) + list(d["placement_warnings"]), warning_count=d["warning_count"])
