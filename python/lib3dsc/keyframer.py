"""The keyframer of a Scene already read, evaluated at any frame by the scene
layer (TCB splines, ease, hierarchy, pivots, hide and morph tracks), with the
meshes placed and the cameras and lights posed as lib3dsc.read places them.

    scene = lib3dsc.read("x.3ds", placement="as_stored")
    kf = lib3dsc.Keyframer(scene)
    at = kf.evaluate(range(kf.frames[0], kf.frames[1] + 1))
    at.world[f, i]          # (4, 4): node i's world matrix at the f-th frame asked
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, List, Optional, Tuple, Union

import numpy as np

from . import _lib3dsc
from ._scene import Scene, item_dict, node_dict

Frames = Union[float, Iterable[float]]


@dataclass
class NodeSamples:
    """Every node at each frame asked (F frames, N nodes, in Scene.nodes order)."""
    frames: np.ndarray          # (F,) float64
    world: np.ndarray           # (F, N, 4, 4): the node's world matrix (points are columns)
    object: np.ndarray          # (F, N, 4, 4): world * T(-pivot), where the mesh's object space goes
    position: np.ndarray        # (F, N, 3): the tracks' local values
    rotation: np.ndarray        # (F, N, 4): w x y z, absolute
    scale: np.ndarray           # (F, N, 3)
    hidden: np.ndarray          # (F, N) bool: by the hide track
    fov: np.ndarray             # (F, N) degrees, NaN where the node has no such track
    roll: np.ndarray            # (F, N)
    hotspot: np.ndarray         # (F, N)
    falloff: np.ndarray         # (F, N)
    color: np.ndarray           # (F, N, 3), NaN where no colour track
    morph: List[List[Optional[str]]]   # [F][N]: the morph track's object, None without one


@dataclass
class DrawnSamples:
    """What lib3dsc.read(placement="keyframer") draws at each frame: D drawings,
    the same list at every frame (mesh-less ones last, node -1)."""
    frames: np.ndarray          # (F,)
    node: np.ndarray            # (D,) int32 index into Scene.nodes, -1: a mesh no node draws
    node_mesh: np.ndarray       # (D,) int32 the mesh the node names
    instance: List[str]         # (D,) INSTANCE_NAME
    mesh: np.ndarray            # (F, D) int32 the mesh drawn (a morph target where one applies)
    transform: np.ndarray       # (F, D, 4, 4) stored vertices -> drawn ones
    hidden: np.ndarray          # (F, D) bool
    mirrors: np.ndarray         # (F, D) bool: det(transform) < 0
    warnings: List[str]         # morph targets refused


@dataclass
class CameraSamples:
    """Scene.cameras at each frame (F frames, C cameras)."""
    position: np.ndarray        # (F, C, 3)
    target: np.ndarray          # (F, C, 3)
    roll: np.ndarray            # (F, C) degrees
    fov: np.ndarray             # (F, C) degrees, horizontal: the FOV track's, else the lens's (2400 / lens)
    lens: np.ndarray            # (F, C) mm
    hidden: np.ndarray          # (F, C) bool
    frame: np.ndarray           # (F, C, 4, 4): columns right, up, backwards (looking down -Z), position


@dataclass
class LightSamples:
    """Scene.lights at each frame (F frames, L lights)."""
    position: np.ndarray        # (F, L, 3)
    target: np.ndarray          # (F, L, 3) (spots)
    color: np.ndarray           # (F, L, 3)
    hotspot: np.ndarray         # (F, L) degrees, full cone
    falloff: np.ndarray         # (F, L)
    hidden: np.ndarray          # (F, L) bool
    frame: np.ndarray           # (F, L, 4, 4): a spot's frame looking down -Z at its target


def _frames(frames: Frames) -> List[float]:
    if np.ndim(frames) == 0:
        return [float(frames)]  # type: ignore[arg-type]
    return [float(f) for f in frames]  # type: ignore[union-attr]


class Keyframer:
    """The scene layer's keyframer over a Scene's nodes, tracks, cameras and
    lights (and, for a Scene read with placement="as_stored", its meshes):
    no file is read again.  Frames are floats (keys sit on integers); ease is
    on unless ease=False (as lib3ds)."""

    def __init__(self, scene: Scene):
        self._stored = scene.placement == "as_stored"
        meshes = [dict(name=m.name, vertex_count=len(m.points),
                       matrix=np.concatenate([m.matrix[:3, c] for c in range(4)]).tolist())
                  for m in scene.meshes] if self._stored else []
        cams = [item_dict(c) for c in scene.cameras]
        lights = [item_dict(x) for x in scene.lights]
        self._kf = _lib3dsc._Keyframer([node_dict(n) for n in scene.nodes], scene.frames, meshes, cams, lights)
        t = self._kf.tree()
        self.object_nodes: np.ndarray = t["object_nodes"].astype(bool)   # (N,) an object node (meshes, dummies)
        self.dummies: np.ndarray = t["dummies"].astype(bool)   # (N,) a $$$DUMMY node (draws nothing)
        self.parents: np.ndarray = t["parents"]           # (N,) node index of each node's parent, -1 root
        self.ids: np.ndarray = t["ids"]                   # (N,) NODE_ID, or the sequence number
        self.warnings: List[str] = t["warnings"]          # unknown parents, cycles, duplicate ids
        self.frames: Tuple[float, float] = t["frames"]    # the segment (KFSEG), (0, 0) without one
        self.is_animated: bool = t["animated"]            # a track has keys on more than one frame
        self.camera_nodes: np.ndarray = t["camera_nodes"]  # per Scene.cameras: the node moving it, -1 none
        self.camera_target_nodes: np.ndarray = t["camera_target_nodes"]
        self.light_nodes: np.ndarray = t["light_nodes"]   # per Scene.lights
        self.light_target_nodes: np.ndarray = t["light_target_nodes"]

    def __len__(self) -> int:
        return self._kf.size()

    def _need_meshes(self) -> None:
        if not self._stored:
            raise ValueError("mesh placement needs a Scene read with placement=\"as_stored\"")

    def mesh_local(self, mesh_index: int) -> np.ndarray:
        """(4, 4): the stored mesh's vertices to its object space (the inverse
        of its mesh matrix, with the mirror 3D Studio applies), the same for
        every node drawing it: DrawnSamples.transform = NodeSamples.object
        of the node @ mesh_local(the mesh drawn)."""
        self._need_meshes()
        return self._kf.mesh_local(mesh_index)

    def evaluate(self, frames: Frames, *, ease: bool = True) -> NodeSamples:
        """Every node at each of frames (a number or a sequence)."""
        f = _frames(frames)
        return NodeSamples(frames=np.asarray(f), **self._kf.nodes(f, ease))

    def drawn(self, frames: Frames, *, ease: bool = True) -> DrawnSamples:
        """The meshes as placement draws them at each of frames."""
        self._need_meshes()
        f = _frames(frames)
        return DrawnSamples(frames=np.asarray(f), **self._kf.drawn(f, ease))

    def views(self, frames: Frames, *, ease: bool = True) -> Tuple[CameraSamples, LightSamples]:
        """The cameras and lights as posed at each of frames."""
        d = self._kf.views(_frames(frames), ease)
        return CameraSamples(**d["cameras"]), LightSamples(**d["lights"])


def rotation_keys(rotations) -> Tuple[np.ndarray, np.ndarray]:
    """Absolute rotations, one per key ((K, 4) w x y z), as ROT_TRACK_TAG key values:
    (K, 4) float32 (angle in radians, axis x y z), each the short-way turn from the
    previous key's rotation as a reader rebuilds it from the stored floats, so rounding
    does not accumulate along the track; and (K, 4) float64, the rotation the stored keys
    give at each key (w x y z). The scene layer's one conversion (keyframer.hpp)."""
    q = np.ascontiguousarray(rotations, np.float64).reshape(-1, 4)
    return _lib3dsc._rotation_keys(q)
