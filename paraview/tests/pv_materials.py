# with_xvfb.py [mpirun -np N] pvbatch pv_materials.py PLUGIN_DIR colors 3DSC MODEL OUT.png
# with_xvfb.py pvbatch pv_materials.py PLUGIN_DIR texture MODEL OUT.png
# with_xvfb.py pvbatch pv_materials.py PLUGIN_DIR show 3DSC MODEL OUT.png (check_gui.py: in the GUI)
# lib3dsc_paraview.show_scene (PLUGIN_DIR: the plugin's folder, the helper in its python/), checked by
# its pixels, unlit so that a pixel is exactly the colour or texel drawn there:
# - colors: each material's faces (a Threshold of MaterialIndex per material, drawn in an ID
#   colour in a second rendering of the same view) show that material's diffuse colour, read
#   from `3DSC dump MODEL` (the edited colour over the linear one, as 3D Studio keeps both);
# - texture: in a parallel view of the model, every pixel inside a face (away from its edges)
#   shows the texel its texture coordinates give, sampled here from the texture file itself
#   through a ray cast of our own; the same comparison with V flipped must fail;
# - show: as colors, drawn by plain Show (what File > Open + Apply does): it must colour by the
#   cell array MaterialColor itself, and with MaterialColors off by no array.
import math
import os
import re
import subprocess
import sys

from paraview import simple

import pvtest
from pvtest import check

SIZE = (400, 300)
BACKGROUND = (0, 0, 0)
CAMERA = [0.3, -0.5, 2], [0, 0, 0], [0, 1, 0]  # position, focal point (then reset), view up
DEFAULT_COLOR = (150, 150, 150)  # a face without a defined material (vtk3DSReader.h)


def dump_diffuse(tool, model):
    """{material name: (r, g, b)} from the dump: COLOR_24 / LIN_COLOR_24 (0..255) or
    COLOR_F / LIN_COLOR_F (0..1) under MAT_DIFFUSE, the edited (non-linear) one preferred."""
    text = subprocess.run([tool, "dump", model], check=True, capture_output=True, text=True).stdout
    colors, name, parent, edited = {}, None, None, False
    for line in text.splitlines():
        m = re.match(r'\s*(A000) MAT_NAME .*: "(.*)"$', line)
        if m:
            name, edited = m.group(2), False
            continue
        m = re.match(r"\s*([0-9A-F]{4}) (\w+) @\d+ len \d+(?:: (.*))?$", line)
        if not m:
            continue
        chunk, value = m.group(1), m.group(3)
        if chunk not in ("0010", "0011", "0012", "0013"):
            parent = chunk  # a colour's parent is the chunk just before it
            continue
        if parent != "A020" or name is None:
            continue
        is_edited = chunk in ("0010", "0011")
        if edited and not is_edited:
            continue
        numbers = [float(x) for x in re.findall(r"-?[0-9.]+(?:e[-+]?\d+)?", value)]
        if chunk in ("0010", "0012"):
            numbers = [x * 255.0 for x in numbers]
        colors[name] = tuple(int(math.floor(min(255.0, max(0.0, x)) + 0.5)) for x in numbers[-3:])
        edited = edited or is_edited
    return colors


IN_GUI = "LIB3DSC_PV_RUN" in os.environ  # set by pv_gui_script.py


def new_view():
    view = simple.CreateView("RenderView")
    if IN_GUI:  # the GUI renders a view only in a layout
        simple.AssignViewToLayout(view)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [c / 255.0 for c in BACKGROUND]
    view.ViewSize = list(SIZE)
    return view


def screenshot(view, path):
    simple.SaveScreenshot(path, view, ImageResolution=list(SIZE))
    image = pvtest.pixels(path)
    check(len(image) == SIZE[0] * SIZE[1], "%s: %d pixels" % (path, len(image)))
    return image


