#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Turn bench/run.sh's measurements into the markdown of bench/RESULTS.md.

report.py --env ENV.json --out RESULTS.md [--python PYTHON.json] [--normals NORMALS.jsonl] RUN.json...
report.py --readmes [--results RESULTS.md]        (rewrite the READMEs' figures)
report.py --check-readmes [--results RESULTS.md]  (fail if they differ; ctest)

Each RUN.json (written by run.sh) names the file, gen3ds's expected counts,
the hyperfine export and the peak RSS of each reader.  hyperfine commands
are named "<reader>#<round>"; the times of all rounds are pooled.
PYTHON.json is bench_python.py's --json: the Python package against the C++
scene layer, in its own section and in the targets.  NORMALS.jsonl is
bench_normals' lines (built-in meshes, then files).  Each run names its gen3ds
profile (tiles when absent); the targets are judged on the largest real run
when there is one (TARGETS_REAL), else on the largest run.

The READMEs quote RESULTS.md's figures in blocks this script writes, from the
finished RESULTS.md (run.sh calls --readmes last):
<!-- bench figures: begin NAME --> ... <!-- bench figures: end -->, NAME one
of README_BLOCKS.  Never edit inside a block by hand.
"""
import argparse
import difflib
import json
import os
import re
import statistics
import sys
from decimal import ROUND_HALF_UP, Decimal

READERS = [
    ("floor", "`dd bs=64k` to /dev/null (the read floor)"),
    ("3dsc", "`3dsc info --json`"),
    ("readsum", "`bench_readsum` (read + sum every byte)"),
    ("lib3ds", "`bench_lib3ds` (lib3ds %(lib3ds)s)"),
    ("assimp", "`bench_assimp` (assimp %(assimp)s)"),
    ("vtkreader", "`bench_vtk_reader` (vtk3DSReader, normals + TCoords)"),
    ("vtkimporter", "`bench_vtk_importer` (vtk3DSImporter %(vtk)s, Read + mapper update)"),
    ("touch", "`touch_floor` (writes as many fresh bytes as vtk3DSReader outputs, all cores)"),
]

TARGET_FLOOR = 1.25     # 3dsc within 1.25x of the read floor (dd)
TARGET_VTK_FLOOR = 12.0  # vtk3DSReader within 12x of the read floor
TARGET_READSUM = 1.25   # 3dsc within 1.25x of read-and-sum
TARGET_LIB3DS = 10.0    # at least 10x faster than lib3ds 1.3
TARGET_RSS_MB = 8.0     # peak RSS under 8 MB
TARGET_VTK_SPEEDUP = 5.0  # vtk3DSReader at least 5x faster than vtk3DSImporter
TARGET_VTK_RSS = 1.5      # vtk3DSReader peak RSS at most 1.5x its output data
TARGET_OPENMESH_PLY = 1.0  # OpenMesh reading 3DS no slower than reading binary PLY
TARGET_PYTHON = 1.5        # lib3dsc.read at most 1.5x the C++ scene layer building the same meshes
# Issue 27's targets, on gen3ds --profile real at 400 MB (replacing the ones above there).
TARGETS_REAL = {
    "vtk_floor": 2.0,      # vtk3DSReader within 2x of dd + touch_floor (its memory floor)
    "vtk_speedup": 8.0,    # at least 8x faster than vtk3DSImporter
    "vtk_rss": 1.1,        # peak RSS at most 1.1x its output
    "normals_ns": 15.0,    # smoothing-group normals, one core, ns per face (smooth and faceted)
    "openmesh_ply": 0.7,   # OpenMesh read_mesh of the 3DS at most 0.7x the binary PLY's
    "python": 1.1,         # lib3dsc.read at most 1.1x the C++ scene layer
}


def round_medians(hyperfine, reader):
    """Median time of reader in each round (over its turns in the round), in round order."""
    out = {}
    for r in hyperfine["results"]:
        name, _, rnd = r["command"].partition("#")
        if name == reader:
            out.setdefault(int(rnd or 0), []).extend(r["times"])
    return [statistics.median(out[k]) for k in sorted(out)]


def pooled_times(hyperfine):
    times = {}
    for r in hyperfine["results"]:
        reader = r["command"].split("#")[0]
        times.setdefault(reader, []).extend(r["times"])
    return times


def fmt_time(s):
    return "%.3f s" % s if s >= 1 else "%.1f ms" % (s * 1e3)


def fmt_int(n):
    return "{:,}".format(n)


def section(run, env):
    exp = run["expected"]
    with open(run["hyperfine"]) as f:
        hf = json.load(f)
    times = pooled_times(hf)
    per_round = [a / b for a, b in zip(round_medians(hf, "3dsc"), round_medians(hf, "readsum"))]
    med = {k: statistics.median(v) for k, v in times.items()}
    rss = run["rss_kib"]
    size_mb = exp["bytes"] / 1e6
    lines = []
    lines.append("### %s: %s bytes (%.0f MB)" % (run["name"], fmt_int(exp["bytes"]), size_mb))
    lines.append("")
    lines.append("`gen3ds --profile %s` (bench/README.md, %s)." % (
        run.get("profile", "tiles"), "\"The shape of real files\"" if run.get("profile") == "real" else "\"The files\""))
    lines.append("")
    lines.append("%s objects, %s vertices, %s faces, %s texture coordinates, %d materials, "
                 "%d keyframer nodes.  %d rounds x %d runs per reader (after 1 warm-up run "
                 "per round)%s." % (fmt_int(exp["objects"]), fmt_int(exp["vertices"]),
                                    fmt_int(exp["faces"]), fmt_int(exp["texcoords"]),
                                    exp["materials"], exp["kf_nodes"], run["rounds"], run["runs"],
                                    "; dd, 3dsc and readsum %d times in turn in each round" % run["fast_turns"]
                                    if run.get("fast_turns", 1) > 1 else ""))
    lines.append("")
    floor = med.get("floor")
    faults = run.get("minflt", {})
    lines.append("| reader | median | min | max | runs | x floor | x 3dsc | x readsum | MB/s | minor faults | peak RSS |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for key, label in READERS:
        if key not in med:
            continue
        t = times[key]
        lines.append("| %s | %s | %s | %s | %d | %s | %.2f | %.2f | %.0f | %s | %.1f MB |" % (
            label % env, fmt_time(med[key]), fmt_time(min(t)), fmt_time(max(t)), len(t),
            "%.2f" % (med[key] / floor) if floor else "-", med[key] / med["3dsc"], med[key] / med["readsum"], size_mb / med[key],
            fmt_int(faults[key]) if key in faults else "-", rss[key] * 1024 / 1e6))
    lines.append("")
    lines.append("3dsc / readsum = **%.2f**; lib3ds / 3dsc = **%.1f**; assimp / 3dsc = **%.1f**; "
                 "3dsc peak RSS **%.1f MB**." % (
                     med["3dsc"] / med["readsum"], med["lib3ds"] / med["3dsc"],
                     med["assimp"] / med["3dsc"], rss["3dsc"] * 1024 / 1e6))
    lines.append("")
    if "touch" in med and "vtkreader" in med:
        lines.append("The reader's floor: dd + touch_floor of %.1f MB = %s; vtk3DSReader / that floor = "
                     "**%.2f**; per round: %s." % (
                         run["touch_bytes"] / 1e6, fmt_time(med["floor"] + med["touch"]), reader_floor_ratio(med),
                         ", ".join("%.2f" % (v / (d + t)) for v, d, t in zip(
                             round_medians(hf, "vtkreader"), round_medians(hf, "floor"), round_medians(hf, "touch")))))
        lines.append("")
    lines.append("3dsc / readsum in each round (medians of the round): %s; ratio of the "
                 "fastest runs: %.2f." % (", ".join("%.2f" % x for x in per_round),
                                           min(times["3dsc"]) / min(times["readsum"])))
    lines.append("")
    if run.get("diff_ok") is False:
        lines.append("**Warning:** the differential check failed for this file "
                     "(see the run.sh output).")
        lines.append("")
    return lines, med, rss


def reader_floor_ratio(med):
    """vtk3DSReader over its floor: reading the file (dd) and getting its output's memory (touch_floor)."""
    return med["vtkreader"] / (med["floor"] + med["touch"])


OPENMESH_READERS = [
    ("om3ds", "3ds", "`.3ds` through lib3dsc::openmesh"),
    ("omply", "ply", "binary `.ply` (OpenMesh's PLY reader)"),
    ("omom", "om", "`.om` (OpenMesh's OM reader)"),
]


def openmesh_medians(run):
    with open(run["openmesh"]["hyperfine"]) as f:
        times = pooled_times(json.load(f))
    return times, {k: statistics.median(v) for k, v in times.items()}


def openmesh_section(run):
    """OpenMesh reading the same geometry as 3DS, binary PLY and OM; the
    target: the 3DS read no slower than the binary PLY read."""
    om = run.get("openmesh")
    if not om:
        return []
    times, med = openmesh_medians(run)
    exp, counts = run["expected"], om["counts"]
    lines = ["OpenMesh 9.0 `read_mesh` into a `TriMesh`, default options (`bench_openmesh`), "
             "%d rounds x %d runs, its own interleaved hyperfine run.  The mesh: %s vertices, "
             "%s faces, %s edges." % (om["rounds"], om["runs"], fmt_int(counts["vertices"]),
                                      fmt_int(counts["faces"]), fmt_int(counts["edges"])), "",
             "| OpenMesh reading | file | median | min | max | runs | x PLY | peak RSS |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for key, ext, label in OPENMESH_READERS:
        t = times[key]
        lines.append("| %s | %.1f MB | %s | %s | %s | %d | %.2f | %.1f MB |" % (
            label, om["bytes"][ext] / 1e6, fmt_time(med[key]), fmt_time(min(t)), fmt_time(max(t)),
            len(t), med[key] / med["omply"], om["rss_kib"][ext] * 1024 / 1e6))
    lines.append("")
    ratio = med["om3ds"] / med["omply"]
    if run.get("profile") == "real":
        want = TARGETS_REAL["openmesh_ply"]
        lines.append("3DS / binary PLY = **%.2f**: target (at most %.1fx binary PLY) %s." % (
            ratio, want, "met" if ratio <= want else "**NOT met**"))
    else:
        lines.append("3DS / binary PLY = **%.2f**: target (no slower than binary PLY) %s." % (
            ratio, "met" if ratio <= TARGET_OPENMESH_PLY else "**NOT met**"))
    if not om["same_counts"] or counts["vertices"] != exp["vertices"] or counts["faces"] != exp["faces"]:
        lines.append("")
        lines.append("**Warning:** OpenMesh's counts differ between the formats or from the "
                     "generator's (see the run.sh output).")
    lines.append("")
    return lines


def vtk_section(run, med, rss):
    """vtk3DSReader against VTK's vtk3DSImporter on the same file, and the
    reader's peak RSS against the size of what it outputs."""
    vtk = run.get("vtk")
    if not vtk or "vtkreader" not in med or "vtkimporter" not in med:
        return []
    rd, im, exp = vtk["reader"], vtk["importer"], run["expected"]
    speedup = med["vtkimporter"] / med["vtkreader"]
    data_mb = rd["data_kib"] * 1024 / 1e6
    ratio = rss["vtkreader"] / rd["data_kib"]
    lines = ["VTK, in the hyperfine run above: `vtk3DSReader` to a complete "
             "`vtkPartitionedDataSetCollection` (%d partitions, %s points with smoothing-group "
             "normals and TCoords, %s triangles, %.1f MB of arrays by `GetActualMemorySize`) "
             "against `vtk3DSImporter` with `ComputeNormals` on, `Read()` and every actor's "
             "mapper updated (%d actors, %s points with normals, no texture coordinates, %s "
             "triangle strips, %.1f MB)." % (
                 rd["meshes"], fmt_int(rd["points"]), fmt_int(rd["faces"]), data_mb, im["meshes"],
                 fmt_int(im["points"]), fmt_int(im["cells"]), im["data_kib"] * 1024 / 1e6), "",
             "| VTK | median | peak RSS | output data | RSS / data |",
             "|---|---:|---:|---:|---:|",
             "| vtk3DSReader | %s | %.1f MB | %.1f MB | %.2f |" % (
                 fmt_time(med["vtkreader"]), rss["vtkreader"] * 1024 / 1e6, data_mb, ratio),
             "| vtk3DSImporter | %s | %.1f MB | %.1f MB | %.2f |" % (
                 fmt_time(med["vtkimporter"]), rss["vtkimporter"] * 1024 / 1e6,
                 im["data_kib"] * 1024 / 1e6, rss["vtkimporter"] / max(1, im["data_kib"])), ""]
    note = "" if exp["bytes"] >= 300e6 else " (the targets are defined on the 400 MB file)"
    real = run.get("profile") == "real"
    want_speedup = TARGETS_REAL["vtk_speedup"] if real else TARGET_VTK_SPEEDUP
    want_rss = TARGETS_REAL["vtk_rss"] if real else TARGET_VTK_RSS
    lines.append("vtk3DSImporter / vtk3DSReader = **%.1f** (target at least %.0f: %s); reader "
                 "peak RSS / output data = **%.2f** (target at most %.1f: %s)%s." % (
                     speedup, want_speedup, "met" if speedup >= want_speedup else "**NOT met**",
                     ratio, want_rss, "met" if ratio <= want_rss else "**NOT met**", note))
    # the reader draws by the keyframer: instances twice (gen3ds's drawn_* where they differ)
    if rd["faces"] != exp.get("drawn_faces", exp["faces"]) or rd["meshes"] != exp.get("drawn_meshes", exp["meshes"]) \
            or im["meshes"] != exp["meshes"]:
        lines.append("")
        lines.append("**Warning:** the VTK harnesses' counts differ from the generator's.")
    lines.append("")
    return lines


def python_section(py):
    """The Python package reading a generated file, against the C++ scene
    layer building the same drawn meshes (bench_python.py)."""
    lines = ["Python: `lib3dsc.read` on `%s` (%.0f MB, %s vertices, %s faces, %d meshes), each "
             "read in a fresh interpreter, interleaved with `bench_placement placed` (the C++ "
             "scene layer: read with the meshes kept, Placer, every drawn mesh placed once); "
             "`bench/bench_python.py`, medians of %d runs." % (
                 py["file"], py["bytes"] / 1e6, fmt_int(py["vertices"]), fmt_int(py["faces"]),
                 py["meshes"], py["runs"]), "",
             "| reader | median | / C++ | peak RSS | numpy arrays | peak - arrays - import |",
             "|---|---:|---:|---:|---:|---:|",
             "| C++ scene layer (read, Placer, place all) | %s | 1.00 | %.0f MiB | | |" % (
                 fmt_time(py["cxx_ms"] / 1e3), py["cxx_peak_mib"])]
    for key in ("keyframer", "as_stored"):
        r = py[key]
        lines.append('| `lib3dsc.read(placement="%s")` | %s | %.2f | %.0f MiB | %.0f MiB | %.0f MiB |' % (
            key, fmt_time(r["ms"] / 1e3), r["ratio"], r["peak_mib"], r["array_mib"],
            r["peak_mib"] - r["array_mib"] - py["import_peak_mib"]))
    lines += ["", "(`import lib3dsc` alone: %.0f MiB peak RSS.)" % py["import_peak_mib"], ""]
    return lines


def normals_section(rows):
    """bench_normals: the smoothing-group normals alone, one core."""
    lines = ["Smoothing-group normals alone (`bench_normals`: `smooth_normals` on one core into one reused "
             "`SmoothNormals`; medians of its repetitions):", "",
             "| mesh | faces | output points | ns per face | fastest |", "|---|---:|---:|---:|---:|"]
    for r in rows:
        lines.append("| %s | %s | %s | %.1f | %.1f |" % (os.path.basename(r["mesh"]), fmt_int(r["faces"]),
                                                       fmt_int(r["points"]), r["ns_per_face"], r["best_ns_per_face"]))
    return lines + [""]


def targets(run, med, rss, py, normals=None):
    real = run.get("profile") == "real"
    r_floor = med["3dsc"] / med["floor"] if "floor" in med else None
    r_vtk = med["vtkreader"] / med["floor"] if "floor" in med and "vtkreader" in med else None
    r_sum = med["3dsc"] / med["readsum"]
    r_lib = med["lib3ds"] / med["3dsc"]
    rss_mb = rss["3dsc"] * 1024 / 1e6

    def verdict(ok):
        return "met" if ok else "**NOT met**"

    size_note = " (on %s, `--profile %s`%s)" % (
        run["name"], run.get("profile", "tiles"),
        "" if run["expected"]["bytes"] >= 300e6 else "; the targets are defined on a 400 MB file")
    rows = []
    if r_floor is not None:
        rows.append("| 3dsc info within %.2fx of the read floor (dd) | %.2fx | %s |" % (
            TARGET_FLOOR, r_floor, verdict(r_floor <= TARGET_FLOOR)))
    if real and "touch" in med and "vtkreader" in med:
        r = reader_floor_ratio(med)
        rows.append("| vtk3DSReader within %.0fx of its floor (dd + touch_floor) | %.2fx | %s |" % (
            TARGETS_REAL["vtk_floor"], r, verdict(r <= TARGETS_REAL["vtk_floor"])))
    elif r_vtk is not None:
        rows.append("| vtk3DSReader within %.0fx of the read floor | %.1fx | %s |" % (
            TARGET_VTK_FLOOR, r_vtk, verdict(r_vtk <= TARGET_VTK_FLOOR)))
    vtk = run.get("vtk")
    if vtk and "vtkreader" in med and "vtkimporter" in med:
        speedup = med["vtkimporter"] / med["vtkreader"]
        ratio = rss["vtkreader"] / vtk["reader"]["data_kib"]
        want_speedup = TARGETS_REAL["vtk_speedup"] if real else TARGET_VTK_SPEEDUP
        want_rss = TARGETS_REAL["vtk_rss"] if real else TARGET_VTK_RSS
        rows.append("| vtk3DSReader at least %.0fx faster than vtk3DSImporter | %.1fx | %s |" % (
            want_speedup, speedup, verdict(speedup >= want_speedup)))
        rows.append("| vtk3DSReader peak RSS at most %.1fx its output | %.2fx | %s |" % (
            want_rss, ratio, verdict(ratio <= want_rss)))
    for r in normals or []:
        if r["mesh"] in ("smooth", "faceted"):
            rows.append("| smoothing-group normals, %s mesh, at most %.0f ns per face (one core) | %.1f ns | %s |" % (
                r["mesh"], TARGETS_REAL["normals_ns"], r["ns_per_face"],
                verdict(r["ns_per_face"] <= TARGETS_REAL["normals_ns"])))
    if run.get("openmesh"):
        om = openmesh_medians(run)[1]
        ratio = om["om3ds"] / om["omply"]
        if real:
            rows.append("| OpenMesh: 3DS at most %.1fx binary PLY | %.2fx | %s |" % (
                TARGETS_REAL["openmesh_ply"], ratio, verdict(ratio <= TARGETS_REAL["openmesh_ply"])))
        else:
            rows.append("| OpenMesh: 3DS no slower than binary PLY | %.2fx | %s |" % (
                ratio, verdict(ratio <= TARGET_OPENMESH_PLY)))
    if py:
        want = TARGETS_REAL["python"] if real else TARGET_PYTHON
        for key in ("keyframer", "as_stored"):
            r = py[key]["ratio"]
            rows.append('| Python `lib3dsc.read(placement="%s")` at most %.1fx the C++ scene layer '
                        '(%.0f MB file, `%s`) | %.2fx | %s |' % (key, want, py["bytes"] / 1e6,
                                                                os.path.basename(py["file"]), r, verdict(r <= want)))
    return [
        "Targets%s:" % size_note,
        "",
        "| target | measured | verdict |",
        "|---|---:|---|",
    ] + rows + [
        "| 3dsc info within %.2fx of read-and-sum | %.2fx | %s |" % (
            TARGET_READSUM, r_sum, verdict(r_sum <= TARGET_READSUM)),
        "| at least %.0fx faster than lib3ds 1.3 | %.1fx | %s |" % (
            TARGET_LIB3DS, r_lib, verdict(r_lib >= TARGET_LIB3DS)),
        "| 3dsc peak RSS under %.0f MB | %.1f MB | %s |" % (
            TARGET_RSS_MB, rss_mb, verdict(rss_mb < TARGET_RSS_MB)),
        "",
    ]


# ---- the READMEs' figures, read back from RESULTS.md ----

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "bench", "RESULTS.md")
README_FILES = ["README.md", "vtk_reader/README.md"]
BLOCK = re.compile(r"(<!-- bench figures: begin (\w+) -->)(.*?)(<!-- bench figures: end -->)", re.S)


def cells(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def row(lines, first):
    """The cells of the first table row whose first cell starts with first."""
    for line in lines:
        if line.startswith("|") and cells(line)[0].startswith(first):
            return cells(line)
    raise SystemExit("RESULTS.md: no table row %r" % first)


# Figures as RESULTS.md states them (Decimal: rounding its text half up, as by hand).
def seconds(text):
    value, unit = re.match(r"([\d.]+) (ms|s)\b", text).groups()
    return Decimal(value) / (1000 if unit == "ms" else 1)


def megabytes(text):
    return Decimal(re.match(r"([\d.]+) MB", text).group(1))


def number_after(text, label):
    m = re.search(re.escape(label) + r"\**([\d.]+)", text)
    if not m:
        raise SystemExit("RESULTS.md: no figure after %r" % label)
    return Decimal(m.group(1))


def significant(d, digits):
    """d to digits significant digits, half up, trailing zeros kept."""
    return d.quantize(Decimal(1).scaleb(d.adjusted() - digits + 1), ROUND_HALF_UP)


def whole(d):
    return d.quantize(Decimal(1), ROUND_HALF_UP)


def section_of(text, heading):
    """The text under the heading that starts with heading, up to the next of its level or higher."""
    m = re.search(r"^%s.*$" % re.escape(heading), text, re.M)
    if not m:
        raise SystemExit("RESULTS.md: no section %r" % heading)
    rest = text[m.end():]
    end = re.search(r"^#{1,%d} " % len(heading.split(" ")[0]), rest, re.M)
    return rest[:end.start() if end else len(rest)]


def fig_time(s):
    """Whole milliseconds under a second (81 ms, 533 ms), else three significant digits (3.81 s)."""
    return "%s ms" % whole(s * 1000) if s < 1 else "%s s" % significant(s, 3)


def fig_ratio(r):
    """Whole from 10 up (47, 200), else two significant digits (1.9)."""
    return str(whole(r)) if r >= 10 else str(significant(r, 2))


def fig_mb(text):
    return "%s MB" % whole(megabytes(text))


def readme_figures(text):
    """The figures the READMEs quote, from RESULTS.md's text (the largest file's section)."""
    files = re.findall(r"^### bench-(\d+)mb: ([\d,]+) bytes", text, re.M)
    mb = max(files, key=lambda f: int(f[1].replace(",", "")))[0]
    big = section_of(text, "### bench-%smb:" % mb)
    lines = big.splitlines()
    f = {"file_mb": mb}
    counts = re.search(r"^(\d+) objects, ([\d,]+) vertices, ([\d,]+) faces", big, re.M)
    f["meshes"] = counts.group(1)
    f["vertices_m"] = significant(Decimal(counts.group(2).replace(",", "")) / 10**6, 3)
    f["faces_m"] = significant(Decimal(counts.group(3).replace(",", "")) / 10**6, 4)
    dd, tool, readsum = row(lines, "`dd"), row(lines, "`3dsc info"), row(lines, "`bench_readsum")
    lib3ds, assimp = row(lines, "`bench_lib3ds"), row(lines, "`bench_assimp")
    vtk, importer = row(lines, "`bench_vtk_reader"), row(lines, "`bench_vtk_importer")
    f["dd"], f["tool"], f["readsum"] = (fig_time(seconds(r[1])) for r in (dd, tool, readsum))
    f["tool_rss"] = tool[-1]
    f["tool_x_floor"], f["tool_x_readsum"] = tool[5], tool[7]
    f["lib3ds"], f["lib3ds_rss"] = fig_time(seconds(lib3ds[1])), fig_mb(lib3ds[-1])
    f["assimp"] = fig_time(seconds(assimp[1]))
    f["assimp_version"] = re.search(r"\(assimp ([\d.]+)", assimp[0]).group(1)
    f["lib3ds_x"] = fig_ratio(number_after(big, "lib3ds / 3dsc = "))
    f["assimp_x"] = fig_ratio(number_after(big, "assimp / 3dsc = "))
    f["vtk"], f["vtk_rss"] = fig_time(seconds(vtk[1])), fig_mb(vtk[-1])
    f["vtk_x_floor"] = significant(Decimal(vtk[5]), 2)
    f["importer"] = fig_time(seconds(importer[1]))
    f["importer_x"] = fig_ratio(number_after(big, "vtk3DSImporter / vtk3DSReader = "))
    vtk_table = row(lines, "vtk3DSReader")
    f["vtk_output"], f["vtk_rss_x"] = fig_mb(vtk_table[3]), vtk_table[4]
    om, ply = row(lines, "`.3ds` through"), row(lines, "binary `.ply`")
    f["openmesh"], f["ply"], f["openmesh_x_ply"] = fig_time(seconds(om[2])), fig_time(seconds(ply[2])), om[6]

    placement = section_of(text, "## vtk3DSReader placement")
    # which file the placement and ParaView sections ran on (older results do not say)
    named = re.search(r"^## vtk3DSReader placement \(\d+ MB file, ([^)]+)\.3ds\)", text, re.M)
    f["scene_file"] = "; on %s" % named.group(1) if named else ""
    keyframer = row(placement.splitlines(), "Keyframer")
    f["first_update"], f["time_step"] = fig_time(seconds(keyframer[1])), fig_time(seconds(keyframer[2]))
    f["time_step_x"] = number_after(placement, "New time step / first update: ")
    f["placement_x"] = number_after(placement, "Keyframer / AsStored, first update: ")
    f["placement_static_x"] = number_after(placement, "static file ")
    f["placement_rss_x"] = number_after(placement, "Peak RSS / output: ")

    pv = section_of(text, "## ParaView open to ready")
    pv_lines = pv.splitlines()
    f["pv_ready"] = fig_time(seconds(row(pv_lines, "pvbatch ready")[1]))
    f["pv_alone"] = fig_time(seconds(row(pv_lines, "vtk3DSReader alone")[1]))
    f["pv_alone_hot"] = fig_time(seconds(row(pv_lines, "vtk3DSReader alone, hot")[1]))
    f["pv_x"] = number_after(pv, "pvbatch ready / reader alone: ")

    mpi = section_of(text, "## ParaView on several ranks").splitlines()
    one, two = row(mpi, "mpiexec -np 1"), row(mpi, "mpiexec -np 2")
    f["mpi1"], f["mpi2"] = fig_time(seconds(one[3])), fig_time(seconds(two[3]))
    f["mpi2_share"] = re.search(r"\((\d+%)\)", two[4]).group(1)
    f["mpi_x"] = fig_ratio(seconds(one[3]) / seconds(two[3]))

    py = re.search(r"^Python: `lib3dsc.read` on .*\((\d+) MB, ([\d,]+) vertices", text, re.M)
    f["py_file_mb"] = py.group(1)
    f["py_vertices_m"] = whole(Decimal(py.group(2).replace(",", "")) / 10**6)
    all_lines = text.splitlines()
    f["py_cxx"] = fig_time(seconds(row(all_lines, "C++ scene layer")[1]))
    py_read = row(all_lines, '`lib3dsc.read(placement="keyframer")`')
    f["py_read"], f["py_x"] = fig_time(seconds(py_read[1])), py_read[2]
    f["real_rows"] = real_rows(text)
    return f


def real_rows(text):
    """The summary table's rows for the largest real-profile file, when RESULTS.md has one
    (an empty string otherwise, so that older results give the same READMEs)."""
    files = re.findall(r"^### real-(\d+)mb: ([\d,]+) bytes", text, re.M)
    if not files:
        return ""
    mb = max(files, key=lambda f: int(f[1].replace(",", "")))[0]
    big = section_of(text, "### real-%smb:" % mb)
    lines = big.splitlines()
    counts = re.search(r"^(\d+) objects, ([\d,]+) vertices, ([\d,]+) faces", big, re.M)
    what = "%s MB `--profile real` file (%s meshes, %s M vertices)" % (
        mb, counts.group(1), significant(Decimal(counts.group(2).replace(",", "")) / 10**6, 3))
    dd, tool, vtk = row(lines, "`dd"), row(lines, "`3dsc info"), row(lines, "`bench_vtk_reader")
    importer, touch = row(lines, "`bench_vtk_importer"), row(lines, "`touch_floor")
    floor = seconds(dd[1]) + seconds(touch[1])
    vtk_table = row(lines, "vtk3DSReader")
    return ("| on the %s: `3dsc info --json` | %s | `dd`: %s | %sx |\n"
            "| the same file: `vtk3DSReader` | %s, %s (%sx its output) | its floor, `dd` + `touch_floor` of its output: %s; "
            "`vtk3DSImporter`: %s | %sx the floor; %sx faster |\n" % (
                what, fig_time(seconds(tool[1])), fig_time(seconds(dd[1])), tool[5],
                fig_time(seconds(vtk[1])), fig_mb(vtk[-1]), vtk_table[4], fig_time(floor),
                fig_time(seconds(importer[1])),
                significant(seconds(vtk[1]) / floor, 2),
                fig_ratio(number_after(big, "vtk3DSImporter / vtk3DSReader = "))))


README_BLOCKS = {
    # README.md, "Figures"
    "summary": """
Measured by `bench/run.sh` on a 2-core VM, on a generated %(file_mb)s MB file (%(meshes)s meshes,
%(vertices_m)s M vertices, %(faces_m)s M faces); method and full tables in [bench/README.md](bench/README.md)
and [bench/RESULTS.md](bench/RESULTS.md).

| what | lib3dsc | against | ratio |
|---|---:|---|---:|
| `3dsc info --json` (decodes every vertex) | %(tool)s, %(tool_rss)s | read and sum every byte: %(readsum)s; `dd` (the read floor): %(dd)s | %(tool_x_readsum)sx; %(tool_x_floor)sx |
| the same | | lib3ds 1.3: %(lib3ds)s, %(lib3ds_rss)s; assimp %(assimp_version)s: %(assimp)s | %(lib3ds_x)sx, %(assimp_x)sx faster |
| `vtk3DSReader`, normals and TCoords (both cores) | %(vtk)s, %(vtk_rss)s | `dd`: %(dd)s; VTK's `vtk3DSImporter`: %(importer)s | %(vtk_x_floor)sx the floor; %(importer_x)sx faster |
| a new time step (every vertex moved%(scene_file)s) | %(time_step)s | the first update: %(first_update)s | %(time_step_x)sx |
| ParaView ready (pvbatch open, update, `GetDataInformation()`%(scene_file)s) | %(pv_ready)s | the reader alone (as the plugin runs it), both on fresh memory: %(pv_alone)s (%(pv_alone_hot)s on recycled memory) | %(pv_x)sx |
| the same on 2 MPI ranks (`mpiexec -np 2 pvbatch`%(scene_file)s) | %(mpi2)s, each rank reading %(mpi2_share)s | 1 rank: %(mpi1)s | %(mpi_x)sx faster |
| Python `lib3dsc.read` (%(py_file_mb)s MB, %(py_vertices_m)s M vertices) | %(py_read)s | the C++ scene layer building the same meshes: %(py_cxx)s | %(py_x)sx |
| OpenMesh `read_mesh` into a `TriMesh` | %(openmesh)s | the same mesh as binary PLY: %(ply)s | %(openmesh_x_ply)sx |
%(real_rows)s""",
    # vtk_reader/README.md, Keyframer placement
    "placement": """one read %(placement_x)sx
  AsStored's (%(placement_static_x)sx on a static copy), a new time step %(time_step)s, %(time_step_x)s of the first read's
  wall time (every vertex moved), peak RSS %(placement_rss_x)sx the output with the file kept for the steps.""",
    # vtk_reader/README.md, performance
    "vtk_reader": """On the benchmark's %(file_mb)s MB file (`bench/RESULTS.md`: %(meshes)s meshes, %(vertices_m)s M vertices, %(faces_m)s M
faces) the reader builds the complete collection, normals and TCoords included, in %(vtk)s
(median; %(vtk_x_floor)sx the `dd` read floor) against %(importer)s for VTK's `vtk3DSImporter` (`Read()` and
the mapper updates, its normals on, no texture coordinates): %(importer_x)sx faster. Its peak RSS is
%(vtk_rss)s for %(vtk_output)s of output arrays (%(vtk_rss_x)sx): the scene layer hands over one object at a
time, so the file's geometry is never held twice.""",
}


def rewrite_readme(text, figures, where):
    def fill(m):
        if m.group(2) not in README_BLOCKS:
            raise SystemExit("%s: no bench figures block named %r" % (where, m.group(2)))
        return m.group(1) + README_BLOCKS[m.group(2)] % figures + m.group(4)
    return BLOCK.sub(fill, text)


def readmes(results, check):
    with open(results) as f:
        figures = readme_figures(f.read())
    stale = 0
    for rel in README_FILES:
        path = os.path.join(ROOT, rel)
        with open(path) as f:
            old = f.read()
        if not BLOCK.search(old):
            raise SystemExit("%s: no bench figures block" % rel)
        new = rewrite_readme(old, figures, rel)
        if new == old:
            continue
        if check:
            stale += 1
            sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), new.splitlines(True),
                                                       rel + " (committed)", rel + " (from RESULTS.md)"))
        else:
            with open(path, "w") as f:
                f.write(new)
            print("report.py: %s: figures from %s" % (rel, os.path.relpath(results, ROOT)))
    if check and stale:
        print("report.py: %d README(s) differ from bench/RESULTS.md: run bench/report.py --readmes" % stale)
        return 1
    return 0


