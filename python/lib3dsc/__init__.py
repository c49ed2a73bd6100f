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
from ._scene import (Camera, Error, Light, Map, Material, Mesh, Node, ParseWarning, Scene, Track,
                     scene_from_dict)
from .keyframer import Keyframer
from .shading import smooth_normals, uv_transform

__all__ = ["read", "info", "iter_chunks", "write", "find_texture", "Error", "ParseWarning", "Scene",
           "Mesh", "Material", "Map", "Light", "Camera", "Node", "Track", "Keyframer", "smooth_normals", "uv_transform"]
__version__: str = _lib3dsc.__version__  # lib3dsc.h's LIB3DSC_VERSION_*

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
        included, hidden ones left out; "as_stored": each mesh once, its
        vertices as the file stores them.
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


def _mesh_arrays(name: str, points: Any, faces: Any, uv: Any = None, face_material: Any = None,
                 smoothing: Any = None, edge_flags: Any = None, matrix: Any = None) -> dict:
    pts = np.ascontiguousarray(points, dtype=np.float32).reshape(-1, 3)
    tri = np.asarray(faces)
    if tri.size and (tri.min() < 0 or tri.max() >= len(pts)):
        raise Error(f"mesh {name!r}: a face index is not below the vertex count {len(pts)}", -10)
    d = dict(name=name, points=pts, faces=np.ascontiguousarray(tri, dtype=np.uint32).reshape(-1, 3))
    n = len(d["faces"])
    d["uv"] = None if uv is None else np.ascontiguousarray(uv, dtype=np.float32).reshape(-1, 2)
    if d["uv"] is not None and len(d["uv"]) != len(pts):
        raise Error(f"mesh {name!r}: {len(d['uv'])} uv rows for {len(pts)} points", -8)
    for key, value, dtype in (("face_material", face_material, np.int32), ("smoothing", smoothing, np.uint32),
                              ("edge_flags", edge_flags, np.uint16)):
        arr = None if value is None else np.ascontiguousarray(value, dtype=dtype).reshape(-1)
        if arr is not None and len(arr) != n:
            raise Error(f"mesh {name!r}: {len(arr)} {key} entries for {n} faces", -8)
        d[key] = arr
    d["matrix"] = None if matrix is None else np.ascontiguousarray(matrix, dtype=np.float32).reshape(12)
    return d


def _stored_matrix(m4: np.ndarray) -> np.ndarray:
    """A 4x4 (points as columns) as MESH_MATRIX's 3 axes then origin."""
    return np.concatenate([m4[:3, 0], m4[:3, 1], m4[:3, 2], m4[:3, 3]])


def write(target: Union[str, "os.PathLike[str]", BinaryIO], scene_or_arrays: Any = None, **arrays: Any) -> None:
    """Write a .3ds file.

    scene_or_arrays: a Scene (its meshes as they are: a keyframer-placed scene
    is written as placed, without keyframer; materials with colours,
    shininess, transparency and maps), or a mapping with points, faces and
    optionally uv, face_material (with material_names), smoothing,
    edge_flags and name for one mesh; the same may be given as keywords.
    Meshes over 65535 vertices or faces are split into parts "name.1", ...
    as the core's writer does.  Raises lib3dsc.Error if the writer refuses.
    """
    if isinstance(scene_or_arrays, Scene):
        scene = scene_or_arrays
        keep_matrix = scene.placement == "as_stored"
        meshes = [_mesh_arrays(m.name, m.points, m.faces, m.uv, m.face_material, m.smoothing, m.edge_flags,
                               _stored_matrix(m.matrix) if keep_matrix else None) for m in scene.meshes]
        materials = [dict(vars(m), maps=[vars(x) for x in m.maps]) for m in scene.materials]
    else:
        spec = dict(scene_or_arrays or {}, **arrays)
        names = spec.pop("material_names", None) or []
        meshes = [_mesh_arrays(spec.pop("name", "mesh"), **spec)]
        materials = [vars(Material.plain(n)) for n in names]
    for m in meshes:
        fm = m["face_material"]
        if fm is not None and len(fm) and fm.max() >= len(materials):
            raise Error(f"mesh {m['name']!r}: face material {int(fm.max())} of {len(materials)} materials", -10)
    out = _lib3dsc._write(meshes, materials)
    if isinstance(out, dict):
        raise Error.from_dict(out)
    if _is_path(target):
        with open(target, "wb") as f:
            f.write(out)
    else:
        target.write(out)  # type: ignore[union-attr]
