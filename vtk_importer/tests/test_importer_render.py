"""vtk3DSSceneImporter rendered (under Xvfb: with_xvfb.py), checked by pixels.

usage: test_importer_render.py DATA_DIR WORK_DIR [PICTURE.png]

Every expectation is derived here, not asked of the importer: the screen
position of known vertices by this file's own pinhole projection of cameras
whose parameters are the file's (as `3dsc dump` shows them) or set here; the
colours the texture has at those points, read from the image file; the
background colour.  PICTURE, when given, is written from the textured scene
(vtk_importer/README.md shows it).
"""
import math
import os
import struct
import sys

import numpy

from checking import Checks
from lib3dsc.vtk import vtk3DSReader, vtk3DSSceneImporter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkOutputWindow
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkWindowToImageFilter

check = Checks()
BACKGROUND = (0.1, 0.2, 0.3)


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def unit(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


class Pinhole:
    """A perspective camera: eye, target, up, view angle (degrees, horizontal or
    vertical) on a w x h window; project() gives continuous pixel coordinates
    (x right, y up from the bottom-left corner, as VTK's display)."""

    def __init__(self, eye, target, up, angle, horizontal, w, h):
        self.eye, self.w, self.h = list(eye), w, h
        self.back = unit(sub(eye, target))
        self.right = unit(cross(up, self.back))
        self.up = cross(self.back, self.right)
        half = (w if horizontal else h) / 2.0
        self.f = half / math.tan(math.radians(angle) / 2)

    def project(self, p):
        d = sub(p, self.eye)
        z = -dot(d, self.back)
        return (self.w / 2.0 + self.f * dot(d, self.right) / z, self.h / 2.0 + self.f * dot(d, self.up) / z)


def importer(path, w, h, search=()):
    imp = vtk3DSSceneImporter()
    imp.SetFileName(path)
    for folder in search:
        imp.AddTextureSearchPath(folder)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(w, h)
    imp.SetRenderWindow(window)
    imp.Update()
    imp.GetRenderer().SetBackground(*BACKGROUND)
    return imp


def use_camera(imp, pin, eye, target, up, angle):
    cam = imp.GetRenderer().GetActiveCamera()
    cam.SetPosition(*eye)
    cam.SetFocalPoint(*target)
    cam.SetViewUp(*up)
    cam.SetViewAngle(angle)
    imp.GetRenderer().ResetCameraClippingRange()


def grab(imp):
    window = imp.GetRenderWindow()
    window.Render()
    shot = vtkWindowToImageFilter()
    shot.SetInput(window)
    shot.ReadFrontBufferOff()
    shot.Update()
    image = shot.GetOutput()
    w, h, _ = image.GetDimensions()
    rgb = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    return rgb.astype(int), image  # rgb[y][x], y from the bottom


def foreground_box(rgb):
    bg = [round(c * 255) for c in BACKGROUND]
    mask = (abs(rgb - bg).max(axis=2) > 3)
    ys, xs = mask.nonzero()
    if len(xs) == 0:
        return None
    return (xs.min(), xs.max(), ys.min(), ys.max())


def stored_mesh(path, name):
    """The mesh object of that name as stored (vtk3DSReader AsStored, the file's vertices)."""
    reader = vtk3DSReader()
    reader.SetFileName(path)
    reader.SetPlacementToAsStored()
    reader.ComputeNormalsOff()
    reader.Update()
    out = reader.GetOutput()
    for i in range(out.GetNumberOfPartitionedDataSets()):
        poly = out.GetPartition(i, 0)
        if poly.GetFieldData().GetAbstractArray("ObjectName").GetValue(0) == name:
            return poly
    raise SystemExit("%s: no mesh %s" % (path, name))


def triangles(poly):
    return [[poly.GetCell(f).GetPointId(k) for k in range(3)] for f in range(poly.GetNumberOfCells())]


def covered(pin, points, tris, w, h, dx=0.0, dy=0.0):
    """Which pixel centres (shifted by dx, dy) the projected triangles cover."""
    xy = [pin.project(p) for p in points]
    gx, gy = numpy.meshgrid(numpy.arange(w) + 0.5 + dx, numpy.arange(h) + 0.5 + dy)
    mask = numpy.zeros((h, w), dtype=bool)
    for a, b, c in tris:
        (ax, ay), (bx, by), (cx, cy) = xy[a], xy[b], xy[c]
        e0 = (bx - ax) * (gy - ay) - (by - ay) * (gx - ax)
        e1 = (cx - bx) * (gy - by) - (cy - by) * (gx - bx)
        e2 = (ax - cx) * (gy - cy) - (ay - cy) * (gx - cx)
        mask |= ((e0 >= 0) & (e1 >= 0) & (e2 >= 0)) | ((e0 <= 0) & (e1 <= 0) & (e2 <= 0))
    return mask


def silhouette_matches(what, rgb, pin, points, tris):
    """The rendered foreground against the projected triangles, pixel by pixel,
    leaving out the pixels within a pixel of the outline (rasterization rules)."""
    h, w, _ = rgb.shape
    want = covered(pin, points, tris, w, h)
    certain = numpy.ones((h, w), dtype=bool)
    for dx, dy in ((-1, -1), (-1, 1), (1, -1), (1, 1), (-1, 0), (1, 0), (0, -1), (0, 1)):
        certain &= covered(pin, points, tris, w, h, dx, dy) == want
    bg = [round(c * 255) for c in BACKGROUND]
    found = abs(rgb - bg).max(axis=2) > 3
    wrong = int(((found != want) & certain).sum())
    inside = int((want & certain).sum())
    outside = int((~want & certain).sum())
    check(wrong == 0 and inside > 300 and outside > 300,
          "%s: %d pixels differ from the projection (%d inside, %d outside checked)" % (what, wrong, inside, outside))
    return found


def mesh_points(poly, matrix=None):
    pts = poly.GetPoints()
    out = []
    for i in range(pts.GetNumberOfPoints()):
        p = list(pts.GetPoint(i))
        if matrix is not None:
            p = [sum(matrix[r][c] * (p[c] if c < 3 else 1.0) for c in range(4)) for r in range(3)]
        out.append(p)
    return out


def textured(data, path, picture=None, u_offset=0.0, what="textured"):
    """The cube of cube_with_diffuse_texture.3DS (at path, its texture in its
    folder or data's), each flat-coloured texel where its UV + (u_offset, 0) puts it."""
    w = h = 240
    imp = importer(path, w, h, search=[os.path.join(data, "assimp", "models", "3DS")])
    actor = imp.GetRenderer().GetActors().GetItemAsObject(0)
    poly = actor.GetMapper().GetInput()
    points = mesh_points(poly)
    lo = [min(p[k] for p in points) for k in range(3)]
    hi = [max(p[k] for p in points) for k in range(3)]
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    size = math.sqrt(dot(sub(hi, lo), sub(hi, lo)))
    direction = unit([0.8, -1.1, 0.7])
    eye = [c + 2.2 * size * d for c, d in zip(centre, direction)]
    pin = Pinhole(eye, centre, (0, 0, 1), 30, False, w, h)
    use_camera(imp, pin, eye, centre, (0, 0, 1), 30)
    if picture:  # as imported: lit by VTK's automatic light (the file has none)
        writer = vtkPNGWriter()
        writer.SetFileName(picture)
        writer.SetInputData(grab(imp)[1])
        writer.Write()
    # Unlit, so that a pixel is its texel: the importer's textured diffuse is white.
    actor.GetProperty().LightingOff()
    rgb, image = grab(imp)

    png = vtkPNGReader()
    png.SetFileName(os.path.join(data, "assimp", "models", "3DS", "test.png"))
    png.Update()
    tw, th, _ = png.GetOutput().GetDimensions()
    tex = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars()).reshape(th, tw, -1)[:, :, :3].astype(int)
    tcoords = poly.GetPointData().GetTCoords()
    sampled = 0
    colours = set()
    for f in range(poly.GetNumberOfCells()):
        ids = [poly.GetCell(f).GetPointId(k) for k in range(3)]
        v = [points[i] for i in ids]
        uv = [tcoords.GetTuple2(i) for i in ids]
        mid = [sum(p[k] for p in v) / 3 for k in range(3)]
        n = cross(sub(v[1], v[0]), sub(v[2], v[0]))
        if dot(n, sub(mid, centre)) < 0:
            n = [-x for x in n]
        if dot(n, sub(eye, mid)) <= 0.05 * math.sqrt(dot(n, n)) * math.sqrt(dot(sub(eye, mid), sub(eye, mid))):
            continue  # faces away (or nearly edge-on)
        for i in range(1, 9):
            for j in range(1, 10 - i):
                k = 10 - i - j
                wt = (i / 10, j / 10, k / 10)
                p = [sum(wt[c] * v[c][a] for c in range(3)) for a in range(3)]
                u = (sum(wt[c] * uv[c][0] for c in range(3)) + u_offset) % 1.0
                t = sum(wt[c] * uv[c][1] for c in range(3)) % 1.0
                tx, ty = int(u * tw), int(t * th)
                patch = tex[max(0, ty - 6):ty + 7, max(0, tx - 6):tx + 7].reshape(-1, 3)
                if (patch.max(axis=0) - patch.min(axis=0)).max() > 0:
                    continue  # near an edge or the lettering: no one colour to expect
                x, y = pin.project(p)
                px = rgb[int(y), int(x)]
                want = patch[0]
                sampled += 1
                colours.add(tuple(want))
                check(abs(px - want).max() <= 6, "%s: pixel (%d, %d) %s, texel (%d, %d) %s"
                      % (what, int(x), int(y), list(px), tx, ty, list(want)))
    check(sampled >= 40, "%s: %d flat texel samples checked" % (what, sampled))
    check(len(colours) >= 3, "%s: three faces' colours or more seen: %r" % (what, sorted(colours)))
    bg = [round(c * 255) for c in BACKGROUND]
    check(all(abs(rgb[y, x] - bg).max() <= 1 for x, y in ((0, 0), (w - 1, 0), (0, h - 1), (w - 1, h - 1))),
          "%s: background in the corners" % what)
    silhouette_matches(what, rgb, pin, points, triangles(poly))


