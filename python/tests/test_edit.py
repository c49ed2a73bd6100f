"""Editable Scenes: one edited value changes only its chunk (and its ancestors'
lengths); structural edits and scenes built from nothing read back field by
field; renames relink the keyframer; a keyframer-placed scene's meshes are views."""
import io

import numpy as np
import pytest

import lib3dsc
from conftest import data_path
from scenes import assert_same_scene, changed_chunks, read_quiet

SHIP = "keyframed/PXLSHIP-animated.3DS"   # meshes, a camera, a light and an animated keyframer
BOX = "assimp/history/UVTransformTest/UVTransform_Cube.3DS"
PASKA = "secondreality/3DS/PASKA2.3DS"    # materials, meshes, a camera, a light, their nodes


def written(scene, **kw):
    buf = io.BytesIO()
    lib3dsc.write(buf, scene, **kw)
    return buf.getvalue()


def original(rel):
    return open(data_path(rel), "rb").read()


def milestone_scene():
    pts = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]],
                   np.float32)
    faces = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                      [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]], np.uint32)
    s = lib3dsc.Scene()
    s.materials.append(lib3dsc.Material(name="Red", diffuse=(1, 0, 0)))
    s.materials[0].maps.append(lib3dsc.Map(kind="texture1", file_name="brick.png"))
    s.meshes.append(lib3dsc.Mesh(name="Cube", points=pts, faces=faces, uv=None,
                                 face_material=np.zeros(len(faces), np.int32), smoothing=np.ones(len(faces), np.uint32),
                                 matrix=np.eye(4)))
    s.cameras.append(lib3dsc.Camera(name="Cam", position=(0, -10, 0), target=(0, 0, 0), lens=35.0))
    s.lights.append(lib3dsc.Light(name="Sun", position=(5, 5, 5), color=(1, 1, 1)))
    s.lights.append(lib3dsc.Light(name="Spot", position=(0, 0, 9), spot=True, target=(0, 0, 0), hotspot=30,
                                  falloff=40))
    pos = lib3dsc.Track(chunk_id=0xB020, frames=np.array([0, 10], np.uint32),
                        values=np.array([[0, 0, 0, 0], [1, 2, 3, 0]], np.float32))
    s.nodes.append(lib3dsc.Node(name="Cube", id=0, parent=-1, pivot=(0, 0, 0), tracks=[pos]))
    rot = lib3dsc.Track(chunk_id=lib3dsc.ROTATION_TRACK, frames=[0, 10], values=[[0, 0, 0, 1], [np.pi / 2, 0, 0, 1]])
    s.nodes.append(lib3dsc.Node(chunk_id=lib3dsc.CAMERA_NODE, name="Cam", id=1, tracks=[
        lib3dsc.Track(chunk_id=lib3dsc.POSITION_TRACK, frames=[0], values=[[0, -10, 0]]),
        lib3dsc.Track(chunk_id=lib3dsc.FOV_TRACK, frames=[0, 50], values=[[45], [30]]),
        lib3dsc.Track(chunk_id=lib3dsc.ROLL_TRACK, frames=[0], values=[[0]])]))
    s.nodes.append(lib3dsc.Node(chunk_id=lib3dsc.CAMERA_TARGET_NODE, name="Cam", id=2, tracks=[
        lib3dsc.Track(frames=[0], values=[[0, 0, 0]])]))
    s.nodes.append(lib3dsc.Node(chunk_id=lib3dsc.LIGHT_NODE, name="Sun", id=3, tracks=[
        lib3dsc.Track(frames=[0], values=[[5, 5, 5]]),
        lib3dsc.Track(chunk_id=lib3dsc.COLOR_TRACK, frames=[0], values=[[1, 1, 1]])]))
    s.nodes.append(lib3dsc.Node(chunk_id=lib3dsc.SPOTLIGHT_NODE, name="Spot", id=4, tracks=[
        lib3dsc.Track(frames=[0], values=[[0, 0, 9]]),
        lib3dsc.Track(chunk_id=lib3dsc.HOTSPOT_TRACK, frames=[0], values=[[30]]),
        lib3dsc.Track(chunk_id=lib3dsc.FALLOFF_TRACK, frames=[0], values=[[40]])]))
    s.nodes.append(lib3dsc.Node(chunk_id=lib3dsc.LIGHT_TARGET_NODE, name="Spot", id=5, tracks=[
        lib3dsc.Track(frames=[0], values=[[0, 0, 0]])]))
    s.nodes[0].tracks.append(rot)
    s.frames = (0, 100)
    return s


