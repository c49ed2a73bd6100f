# python3 with_xvfb.py python3 bench_open.py FILE --server meshlabserver --plugin libio_0_3dsc.so
#                                            --tool 3dsc --work DIR [--runs N]
# Wall time and peak memory of `meshlabserver -i FILE` (open only, nothing
# written) with our plugin and with the stock io_3ds plugin, each from its own
# private plugin tree.  The stock plugin's layer question is answered by
# answer_dialog.py (its default, one mesh); ours never asks.  The file is
# opened from WORK/file/ (a symlink) with an empty file for each texture map
# it names: the stock plugin crashes (fclose(NULL)) when a texture is missing.
import argparse
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests"))
from check_meshlab import add_tree_arguments, make_tree, stock_plugin  # noqa: E402


def timed(cmd):
    """(wall seconds, peak RSS in MB, the mesh line meshlabserver printed, CPU seconds)"""
    p = subprocess.run(["/usr/bin/time", "-f", "TIME %e %M %U %S"] + cmd, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=1800)
    out = p.stdout.decode(errors="replace").splitlines()
    t = [line.split() for line in out if line.startswith("TIME ")][-1]
    loaded = [line for line in out if " loaded has " in line]
    if p.returncode != 0 or not loaded:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), "\n".join(out[-20:])))
    return float(t[1]), int(t[2]) / 1024.0, loaded[-1], float(t[3]) + float(t[4])


def staged(args):
    """A symlink to the file in WORK/file/ with an empty file per texture name."""
    folder = os.path.join(args.work, "file")
    os.makedirs(folder, exist_ok=True)
    link = os.path.join(folder, os.path.basename(args.file))
    if os.path.lexists(link):
        os.remove(link)
    os.symlink(os.path.abspath(args.file), link)
    dump = subprocess.run([args.tool, "dump", args.file], stdout=subprocess.PIPE).stdout.decode(errors="replace")
    names = sorted(set(re.findall(r'A300 MAT_MAPNAME @\d+ len \d+: "([^"/\\]+)"', dump)))
    for name in names:
        open(os.path.join(folder, name), "ab").close()
    return link, names


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("file")
    add_tree_arguments(ap)
    ap.add_argument("--runs", type=int, default=3)
    args = ap.parse_args()
    args.plugin = os.path.abspath(args.plugin)
    os.makedirs(args.work, exist_ok=True)
    args.file, textures = staged(args)
    ours = make_tree(args, "bench-ours", [stock_plugin("libio_base.so"), args.plugin])
    stock = make_tree(args, "bench-stock", [stock_plugin("libio_base.so"), stock_plugin("libio_3ds.so")])
    variants = [("lib3dsc plugin", [ours, "-i", args.file]),
                ("stock io_3ds (lib3ds 1.3)", [sys.executable, os.path.join(HERE, "answer_dialog.py"),
                                               stock, "-i", args.file])]
    size_mb = os.path.getsize(args.file) / 1e6
    print("meshlabserver -i %s (%.0f MB), %d runs each; empty texture files beside it: %s" % (
        os.path.basename(args.file), size_mb, args.runs, " ".join(textures)))
    for name, cmd in variants:
        runs = [timed(cmd) for _ in range(args.runs)]
        times = sorted(r[0] for r in runs)
        cpu = sorted(r[3] for r in runs)
        # CPU time (user + system) varies less than wall time on a shared machine
        print("%-26s wall median %6.2f s (min %.2f, max %.2f), CPU median %.2f s, peak RSS %.0f MB; %s" % (
            name, times[len(times) // 2], times[0], times[-1], cpu[len(cpu) // 2], max(r[1] for r in runs),
            runs[0][2].split(" loaded ")[1]))


main()
