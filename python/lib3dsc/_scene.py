"""The objects lib3dsc.read returns (made from the native module's dicts) and
lib3dsc.write takes: plain, editable dataclasses.  Every field has a default,
so a scene can be built from nothing.  An item read from a file remembers its
place in the read (`_origin`: the read's native scene, then the indices of
its parent and of itself), so lib3dsc.write starts from that item as the file
stored it (the scene layer's forms, raw chunks and unexposed fields, held by
Scene._native) and takes the fields shown here from Python.  An item put into
another scene than its read's is written as a new one."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, FrozenSet, List, Optional, Tuple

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


def _f32(a, cols):
    return np.ascontiguousarray(a, dtype=np.float32).reshape(-1, cols)


def _per_face(a, n, dtype, fill):
    return np.full(n, fill, dtype) if a is None else np.ascontiguousarray(a, dtype=dtype).reshape(-1)


# fields of a keyframer-placed mesh that a write without flatten cannot take
_VIEW_FIELDS = frozenset(("name", "points", "faces", "uv", "face_material", "smoothing", "edge_flags",
                          "matrix", "hidden", "object_flags"))

# The flag chunks of a mesh's, light's or camera's NAMED_OBJECT besides OBJ_HIDDEN (0x4011..0x4017).
OBJECT_FLAGS = frozenset(("lofter_visible", "no_cast", "matte", "fast", "procedural", "frozen", "no_receive"))


@dataclass
class Mesh:
    """One mesh: as stored (world-space vertices, `matrix` its MESH_MATRIX),
    or one drawing of it by the keyframer (a view: see lib3dsc.write)."""
    name: str = "mesh"
    points: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.float32))   # (N, 3) float32
    faces: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.uint32))     # (M, 3) uint32
    uv: Optional[np.ndarray] = None     # (N, 2) float32 or None
    face_material: Optional[np.ndarray] = None   # (M,) int32: index into Scene.materials, -1 none (default)
    smoothing: Optional[np.ndarray] = None       # (M,) uint32 smoothing-group masks (default 0)
    edge_flags: Optional[np.ndarray] = None      # (M,) uint16 face flags (default 7: all edges shown)
    matrix: np.ndarray = field(default_factory=lambda: np.eye(4))   # (4, 4) float64: the mesh matrix or the drawn transform
    mesh_index: int = 0         # the stored mesh drawn
    node: int = -1              # index into Scene.nodes drawing it; -1 as stored
    instance: str = ""          # the node's INSTANCE_NAME
    mirrored: bool = False      # the transform mirrors: faces were rewound
    hidden: bool = False        # OBJ_HIDDEN set on the stored mesh
    object_flags: FrozenSet[str] = frozenset()   # the object's other flags: OBJECT_FLAGS
    _origin: Optional[tuple] = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        # arrays of the read already have these types: nothing is copied for them
        object.__setattr__(self, "points", _f32(self.points, 3))
        object.__setattr__(self, "faces", np.ascontiguousarray(self.faces, dtype=np.uint32).reshape(-1, 3))
        if self.uv is not None:
            object.__setattr__(self, "uv", _f32(self.uv, 2))
        n = len(self.faces)
        object.__setattr__(self, "face_material", _per_face(self.face_material, n, np.int32, -1))
        object.__setattr__(self, "smoothing", _per_face(self.smoothing, n, np.uint32, 0))
        object.__setattr__(self, "edge_flags", _per_face(self.edge_flags, n, np.uint16, 7))
        object.__setattr__(self, "matrix", np.asarray(self.matrix, dtype=np.float64).reshape(4, 4))

    def __setattr__(self, name, value):
        # a drawn mesh (keyframer placement) notes an edit: write then needs flatten=True
        if name in _VIEW_FIELDS and self.__dict__.get("_view") is not None:
            self.__dict__["_edited"] = True
        object.__setattr__(self, name, value)

    def __repr__(self) -> str:
        return f"<Mesh {self.name!r}: {len(self.points)} points, {len(self.faces)} faces>"


@dataclass
class Map:
    """A texture or mask block.  chunk_id (0xA200 texture1, ...) and kind
    ("texture1", "bump", ...) name the same thing: give either (chunk_id
    wins when both are given)."""
    chunk_id: Optional[int] = None
    kind: str = "texture1"
    file_name: str = ""
    amount: float = 1.0         # 0..1
    u_scale: float = 1.0
    v_scale: float = 1.0
    u_offset: float = 0.0
    v_offset: float = 0.0
    rotation: float = 0.0       # degrees
    tiling: int = 0             # MAT_MAP_TILING flags as stored
    _origin: Optional[tuple] = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        from . import _lib3dsc
        if self.chunk_id is None:
            ids = [k for k, v in _lib3dsc._MAP_KINDS.items() if v == self.kind]
            if not ids:
                raise ValueError(f"unknown map kind {self.kind!r}: one of {sorted(_lib3dsc._MAP_KINDS.values())}")
            self.chunk_id = ids[0]
        elif self.chunk_id in _lib3dsc._MAP_KINDS:
            self.kind = _lib3dsc._MAP_KINDS[self.chunk_id]
        else:
            raise ValueError(f"chunk_id {self.chunk_id:#06x} is not a map block")


@dataclass
class Material:
    name: str = "material"
    defined: bool = True        # False: only named by a face list (not written)
    ambient: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    diffuse: Tuple[float, float, float] = (0.8, 0.8, 0.8)
    specular: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    shininess: float = 0.0      # 0..1, as the other fractions
    shininess_strength: float = 0.0
    transparency: float = 0.0
    self_illum: float = 0.0
    two_sided: bool = False
    shading: int = 3            # 0 wire, 1 flat, 2 Gouraud, 3 Phong, 4 metal
    maps: List[Map] = field(default_factory=list)
    shininess_3: float = 0.0            # MAT_SHIN3PCT
    transparency_falloff: float = 0.0   # MAT_XPFALL
    reflection_blur: float = 0.0        # MAT_REFBLUR
    _origin: Optional[tuple] = field(default=None, repr=False, compare=False)

    @classmethod
    def plain(cls, name: str) -> "Material":
        """A grey material of that name, for writing arrays that only name materials."""
        return cls(name=name, ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.8, 0.8))


@dataclass
class Light:
    name: str = "light"
    position: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    color: Tuple[float, float, float] = (1.0, 1.0, 1.0)
    multiplier: float = 1.0
    off: bool = False
    spot: bool = False          # a spotlight: target, hotspot and falloff apply
    target: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    hotspot: float = 0.0        # degrees
    falloff: float = 0.0        # degrees
    attenuate: bool = False     # DL_ATTENUATE
    inner_range: float = 0.0    # DL_INNER_RANGE
    outer_range: float = 0.0    # DL_OUTER_RANGE
    hidden: bool = False        # OBJ_HIDDEN
    object_flags: FrozenSet[str] = frozenset()   # OBJECT_FLAGS
    _origin: Optional[tuple] = field(default=None, repr=False, compare=False)


@dataclass
class Camera:
    name: str = "camera"
    position: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    target: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    roll: float = 0.0           # degrees
    lens: float = 50.0          # mm
    near_range: float = 0.0     # CAM_RANGES
    far_range: float = 0.0
    hidden: bool = False        # OBJ_HIDDEN
    object_flags: FrozenSet[str] = frozenset()   # OBJECT_FLAGS
    _origin: Optional[tuple] = field(default=None, repr=False, compare=False)


def _key_values(values, k: int) -> np.ndarray:
    """(K, 4) float32 from K rows of up to 4 values (the rest 0)."""
    v = np.asarray(values, dtype=np.float32)
    if v.ndim == 1 and k:
        v = v.reshape(k, -1)
    if v.ndim == 2 and v.shape[1] < 4:
        v = np.hstack([v, np.zeros((len(v), 4 - v.shape[1]), np.float32)])
    return np.ascontiguousarray(v, dtype=np.float32).reshape(-1, 4)


@dataclass
class Track:
    """One track: K keys.  values per key as the file stores them (the
    core's lib3dsc_key.value): position and scale x y z; rotation angle in
    radians and axis x y z, each key relative to the one before; FOV, roll,
    hotspot, falloff in value[0] (degrees), morph and hide nothing; colour r
    g b.  Columns past those given are 0."""
    chunk_id: int = 0xB020      # 0xB020 position ... 0xB029 hide (lib3dsc.POSITION_TRACK, ...)
    flags: int = 0              # the track header's flags (3: loop, 2: repeat)
    frames: np.ndarray = field(default_factory=lambda: np.zeros(0, np.uint32))       # (K,) uint32
    values: np.ndarray = field(default_factory=lambda: np.zeros((0, 4), np.float32))  # (K, 4) float32
    morph_names: List[str] = field(default_factory=list)   # morph tracks: one per key
    # per key: which of TCB/ease were stored (LIB3DSC_KEY_*), tension continuity bias, ease_to ease_from
    spline_flags: np.ndarray = field(default_factory=lambda: np.zeros(0, np.uint16))   # (K,) uint16
    tcb: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.float32))      # (K, 3) float32
    ease: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.float32))     # (K, 2) float32
    _origin: Optional[tuple] = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        self.frames = np.ascontiguousarray(self.frames, dtype=np.uint32).reshape(-1)
        k = len(self.frames)
        self.values = _key_values(self.values, k)
        for name, cols, dtype in (("spline_flags", 0, np.uint16), ("tcb", 3, np.float32), ("ease", 2, np.float32)):
            a = np.asarray(getattr(self, name))
            if a.size == 0 and k:
                a = np.zeros((k, cols) if cols else k, dtype)
            setattr(self, name, np.ascontiguousarray(a, dtype=dtype))


@dataclass
class Node:
    """A keyframer node.  Its name is its link to the mesh, camera or light it
    animates ("$$$DUMMY" for a dummy)."""
    chunk_id: int = 0xB002      # 0xB002 object, 0xB003 camera, ... (lib3dsc.OBJECT_NODE, ...)
    id: int = -1                # NODE_ID, -1 if absent
    parent: int = -1            # NODE_HDR parent as stored (the parent's id), -1 none
    name: str = ""
    instance: str = ""
    flags1: int = 0
    flags2: int = 0
    pivot: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    bbox: Optional[Tuple[float, ...]] = None    # min xyz, max xyz
    tracks: List[Track] = field(default_factory=list)
    _origin: Optional[tuple] = field(default=None, repr=False, compare=False)


@dataclass
class Scene:
    """Everything lib3dsc.read found in one file, or a scene built in Python."""
    meshes: List[Mesh] = field(default_factory=list)
    materials: List[Material] = field(default_factory=list)
    cameras: List[Camera] = field(default_factory=list)
    lights: List[Light] = field(default_factory=list)
    nodes: List[Node] = field(default_factory=list)
    frames: Optional[Tuple[int, int]] = None    # KFSEG start, end
    current_frame: Optional[float] = None       # KFCURTIME in frames
    frame: float = 0.0                          # the time placed at (keyframer)
    placement: str = "as_stored"
    version: int = 3
    mesh_version: int = 3
    master_scale: float = 1.0
    warnings: List[str] = field(default_factory=list)
    warning_count: int = 0
    _native: Any = field(default=None, repr=False, compare=False)
    _drawn: frozenset = field(default=frozenset(), repr=False, compare=False)   # stored meshes drawn (keyframer)

    def __repr__(self) -> str:
        v = sum(len(m.points) for m in self.meshes)
        f = sum(len(m.faces) for m in self.meshes)
        return (f"<lib3dsc.Scene: {len(self.meshes)} meshes ({self.placement}), {v} points, {f} faces, "
                f"{len(self.materials)} materials, {len(self.cameras)} cameras, {len(self.lights)} lights, "
                f"{len(self.nodes)} nodes, {len(self.warnings)} warnings>")


def origin_in(obj: Any, parent: Optional[tuple]) -> int:
    """The item's index in the read's list, when parent is where it was read from (the scene's native
    handle as a 1-tuple, or the parent item's origin); else -1 (an item made in Python, or read elsewhere)."""
    o = obj._origin
    if o is None or parent is None or len(o) != len(parent) + 1 or o[0] is not parent[0] or o[1:-1] != parent[1:]:
        return -1
    return o[-1]


def item_dict(obj: Any, parent: Optional[tuple] = None, **extra: Any) -> dict:
    """An item's public fields and its origin (origin_in), as the native module takes them."""
    d = {k: v for k, v in vars(obj).items() if not k.startswith("_")}
    d["origin"] = origin_in(obj, parent)
    d.update(extra)
    return d


def node_dict(n: "Node", parent: Optional[tuple] = None) -> dict:
    """A node with its tracks, their arrays of the native types."""
    c = np.ascontiguousarray
    own = n._origin if origin_in(n, parent) >= 0 else None
    return item_dict(n, parent, tracks=[item_dict(
        t, own, frames=c(t.frames, np.uint32).reshape(-1), values=_key_values(t.values, len(t.frames)),
        spline_flags=c(t.spline_flags, np.uint16).reshape(-1), tcb=c(t.tcb, np.float32).reshape(-1, 3),
        ease=c(t.ease, np.float32).reshape(-1, 2), morph_names=list(t.morph_names)) for t in n.tracks])


def _listed(cls, items, parent):
    return [cls(**it, _origin=parent + (i,)) for i, it in enumerate(items)]


def scene_from_dict(d: dict, placement: str) -> Scene:
    placed = placement == "keyframer"
    native = (d["native"],)
    meshes = [Mesh(**m, _origin=None if placed else native + (i,)) for i, m in enumerate(d["meshes"])]
    if placed:
        # views of the stored meshes: the native read made their arrays read-only for good
        # (some share the stored meshes' memory); field assignments are noted
        for m in meshes:
            m.__dict__["_view"] = d["native"]   # a view of this read's stored meshes
    return Scene(
        meshes=meshes,
        materials=[Material(**{**m, "maps": _listed(Map, m["maps"], native + (i,))}, _origin=native + (i,))
                   for i, m in enumerate(d["materials"])],
        cameras=_listed(Camera, d["cameras"], native),
        lights=_listed(Light, d["lights"], native),
        nodes=[Node(**{**n, "tracks": _listed(Track, n["tracks"], native + (i,))}, _origin=native + (i,))
               for i, n in enumerate(d["nodes"])],
        frames=d["frames"], current_frame=d["current_frame"], frame=d["frame"], placement=placement,
        version=d["version"], mesh_version=d["mesh_version"], master_scale=d["master_scale"],
        warnings=list(d["warnings"]) + list(d["placement_warnings"]), warning_count=d["warning_count"],
        _native=d["native"], _drawn=frozenset(m["mesh_index"] for m in d["meshes"]) if placed else frozenset())
