"""meshio.read and trimesh.load (after import lib3dsc.meshio / lib3dsc.trimesh)
agree with lib3dsc.read; meshio.write round trips."""
import os
import warnings

import meshio
import numpy as np
import pytest
import trimesh

import lib3dsc
import lib3dsc.meshio  # noqa: F401  (registers "3ds")
import lib3dsc.trimesh  # noqa: F401
from conftest import by_file, data_path

pytestmark = pytest.mark.filterwarnings("ignore::lib3dsc.ParseWarning")


@by_file()
def test_meshio_agrees_with_read(row):
    s = lib3dsc.read(data_path(row["file"]))
    m = meshio.read(data_path(row["file"]))
    assert len(m.points) == sum(len(x.points) for x in s.meshes)
    blocks = [c for c in m.cells if c.type == "triangle"]
    assert len(blocks) == len(s.meshes)
    start = 0
    for i, (c, x) in enumerate(zip(blocks, s.meshes)):
        assert np.array_equal(m.points[start:start + len(x.points)], x.points)
        assert np.array_equal(c.data - start, x.faces)
        assert np.array_equal(m.cell_data["object"][i], np.full(len(x.faces), i))
        assert np.array_equal(m.cell_data["material"][i], x.face_material)
        assert np.array_equal(m.cell_data["smoothing"][i], x.smoothing)
        if x.uv is not None:
            assert np.array_equal(m.point_data["uv"][start:start + len(x.points)], x.uv)
        start += len(x.points)


@by_file()
def test_meshio_write_round_trip(row, tmp_path):
    m = meshio.read(data_path(row["file"]))
    if not m.cells:
        return
    meshio.write(tmp_path / "x.3ds", m)
    back = meshio.read(tmp_path / "x.3ds")
    assert len(back.cells) == len(m.cells)
    for a, b in zip(m.cells, back.cells):
        assert np.array_equal(m.points[a.data], back.points[b.data])   # same triangles, same corners
    for key in ("material", "smoothing"):
        for a, b in zip(m.cell_data[key], back.cell_data[key]):
            assert np.array_equal(a, b)


@by_file()
def test_trimesh_agrees_with_read(row):
    s = lib3dsc.read(data_path(row["file"]))
    t = trimesh.load(data_path(row["file"]), process=False)
    assert isinstance(t, trimesh.Scene)
    assert len(t.geometry) == len(s.meshes)
    for (key, g), x in zip(t.geometry.items(), s.meshes):   # in read's order
        assert key == g.metadata["name"] and key.split(":")[0].startswith(x.name)
        assert g.metadata["node"] == x.node
        assert np.array_equal(np.asarray(g.vertices, np.float32), x.points)
        assert np.array_equal(g.faces, x.faces)


def test_trimesh_textures_found_ignoring_case():
    t = trimesh.load(data_path("assimp/models/3DS/test1.3ds"), process=False)
    visuals = [g.visual for g in t.geometry.values()]
    assert visuals and all(isinstance(v, trimesh.visual.TextureVisuals) for v in visuals)
    assert all(v.material.image is not None for v in visuals)
    stored = {x.file_name for mat in lib3dsc.read(data_path("assimp/models/3DS/test1.3ds")).materials
              for x in mat.maps if x.kind == "texture1"}
    found = {os.path.basename(lib3dsc.trimesh.find_texture(data_path("assimp/models/3DS"), n)) for n in stored}
    assert found <= set(os.listdir(data_path("assimp/models/3DS")))
    assert lib3dsc.trimesh.find_texture(data_path("assimp/models/3DS"), "no-such.jpg") is None


def test_find_texture_is_the_scene_layers_rule(tmp_path):
    (tmp_path / "model").mkdir()
    (tmp_path / "tex").mkdir()
    (tmp_path / "model" / "image1.jpg").write_bytes(b"x")
    (tmp_path / "tex" / "Wall.PNG").write_bytes(b"x")
    (tmp_path / "secret.png").write_bytes(b"x")
    model, tex = str(tmp_path / "model"), str(tmp_path / "tex")
    assert lib3dsc.find_texture(model, "C:\\MAPS\\IMAGE1.JPG") == model + "/image1.jpg"
    assert lib3dsc.find_texture(model, "wall.png", [tex]) == tex + "/Wall.PNG"
    with pytest.warns(lib3dsc.ParseWarning, match=r"texture 'secret.png' not found in '.*model', '.*tex'"):
        assert lib3dsc.find_texture(model, "../secret.png", [tex]) is None
    with pytest.warns(lib3dsc.ParseWarning, match="names no file"):
        assert lib3dsc.find_texture(model, "maps/..") is None