def test_scene_from_nothing_reads_back(tmp_path):
    s = milestone_scene()
    out = tmp_path / "out.3ds"
    lib3dsc.write(out, s)
    back = lib3dsc.read(out, strict=True, placement="as_stored")
    assert_same_scene(s, back)
    assert back.materials[0].maps[0].chunk_id == 0xA200 and back.materials[0].maps[0].amount == 1.0
    assert back.version == 3 and back.mesh_version == 3 and back.master_scale == 1.0
    # the keyframer it wrote is the one evaluated: the cube at frame 10 is at (1, 2, 3), turned 90 degrees about z
    kf = lib3dsc.Keyframer(back)
    pose = kf.evaluate(10.0)
    assert np.allclose(pose.position[0, 0], [1, 2, 3])
    assert np.allclose(pose.world[0, 0][:3, :3] @ [1, 0, 0], [0, -1, 0], atol=1e-6)   # angle negated, as 3DS
    assert list(kf.camera_nodes) == [1] and list(kf.light_nodes) == [3, 4]
    # written again it gives the same bytes
    assert written(back) == out.read_bytes()


def test_camera_light_keyframer_survives_edit():
    """The issue's example: a scene with meshes, a camera, a light and their nodes, read, edited, written."""
    s = read_quiet(data_path(SHIP), placement="as_stored")
    assert s.cameras and s.lights and len(s.nodes) >= 10
    node_kinds = sorted({n.chunk_id for n in s.nodes})
    assert lib3dsc.CAMERA_NODE in node_kinds and lib3dsc.LIGHT_NODE in node_kinds
    s.lights[0].multiplier = 0.5
    s.cameras[0].lens = 28.0
    assert s.nodes[0].tracks[0].chunk_id == lib3dsc.POSITION_TRACK
    s.nodes[0].tracks[0].values = s.nodes[0].tracks[0].values + np.float32([1, 1, 1, 0])
    back = read_quiet(written(s), placement="as_stored")
    assert_same_scene(s, back)
    assert len(back.nodes) == len(s.nodes) and back.lights[0].multiplier == 0.5 and back.cameras[0].lens == 28.0


@pytest.mark.parametrize("edit, chunk", [
    (lambda s: setattr(s.materials[0], "diffuse", (0.25, 0.5, 1.0)), "diffuse"),
    (lambda s: s.meshes[0].points.__setitem__((0, 0), 123.5), 0x4110),
    (lambda s: s.nodes[0].tracks[0].values.__setitem__((0, 1), 7.0), 0xB020),
    (lambda s: setattr(s.lights[0], "color", (0.5, 1.0, 0.25)), 0x0010),
    (lambda s: setattr(s.cameras[0], "lens", 85.0), 0x4700),
    (lambda s: setattr(s.materials[1], "shininess", 0.75), "percent"),
    (lambda s: setattr(s.nodes[0], "pivot", (1.0, 2.0, 3.0)), 0xB013),   # an object node: PIVOT stored
])
def test_one_edit_changes_one_chunk(edit, chunk):
    s = read_quiet(data_path(PASKA), placement="as_stored")
    before = written(s)
    assert before == original(PASKA)
    edit(s)
    content, length = changed_chunks(before, written(s))
    if chunk == "diffuse":   # MAT_DIFFUSE's colour chunk (and a linear copy of it, which takes the new colour)
        assert content and set(content) <= {0x0010, 0x0011, 0x0012, 0x0013}
    elif chunk == "percent":   # MAT_SHININESS's percent chunk, in its form
        assert len(content) == 1 and content[0] in (0x0030, 0x0031)
    else:
        assert content == [chunk]
    assert length == []   # the same sizes: no ancestor length changes either


