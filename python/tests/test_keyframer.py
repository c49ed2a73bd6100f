"""lib3dsc.Keyframer on every data file: its placement at the segment start,
middle and end gives the points lib3dsc.read(placement="keyframer", frame=f)
gives (the scene layer's own placement), its transform splits into the node's
object matrix times the mesh's local one, cameras sit at their nodes' origins;
the tracks' TCB and ease values; smoothing normals; Error.scene."""
import numpy as np
import pytest

import lib3dsc
from conftest import by_file, data_path
from test_read import read_quiet


def diagonal(scene):
    pts = [m.points for m in scene.meshes if len(m.points)]
    if not pts:
        return 1.0
    p = np.concatenate(pts).astype(np.float64)
    return max(float(np.linalg.norm(p.max(axis=0) - p.min(axis=0))), 1e-30)


def tolerance(scene):
    """1e-5 of the placed scene's diagonal, or where that is below what float32
    holds at its largest coordinate (ship.3ds: a 171-unit ship placed 64000
    units out), a float32 step there: the read's own points are float32."""
    pts = [m.points for m in scene.meshes if len(m.points)]
    big = float(np.abs(np.concatenate(pts)).max()) if pts else 0.0
    return max(1e-5 * diagonal(scene), float(np.spacing(np.float32(big))))


def sample_frames(kf):
    a, b = kf.frames
    return [a, float(np.floor((a + b) / 2)), b]


def apply(m, pts):
    return pts.astype(np.float64) @ m[:3, :3].T + m[:3, 3]


@by_file()
def test_drawn_matches_read(row):
    stored = read_quiet(data_path(row["file"]), placement="as_stored")
    kf = lib3dsc.Keyframer(stored)
    frames = sample_frames(kf)
    drawn = kf.drawn(frames)
    nodes = kf.evaluate(frames)
    for k, f in enumerate(frames):
        placed = read_quiet(data_path(row["file"]), frame=f)
        tol = tolerance(placed)
        visible = [d for d in range(len(drawn.node)) if not drawn.hidden[k, d]]
        assert len(placed.meshes) == len(visible)
        for m, d in zip(placed.meshes, visible):
            mesh = int(drawn.mesh[k, d])
            assert m.mesh_index == mesh and m.node == drawn.node[d]
            got = apply(drawn.transform[k, d], stored.meshes[mesh].points)
            assert np.abs(got - m.points).max(initial=0) <= tol
            if drawn.node[d] >= 0:
                split = nodes.object[k, drawn.node[d]] @ kf.mesh_local(mesh)
                assert np.abs(apply(split, stored.meshes[mesh].points) - m.points).max(initial=0) <= tol
                assert np.linalg.det(kf.mesh_local(mesh)[:3, :3]) > 0


@by_file()
def test_views_at_their_nodes(row):
    s = read_quiet(data_path(row["file"]), placement="as_stored")
    kf = lib3dsc.Keyframer(s)
    frames = sample_frames(kf)
    assert kf.object_nodes.tolist() == [n.chunk_id == 0xB002 for n in s.nodes]
    assert kf.dummies.tolist() == [n.name == "$$$DUMMY" for n in s.nodes]
    cams, lights = kf.views(frames)
    nodes = kf.evaluate(frames)
    assert cams.position.shape == (3, len(s.cameras), 3) and lights.position.shape == (3, len(s.lights), 3)
    for c, cam in enumerate(s.cameras):
        node = kf.camera_nodes[c]
        for k in range(3):
            want = nodes.world[k, node, :3, 3] if node >= 0 else cam.position
            assert np.allclose(cams.position[k, c], want, rtol=1e-6, atol=1e-4)
            fr = cams.frame[k, c]
            assert np.allclose(fr[:3, :3].T @ fr[:3, :3], np.eye(3), atol=1e-9)
            d = cams.target[k, c] - cams.position[k, c]
            if np.linalg.norm(d) > 0:
                assert np.allclose(-fr[:3, 2], d / np.linalg.norm(d), atol=1e-6)
            if node < 0 or np.isnan(nodes.fov[k, node]):
                assert cams.fov[k, c] == pytest.approx(2400.0 / cam.lens)


