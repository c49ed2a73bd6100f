"""vtk3DSSceneImporter without rendering: what it makes of data/ files.

usage: test_importer.py DATA_DIR WORK_DIR   (Debian's /usr/bin/python3; PYTHONPATH
holds the lib3dsc package of the build or install tree)

Expected values come from the files as `3dsc dump` shows them (offsets, keys,
colours as stored), written out below, and from vtk3DSReader where a value is
the reader's too (posed lights).
"""
import math
import os
import re
import shutil
import struct
import sys

from checking import Checks
from lib3dsc.vtk import vtk3DSReader, vtk3DSSceneImporter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the mappers' render module)
from vtkmodules.vtkCommonCore import reference, vtkCommand, vtkDoubleArray, vtkOutputWindow
from vtkmodules.vtkRenderingCore import vtkProp, vtkRenderWindow, vtkTexture
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

check = Checks()


def close(a, b, tol=1e-5):
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(close(x, y, tol) for x, y in zip(a, b))
    return abs(a - b) <= tol


def imported(path, search=(), frame_rate=None):
    imp = vtk3DSSceneImporter()
    imp.SetFileName(path)
    for folder in search:
        imp.AddTextureSearchPath(folder)
    if frame_rate:
        imp.SetFrameRate(frame_rate)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)  # never shown: nothing here renders
    imp.SetRenderWindow(window)
    imp.Update()
    return imp


def actors(imp):
    coll = imp.GetRenderer().GetActors()
    return [coll.GetItemAsObject(i) for i in range(coll.GetNumberOfItems())]


def object_name(actor):
    return actor.GetMapper().GetInput().GetFieldData().GetAbstractArray("ObjectName").GetValue(0)


def warnings(imp):
    return [imp.GetWarning(i) for i in range(imp.GetNumberOfWarnings())]


def patched(src, dst, patches):
    """src with bytes replaced at offsets ({offset: (old bytes, new bytes)})."""
    data = bytearray(open(src, "rb").read())
    for offset, (old, new) in patches.items():
        if bytes(data[offset:offset + len(old)]) != old:
            raise SystemExit("%s: unexpected bytes at %d" % (src, offset))
        data[offset:offset + len(new)] = new
    open(dst, "wb").write(bytes(data))
    return dst


def det3(m):
    return (m.GetElement(0, 0) * (m.GetElement(1, 1) * m.GetElement(2, 2) - m.GetElement(1, 2) * m.GetElement(2, 1))
            - m.GetElement(0, 1) * (m.GetElement(1, 0) * m.GetElement(2, 2) - m.GetElement(1, 2) * m.GetElement(2, 0))
            + m.GetElement(0, 2) * (m.GetElement(1, 0) * m.GetElement(2, 1) - m.GetElement(1, 1) * m.GetElement(2, 0)))


