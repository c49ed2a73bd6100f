# xvfb-run pvbatch pv_render.py PLUGIN MODEL OUT.png [--size W H] [--camera PX PY PZ FX FY FZ]
#                              [--min-foreground F] [--min-textured F]
# Renders MODEL as lib3dsc_paraview.show_scene shows it (the helper beside PLUGIN: material colours,
# the texture maps the reader found), saves OUT.png, and checks the picture: at least F of the pixels differ from the background, they hold
# at least 1000 colours, and the textured rendering differs from an untextured one in at least
# --min-textured of them (a black or failed rendering passes none of these).
import argparse
import os
import sys

from paraview import simple

import pvtest
from pvtest import check

BACKGROUND = (0.12, 0.12, 0.16)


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

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(args.plugin)), "python"))
    import lib3dsc_paraview
    pvtest.load_plugin(args.plugin)
    reader = pvtest.open_3ds(args.model)

    view = simple.CreateView("RenderView")
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = list(BACKGROUND)
    view.ViewSize = list(args.size)
    shown = lib3dsc_paraview.show_scene(reader, view)
    textured = [rep for rep in shown if rep.Texture is not None]
    for name in sorted(set(os.path.basename(rep.Texture.FileName) for rep in textured)):
        print("texture %s" % name, flush=True)
    check(textured, "%s: no block shown textured" % args.model)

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
