"""lib3dsc.write: read -> write -> read gives the same scene; arrays for one
mesh; meshes over 65535 vertices split as the core's writer does."""
import io
import warnings

import numpy as np
import pytest

import lib3dsc
from conftest import EXPECTED, by_file, data_path


def read_quiet(source, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", lib3dsc.ParseWarning)
        return lib3dsc.read(source, **kw)


def same_geometry(a, b):
    assert [m.name for m in a.meshes] == [m.name for m in b.meshes]
    for x, y in zip(a.meshes, b.meshes):
        assert np.array_equal(x.points, y.points)
        assert np.array_equal(x.faces, y.faces)
        assert np.array_equal(x.smoothing, y.smoothing)
        assert np.array_equal(x.edge_flags, y.edge_flags)
        assert (x.uv is None) == (y.uv is None)
        if x.uv is not None:
            assert np.array_equal(x.uv, y.uv)
        names_x = [a.materials[i].name if i >= 0 else None for i in x.face_material]
        names_y = [b.materials[i].name if i >= 0 else None for i in y.face_material]
        assert names_x == names_y


@by_file()
@pytest.mark.parametrize("placement", ["as_stored", "keyframer"])
def test_round_trip(row, placement, tmp_path):
    s = read_quiet(data_path(row["file"]), placement=placement)
    assert all(len(m.points) <= 65535 and len(m.faces) <= 65535 for m in s.meshes)   # written unsplit
    # instances drawn by the keyframer share names: written they are separate meshes
    names = [m.name for m in s.meshes]
    if len(set(names)) != len(names):
        for k, m in enumerate(s.meshes):
            m.name = f"{m.name[:50]}#{k}"
    out = tmp_path / "x.3ds"
    lib3dsc.write(out, s)
    back = lib3dsc.read(out, strict=True, placement="as_stored")
    same_geometry(s, back)
    if placement == "as_stored":
        for x, y in zip(s.meshes, back.meshes):
            assert np.array_equal(x.matrix.astype(np.float32), y.matrix.astype(np.float32))
    defined = [m for m in s.materials if m.defined]
    for m in defined:
        got = next(x for x in back.materials if x.name == m.name)
        assert (got.diffuse, got.ambient, got.specular) == (m.diffuse, m.ambient, m.specular)
        assert (got.shininess, got.transparency, got.two_sided) == (m.shininess, m.transparency, m.two_sided)
        assert [(x.kind, x.file_name, x.u_scale, x.v_offset, x.rotation) for x in got.maps] == \
               [(x.kind, x.file_name, x.u_scale, x.v_offset, x.rotation) for x in m.maps]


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
        lib3dsc.write(io.BytesIO(), points=pts, faces=[[0, 1, 2]], name="x" * 400)
    assert e.value.code < 0