def textured_cube(data, work):
    cube_dir = os.path.join(data, "assimp", "models", "3DS")
    cube = os.path.join(cube_dir, "cube_with_diffuse_texture.3DS")
    imp = imported(cube)
    acts = actors(imp)
    check(len(acts) == 1, "cube: 1 actor, got %d" % len(acts))
    check(imp.GetNumberOfCameras() == 0, "cube: no cameras")
    check(imp.GetRenderer().GetLights().GetNumberOfItems() == 0, "cube: no lights")
    check(imp.GetNumberOfAnimations() == 0, "cube: one-key tracks do not animate")
    steps = vtkDoubleArray()
    check(not imp.GetTemporalInformation(0, 30, reference(0), [0, 0], steps), "cube: no temporal information")
    check(warnings(imp) == [], "cube: no warnings, got %r" % warnings(imp))
    a = acts[0]
    tex = a.GetTexture()
    check(tex is not None, "cube: textured (TEST.PNG found as test.png)")
    if tex is not None:
        check(tex.GetInput().GetDimensions() == (512, 512, 1), "cube: the 512x512 PNG")
        check(tex.GetWrap() == vtkTexture.Repeat, "cube: tiling 0 repeats")
    p = a.GetProperty()
    # 3dsc dump: ambient 150 150 150, diffuse 150 150 150, specular 229 229 229,
    # shininess 10 %, strength 0 %, transparency 0 %, shading 3, self-illumination 0.
    check(close(p.GetDiffuseColor(), (1, 1, 1)), "cube: textured diffuse white")
    check(close(p.GetAmbientColor(), (150 / 255,) * 3), "cube: ambient colour %r" % (p.GetAmbientColor(),))
    check(close(p.GetSpecularColor(), (229 / 255,) * 3), "cube: specular colour")
    check(close(p.GetAmbient(), 0) and close(p.GetDiffuse(), 1), "cube: no self-illumination")
    check(close(p.GetSpecular(), 0), "cube: strength 0")
    check(close(p.GetSpecularPower(), 12.8), "cube: shininess 0.10 -> power 12.8, got %g" % p.GetSpecularPower())
    check(close(p.GetOpacity(), 1), "cube: opaque")
    check(p.GetBackfaceCulling() == 1, "cube: one-sided culls back faces")
    check(p.GetInterpolation() == 2, "cube: shading 3 is Phong")
    keys = a.GetPropertyKeys()
    check(keys is not None and keys.Has(vtkProp.GeneralTextureTransform()), "cube: texture transform set")
    if keys is not None and keys.Has(vtkProp.GeneralTextureTransform()):
        m = keys.Get(vtkProp.GeneralTextureTransform())
        check(close(m, (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)), "cube: identity UV transform")
    m = a.GetUserMatrix()
    ident = all(close(m.GetElement(r, c), 1.0 if r == c else 0.0, 1e-4) for r in range(4) for c in range(4))
    check(ident, "cube: a node at its mesh matrix draws the stored vertices")
    check(a.GetMapper().GetInput().GetNumberOfCells() == 12, "cube: 12 faces")

    # The material patched (offsets from 3dsc dump): self-illumination 40 %
    # (0x0030 @186), strength 50 % (@122), transparency 25 % (@136), MAT_XPFALLIN
    # @194 turned MAT_TWO_SIDE (both empty), tiling 0x10 "no tile" (@239), the
    # blur chunk @247 turned U scale 2.  Copied where no texture is.
    alone = os.path.join(work, "alone")
    shutil.rmtree(alone, ignore_errors=True)
    os.makedirs(alone)
    u16 = lambda v: struct.pack("<H", v)
    copy = patched(cube, os.path.join(alone, "cube.3ds"), {
        192: (u16(0), u16(40)), 128: (u16(0), u16(50)), 142: (u16(0), u16(25)),
        194: (u16(0xA08A), u16(0xA081)), 245: (u16(0), u16(0x10)),
        247: (u16(0xA353), u16(0xA354)), 253: (struct.pack("<f", 0), struct.pack("<f", 2))})
    imp = imported(copy)
    a = actors(imp)[0]
    w = warnings(imp)
    check(a.GetTexture() is None, "patched cube alone: untextured")
    check(len(w) == 1 and "TEST.PNG" in w[0] and "not found" in w[0], "patched cube: missing texture warned: %r" % w)
    p = a.GetProperty()
    check(close(p.GetAmbient(), 0.4) and close(p.GetDiffuse(), 0.6), "self-illumination 0.4 -> ambient 0.4, diffuse 0.6")
    check(close(p.GetAmbientColor(), (150 / 255,) * 3), "self-illuminated: ambient colour = diffuse colour")
    check(close(p.GetDiffuseColor(), (150 / 255,) * 3), "untextured: the file's diffuse")
    check(close(p.GetSpecular(), 0.5), "strength 0.5 -> specular 0.5")
    check(close(p.GetOpacity(), 0.75), "transparency 0.25 -> opacity 0.75")
    check(p.GetBackfaceCulling() == 0, "two-sided: no culling")
    # The search path finds it; the wrap and U scale of the patched map.
    imp = imported(copy, search=[cube_dir])
    a = actors(imp)[0]
    check(warnings(imp) == [], "search path: found, no warning: %r" % warnings(imp))
    check(a.GetTexture() is not None and a.GetTexture().GetWrap() == vtkTexture.ClampToEdge,
          "tiling 0x10 -> ClampToEdge")
    m = a.GetPropertyKeys().Get(vtkProp.GeneralTextureTransform()) if a.GetPropertyKeys() else None
    check(m is not None and close(m, (2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)), "U scale 2: %r" % (m,))
    check(close(a.GetProperty().GetAmbientColor(), (1, 1, 1)), "textured, self-illuminated: ambient white")
    # A file named like the map that VTK cannot decode: a warning, untextured.
    open(os.path.join(alone, "test.png"), "wb").write(b"not a PNG at all")
    imp = imported(copy)
    w = warnings(imp)
    check(actors(imp)[0].GetTexture() is None and len(w) == 1 and "cannot be read" in w[0],
          "undecodable texture warned: %r" % w)