def test_new_field_adds_its_chunk():
    """A value the file did not store (PASKA2's light has no DL_MULTIPLIER): its chunk is added, and the
    lengths of the chunks around it grow."""
    s = read_quiet(data_path(PASKA), placement="as_stored")
    before = written(s)
    s.lights[0].multiplier = 2.5
    after = written(s)
    content, length = changed_chunks(before, after)
    assert content == [0x465B] and length == sorted([0x4000, 0x4600, 0x3D3D, 0x4D4D])
    assert len(after) == len(before) + 10
    assert read_quiet(after, placement="as_stored").lights[0].multiplier == 2.5


def test_rename_relinks_its_nodes():
    s = read_quiet(data_path(SHIP), placement="as_stored")
    before = written(s)
    old = s.meshes[0].name
    drawing = [i for i, n in enumerate(s.nodes) if n.name == old]
    assert drawing
    s.meshes[0].name = "Renamed"
    after = written(s)
    back = read_quiet(after, placement="as_stored")
    assert back.meshes[0].name == "Renamed"
    assert [i for i, n in enumerate(back.nodes) if n.name == "Renamed"] == drawing
    assert not any(n.name == old for n in back.nodes)
    # only the object's name, its nodes' headers and the morph keys naming it changed (and the lengths above)
    morphs = any(k == old for n in s.nodes for t in n.tracks if t.chunk_id == lib3dsc.MORPH_TRACK for k in t.morph_names)
    content, _ = changed_chunks(before, after)
    assert content == sorted({0x4000, 0xB010} | ({lib3dsc.MORPH_TRACK} if morphs else set()))
    # a node renamed alone relinks: it names another object (here none)
    s2 = read_quiet(data_path(SHIP), placement="as_stored")
    s2.nodes[drawing[0]].name = "Elsewhere"
    back2 = read_quiet(written(s2), placement="as_stored")
    assert back2.meshes[0].name == old and back2.nodes[drawing[0]].name == "Elsewhere"


def test_rename_of_camera_and_light_relinks():
    s = read_quiet(data_path(SHIP), placement="as_stored")
    cam, light = s.cameras[0].name, s.lights[0].name
    cam_nodes = [i for i, n in enumerate(s.nodes) if n.name == cam]
    light_nodes = [i for i, n in enumerate(s.nodes) if n.name == light]
    s.cameras[0].name, s.lights[0].name = light, cam     # swapped: the nodes swap too
    back = read_quiet(written(s), placement="as_stored")
    assert [i for i, n in enumerate(back.nodes) if n.name == light] == cam_nodes
    assert [i for i, n in enumerate(back.nodes) if n.name == cam] == light_nodes


def test_structural_edits(tmp_path):
    s = read_quiet(data_path(SHIP), placement="as_stored")
    n_meshes, n_nodes = len(s.meshes), len(s.nodes)
    removed = s.meshes.pop(1)
    s.nodes = [n for n in s.nodes if n.name != removed.name]
    s.materials.append(lib3dsc.Material(name="Extra", diffuse=(0, 1, 0), maps=[lib3dsc.Map(chunk_id=0xA230,
                                                                                          file_name="b.gif")]))
    s.meshes.append(lib3dsc.Mesh(name="Tri", points=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces=[[0, 1, 2]],
                                 face_material=[len(s.materials) - 1], smoothing=[1]))
    s.nodes.append(lib3dsc.Node(name="Tri", id=max(n.id for n in s.nodes) + 1,
                                tracks=[lib3dsc.Track(frames=[0, 5], values=[[0, 0, 0], [1, 1, 1]])]))
    track = s.nodes[0].tracks[0]
    track.frames = np.append(track.frames, track.frames[-1] + 7)
    track.values = np.vstack([track.values, track.values[-1:]])
    track.spline_flags = np.append(track.spline_flags, np.uint16(0))
    track.tcb = np.vstack([track.tcb, np.zeros((1, 3), np.float32)])
    track.ease = np.vstack([track.ease, np.zeros((1, 2), np.float32)])
    back = read_quiet(written(s), placement="as_stored")
    assert_same_scene(s, back)
    assert len(back.meshes) == n_meshes and len(back.nodes) < n_nodes + 1
    assert back.materials[-1].maps[0].kind == "bump"
    # and a key removed
    track = back.nodes[0].tracks[0]
    for name in ("frames", "values", "spline_flags", "tcb", "ease"):
        setattr(track, name, getattr(track, name)[:-1])
    again = read_quiet(written(back), placement="as_stored")
    assert_same_scene(back, again)
    assert len(again.nodes[0].tracks[0].frames) == len(s.nodes[0].tracks[0].frames) - 1


