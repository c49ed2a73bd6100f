"""lib3dsc.write: read -> write -> read gives the same scene; arrays for one
mesh; meshes over 65535 vertices split as the core's writer does."""
import io
import numpy as np
import pytest

import lib3dsc
from conftest import by_file, data_path
from scenes import assert_same_scene, read_quiet


def strict_valid(path):
    try:
        lib3dsc.read(path, strict=True, placement="as_stored")
        return True
    except lib3dsc.Error:
        return False


@by_file()
def test_round_trip(row, tmp_path):
    """read -> write -> read: the same scene, every field and key; a file the strict parser takes comes
    back byte for byte (from an as_stored read and from a keyframer-placed one, which writes its stored
    meshes and keyframer)."""
    path = data_path(row["file"])
    s = read_quiet(path, placement="as_stored")
    buf = io.BytesIO()
    lib3dsc.write(buf, s)
    out = buf.getvalue()
    assert_same_scene(s, read_quiet(out, placement="as_stored"))
    placed = read_quiet(path)
    buf = io.BytesIO()
    lib3dsc.write(buf, placed)
    assert buf.getvalue() == out
    assert_same_scene(placed, read_quiet(out))   # and read placed again, the same drawings
    if strict_valid(path):
        assert out == open(path, "rb").read()


@by_file()
def test_flatten_writes_the_drawn_meshes(row, tmp_path):
    """flatten=True: the placed geometry as it is, no keyframer (the old write of a placed scene)."""
    s = read_quiet(data_path(row["file"]))
    out = tmp_path / "x.3ds"
    lib3dsc.write(out, s, flatten=True)
    back = lib3dsc.read(out, strict=True, placement="as_stored")
    assert back.nodes == [] and back.frames is None
    assert len(back.meshes) == len(s.meshes)
    for x, y in zip(s.meshes, back.meshes):
        assert np.array_equal(x.points, y.points) and np.array_equal(x.faces, y.faces)
        assert np.array_equal(x.smoothing, y.smoothing) and np.array_equal(x.edge_flags, y.edge_flags)
        assert (x.uv is None) == (y.uv is None) and (x.uv is None or np.array_equal(x.uv, y.uv))
        names_x = [s.materials[i].name if i >= 0 else None for i in x.face_material]
        names_y = [back.materials[i].name if i >= 0 else None for i in y.face_material]
        assert names_x == names_y
    # drawn instances share a name: the writer makes them unique (names.hpp)
    names = [m.name for m in back.meshes]
    assert len({n.upper() for n in names}) == len(names)


def test_arrays_to_file_object():
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32)
    tri = np.array([[0, 1, 2], [0, 2, 3]])
    buf = io.BytesIO()
    lib3dsc.write(buf, {"points": pts, "faces": tri, "uv": pts[:, :2], "smoothing": [1, 2],
                        "face_material": [0, -1], "material_names": ["red"], "name": "tet"})
    s = lib3dsc.read(buf.getvalue(), strict=True)
    (m,) = s.meshes
    assert m.name == "tet" and np.array_equal(m.points, pts) and np.array_equal(m.faces, tri)
    assert np.array_equal(m.uv, pts[:, :2]) and list(m.smoothing) == [1, 2]
    assert list(m.face_material) == [0, -1] and s.materials[0].name == "red"
    assert list(m.edge_flags) == [7, 7]   # all edges shown when none are given


def test_keywords_and_split_over_65535(tmp_path):
    n = 70000   # a strip of triangles: 70000 points, 69998 faces
    x = np.arange(n, dtype=np.float32)
    pts = np.column_stack([x, (np.arange(n) % 2).astype(np.float32), np.zeros(n, np.float32)])
    tri = np.column_stack([np.arange(n - 2), np.arange(1, n - 1), np.arange(2, n)])
    lib3dsc.write(tmp_path / "big.3ds", points=pts, faces=tri, name="strip")
    s = lib3dsc.read(tmp_path / "big.3ds", strict=True)
    assert [m.name for m in s.meshes] == ["strip.1", "strip.2"]
    assert all(len(m.points) <= 65535 and len(m.faces) <= 65535 for m in s.meshes)
    assert sum(len(m.faces) for m in s.meshes) == n - 2
    # every written face is an input face, in order
    got = np.concatenate([m.points[m.faces][:, :, 0] for m in s.meshes])
    assert np.array_equal(got, x[tri])


def test_bad_arrays_raise_error():
    pts = np.zeros((3, 3), np.float32)
    with pytest.raises(lib3dsc.Error):
        lib3dsc.write(io.BytesIO(), points=pts, faces=[[0, 1, 3]])
    with pytest.raises(lib3dsc.Error):
        lib3dsc.write(io.BytesIO(), points=pts, faces=[[0, 1, 2]], smoothing=[1, 2])
    with pytest.raises(lib3dsc.Error) as e:
        lib3dsc.write(io.BytesIO(), points=pts, faces=[[0, 1, 2]], face_material=[1], material_names=["a"])
    assert e.value.code < 0
    with pytest.raises(lib3dsc.Error) as e:   # the core's writer refuses a string over LIB3DSC_WRITER_STRING_MAX
        lib3dsc.write(io.BytesIO(), lib3dsc.Scene(materials=[lib3dsc.Material(
            name="m", maps=[lib3dsc.Map(kind="texture1", file_name="m" * 400)])]))
    assert e.value.code < 0 and e.value.chunk_path[:4] == (0x4D4D, 0x3D3D, 0xAFFF, 0xA200)


def test_material_names_follow_the_scene_layer():
    """New material names as names.hpp says: 16 bytes (material_name_max), "~2" where taken."""
    pts = np.zeros((3, 3), np.float32)
    buf = io.BytesIO()
    lib3dsc.write(buf, points=pts, faces=[[0, 1, 2]], face_material=[1],
                  material_names=["BrickMaterialWithALongName", "BrickMaterialWithAShortName"])
    back = lib3dsc.read(buf.getvalue(), strict=True)
    assert [m.name for m in back.materials] == ["BrickMaterialWit", "BrickMaterialW~2"]
    assert back.meshes[0].face_material.tolist() == [1]


def test_names_follow_the_scene_layer():
    """Object names as names.hpp says: 10 bytes, "~2" where taken (without case)."""
    pts = np.zeros((3, 3), np.float32)
    s = lib3dsc.Scene(meshes=[lib3dsc.Mesh(name="x" * 400, points=pts, faces=[[0, 1, 2]]),
                              lib3dsc.Mesh(name="XXXXXXXXXXXX", points=pts, faces=[[0, 1, 2]])])
    buf = io.BytesIO()
    lib3dsc.write(buf, s)
    assert [m.name for m in lib3dsc.read(buf.getvalue(), strict=True).meshes] == ["xxxxxxxxxx", "XXXXXXXX~2"]