def camera_file(data, work):
    path = os.path.join(data, "assimp", "models", "3DS", "TargetCameraAnim.3ds")
    # Its camera renamed with a Windows-1252 byte (0xE9, e acute) in both places
    # (N_CAMERA's object and the keyframer nodes): names come out UTF-8.
    raw = open(path, "rb").read()
    check(raw.count(b"Camera01") == 3, "TargetCameraAnim: Camera01 three times")
    copy = os.path.join(work, "camera-1252.3ds")
    open(copy, "wb").write(raw.replace(b"Camera01", b"Cam\xe9ra01"))
    imp = imported(copy)
    check(imp.GetNumberOfCameras() == 1, "camera: one")
    check(imp.GetCameraName(0) == "Cam\u00e9ra01", "camera name through to_utf8: %r" % imp.GetCameraName(0))
    cam = imp.GetRenderer().GetActiveCamera()
    check(cam is imp.GetFileCamera(0), "camera 0 active by default")
    # 3dsc dump: camera node position key 0 (-65.8677063 16.1213074 0), target
    # node key 0 (14.4292145 28.2158966 0), FOV key 45, roll key 0.
    check(close(cam.GetPosition(), (-65.8677063, 16.1213074, 0), 1e-4), "camera position %r" % (cam.GetPosition(),))
    check(close(cam.GetFocalPoint(), (14.4292145, 28.2158966, 0), 1e-4), "camera target %r" % (cam.GetFocalPoint(),))
    check(cam.GetUseHorizontalViewAngle() == 1 and close(cam.GetViewAngle(), 45, 1e-4),
          "horizontal view angle 45: %g" % cam.GetViewAngle())
    check(close(cam.GetViewUp(), (0, 0, 1), 1e-6), "roll 0: Z up %r" % (cam.GetViewUp(),))
    # Time: segment 0..300 at 30 frames per second.
    check(imp.GetNumberOfAnimations() == 1 and imp.GetAnimationName(0) == "Keyframer", "one animation")
    check(not imp.IsAnimationEnabled(0), "disabled until enabled")
    steps = vtkDoubleArray()
    rng = [0.0, 0.0]
    n = reference(0)
    ok = imp.GetTemporalInformation(0, 2.0, n, rng, steps)
    check(ok and close(rng, (0, 10)) and n == 21 and steps.GetNumberOfTuples() == 21 and close(steps.GetValue(20), 10),
          "2 steps a second over 0..10 s: %r %d" % (rng, steps.GetNumberOfTuples()))
    ok = imp.GetTemporalInformation(0, 0.0, n, rng, steps)
    check(ok and steps.GetNumberOfTuples() == 301 and close(steps.GetValue(1), 1 / 30), "frameRate 0: the 301 frames")
    imp.UpdateTimeStep(1.0)
    check(close(cam.GetPosition(), (-65.8677063, 16.1213074, 0), 1e-4), "disabled: UpdateTimeStep changes nothing")
    imp.EnableAnimation(0)
    imp.UpdateTimeStep(1.0)  # frame 30: the keys there
    check(close(imp.GetCurrentFrame(), 30), "1 s at 30 fps is frame 30")
    check(close(cam.GetPosition(), (-65.8677063, 16.1213074, 85.4181366), 1e-3),
          "frame 30: camera key 1 %r" % (cam.GetPosition(),))
    check(close(cam.GetFocalPoint(), (14.4292145, 28.2158966, 0), 1e-3), "frame 30: target key 1")
    imp.UpdateTimeStep(2.0)  # frame 60: target key 2
    check(close(cam.GetFocalPoint(), (100.410049, 28.2158966, 0), 1e-3), "frame 60: target key 2")
    imp.SetCamera(-1)
    check(imp.GetRenderer().GetActiveCamera() is not imp.GetFileCamera(0), "SetCamera(-1): the renderer's own camera")
    imp.SetCamera(0)
    check(imp.GetRenderer().GetActiveCamera() is imp.GetFileCamera(0), "SetCamera(0): the file's camera")
    imp = imported(path, frame_rate=15)
    ok = imp.GetTemporalInformation(0, 1.0, n, rng, steps)
    check(ok and close(rng, (0, 20)) and steps.GetNumberOfTuples() == 21, "FrameRate 15: 0..20 s")
    imp.EnableAnimation(0)
    imp.UpdateTimeStep(2.0)
    check(close(imp.GetCurrentFrame(), 30) and close(imp.GetRenderer().GetActiveCamera().GetPosition()[2], 85.4181366, 1e-3),
          "FrameRate 15: 2 s is frame 30")