def inside(image, k):
    """Whether the pixel k and its 8 neighbours are alike (none on an edge of what is drawn)."""
    i, j = k % SIZE[0], k // SIZE[0]
    if not (0 < i < SIZE[0] - 1 and 0 < j < SIZE[1] - 1):
        return False
    return all(image[(j + dj) * SIZE[0] + i + di] == image[k] for dj in (-1, 0, 1) for di in (-1, 0, 1))


def show_plain(reader, view, lit):
    """Show's own default representation, only the lighting set: the reader's hint picks the
    "3DS Materials" type, which colours by MaterialColor (the active cell scalars) directly
    although Map Scalars stays on, as ParaView 5.11 sets it for any new representation."""
    rep = simple.Show(reader, view)
    coloring = list(rep.ColorArrayName)
    print("Show: %s, colours by %s, MapScalars %d" % (rep.Representation, coloring, rep.MapScalars),
          flush=True)
    check(coloring == ["CELLS", "MaterialColor"], "Show colours by %s, not MaterialColor" % coloring)
    check(rep.Representation == "3DS Materials", "Show picks %s, not 3DS Materials" % rep.Representation)
    check(rep.MapScalars == 1, "Map Scalars is off: the check would not show the type's effect")
    if not lit:
        rep.Ambient, rep.Diffuse, rep.Specular = 1.0, 0.0, 0.0
    return [rep]


def check_no_default_coloring(model):
    """MaterialColors off: no active cell scalars, so Show colours by no array."""
    reader = pvtest.open_3ds(model, MaterialColors=0)
    rep = simple.Show(reader, new_view())
    coloring = list(rep.ColorArrayName)
    print("MaterialColors off: Show colours by %s" % coloring, flush=True)
    check(not coloring[1], "MaterialColors off, yet Show colours by %s" % coloring)
    simple.Delete(reader)


def check_mapped_differ(tool, model, out):
    """The same scene as plain "Surface" with Map Scalars on: the colour map, not the diffuse
    colours (so the "3DS Materials" check above can fail)."""
    expected = set(dump_diffuse(tool, model).values())
    reader = pvtest.open_3ds(model)
    view = new_view()
    rep = simple.Show(reader, view)
    rep.SetRepresentationType("Surface")
    rep.Ambient, rep.Diffuse, rep.Specular = 1.0, 0.0, 0.0
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = CAMERA
    view.ResetCamera()
    image = screenshot(view, out)
    drawn = [p for p in image if p != BACKGROUND]
    diffuse = sum(1 for p in drawn if any(max(abs(p[c] - e[c]) for c in range(3)) <= 2 for e in expected))
    print("Surface, Map Scalars on: %d of %d pixels in a diffuse colour" % (diffuse, len(drawn)), flush=True)
    check(len(drawn) >= 1000 and diffuse <= 0.1 * len(drawn),
          "Surface with Map Scalars on shows the diffuse colours too (%d of %d)" % (diffuse, len(drawn)))
    simple.Delete(rep)
    simple.Delete(reader)