def test_remove_a_material():
    """Removing a material: faces that used it get -1 (no material), the others follow its index."""
    s = read_quiet(data_path(PASKA), placement="as_stored")
    used = {int(i) for m in s.meshes for i in m.face_material}
    k = min(used - {-1})
    gone = s.materials.pop(k).name
    for m in s.meshes:
        fm = m.face_material.copy()
        fm[fm == k] = -1
        fm[fm > k] -= 1
        m.face_material = fm
    back = read_quiet(written(s), placement="as_stored")
    assert gone not in [x.name for x in back.materials]
    assert_same_scene(s, back)


def test_items_moved_between_scenes_are_new_there():
    """An item read from one file and put into another scene is written from its fields (not from a form of
    the other scene's read)."""
    ship = read_quiet(data_path(SHIP), placement="as_stored")
    paska = read_quiet(data_path(PASKA), placement="as_stored")
    s = lib3dsc.Scene(materials=paska.materials[:2], meshes=[ship.meshes[0]], cameras=paska.cameras,
                      lights=ship.lights, nodes=ship.nodes[:1])
    s.meshes[0].face_material = np.full(len(s.meshes[0].faces), 1, np.int32)
    back = read_quiet(written(s), placement="as_stored")
    assert_same_scene(s, back)
    paska.meshes.append(ship.meshes[1])   # beside PASKA2's own meshes, in PASKA2's read
    paska.meshes[-1].face_material = np.full(len(paska.meshes[-1].faces), -1, np.int32)
    assert_same_scene(paska, read_quiet(written(paska), placement="as_stored"))


def test_placed_scene_is_a_view():
    """A keyframer-placed scene writes its stored meshes and keyframer; its drawn arrays are read-only,
    and a write after assigning to a drawn mesh needs flatten=True."""
    placed = read_quiet(data_path(PASKA))
    stored = read_quiet(data_path(PASKA), placement="as_stored")
    assert written(placed) == written(stored) == original(PASKA)
    with pytest.raises(ValueError):
        placed.meshes[0].points[0, 0] = 1.0
    placed.materials[0].diffuse = (0.5, 0.5, 0.5)    # not a view: edits are written
    placed.meshes[0].points = placed.meshes[0].points + np.float32(1)
    with pytest.raises(lib3dsc.Error, match="flatten=True"):
        written(placed)
    back = read_quiet(written(placed, flatten=True), placement="as_stored")
    assert back.nodes == [] and np.array_equal(back.meshes[0].points, placed.meshes[0].points)
    assert back.materials[0].diffuse == pytest.approx((128 / 255,) * 3, abs=1e-6)   # in its 24-bit form
    # removing every drawing of a stored mesh removes it; adding a mesh adds a stored one
    placed = read_quiet(data_path(PASKA))
    gone = placed.meshes.pop(0)
    placed.meshes.append(lib3dsc.Mesh(name="New", points=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces=[[0, 1, 2]]))
    back = read_quiet(written(placed), placement="as_stored")
    names = [m.name for m in back.meshes]
    assert gone.name not in names and names[-1] == "New" and len(names) == len(stored.meshes)
    assert len(back.nodes) == len(stored.nodes)


DRAWN_ARRAYS = ("points", "faces", "uv", "face_material", "smoothing", "edge_flags", "matrix")