def rolled_camera(data):
    # CameraRollAnim.3ds (3dsc dump): roll keys -0.0532355011 at frame 0 and
    # -77.3054428 at 120, the camera and target level (z 22.7776241 both).
    imp = imported(os.path.join(data, "assimp", "models", "3DS", "CameraRollAnim.3ds"))
    imp.EnableAnimation(0)
    imp.UpdateTimeStep(4.0)
    cam = imp.GetFileCamera(0)
    # lib3ds 1.3's lib3ds_matrix_camera(pos, target, roll) turns the level up
    # vector u about the view by roll towards the left: u' = cos(roll) u - sin(roll) r,
    # r = forward x u (the camera's right).
    pos, tgt = (-153.077103, 3.27200508, 22.7776241), (-37.2279053, -0.220475242, 22.7776241)
    f = [t - p for t, p in zip(tgt, pos)]
    n = math.sqrt(sum(x * x for x in f))
    f = [x / n for x in f]
    u = (0.0, 0.0, 1.0)
    r = (f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2], f[0] * u[1] - f[1] * u[0])
    roll = math.radians(-77.3054428)
    want = [math.cos(roll) * a - math.sin(roll) * b for a, b in zip(u, r)]
    check(close(cam.GetViewUp(), want, 1e-4), "roll -77.3 at frame 120: view up %r, lib3ds's %r" % (cam.GetViewUp(), want))
    check(close(cam.GetPosition(), pos, 1e-3) and close(cam.GetFocalPoint(), tgt, 1e-3), "rolled camera where its keys are")


def animated_ship(data):
    path = os.path.join(data, "keyframed", "PXLSHIP-animated.3DS")
    imp = imported(path)
    acts = actors(imp)
    names = [object_name(a) for a in acts]
    # 3dsc info: 7 object nodes drawing meshes, runko hidden from frame 0.
    check(len(acts) == 7, "ship: 7 actors, got %d" % len(acts))
    check(sum(a.GetVisibility() for a in acts) == 6, "ship: runko hidden")
    check([a.GetVisibility() for a in acts if object_name(a) == "runko"] == [0], "ship: runko's actor invisible")
    check(imp.GetNumberOfCameras() == 1 and imp.GetRenderer().GetLights().GetNumberOfItems() == 1, "ship: 1 camera, 1 light")
    light = imp.GetRenderer().GetLights().GetItemAsObject(0)
    check(light.GetPositional() == 1 and light.GetConeAngle() >= 90 and light.GetSwitch() == 1,
          "ship: omni light a positional point light, on")
    check(light.GetLightType() == 3, "ship: a scene light")  # VTK_LIGHT_TYPE_SCENE_LIGHT
    # siipi01 has scale -1 in x: its transform mirrors, its mapper's triangles are rewound.
    mirrored = [a for a in acts if object_name(a) == "siipi01"]
    check(len(mirrored) == 1 and det3(mirrored[0].GetUserMatrix()) < 0, "ship: siipi01 mirrors")
    reader = vtk3DSReader()
    reader.SetFileName(path)
    reader.SetPlacementToAsStored()
    reader.Update()
    out = reader.GetOutput()
    stored = {}
    for i in range(out.GetNumberOfPartitionedDataSets()):
        pd = out.GetPartition(i, 0)
        stored[pd.GetFieldData().GetAbstractArray("ObjectName").GetValue(0)] = pd
    if mirrored:
        mine = mirrored[0].GetMapper().GetInput()
        theirs = stored["siipi01"]
        ids = [mine.GetCell(0).GetPointId(k) for k in range(3)]
        want = [theirs.GetCell(0).GetPointId(k) for k in (2, 1, 0)]
        check(ids == want, "ship: siipi01 rewound %r vs %r" % (ids, want))
    # Instances share their mesh's mapper: every actor of a mesh has the same one.
    for a in acts:
        if object_name(a) in stored and object_name(a) != "siipi01" and object_name(a) != "Object":
            check(a.GetMapper().GetInput().GetNumberOfPoints() == stored[object_name(a)].GetNumberOfPoints(),
                  "ship: %s's mapper holds the stored mesh" % object_name(a))
    # The morph track draws Object01's mesh on node Object until frame 20.
    check(names.count("Object01") == 2, "ship: Object draws Object01 at frame 0: %r" % names)
    imp.EnableAnimation(0)
    imp.UpdateTimeStep(25 / 30)
    names = [object_name(a) for a in actors(imp)]
    check(names.count("Object01") == 1 and names.count("Object") == 1, "ship: frame 25 Object draws itself: %r" % names)
    check(len(actors(imp)) == 7, "ship: still 7 actors")