def camera_view(data):
    path = os.path.join(data, "assimp", "models", "3DS", "TargetCameraAnim.3ds")
    w, h = 320, 200
    imp = importer(path, w, h)
    # 3dsc dump, frame 0: camera node key (-65.8677063, 16.1213074, 0), target
    # node key (14.4292145, 28.2158966, 0), FOV key 45 (horizontal), roll 0.
    pin = Pinhole((-65.8677063, 16.1213074, 0), (14.4292145, 28.2158966, 0), (0, 0, 1), 45, True, w, h)
    # Box01: node position key (10.5413103, -0.854701042, 0), no rotation or
    # scale; mesh matrix the identity axes at that same origin: drawn as stored.
    box = stored_mesh(path, "Box01")
    origin, position = (10.5413103, -0.854701042, 0), (10.5413103, -0.854701042, 0)
    placed = [sub(p, sub(origin, position)) for p in mesh_points(box)]
    tris = triangles(box)
    silhouette_matches("camera view, frame 0", grab(imp)[0], pin, placed, tris)
    # Frame 60: camera key 2 (-65.8677063, 16.1213074, 85.4181366), target key 2
    # (100.410049, 28.2158966, 0).
    imp.EnableAnimation(0)
    imp.UpdateTimeStep(2.0)
    pin = Pinhole((-65.8677063, 16.1213074, 85.4181366), (100.410049, 28.2158966, 0), (0, 0, 1), 45, True, w, h)
    silhouette_matches("camera view, frame 60", grab(imp)[0], pin, placed, tris)


