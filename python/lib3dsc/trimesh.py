"""`import lib3dsc.trimesh` registers a .3ds loader with trimesh.

trimesh.load("x.3ds", process=False) gives a trimesh.Scene with one named
geometry per drawn mesh (a node's instance gets "name:instance", a name met
again "name.2", ...).  A mesh with UVs whose first face's material has a
texture map (MAT_TEXMAP) found beside the file gets a textured visual
(TextureVisuals with that image, when Pillow is installed); other meshes a
colour per face from their materials' diffuse colours.

Finding the texture: lib3dsc.find_texture's rule, the one every adapter
follows (the stored name's file name beside the file, ASCII case ignored:
IMAGE1.JPG finds image1.jpg).  Faces without a material are the scene
layer's grey (150, 150, 150).
"""
from __future__ import annotations

import os
import warnings as _warnings
from typing import Optional

import numpy as np
import trimesh as _trimesh

from . import ParseWarning as _ParseWarning
from . import _lib3dsc
from . import find_texture as _find_texture
from . import read as _read

__all__ = ["load_3ds", "find_texture"]

_TEXTURE1 = 0xA200
_GREY = np.array(_lib3dsc._NO_MATERIAL_COLOR + (255,), np.uint8)


def find_texture(directory: str, stored: str) -> Optional[str]:
    """The path of the texture file `stored` names, beside the .3ds file in
    `directory`: lib3dsc.find_texture's rule (file name only, ASCII case
    ignored); None without a warning when there is none."""
    if not stored or not directory:
        return None
    with _warnings.catch_warnings():
        _warnings.simplefilter("ignore", _ParseWarning)
        return _find_texture(directory, stored)


def _visual(mesh, scene, directory):
    mats = scene.materials
    if mesh.uv is not None and len(mesh.face_material) and mesh.face_material[0] >= 0:
        mat = mats[mesh.face_material[0]]
        tex = next((m for m in mat.maps if m.chunk_id == _TEXTURE1), None)
        path = find_texture(directory, tex.file_name) if tex else None
        if path:
            try:
                from PIL import Image
            except ImportError:
                Image = None
            if Image is not None:
                image = Image.open(path)
                material = _trimesh.visual.material.SimpleMaterial(
                    image=image, diffuse=np.append(np.round(np.asarray(mat.diffuse) * 255), 255).astype(np.uint8),
                    name=mat.name)
                return _trimesh.visual.TextureVisuals(uv=mesh.uv, material=material)
    colors = np.tile(_GREY, (len(mesh.faces), 1))
    for i, mat in enumerate(mats):
        rgba = np.append(np.round(np.asarray(mat.diffuse) * 255), 255).astype(np.uint8)
        colors[mesh.face_material == i] = rgba
    return _trimesh.visual.ColorVisuals(face_colors=colors)


def load_3ds(file_obj, file_type=None, resolver=None, metadata=None, **kwargs):
    """trimesh's loader signature: the kwargs of a trimesh.Scene (each geometry's Trimesh kwargs by name)."""
    directory = ""
    name = getattr(file_obj, "name", None)
    if isinstance(name, str):
        directory = os.path.dirname(os.path.abspath(name))
    options = {k: kwargs.pop(k) for k in ("placement", "frame", "strict") if k in kwargs}
    scene = _read(file_obj, **options)
    process = kwargs.get("process", True)
    geometry = {}
    for m in scene.meshes:
        key = f"{m.name}:{m.instance}" if m.instance else m.name
        base, n = key, 1
        while key in geometry:
            n += 1
            key = f"{base}.{n}"
        geometry[key] = dict(vertices=m.points, faces=m.faces, visual=_visual(m, scene, directory),
                             process=process, metadata={"name": key, "node": m.node})
    return {"geometry": geometry}


_trimesh.exchange.load.mesh_loaders["3ds"] = load_3ds
_trimesh.exchange.load.mesh_loaders["prj"] = load_3ds   # 3D Studio projects: the same sections
