"""lib3dsc: Autodesk 3D Studio (.3ds) files as numpy arrays.

    import lib3dsc
    scene = lib3dsc.read("room.3ds")          # meshes as the keyframer draws them
    for m in scene.meshes:
        m.points, m.faces, m.uv               # (N,3) float32, (M,3) uint32, (N,2) or None

lib3dsc.info(path), lib3dsc.iter_chunks(path), lib3dsc.write(target, scene_or_arrays);
import lib3dsc.meshio / lib3dsc.trimesh to register the readers with those libraries.
"""
from __future__ import annotations

# The VTK build installs lib3dsc/vtk.py into the system's dist-packages with no
# __init__.py: extending __path__ lets `import lib3dsc.vtk` find it from here.
from pkgutil import extend_path

__path__ = extend_path(__path__, __name__)

import io
import os
import warnings as _warnings
from typing import Any, BinaryIO, Iterator, Optional, Sequence, Union

import numpy as np

from . import _lib3dsc
from ._scene import (OBJECT_FLAGS, Camera, Error, Light, Map, Material, Mesh, Node, ParseWarning, Scene, Track,
                     item_dict, node_dict, origin_in, scene_from_dict)
from .keyframer import Keyframer, rotation_keys
from .shading import smooth_normals, uv_transform

__all__ = ["read", "info", "iter_chunks", "write", "find_texture", "Error", "ParseWarning", "Scene",
           "Mesh", "Material", "Map", "Light", "Camera", "Node", "Track", "Keyframer", "rotation_keys", "smooth_normals", "uv_transform"] + sorted(_lib3dsc._CHUNK_IDS) + ["MAP_KINDS", "OBJECT_FLAGS"]
__version__: str = _lib3dsc.__version__  # lib3dsc.h's LIB3DSC_VERSION_*

# Node kinds and track kinds (chunk ids, from the core's chunks.h): Node.chunk_id, Track.chunk_id.
AMBIENT_NODE: int = _lib3dsc._CHUNK_IDS["AMBIENT_NODE"]
OBJECT_NODE: int = _lib3dsc._CHUNK_IDS["OBJECT_NODE"]
CAMERA_NODE: int = _lib3dsc._CHUNK_IDS["CAMERA_NODE"]
CAMERA_TARGET_NODE: int = _lib3dsc._CHUNK_IDS["CAMERA_TARGET_NODE"]
LIGHT_NODE: int = _lib3dsc._CHUNK_IDS["LIGHT_NODE"]
LIGHT_TARGET_NODE: int = _lib3dsc._CHUNK_IDS["LIGHT_TARGET_NODE"]
SPOTLIGHT_NODE: int = _lib3dsc._CHUNK_IDS["SPOTLIGHT_NODE"]
POSITION_TRACK: int = _lib3dsc._CHUNK_IDS["POSITION_TRACK"]
ROTATION_TRACK: int = _lib3dsc._CHUNK_IDS["ROTATION_TRACK"]
SCALE_TRACK: int = _lib3dsc._CHUNK_IDS["SCALE_TRACK"]
FOV_TRACK: int = _lib3dsc._CHUNK_IDS["FOV_TRACK"]
ROLL_TRACK: int = _lib3dsc._CHUNK_IDS["ROLL_TRACK"]
COLOR_TRACK: int = _lib3dsc._CHUNK_IDS["COLOR_TRACK"]
MORPH_TRACK: int = _lib3dsc._CHUNK_IDS["MORPH_TRACK"]
HOTSPOT_TRACK: int = _lib3dsc._CHUNK_IDS["HOTSPOT_TRACK"]
FALLOFF_TRACK: int = _lib3dsc._CHUNK_IDS["FALLOFF_TRACK"]
HIDE_TRACK: int = _lib3dsc._CHUNK_IDS["HIDE_TRACK"]
MAP_KINDS: dict = dict(_lib3dsc._MAP_KINDS)   # map chunk id -> kind ("texture1", ...)

Source = Union[str, "os.PathLike[str]", bytes, bytearray, memoryview, BinaryIO]
_PIECE = 1 << 16


def _is_path(source: Any) -> bool:
    return isinstance(source, (str, os.PathLike))


