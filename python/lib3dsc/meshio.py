"""`import lib3dsc.meshio` registers the "3ds" format (.3ds, and 3D Studio
projects .prj, which hold the same sections) with meshio.

meshio.read("x.3ds") gives every drawn mesh's points (one points array, the
meshes one after another) and one "triangle" cell block per mesh, with cell
data "object" (the mesh's index in lib3dsc.read's list), "material" (index
into its materials, -1 none) and "smoothing" (group masks), and point data
"uv" (NaN for points of meshes without UVs) when any mesh has UVs.
meshio.write("x.3ds", mesh) writes the triangle blocks as one mesh each,
with the cell data "material" and "smoothing" and point data "uv" if given.
"""
from __future__ import annotations

import numpy as np
import meshio as _meshio

from . import read as _read
from . import write as _write

__all__ = ["read", "write"]


def read(filename, **kwargs) -> "_meshio.Mesh":
    """The file as a meshio.Mesh; kwargs go to lib3dsc.read (placement, frame, strict)."""
    scene = _read(filename, **kwargs)
    meshes = scene.meshes
    points = np.concatenate([m.points for m in meshes]) if meshes else np.zeros((0, 3), np.float32)
    cells, objects, materials, smoothing = [], [], [], []
    start = 0
    for i, m in enumerate(meshes):
        cells.append(("triangle", m.faces.astype(np.int64) + start))
        objects.append(np.full(len(m.faces), i, dtype=np.int32))
        materials.append(m.face_material)
        smoothing.append(m.smoothing)
        start += len(m.points)
    point_data = {}
    if any(m.uv is not None for m in meshes):
        point_data["uv"] = np.concatenate(
            [m.uv if m.uv is not None else np.full((len(m.points), 2), np.nan, np.float32) for m in meshes])
    cell_data = {"object": objects, "material": materials, "smoothing": smoothing} if meshes else {}
    return _meshio.Mesh(points, cells, point_data=point_data, cell_data=cell_data)


def write(filename, mesh: "_meshio.Mesh", **kwargs) -> None:
    """Write the triangle blocks of a meshio.Mesh as .3ds meshes "object0", ...

    Every block is written with the points its faces use; "material" cell
    data indexes material names "material0", ... (written as materials)."""
    import lib3dsc
    points = np.asarray(mesh.points, dtype=np.float32)
    if points.shape[1] == 2:
        points = np.column_stack([points, np.zeros(len(points), np.float32)])
    uv = mesh.point_data.get("uv")
    blocks = [(i, c) for i, c in enumerate(mesh.cells) if c.type == "triangle"]
    material_count = 0
    for i, _ in blocks:
        if "material" in mesh.cell_data and len(mesh.cell_data["material"][i]):
            material_count = max(material_count, int(np.max(mesh.cell_data["material"][i])) + 1)
    meshes = []
    for k, (i, block) in enumerate(blocks):
        used, faces = np.unique(block.data, return_inverse=True)
        mesh_uv = None if uv is None else np.asarray(uv)[used]
        if mesh_uv is not None and np.isnan(mesh_uv).any():
            mesh_uv = None
        fm = mesh.cell_data["material"][i] if "material" in mesh.cell_data else None
        sm = mesh.cell_data["smoothing"][i] if "smoothing" in mesh.cell_data else None
        meshes.append(lib3dsc.Mesh(name=f"object{k}", points=points[used], faces=faces.reshape(-1, 3),
                                   uv=mesh_uv, face_material=fm, smoothing=sm))
    scene = lib3dsc.Scene(meshes=meshes, materials=[lib3dsc.Material.plain(f"material{j}") for j in range(material_count)])
    _write(filename, scene)


_meshio.register_format("3ds", [".3ds", ".prj"], read, {"3ds": write})