def test_drawn_arrays_equal_the_stored_ones_and_stay_read_only():
    """A keyframer read's arrays are the stored meshes' values exactly (faces rewound where mirrored); the
    ones equal to the stored arrays share their memory (two drawings of one mesh share it), and none can
    be made writeable, so no edit in place can reach the stored meshes a write writes, nor be lost."""
    placed = read_quiet(data_path(SHIP))
    stored = read_quiet(data_path(SHIP), placement="as_stored")
    assert sorted({m.mesh_index for m in placed.meshes}) == [1, 2, 3, 5, 6]
    for m in placed.meshes:
        s = stored.meshes[m.mesh_index]
        for key in ("face_material", "smoothing", "edge_flags"):
            assert getattr(m, key).dtype == getattr(s, key).dtype
            assert np.array_equal(getattr(m, key), getattr(s, key))
        assert np.array_equal(m.faces, s.faces[:, [0, 2, 1]] if m.mirrored else s.faces)
        identity = np.array_equal(m.matrix, np.eye(4))
        assert identity == (m.name == "ohjaamo")
        if identity:
            assert np.array_equal(m.points, s.points)
        for key in DRAWN_ARRAYS:
            a = getattr(m, key)
            if a is None:
                continue
            assert not a.flags.writeable
            with pytest.raises(ValueError):
                a.flags.writeable = True
            with pytest.raises(ValueError):
                a.reshape(-1)[0] = 1
    twice = [m for m in placed.meshes if m.mesh_index == 2]
    assert [m.name for m in twice] == ["Object", "Object01"]
    assert np.shares_memory(twice[0].smoothing, twice[1].smoothing)
    assert np.shares_memory(twice[0].face_material, twice[1].face_material)
    assert not np.shares_memory(twice[0].points, twice[1].points)   # placed apart
    assert twice[0].mirrored == twice[1].mirrored
    assert np.shares_memory(twice[0].faces, twice[1].faces)   # wound alike
    assert np.shares_memory(twice[0].edge_flags, twice[1].edge_flags)
    assert written(placed) == original(SHIP)
    # the views keep the read alive after the scene is gone
    smoothing, expected = twice[0].smoothing, stored.meshes[2].smoothing.copy()
    del placed, twice
    assert np.array_equal(smoothing, expected)


def test_drawings_share_faces_of_their_winding():
    """Three drawings of one mesh, one mirrored: the two wound alike share one faces array, the mirrored
    one has its own (b and c swapped); all share the edge flags; the values are as_stored's."""
    pts = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], np.float32)
    s = lib3dsc.Scene()
    s.meshes.append(lib3dsc.Mesh(name="Quad", points=pts, faces=[[0, 1, 2], [0, 2, 3]],
                                 edge_flags=np.array([3, 6], np.uint16)))

    def node(i, instance, position, scale):
        return lib3dsc.Node(name="Quad", id=i, instance=instance, tracks=[
            lib3dsc.Track(chunk_id=lib3dsc.POSITION_TRACK, frames=[0], values=[position]),
            lib3dsc.Track(chunk_id=lib3dsc.SCALE_TRACK, frames=[0], values=[scale])])

    s.nodes = [node(0, "a", [0, 0, 0], [1, 1, 1]), node(1, "b", [5, 0, 0], [1, 1, 1]),
               node(2, "c", [0, 5, 0], [-1, 1, 1])]
    data = written(s)
    stored = read_quiet(data, placement="as_stored").meshes[0]
    a, b, c = read_quiet(data).meshes
    assert [m.instance for m in (a, b, c)] == ["a", "b", "c"]
    assert [m.mirrored for m in (a, b, c)] == [False, False, True]
    assert a.faces.tolist() == b.faces.tolist() == stored.faces.tolist() == [[0, 1, 2], [0, 2, 3]]
    assert c.faces.tolist() == [[0, 2, 1], [0, 3, 2]]
    assert np.shares_memory(a.faces, b.faces) and not np.shares_memory(a.faces, c.faces)
    for m in (a, b, c):
        assert m.edge_flags.tolist() == stored.edge_flags.tolist() == [3, 6]
        assert np.shares_memory(m.edge_flags, a.edge_flags)
        assert not m.faces.flags.writeable and not m.edge_flags.flags.writeable
    assert b.points.tolist() == (pts + [5, 0, 0]).tolist()
    assert c.points[:, 0].tolist() == [0, -1, -1, 0]
    # a shared array outlives the scene and the other drawings
    faces = b.faces
    del a, b, c
    assert faces.tolist() == [[0, 1, 2], [0, 2, 3]]