def test_tcb_and_ease_as_flagged():
    s = read_quiet(data_path("secondreality/VISU/C/CITY.3DS"), placement="as_stored")
    flagged = 0
    for n in s.nodes:
        for t in n.tracks:
            assert t.tcb.shape == (len(t.frames), 3) and t.ease.shape == (len(t.frames), 2)
            for bit, col in ((0x01, t.tcb[:, 0]), (0x02, t.tcb[:, 1]), (0x04, t.tcb[:, 2]),
                             (0x08, t.ease[:, 0]), (0x10, t.ease[:, 1])):
                has = (t.spline_flags & bit) != 0
                assert np.all(col[~has] == 0)
                flagged += int(np.count_nonzero(col[has]))
    assert flagged >= 46


def test_morph_and_hide_tracks():
    s = read_quiet(data_path("keyframed/PXLSHIP-animated.3DS"), placement="as_stored")
    kf = lib3dsc.Keyframer(s)
    frames = list(range(int(kf.frames[0]), int(kf.frames[1]) + 1))
    at = kf.evaluate(frames)
    drawn = kf.drawn(frames)
    morph = [i for i, n in enumerate(s.nodes) if any(t.chunk_id == 0xB026 for t in n.tracks)]
    hide = [i for i, n in enumerate(s.nodes) if any(t.chunk_id == 0xB029 for t in n.tracks)]
    assert morph and hide
    for k, f in enumerate(frames):
        for i in morph:
            assert at.morph[k][i] is not None
        placed = read_quiet(data_path("keyframed/PXLSHIP-animated.3DS"), frame=f)
        assert len(placed.meshes) == int((~drawn.hidden[k].astype(bool)).sum())
        assert [bool(at.hidden[k, i]) for i in hide] == [bool(drawn.hidden[k, list(drawn.node).index(i)])
                                                          for i in hide]


def test_smooth_normals_faceted_and_smooth():
    s = read_quiet(data_path("irrlicht/media/room.3ds"), placement="as_stored")
    for m in s.meshes:
        sn = lib3dsc.smooth_normals(m)
        assert sn.corners.shape == m.faces.shape and len(sn.point_source) == len(sn.normals)
        assert np.array_equal(sn.point_source[:len(m.points)], np.arange(len(m.points)))
        p = m.points.astype(np.float64)
        fn = np.cross(p[m.faces[:, 1]] - p[m.faces[:, 0]], p[m.faces[:, 2]] - p[m.faces[:, 0]])
        area = np.linalg.norm(fn, axis=1)
        ok = area > 1e-9 * area.max()
        fn = fn[ok] / area[ok, None]
        for c in range(3):
            n = sn.normals[sn.corners[ok, c]]
            assert np.all(np.einsum("ij,ij->i", n, fn) > 0)
            flat = m.smoothing[ok] == 0
            assert np.allclose(n[flat], fn[flat], atol=1e-5)


def test_uv_transform_is_trs():
    s = read_quiet(data_path("assimp/history/UVTransformTest/UVTransform_OffsetU0.56V0.5_ScaleU10V2_Rotate45.3DS"))
    mp = s.materials[0].maps[0]
    m = lib3dsc.uv_transform(mp)
    a = np.radians(mp.rotation)
    assert np.allclose(m, [np.cos(a) * mp.u_scale, -np.sin(a) * mp.v_scale, mp.u_offset,
                           np.sin(a) * mp.u_scale, np.cos(a) * mp.v_scale, mp.v_offset])
    assert mp.rotation != 0 and mp.u_scale != 1


def test_damaged_file_keeps_what_was_read():
    with pytest.raises(lib3dsc.Error) as e:
        read_quiet(data_path("invalid/assimp-history/pyramob@a8a1ca98.3DS"), placement="as_stored")
    assert e.value.offset > 0 and e.value.scene is not None
    assert sum(len(m.points) for m in e.value.scene.meshes) == 18876
    with pytest.raises(lib3dsc.Error) as e:
        read_quiet(data_path("invalid/assimp-history/pyramob@a8a1ca98.3DS"), strict=True)
    assert e.value.scene is None


@pytest.mark.parametrize("rel", ["secondreality/3DS/PASKA2.3DS", "misc-github/kjetilos_3ds-parser/stall.3ds",
                                 "assimp/models/3DS/fels.3ds"])