def quat(angle, axis):
    axis = unit(axis) if dot(axis, axis) > 0 else [1.0, 0.0, 0.0]
    s = math.sin(angle / 2)
    return (math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s)


def qmul(a, b):
    return (a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0])


def qmatrix(q):
    w, x, y, z = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def invert_affine(axes, origin):
    """The inverse of the mesh matrix [X Y Z | origin] (its columns), as 3x4 rows."""
    m = numpy.identity(4)
    for c in range(3):
        m[0:3, c] = axes[c]
    m[0:3, 3] = origin
    return numpy.linalg.inv(m)[0:3].tolist(), float(numpy.linalg.det(m))


def animated(data):
    path = os.path.join(data, "keyframed", "PXLSHIP-animated.3DS")
    w = h = 240
    imp = importer(path, w, h)
    imp.SetCamera(-1)  # this test's own camera
    actors = imp.GetRenderer().GetActors()
    mine, others = None, []
    for i in range(actors.GetNumberOfItems()):
        a = actors.GetItemAsObject(i)
        name = a.GetMapper().GetInput().GetFieldData().GetAbstractArray("ObjectName").GetValue(0)
        if name == "siipi2":
            mine = a
        else:
            others.append(a)

    # siipi2 at frame 30 (3dsc dump): position key 2 (-191.171753, 139.964569,
    # -10.8875523); rotation keys 0 (1.65638196 rad about 0.917878449
    # -0.280623615 -0.280623645) and 1 (0.349999994 about Z), each a delta, the
    # angle negated (q_k = q(axis_k, -angle_k) q_(k-1), keyframer.hpp); scale 1;
    # pivot 0; vertices through world * inverse(mesh matrix).
    q = qmul(quat(-0.349999994, (0, 0, 1)), quat(-1.65638196, (0.917878449, -0.280623615, -0.280623645)))
    r = qmatrix(q)
    pos = (-191.171753, 139.964569, -10.8875523)
    part = stored_mesh(path, "siipi2")
    mm = [part.GetFieldData().GetArray("MeshMatrix").GetValue(k) for k in range(12)]
    inv, det = invert_affine([mm[0:3], mm[3:6], mm[6:9]], mm[9:12])
    check(det > 0, "siipi2: a mesh matrix of positive determinant (no load-time mirror)")
    stored = mesh_points(part)
    local = [[sum(inv[i][c] * (p[c] if c < 3 else 1.0) for c in range(4)) for i in range(3)] for p in stored]
    placed = [[sum(r[i][c] * p[c] for c in range(3)) + pos[i] for i in range(3)] for p in local]

    lo = [min(p[k] for p in placed) for k in range(3)]
    hi = [max(p[k] for p in placed) for k in range(3)]
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    size = math.sqrt(dot(sub(hi, lo), sub(hi, lo)))
    eye = [c + 2.5 * size * d for c, d in zip(centre, unit([0.3, -1.0, 0.4]))]
    pin = Pinhole(eye, centre, (0, 0, 1), 30, False, w, h)
    use_camera(imp, pin, eye, centre, (0, 0, 1), 30)
    for a in others:
        a.VisibilityOff()  # one object on screen
    start = foreground_box(grab(imp)[0])
    imp.EnableAnimation(0)
    imp.UpdateTimeStep(1.0)  # 30 frames a second: frame 30
    check(actors.GetNumberOfItems() == 7, "animated: the same 7 actors (a morph keeps its node's)")
    check(sum(a.GetVisibility() for a in others) == 5, "animated: the others shown again (runko hidden)")
    for a in others:
        a.VisibilityOff()
    imp.GetRenderer().ResetCameraClippingRange()
    check(mine.GetVisibility() == 1, "animated: siipi2 visible at frame 30")
    rgb = grab(imp)[0]
    silhouette_matches("animated, frame 30", rgb, pin, placed, triangles(part))
    found = foreground_box(rgb)
    check(start != found, "animated: it moved since frame 0 (%r -> %r)" % (start, found))


def main(data, work, picture=None):
    vtkOutputWindow.GetInstance().SetDisplayModeToNever()
    os.makedirs(work, exist_ok=True)
    cube = os.path.join(data, "assimp", "models", "3DS", "cube_with_diffuse_texture.3DS")
    textured(data, cube, picture)
    # A copy whose map has a U offset of 0.25 (the blur chunk @247 of 3dsc dump
    # turned MAT_MAP_UOFFSET), its texture found through the search path: the
    # texture transform moves every texel by a quarter of the image.
    raw = bytearray(open(cube, "rb").read())
    check(raw[247:249] == struct.pack("<H", 0xA353) and raw[253:257] == struct.pack("<f", 0), "cube: blur chunk @247")
    raw[247:249] = struct.pack("<H", 0xA358)
    raw[253:257] = struct.pack("<f", 0.25)
    shifted = os.path.join(work, "cube-offset.3ds")
    open(shifted, "wb").write(bytes(raw))
    textured(data, shifted, u_offset=0.25, what="U offset 0.25")
    camera_view(data)
    animated(data)
    return check.finish("test_importer_render")


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