def spot_lights(data):
    path = os.path.join(data, "secondreality", "3DS", "PEILI.PRJ")
    imp = imported(path)
    lights = imp.GetRenderer().GetLights()
    check(lights.GetNumberOfItems() == 2, "PEILI: 2 lights")
    reader = vtk3DSReader()
    reader.SetFileName(path)
    reader.Update()
    fd = reader.GetOutput().GetFieldData()
    pos, tgt = fd.GetArray("LightPositions"), fd.GetArray("LightTargets")
    hot, fall = fd.GetArray("LightHotspots"), fd.GetArray("LightFalloffs")
    for i in range(min(2, lights.GetNumberOfItems())):
        light = lights.GetItemAsObject(i)
        check(close(light.GetPosition(), pos.GetTuple3(i), 1e-3), "PEILI light %d where the reader poses it" % i)
        check(close(light.GetFocalPoint(), tgt.GetTuple3(i), 1e-3), "PEILI light %d aims at its target" % i)
        check(close(light.GetConeAngle(), fall.GetValue(i) / 2, 1e-4), "PEILI light %d: cone = falloff / 2" % i)
        e = light.GetExponent()

        def error(x, h=math.radians(hot.GetValue(i)) / 2, f=math.radians(fall.GetValue(i)) / 2):
            total = 0.0
            for k in range(201):
                a = f * k / 200
                want = 1.0 if a <= h else (f - a) / (f - h)
                total += (math.cos(a) ** x - want) ** 2
            return total
        # Best over VTK's range (vtkLight clamps the exponent to 0..128).
        check(0 < e <= 128 and error(e) <= error(min(128, e + 0.5)) and error(e) <= error(max(0, e - 0.5)),
              "PEILI light %d: exponent %g best fits the hotspot" % (i, e))
    # Its maps: MARBTEAL.GIF and PAT0035.TGA, in no folder here.
    w = warnings(imp)
    check(len(w) == 2 and all("not found" in x for x in w), "PEILI: two missing textures listed: %r" % w)


def damaged(data):
    # A file the parser rejects: the core's message as an error, nothing imported.
    name = os.path.join("invalid", "utf8-mangled", "portalgun.3ds")
    imp = vtk3DSSceneImporter()
    imp.SetFileName(os.path.join(data, name))
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    imp.SetRenderWindow(window)
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, message):
        errors.append(message)
    imp.AddObserver(vtkCommand.ErrorEvent, on_error)
    imp.Update()
    check(len(errors) == 1 and re.search(r"Cannot read .*: offset [0-9]+ \(0x[0-9A-F]+\): [0-9A-F/]+: ", errors[0]),
          "%s: one error with the offset and chunk path: %r" % (name, errors))
    check(imp.GetRenderer().GetActors().GetNumberOfItems() == 0 and imp.GetNumberOfCameras() == 0,
          "%s: nothing imported" % name)


def main(data, work):
    vtkOutputWindow.GetInstance().SetDisplayModeToNever()  # warnings are checked through GetWarning
    os.makedirs(work, exist_ok=True)
    textured_cube(data, work)
    camera_file(data, work)
    rolled_camera(data)
    animated_ship(data)
    spot_lights(data)
    damaged(data)
    return check.finish("test_importer")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