def test_sharp_edges_by_brute_force(rel):
    s = read_quiet(data_path(rel), placement="as_stored")
    sharp_total = 0
    for m in s.meshes:
        edges, sharp, face_edges = lib3dsc.shading.sharp_edges(m)
        faces_of = {}
        for fi, f in enumerate(m.faces.tolist()):
            for a, b in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
                faces_of.setdefault((min(a, b), max(a, b)), []).append(int(m.smoothing[fi]))
        assert [tuple(e) for e in edges.tolist()] == sorted(faces_of)
        for f, fe in zip(m.faces.tolist(), face_edges.tolist()):
            assert [sorted(edges[i].tolist()) for i in fe] == [sorted((f[0], f[1])), sorted((f[1], f[2])),
                                                               sorted((f[2], f[0]))]
        for e, flag in zip(edges.tolist(), sharp.tolist()):
            masks = faces_of[tuple(e)]
            shared = masks[0]
            for x in masks[1:]:
                shared &= x
            assert flag == (len(masks) > 1 and (shared == 0 or min(masks) == 0))
        sharp_total += int(sharp.sum())
        assert np.array_equal(lib3dsc.shading.sharp_face_edges(m), sharp[face_edges])
    assert sharp_total > 0


def test_sharp_face_edges_of_one_group():
    s = read_quiet(data_path("irrlicht/media/room.3ds"), placement="as_stored")
    one = [m for m in s.meshes if len(m.faces) and m.smoothing[0] != 0 and np.all(m.smoothing == m.smoothing[0])]
    assert one
    for m in one:
        assert not lib3dsc.shading.sharp_face_edges(m).any() and not lib3dsc.shading.sharp_edges(m)[1].any()


def test_camera_roll_turns_up_to_the_left():
    # CameraRollAnim.3ds rolls its camera from 0 to -77 degrees: a negative roll turns
    # the up vector towards the camera's right (lib3ds_matrix_camera's sense), by the roll
    s = read_quiet(data_path("assimp/models/3DS/CameraRollAnim.3ds"), placement="as_stored")
    cams, _ = lib3dsc.Keyframer(s).views(range(0, 301, 50))
    rolled = 0
    for k in range(len(cams.roll)):
        fr, roll = cams.frame[k, 0], np.radians(cams.roll[k, 0])
        forward = -fr[:3, 2]
        right0 = np.cross(forward, [0, 0, 1])
        right0 /= np.linalg.norm(right0)
        up0 = np.cross(right0, forward)
        up = fr[:3, 1]
        assert np.dot(up, up0) == pytest.approx(np.cos(roll), abs=1e-9)
        assert np.dot(up, -right0) == pytest.approx(np.sin(roll), abs=1e-9)
        rolled += abs(roll) > 1
    assert rolled >= 4


def _quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array((w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2))


def test_rotation_keys_rebuild_the_rotations():
    rng = np.random.default_rng(7)
    q = rng.normal(size=(200, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    q[50] = q[49]                       # no turn but the float keys' rounding
    q[80] = -q[79]                      # the same rotation, other sign
    keys, rebuilt = lib3dsc.rotation_keys(q)
    assert keys.dtype == np.float32 and keys.shape == (200, 4) and rebuilt.shape == (200, 4)
    assert np.all((keys[:, 0] >= 0) & (keys[:, 0] <= np.float32(np.pi)))   # the short way
    assert keys[50, 0] < 1e-6 and keys[80, 0] < 1e-6
    assert tuple(lib3dsc.rotation_keys([(1.0, 0.0, 0.0, 0.0)])[0][0]) == (0, 0, 0, 1)   # no turn at all
    # an oracle of its own: each stored key is q(axis, -angle) applied after the previous
    have = np.array((1.0, 0.0, 0.0, 0.0))
    for k in range(len(q)):
        angle, axis = float(keys[k, 0]), keys[k, 1:].astype(np.float64)
        n = np.linalg.norm(axis)
        if n > 0 and angle != 0:
            delta = np.concatenate(([np.cos(-angle / 2)], axis / n * np.sin(-angle / 2)))
            have = _quat_mul(delta, have)
            have /= np.linalg.norm(have)
        assert np.allclose(rebuilt[k], have, atol=1e-12)
        assert abs(abs(np.dot(have, q[k])) - 1) < 1e-6      # the rotation asked, up to sign