def main():
    if "--readmes" in sys.argv[1:] or "--check-readmes" in sys.argv[1:]:
        ap = argparse.ArgumentParser()
        ap.add_argument("--readmes", action="store_true")
        ap.add_argument("--check-readmes", action="store_true")
        ap.add_argument("--results", default=RESULTS)
        args = ap.parse_args()
        return readmes(args.results, args.check_readmes)
    ap = argparse.ArgumentParser()
    ap.add_argument("--env", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--python", help="bench_python.py --json output")
    ap.add_argument("--normals", help="bench_normals output (JSON lines)")
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    with open(args.env) as f:
        env = json.load(f)
    runs = []
    for path in args.runs:
        with open(path) as f:
            runs.append(json.load(f))

    out = ["# Benchmark results", "",
           "Written by `bench/run.sh` on %(date)s at commit %(commit)s." % env, "",
           "Host: %(cpu)s, %(cores)s cores, %(mem)s, Linux %(kernel)s, load average %(load)s "
           "at the start; %(cc)s, Release "
           "(-O3); lib3ds %(lib3ds)s, assimp %(assimp)s, %(hyperfine)s.  Warm page cache; "
           "each reader's output goes to /dev/null.  All readers of a file are timed in one "
           "hyperfine run, in rounds (every reader once per round) so that drift hits them "
           "alike; the median is over the runs of all rounds.  Ratios are of medians.  "
           "Peak RSS is GNU time's maximum resident set size, 1 MB = 10^6 bytes." % env, ""]
    largest = None
    for run in runs:
        lines, med, rss = section(run, env)
        out += lines
        out += openmesh_section(run)
        out += vtk_section(run, med, rss)
        # the targets: on the largest real file, else the largest
        key = (run.get("profile") == "real", run["expected"]["bytes"])
        if largest is None or key > (largest[0].get("profile") == "real", largest[0]["expected"]["bytes"]):
            largest = (run, med, rss)
    normals = None
    if args.normals:
        with open(args.normals) as f:
            normals = [json.loads(line) for line in f if line.strip()]
        out += normals_section(normals)
    py = None
    if args.python:
        with open(args.python) as f:
            py = json.load(f)
        out += python_section(py)
    out += targets(*largest, py, normals)
    text = "\n".join(out)
    with open(args.out, "w") as f:
        f.write(text)
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