def test_drawn_uv_edited_on_a_copy():
    """Editing a keyframer read's uv goes through a copy: assigned, the write refuses without flatten and
    writes the edited values with it; a copy edited but not assigned leaves the write byte-exact."""
    placed = read_quiet(data_path(BOX))
    box = placed.meshes[0]
    assert box.uv is not None and np.array_equal(box.matrix, np.eye(4))
    stored = read_quiet(data_path(BOX), placement="as_stored").meshes[0]
    assert np.array_equal(box.uv, stored.uv) and np.array_equal(box.points, stored.points)
    loose = np.array(box.uv)
    loose[:] = 0.5
    assert written(placed) == original(BOX)
    edited = box.uv.copy()
    edited[0] = (0.25, 0.75)
    box.uv = edited
    with pytest.raises(lib3dsc.Error, match="flatten=True"):
        written(placed)
    back = read_quiet(written(placed, flatten=True), placement="as_stored").meshes[0]
    assert back.uv[0].tolist() == [0.25, 0.75]
    assert np.array_equal(back.uv[1:], stored.uv[1:])


def test_arrays_form_through_the_scene_writer():
    """write(points=..., faces=...) with a matrix writes MESH_MATRIX; without, none (as before)."""
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    plain = io.BytesIO()
    lib3dsc.write(plain, points=pts, faces=[[0, 1, 2]], name="t")
    assert 0x4160 not in [c["id"] for c in lib3dsc.iter_chunks(plain.getvalue())]
    m = np.eye(4)
    m[:3, 3] = (1, 2, 3)
    with_matrix = io.BytesIO()
    lib3dsc.write(with_matrix, points=pts, faces=[[0, 1, 2]], name="t", matrix=m)
    (back,) = lib3dsc.read(with_matrix.getvalue(), strict=True, placement="as_stored").meshes
    assert np.array_equal(back.matrix, m)


def test_box_edit_vertex_only_point_array():
    s = read_quiet(data_path(BOX), placement="as_stored")
    before = written(s)
    s.meshes[0].points = s.meshes[0].points.copy()
    s.meshes[0].points[3] = (9, 8, 7)
    content, length = changed_chunks(before, written(s))
    assert content == [0x4110] and length == []


def test_refusals_are_errors():
    """What the writer cannot take is a lib3dsc.Error, not a crash."""
    s = milestone_scene()
    s.nodes[0].tracks[0].tcb = np.zeros((5, 3), np.float32)   # 2 keys
    with pytest.raises(lib3dsc.Error, match="key count"):
        written(s)
    s = milestone_scene()
    s.nodes[0].parent = 70000
    with pytest.raises(lib3dsc.Error, match="out of range"):
        written(s)
    s = milestone_scene()
    s.meshes[0].face_material = np.full(len(s.meshes[0].faces), 3, np.int32)   # one material
    with pytest.raises(lib3dsc.Error) as e:
        written(s)
    assert e.value.code == -10
    s = milestone_scene()
    s.nodes[0].tracks[0].values = [[0, 0, 0], [1, 2, 3]]   # fewer columns: padded
    assert lib3dsc.read(written(s), strict=True, placement="as_stored").nodes[0].tracks[0].values[1].tolist() == \
        [1, 2, 3, 0]
    with pytest.raises(ValueError):
        lib3dsc.Map(kind="no-such-map")


def test_object_flags():
    s = milestone_scene()
    s.meshes[0].object_flags = frozenset({"no_cast", "matte"})
    s.lights[0].object_flags = frozenset({"frozen"})
    back = lib3dsc.read(written(s), strict=True, placement="as_stored")
    assert back.meshes[0].object_flags == {"no_cast", "matte"} and back.lights[0].object_flags == {"frozen"}
    assert {0x4012, 0x4013, 0x4016} <= {c["id"] for c in lib3dsc.iter_chunks(written(s))}
    assert lib3dsc.OBJECT_FLAGS >= back.meshes[0].object_flags
    s.cameras[0].object_flags = {"no_such_flag"}
    with pytest.raises(lib3dsc.Error, match="no_such_flag"):
        written(s)