def read(source: Source, *, strict: bool = False, placement: str = "keyframer",
         frame: Optional[float] = None) -> Scene:
    """Read a .3ds file into a Scene.

    source: a path (str or os.PathLike), a binary file object, or the bytes.
    strict: every warning is an error (else damaged parts are skipped, each
        with a ParseWarning through the warnings module, and listed in
        Scene.warnings).
    placement: "keyframer" (default): meshes as the keyframer draws them at
        `frame` (default the segment start), one per drawing node, instances
        included, hidden ones left out (views: their arrays are read-only for
        good, some sharing the stored meshes' memory; assign new arrays, see
        lib3dsc.write); "as_stored": each mesh once, its vertices as the file
        stores them (editable).
    The GIL is released while the file is parsed.  Raises lib3dsc.Error
    (with code, offset, chunk_path) for a file that cannot be read; in
    lenient mode its `scene` is what was read before the damage.
    """
    if _is_path(source):
        d = _lib3dsc._read_path(os.fspath(source), strict, placement, frame)
    else:
        data = source.read() if hasattr(source, "read") else source
        d = _lib3dsc._read_bytes(bytes(data), strict, placement, frame)
    if d["error"] is not None:
        err = Error.from_dict(d["error"])
        if not strict:
            err.scene = scene_from_dict(d, placement)   # what lenient reading kept
        raise err
    scene = scene_from_dict(d, placement)
    for w in scene.warnings:
        _warnings.warn(w, ParseWarning, stacklevel=2)
    return scene


def info(path: Union[str, "os.PathLike[str]"], *, strict: bool = False) -> dict:
    """The record `3dsc info --json` prints, from the same library calls.

    Counts, bounds, the drawn counts at the segment start, the first 100
    warnings; "ok" False with "error" (the message) for a damaged file:
    info never raises for bad input.
    """
    return _lib3dsc._info(os.fspath(path), strict)


def find_texture(model_dir: Union[str, "os.PathLike[str]"], stored: str,
                 search_path: Sequence[Union[str, "os.PathLike[str]"]] = ()) -> Optional[str]:
    """The path of the texture file a map name (`Map.file_name`) names, by the
    rule every lib3dsc adapter follows: its file name only (no folders, no
    ".."), looked for in model_dir and then each folder of search_path,
    ignoring ASCII case (IMAGE1.JPG finds image1.jpg).  None, with a
    ParseWarning saying where it looked, when there is no such file."""
    path, warning = _lib3dsc._find_texture(os.fspath(model_dir), stored, [os.fspath(p) for p in search_path])
    if path is None:
        _warnings.warn(warning, ParseWarning, stacklevel=2)
    return path


def iter_chunks(source: Source, *, strict: bool = False) -> Iterator[dict]:
    """The chunk tree, lazily, in file order: one dict per chunk with id, name,
    offset, length, depth, parent_id, known and value (its decoded fields, the
    element count for arrays, None for containers).  The file is read in
    64 KiB pieces as the iteration goes.  Raises lib3dsc.Error where parsing
    stops; lenient-mode warnings go through the warnings module."""
    if _is_path(source):
        f: BinaryIO = open(source, "rb")
        close = True
    elif hasattr(source, "read"):
        f, close = source, False  # type: ignore[assignment]
    else:
        f, close = io.BytesIO(bytes(source)), True  # type: ignore[arg-type]
    walker = _lib3dsc._ChunkWalker(strict)
    try:
        while True:
            piece = f.read(_PIECE)
            records = walker.feed(piece) if piece else walker.finish()
            for w in walker.take_warnings():
                _warnings.warn(w, ParseWarning, stacklevel=2)
            yield from records
            err = walker.error()
            if err is not None:
                raise Error.from_dict(err)
            if not piece:
                return
    finally:
        if close:
            f.close()


def _mesh_dict(m: Mesh, n_materials: int, read: Optional[tuple], stored_matrix: bool = True) -> dict:
    """A mesh's fields as the native writer takes them (arrays checked, of its types)."""
    name = m.name
    pts = np.ascontiguousarray(m.points, dtype=np.float32).reshape(-1, 3)
    tri = np.asarray(m.faces)
    if tri.size and (tri.min() < 0 or tri.max() >= len(pts)):
        raise Error(f"mesh {name!r}: a face index is not below the vertex count {len(pts)}", -10)
    d = dict(name=name, points=pts, faces=np.ascontiguousarray(tri, dtype=np.uint32).reshape(-1, 3),
             hidden=bool(m.hidden), object_flags=list(m.object_flags), origin=origin_in(m, read))
    n = len(d["faces"])
    d["uv"] = None if m.uv is None else np.ascontiguousarray(m.uv, dtype=np.float32).reshape(-1, 2)
    if d["uv"] is not None and len(d["uv"]) != len(pts):
        raise Error(f"mesh {name!r}: {len(d['uv'])} uv rows for {len(pts)} points", -8)
    for key, dtype, fill in (("face_material", np.int32, -1), ("smoothing", np.uint32, 0),
                             ("edge_flags", np.uint16, 7)):
        value = getattr(m, key)
        arr = np.full(n, fill, dtype) if value is None else np.ascontiguousarray(value, dtype=dtype).reshape(-1)
        if len(arr) != n:
            raise Error(f"mesh {name!r}: {len(arr)} {key} entries for {n} faces", -8)
        d[key] = arr
    fm = d["face_material"]
    if len(fm) and (fm.max() >= n_materials or fm.min() < -1):
        raise Error(f"mesh {name!r}: face material {int(fm.max())} of {n_materials} materials", -10)
    d["matrix"] = _stored_matrix(np.asarray(m.matrix, dtype=np.float64).reshape(4, 4)) if stored_matrix else None
    return d


