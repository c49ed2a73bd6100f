"""lib3dsc.read on every data file: counts and bounds as data/expected.jsonl
says, arrays as the scene layer gives them (scene_digest), the same scene from
a path, a file object and bytes; lib3dsc.Error on every invalid file."""
import io
import math
import os
import warnings

import numpy as np
import pytest

import lib3dsc
from conftest import DATA, EXPECTED, INVALID, by_file, checksum, data_path, digest


def read_quiet(source, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", lib3dsc.ParseWarning)
        return lib3dsc.read(source, **kw)


def bounds(scene):
    pts = [m.points for m in scene.meshes if len(m.points)]
    if not pts:
        return None
    allp = np.concatenate(pts)
    return list(allp.min(axis=0)) + list(allp.max(axis=0))


def test_every_data_file_listed():
    # every well-formed model or project in data/ has its reference row, and no row more
    found = set()
    for root, _, names in os.walk(DATA):
        for name in names:
            rel = os.path.relpath(os.path.join(root, name), DATA).replace(os.sep, "/")
            if name.lower().endswith((".3ds", ".prj")) and not rel.startswith("invalid/"):
                found.add(rel)
    assert found == {row["file"] for row in EXPECTED}
    assert len(EXPECTED) >= 44


@by_file()
def test_as_stored_counts_and_bounds(row):
    s = read_quiet(data_path(row["file"]), placement="as_stored")
    assert len(s.meshes) == row["meshes"]
    assert sum(len(m.points) for m in s.meshes) == row["vertices"]
    assert sum(len(m.faces) for m in s.meshes) == row["faces"]
    assert sum(len(m.uv) for m in s.meshes if m.uv is not None) == row["texcoords"]
    assert sum(m.defined for m in s.materials) == row["materials"]
    assert len(s.cameras) == row["cameras"] and len(s.lights) == row["lights"]
    assert sum(l.spot for l in s.lights) == row["spotlights"]
    assert len(s.nodes) == row["kf_nodes"]
    assert (list(s.frames) if s.frames else None) == row["frames"]
    b = bounds(s)
    if row["bbox"] is None:
        assert b is None
    else:
        assert [np.float32(x) for x in row["bbox"]] == b


@by_file()
def test_keyframer_counts_and_bounds(row):
    s = read_quiet(data_path(row["file"]))
    if "drawn_nodes" not in row:   # no keyframer nodes: drawn as stored
        assert [len(m.points) for m in s.meshes] == [len(m.points) for m in read_quiet(
            data_path(row["file"]), placement="as_stored").meshes]
        return
    assert sum(m.node >= 0 for m in s.meshes) == row["drawn_nodes"]
    assert sum(len(m.points) for m in s.meshes) == row["drawn_vertices"]
    assert sum(len(m.faces) for m in s.meshes) == row["drawn_faces"]
    _, comparable = digest(row["file"], "keyframer")
    if row["drawn_bbox"] is None or not comparable:
        return
    b, want = bounds(s), row["drawn_bbox"]
    diag = math.dist(want[:3], want[3:])
    assert b is not None
    for got, exp in zip(b, want):
        assert abs(got - exp) <= 1e-5 * max(diag, 1e-6)


def test_bounds_compared_on_most_keyframer_files():
    compared = sum(1 for r in EXPECTED if r.get("drawn_bbox") and digest(r["file"], "keyframer")[1])
    assert compared >= 25


@by_file()
@pytest.mark.parametrize("placement", ["as_stored", "keyframer"])
def test_arrays_equal_the_scene_layer(row, placement):
    want, _ = digest(row["file"], placement)
    s = read_quiet(data_path(row["file"]), placement=placement)
    assert len(s.meshes) == len(want)
    for m, w in zip(s.meshes, want):
        assert m.points.dtype == np.float32 and m.points.shape == (w["points"], 3)
        assert m.faces.dtype == np.uint32 and m.faces.shape == (w["faces"], 3)
        assert m.face_material.dtype == np.int32 and m.smoothing.dtype == np.uint32
        assert m.edge_flags.dtype == np.uint16 and m.matrix.shape == (4, 4)
        assert (m.uv is not None) == w["has_uv"]
        assert checksum(m.points) == w["points_sum"]
        assert checksum(m.faces) == w["faces_sum"]
        if m.uv is not None:
            assert m.uv.shape == (w["points"], 2) and checksum(m.uv) == w["uv_sum"]
        assert checksum(m.face_material) == w["face_material_sum"]
        assert checksum(m.smoothing) == w["smoothing_sum"]
        assert checksum(m.edge_flags) == w["edge_flags_sum"]


def same_scene(a, b):
    assert len(a.meshes) == len(b.meshes)
    for x, y in zip(a.meshes, b.meshes):
        assert x.name == y.name
        for key in ("points", "faces", "face_material", "smoothing", "edge_flags", "matrix"):
            assert np.array_equal(getattr(x, key), getattr(y, key))
        assert (x.uv is None) == (y.uv is None)
        if x.uv is not None:
            assert np.array_equal(x.uv, y.uv)
    assert a.materials == b.materials and a.cameras == b.cameras and a.lights == b.lights
    assert a.warnings == b.warnings and a.frames == b.frames


@by_file()
def test_path_file_and_bytes_agree(row):
    path = data_path(row["file"])
    by_path = read_quiet(path)
    with open(path, "rb") as f:
        by_file_obj = read_quiet(f)
    raw = open(path, "rb").read()
    same_scene(by_path, by_file_obj)
    same_scene(by_path, read_quiet(raw))
    same_scene(by_path, read_quiet(io.BytesIO(raw)))


def test_names_are_str_and_materials_decoded():
    s = lib3dsc.read(data_path("assimp/models/3DS/test1.3ds"))
    assert all(isinstance(m.name, str) for m in s.meshes)
    assert [m.name for m in s.meshes][:2] == ["Box01", "Box02"]
    tex = [x for mat in s.materials for x in mat.maps if x.kind == "texture1"]
    assert tex and all(isinstance(x.file_name, str) and x.file_name for x in tex)


def test_names_by_the_string_rule(tmp_path):
    # stored bytes that are not UTF-8 are Windows-1252: 0x80 the euro sign, 0xE9 e-acute
    s = lib3dsc.read(data_path("assimp/models/3DS/test1.3ds"), placement="as_stored")
    linked = sum(n.name == s.meshes[0].name for n in s.nodes)
    s.meshes[0].name = "BOXAA"   # and the nodes naming it
    out = tmp_path / "names.3ds"
    lib3dsc.write(out, s)
    raw = out.read_bytes()
    assert raw.count(b"BOXAA\0") == 1 + linked
    out.write_bytes(raw.replace(b"BOXAA\0", b"BOX\x80\xe9\0"))
    assert lib3dsc.read(out).meshes[0].name == "BOX\u20ac\u00e9"
    out.write_bytes(raw.replace(b"BOXAA\0", b"BOX\xc3\xa9\0"))  # valid UTF-8 is kept
    assert lib3dsc.read(out).meshes[0].name == "BOX\u00e9"


@pytest.mark.parametrize("rel", INVALID)
def test_invalid_raises_error_with_offset(rel):
    with pytest.raises(lib3dsc.Error) as e:
        read_quiet(data_path(rel), strict=True)
    assert isinstance(e.value, ValueError)
    assert e.value.code < 0 and e.value.offset >= 0
    assert str(e.value).startswith(f"offset {e.value.offset} ")


def test_lenient_warnings_go_through_warnings_module():
    rows = [r for r in EXPECTED if r["ok"]]
    warned = 0
    for r in rows:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            s = lib3dsc.read(data_path(r["file"]))
        got = [str(w.message) for w in caught if issubclass(w.category, lib3dsc.ParseWarning)]
        assert got == s.warnings
        warned += bool(got)
    assert warned >= 1


def test_strict_refuses_what_lenient_warns_about():
    for r in EXPECTED:
        s = read_quiet(data_path(r["file"]))
        if s.warning_count:
            with pytest.raises(lib3dsc.Error):
                lib3dsc.read(data_path(r["file"]), strict=True)
            return
    pytest.fail("no data file with warnings")


def test_bad_arguments():
    with pytest.raises(ValueError):
        lib3dsc.read(data_path(EXPECTED[0]["file"]), placement="drawn")
    with pytest.raises(lib3dsc.Error) as e:
        lib3dsc.read(data_path("no/such/file.3ds"))
    assert "cannot open" in str(e.value)


def test_frame_moves_an_animated_file():
    for r in EXPECTED:
        s = read_quiet(data_path(r["file"]))
        if s.frames and s.frames[1] > s.frames[0] and any(len(t.frames) > 1 for n in s.nodes for t in n.tracks):
            later = read_quiet(data_path(r["file"]), frame=float(s.frames[1]))
            assert later.frame == float(s.frames[1]) and s.frame == float(s.frames[0])
            if any(not np.array_equal(a.points, b.points) for a, b in zip(s.meshes, later.meshes)):
                return
    pytest.fail("no data file moves between its segment's start and end")
