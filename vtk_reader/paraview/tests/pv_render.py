# xvfb-run pvbatch pv_render.py PLUGIN|- MODEL OUT.png [--size W H] [--camera PX PY PZ FX FY FZ]
#                                [--min-foreground F] [--min-textured F]
# Renders MODEL with the texture maps its materials name (looked up next to it, any case), saves
# OUT.png, and checks the picture: at least F of the pixels differ from the background, they hold
# at least 1000 colours, and the textured rendering differs from an untextured one in at least
# --min-textured of them (a black or failed rendering passes none of these).
import argparse
import os

from paraview import simple
from vtkmodules.vtkCommonDataModel import vtkDataAssembly, vtkDataAssemblyUtilities

import pvtest
from pvtest import check

BACKGROUND = (0.12, 0.12, 0.16)


def texture_files(pdc, model):
    """{texture path: [partitioned dataset index, ...]} from the material table and MaterialIndex;
    a mesh takes the texture of the material most of its faces use."""
    directory = os.path.dirname(os.path.abspath(model))
    on_disk = {name.lower(): os.path.join(directory, name) for name in os.listdir(directory)}
    groups = {}
    for index, _, parts in pvtest.partitions(pdc):
        for pd in parts:
            materials = pd.GetCellData().GetArray("MaterialIndex")
            textures = pd.GetFieldData().GetAbstractArray("MaterialTextureFile")
            if materials is None or textures is None or not materials.GetNumberOfTuples():
                continue
            counts = {}
            for k in range(materials.GetNumberOfTuples()):
                m = int(materials.GetValue(k))
                counts[m] = counts.get(m, 0) + 1
            material = max(counts, key=counts.get)
            name = textures.GetValue(material) if 0 <= material < textures.GetNumberOfValues() else ""
            path = on_disk.get(name.lower()) if name else None
            if path:
                groups.setdefault(path, []).append(index)
    return groups


def selectors(pdc, indices):
    """ExtractBlock selectors (ParaView's "Hierarchy") for partitioned datasets by index."""
    hierarchy = vtkDataAssembly()
    vtkDataAssemblyUtilities.GenerateHierarchy(pdc, hierarchy)
    root = hierarchy.GetRootNode()
    return [hierarchy.GetNodePath(hierarchy.GetChild(root, i)) for i in indices]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("plugin")
    parser.add_argument("model")
    parser.add_argument("out")
    parser.add_argument("--size", type=int, nargs=2, default=[800, 600])
    parser.add_argument("--camera", type=float, nargs=6)
    parser.add_argument("--min-foreground", type=float, default=0.2)
    parser.add_argument("--min-textured", type=float, default=0.3)
    args = parser.parse_args()

    pvtest.load_plugin(args.plugin)
    reader = pvtest.open_3ds(args.model)
    pdc = pvtest.local_output(reader)
    groups = texture_files(pdc, args.model)
    check(groups, "%s: no mesh has a texture map found next to the file" % args.model)

    view = simple.CreateView("RenderView")
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = list(BACKGROUND)
    view.ViewSize = list(args.size)
    plain = simple.Show(reader, view)
    simple.ColorBy(plain, ("POINTS", None))
    textured = []
    for path, indices in sorted(groups.items()):
        part = simple.ExtractBlock(Input=reader, Selectors=selectors(pdc, indices))
        shown = simple.Show(part, view)
        simple.ColorBy(shown, ("POINTS", None))
        shown.Texture = simple.CreateTexture(path)
        textured.append(shown)
        print("texture %s on %d meshes" % (os.path.basename(path), len(indices)), flush=True)
    simple.Hide(reader, view)
    # meshes without a texture map stay visible, untextured
    untextured = [i for i in range(pdc.GetNumberOfPartitionedDataSets())
                  if not any(i in idx for idx in groups.values())]
    if untextured:
        rest = simple.Show(simple.ExtractBlock(Input=reader, Selectors=selectors(pdc, untextured)), view)
        simple.ColorBy(rest, ("POINTS", None))

    view.CameraViewUp = [0, 1, 0]
    if args.camera:
        view.CameraPosition = args.camera[:3]
        view.CameraFocalPoint = args.camera[3:]
        view.CameraViewAngle = 60
    else:
        view.CameraPosition = [1, 1, 1]
        view.CameraFocalPoint = [0, 0, 0]
        view.ResetCamera()
    simple.SaveScreenshot(args.out, view, ImageResolution=list(args.size), CompressionLevel="9")

    for shown in textured:
        shown.Texture = None
    bare = os.path.splitext(args.out)[0] + "-untextured.png"
    simple.SaveScreenshot(bare, view, ImageResolution=list(args.size))

    image, untextured_image = pvtest.pixels(args.out), pvtest.pixels(bare)
    check(len(image) == args.size[0] * args.size[1], "%s: %d pixels" % (args.out, len(image)))
    background = tuple(int(round(c * 255)) for c in BACKGROUND)
    foreground = [k for k, p in enumerate(image) if max(abs(p[c] - background[c]) for c in range(3)) > 8]
    changed = sum(1 for k in foreground if max(abs(image[k][c] - untextured_image[k][c]) for c in range(3)) > 24)
    colours = len(set(image[k] for k in foreground))
    fraction, textured_fraction = len(foreground) / len(image), changed / max(1, len(foreground))
    print("%s: %dx%d, %d foreground pixels (%.1f%%), %d colours, %.1f%% changed by the textures"
          % (args.out, args.size[0], args.size[1], len(foreground), 100 * fraction, colours,
             100 * textured_fraction), flush=True)
    check(fraction >= args.min_foreground, "only %.1f%% of the image is not background" % (100 * fraction))
    check(colours >= 1000, "only %d colours: no texture detail" % colours)
    check(textured_fraction >= args.min_textured,
          "the textures change only %.1f%% of the foreground" % (100 * textured_fraction))
    os.remove(bare)


main()