def _stored_matrix(m4: np.ndarray) -> np.ndarray:
    """A 4x4 (points as columns) as MESH_MATRIX's 3 axes then origin."""
    return np.concatenate([m4[:3, 0], m4[:3, 1], m4[:3, 2], m4[:3, 3]]).astype(np.float32)


def _scene_dict(scene: Scene, flatten: bool) -> dict:
    read = (scene._native,) if scene._native is not None else None
    placed = scene.placement == "keyframer" and read is not None
    nm = len(scene.materials)

    def view(m: Mesh) -> bool:   # a drawing of this scene's stored meshes
        return placed and m.__dict__.get("_view") is scene._native

    if placed and not flatten:
        edited = [m.name for m in scene.meshes if view(m) and m.__dict__.get("_edited")]
        if edited:
            raise Error(f"mesh {edited[0]!r} of a keyframer-placed scene was edited: its meshes are views of "
                        "the stored ones; read with placement=\"as_stored\" to edit them, or write with "
                        "flatten=True to write the placed geometry without keyframer", -1)
        removed = scene._drawn - {m.mesh_index for m in scene.meshes if view(m)}   # all its drawings removed
        stored = [i for i in range(_lib3dsc._native_mesh_count(scene._native)) if i not in removed]
        meshes = [_mesh_dict(m, nm, read) for m in scene.meshes if not view(m)]
    else:
        stored = []
        # drawn meshes (flattened) have no mesh matrix: their points are placed
        meshes = [_mesh_dict(m, nm, read, stored_matrix=not view(m)) for m in scene.meshes]
    return dict(
        version=scene.version, mesh_version=scene.mesh_version, master_scale=scene.master_scale,
        materials=[item_dict(m, read, maps=[item_dict(x, m._origin if origin_in(m, read) >= 0 else None)
                                            for x in m.maps]) for m in scene.materials],
        stored_meshes=stored, meshes=meshes,
        lights=[item_dict(x, read) for x in scene.lights], cameras=[item_dict(c, read) for c in scene.cameras],
        keyframer=not flatten,
        nodes=[node_dict(n, read) for n in scene.nodes],
        frames=scene.frames, current_frame=scene.current_frame)


def write(target: Union[str, "os.PathLike[str]", BinaryIO], scene_or_arrays: Any = None, *,
          flatten: bool = False, **arrays: Any) -> None:
    """Write a .3ds file through the scene layer's writer (write_scene).

    scene_or_arrays: a Scene: all of it (meshes, materials, cameras, lights,
    the keyframer's nodes and tracks, the settings).  Items read from a file
    are written from their stored form (an unedited scene of a well-formed
    file gives its bytes back); new ones from their fields.  A scene read
    with placement="keyframer" writes its stored meshes and its keyframer
    (placement is a view; editing a drawn mesh then raises lib3dsc.Error);
    flatten=True writes the meshes as they are (placed) and no keyframer.
    Or a mapping with points, faces and optionally uv, face_material (with
    material_names), smoothing, edge_flags, matrix (4x4) and name for one
    mesh; the same may be given as keywords.  Names follow the scene layer's rules (10
    bytes, "~2" where taken; meshes over 65535 vertices or faces become
    parts "name.1", ...).  Raises lib3dsc.Error if the writer refuses.
    """
    if isinstance(scene_or_arrays, Scene):
        scene = scene_or_arrays
    else:
        spec = dict(scene_or_arrays or {}, **arrays)
        names = spec.pop("material_names", None) or []
        matrix = spec.pop("matrix", None)
        mesh = Mesh(name=spec.pop("name", "mesh"), **spec)
        scene = Scene(meshes=[mesh], materials=[Material.plain(n) for n in names])
        d = _scene_dict(scene, False)
        if matrix is None:
            d["meshes"][0]["matrix"] = None   # no MESH_MATRIX unless given
        else:
            m = np.asarray(matrix, dtype=np.float64)
            d["meshes"][0]["matrix"] = (m.reshape(12).astype(np.float32) if m.size == 12   # MESH_MATRIX's own layout
                                        else _stored_matrix(m.reshape(4, 4)))
        return _write_bytes(target, _native_write(None, d))
    _write_bytes(target, _native_write(scene._native, _scene_dict(scene, flatten)))


def _native_write(native: Any, d: dict) -> Any:
    try:
        return _lib3dsc._write_scene(native, d)
    except (ValueError, TypeError, RuntimeError) as e:   # a field the native types do not take
        raise Error(f"cannot write the scene: {e}", -1) from e


def _write_bytes(target: Any, out: Any) -> None:
    if isinstance(out, dict):
        raise Error.from_dict(out)
    if _is_path(target):
        with open(target, "wb") as f:
            f.write(out)
    else:
        target.write(out)  # type: ignore[union-attr]