def check_colors(helper, tool, model, out, draw=None):
    expected_by_name = dump_diffuse(tool, model)
    reader = pvtest.open_3ds(model)
    pdc = pvtest.local_output(reader)
    held = sum(1 for _, _, parts in pvtest.partitions(pdc) if parts)
    print("this process holds %d of %d blocks" % (held, pdc.GetNumberOfPartitionedDataSets()))
    # every material of the table (each piece has it whole, under MPI too) draws some faces
    names = pdc.GetFieldData().GetAbstractArray("MaterialNames")
    used = set(range(names.GetNumberOfValues()))
    expected = {}
    for m in sorted(used):
        name = names.GetValue(m) if 0 <= m < names.GetNumberOfValues() else None
        expected[m] = expected_by_name.get(name, DEFAULT_COLOR)
    print("materials used: %s" % ", ".join("%d %r %s" % (m, names.GetValue(m) if m >= 0 else None,
                                                           expected[m]) for m in sorted(used)))
    check(len(set(expected.values())) >= 3, "%s: fewer than 3 distinct diffuse colours" % model)

    view = new_view()
    shown = (draw or helper.show_scene)(reader, view, lit=False)
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = CAMERA
    view.ResetCamera()
    image = screenshot(view, out)
    for rep in shown:
        rep.Visibility = 0

    # The same view, each material's faces in an ID colour of their own.
    ids = {}
    for k, m in enumerate(sorted(used)):
        ident = (40 + 50 * (k % 5), 255 - 60 * ((k // 5) % 4), 30 + 90 * ((k // 20) % 3))
        rep = simple.Show(helper.material_faces(reader, m), view)
        simple.ColorBy(rep, ("POINTS", None))
        rep.AmbientColor = rep.DiffuseColor = [c / 255.0 for c in ident]
        rep.Ambient, rep.Diffuse, rep.Specular = 1.0, 0.0, 0.0
        ids[ident] = m
    id_image = screenshot(view, os.path.splitext(out)[0] + "-ids.png")

    for ident, m in sorted(ids.items(), key=lambda item: item[1]):
        where = [k for k, p in enumerate(id_image) if p == ident and inside(id_image, k)]
        right = sum(1 for k in where if max(abs(image[k][c] - expected[m][c]) for c in range(3)) <= 2)
        print("material %d: %d pixels, %d of them %s" % (m, len(where), right, expected[m]), flush=True)
        check(len(where) >= 200, "material %d covers only %d pixels" % (m, len(where)))
        check(right >= 0.99 * len(where), "material %d: only %d of %d pixels show %s"
              % (m, right, len(where), expected[m]))
    stray = sum(1 for k, p in enumerate(id_image) if p == BACKGROUND and image[k] != BACKGROUND)
    check(stray == 0, "the scene draws %d pixels where no material's faces are" % stray)


def texel(texture, width, height, u, v):
    """Bilinear sample at (u, v), repeating, as the texture is drawn (t = 0 the bottom row)."""
    x, y = (u % 1.0) * width - 0.5, (v % 1.0) * height - 0.5
    x0, y0 = math.floor(x), math.floor(y)
    fx, fy = x - x0, y - y0
    out = []
    for c in range(3):
        def at(i, j):
            return texture[(j % height) * width + (i % width)][c]
        top = at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx
        bottom = at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx
        out.append(top * (1 - fy) + bottom * fy)
    return out


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def unit(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


def check_texture(helper, model, out):
    reader = pvtest.open_3ds(model)
    pdc = pvtest.local_output(reader)
    triangles, path = [], None
    for _, _, parts in pvtest.partitions(pdc):
        for pd in parts:
            tex = pd.GetFieldData().GetAbstractArray("TextureFile").GetValue(0)
            path = path or tex
            tcoords = pd.GetPointData().GetTCoords()
            for c in range(pd.GetNumberOfCells()):
                ids = pd.GetCell(c).GetPointIds()
                triangles.append([(pd.GetPoint(ids.GetId(k)), tcoords.GetTuple2(ids.GetId(k)))
                                  for k in range(3)])
    check(path and os.path.isfile(path), "%s: no texture file found: %r" % (model, path))
    texture, (tw, th) = pvtest.pixels(path), pvtest.image_size(path)
    print("texture %s %dx%d, %d triangles" % (path, tw, th, len(triangles)), flush=True)

    view = new_view()
    helper.show_scene(reader, view, lit=False)
    bounds = [0.0] * 6
    pdc.GetBounds(bounds)
    centre = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    radius = math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3))) / 2
    direction = unit([-0.8, 0.5, -0.6])  # of projection: three faces in sight
    up = unit(cross(cross(direction, [0, 0, 1]), direction))
    right = cross(direction, up)
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[a] - 4 * radius * direction[a] for a in range(3)]
    view.CameraViewUp = up
    view.CameraParallelScale = radius * 1.1
    image = screenshot(view, out)

    # Our own ray cast: which triangle (front-most) and texture coordinates each pixel shows.
    scale = 2 * view.CameraParallelScale / SIZE[1]
    hit = [None] * len(image)
    for j in range(SIZE[1]):
        for i in range(SIZE[0]):
            x, y = (i + 0.5 - SIZE[0] / 2) * scale, (j + 0.5 - SIZE[1] / 2) * scale
            origin = [centre[a] + x * right[a] + y * up[a] for a in range(3)]
            best = None
            for t, tri in enumerate(triangles):
                (p0, uv0), (p1, uv1), (p2, uv2) = tri
                e1, e2 = sub(p1, p0), sub(p2, p0)
                h = cross(direction, e2)
                det = dot(e1, h)
                if abs(det) < 1e-12:
                    continue
                s = sub(origin, p0)
                b1 = dot(s, h) / det
                q = cross(s, e1)
                b2 = dot(direction, q) / det
                if b1 < 0 or b2 < 0 or b1 + b2 > 1:
                    continue
                depth = dot(e2, q) / det
                if best is None or depth < best[0]:
                    b0 = 1 - b1 - b2
                    uv = (b0 * uv0[0] + b1 * uv1[0] + b2 * uv2[0], b0 * uv0[1] + b1 * uv1[1] + b2 * uv2[1])
                    plane = tuple(round(x, 3) for x in unit(cross(e1, e2)))
                    best = (depth, plane, uv)
            if best:
                hit[j * SIZE[0] + i] = best

    planes = [h[1] if h else None for h in hit]
    counted = [k for k in range(len(image)) if hit[k] and inside(planes, k)]
    close = flipped = 0
    for k in counted:
        u, v = hit[k][2]
        if max(abs(a - b) for a, b in zip(image[k], texel(texture, tw, th, u, v))) <= 24:
            close += 1
        if max(abs(a - b) for a, b in zip(image[k], texel(texture, tw, th, u, 1 - v))) <= 24:
            flipped += 1
    faces = len(set(hit[k][1] for k in counted))
    colours = len(set(image[k] for k in counted))
    print("%d pixels inside %d faces, %d colours: %d (%.1f%%) show their texel, %d (%.1f%%) with V "
          "flipped" % (len(counted), faces, colours, close, 100.0 * close / max(1, len(counted)), flipped,
                       100.0 * flipped / max(1, len(counted))), flush=True)
    check(len(counted) >= 0.2 * len(image) and faces == 3, "the model covers too little of the view")
    check(colours >= 500, "only %d colours: no texture detail" % colours)
    check(close >= 0.9 * len(counted), "only %d of %d pixels show their texel" % (close, len(counted)))
    check(flipped <= 0.5 * len(counted), "the check does not tell V from 1 - V (%d of %d)"
          % (flipped, len(counted)))


def main():
    plugin_dir, mode = sys.argv[1], sys.argv[2]
    sys.path.insert(0, os.path.join(plugin_dir, "python"))
    import lib3dsc_paraview
    if not IN_GUI:  # the GUI loads it from PV_PLUGIN_PATH
        lib3dsc_paraview.load_plugin()
    pvtest.load_plugin("-")
    if mode == "colors":
        check_colors(lib3dsc_paraview, *sys.argv[3:6])
    elif mode == "show":
        check_no_default_coloring(sys.argv[4])
        check_mapped_differ(sys.argv[3], sys.argv[4], os.path.splitext(sys.argv[5])[0] + "-mapped.png")
        check_colors(lib3dsc_paraview, *sys.argv[3:6], draw=show_plain)
    elif mode == "texture":
        check_texture(lib3dsc_paraview, *sys.argv[3:5])
    else:
        pvtest.fail("unknown mode " + mode)
    print("OK", flush=True)


main()
