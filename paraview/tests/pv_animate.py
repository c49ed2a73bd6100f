# pvbatch pv_animate.py PLUGIN PROBE DATA_DIR EXPECTED_JSONL FILE...
# Each animated FILE, opened through the reader factory with the default Placement (Keyframer):
# TimestepValues are the keyframer segment's frames, the animation scene and time keeper take
# them, and stepping through frames gives the drawn bounds of lib3ds 1.3's evaluation (PROBE is
# tests/peers/probe_lib3ds_eval; at the segment start also data/expected.jsonl's drawn_bbox).
# Placement = 'AsStored' then gives the stored bounds and no time steps.
import math
import subprocess
import sys

from paraview import simple

import pvtest
from pvtest import check
from reference import expected


def probe_scene(probe, path, frames):
    """lib3ds's drawn scene bounds (min xyz, max xyz) per frame."""
    out = subprocess.run([probe, path] + ["%g" % f for f in frames], check=True,
                         capture_output=True, text=True).stdout
    scenes = [line.split() for line in out.splitlines() if line.startswith("scene ")]
    check(len(scenes) == len(frames), "%s: the probe gave %d scene lines for %d frames"
          % (path, len(scenes), len(frames)))
    return [[float(v) for v in s[5:11]] for s in scenes]


def bounds_at(reader, frame):
    reader.UpdatePipeline(time=frame)
    b = reader.GetDataInformation().GetBounds()
    return [b[0], b[2], b[4], b[1], b[3], b[5]]


def agree(got, want):
    diagonal = math.dist(want[:3], want[3:])
    return all(abs(g - w) <= 1e-5 * max(diagonal, 1e-6) for g, w in zip(got, want))


def check_animated(probe, path, want):
    reader = pvtest.open_3ds(path)
    start, end = want["frames"]
    steps = list(reader.TimestepValues)
    check(steps == [float(f) for f in range(start, end + 1)],
          "%s: TimestepValues %s..%s (%d), want the frames %d..%d"
          % (path, steps[:1], steps[-1:], len(steps), start, end))
    scene = simple.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    keeper = simple.GetTimeKeeper()
    check(len(keeper.TimestepValues) == len(steps), "%s: the time keeper has %d time steps, want %d"
          % (path, len(keeper.TimestepValues), len(steps)))
    check(agree(bounds_at(reader, start), want["drawn_bbox"]),
          "%s: bounds at the segment start %s, want drawn_bbox %s"
          % (path, bounds_at(reader, start), want["drawn_bbox"]))
    frames = [start, start + (end - start) // 3, (start + end) // 2, end]
    for frame, ref in zip(frames, probe_scene(probe, path, frames)):
        got = bounds_at(reader, frame)
        check(agree(got, ref), "%s: bounds at frame %d %s, lib3ds %s" % (path, frame, got, ref))
    # The animation scene plays: its last frame shows the probe's last bounds.
    scene.AnimationTime = float(end)
    view_time = keeper.Time
    check(view_time == float(end), "%s: the time keeper is at %s, not %d" % (path, view_time, end))
    moved = any(not agree(bounds_at(reader, f), bounds_at(reader, start)) for f in frames[1:])
    check(moved, "%s: the drawn bounds never change over the frames" % path)
    reader.Placement = "AsStored"
    reader.UpdatePipelineInformation()
    check(len(reader.TimestepValues) == 0, "%s: AsStored has time steps %s" % (path, list(reader.TimestepValues)[:3]))
    check(agree(bounds_at(reader, start), want["bbox"]), "%s: AsStored bounds, want the stored bbox" % path)
    simple.Delete(reader)
    print("%s: %d time steps, bounds as lib3ds's at frames %s" % (path, len(steps), frames), flush=True)


def main(argv):
    plugin, probe, data_dir, jsonl = argv[1:5]
    files = argv[5:]
    check(files, "no files given")
    pvtest.load_plugin(plugin)
    for path in files:
        check_animated(probe, path, expected(jsonl, data_dir, path))
    print("OK %d animated files" % len(files), flush=True)


main(sys.argv)
