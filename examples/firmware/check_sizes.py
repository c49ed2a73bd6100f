#!/usr/bin/env python3
"""Sizes of the decoder on Cortex-M, per profile, from cross builds with the
arm-none-eabi toolchain files (build/cm4, build/cm0: each builds the decoder
in every profile, examples/firmware/CMakeLists.txt), checked against the
firmware budget:

  decoder .text + .rodata at -Os (reader, layout, table, error, pull)
      full, without names      <= 13312 B (Cortex-M4), 14336 B (Cortex-M0+)
      geometry, without names  <=  8192 B (M4), 9216 B (M0+)
      full with names: .text   <= 16384 B
  deepest decoder stack (any entry point, the callback's own use apart),
      every profile            <= 364 B (M4), 424 B (M0+)
  sizeof(lib3dsc_parser) (the example's static fw_parser)   <= 848 B
  .data + .bss of the decoder                               == 0

The stack figure sums, along every call path, the frame sizes gcc reports
with -fstack-usage; the paths come from -fcallgraph-info=su.  A cycle in
the graph (recursion) or a frame gcc cannot bound fails the check.

Usage: check_sizes.py BUILD_DIR... [--readme README.md (--write | --check)]
--write replaces the block between the README's check_sizes.py markers
with the tables of these builds and the instructions per byte their
firmware:qemu runs measured (qemu-*.json); --check fails when the block
differs from what --write would write."""
import glob
import json
import os
import re
import subprocess
import sys

DECODER = {"reader", "layout", "table", "error", "pull"}
VARIANTS = ["full", "full_nonames", "geometry", "geometry_nonames"]
CORES = {"cm4": "Cortex-M4", "cm0": "Cortex-M0+"}
# decoder .text + .rodata per core and variant (None: no limit)
BUDGET = {"cm4": {"full_nonames": 13312, "geometry_nonames": 8192},
          "cm0": {"full_nonames": 14336, "geometry_nonames": 9216}}
TEXT_LIMIT = {"full": 16384}   # the limit before the profiles
STACK = {"cm4": 364, "cm0": 424}
PARSER = 848
ENTRIES = ["lib3dsc_feed", "lib3dsc_finish", "lib3dsc_parse_buffer", "lib3dsc_parse_reader",
           "lib3dsc_init", "lib3dsc_format_error"]
BEGIN = "<!-- check_sizes.py: begin (generated: check_sizes.py build/cm4 build/cm0 --readme README.md --write) -->"
END = "<!-- check_sizes.py: end -->"
# the files the README reports instructions per byte for
IPB_FILES = [("mesh-heavy", "misc-github/kjetilos_3ds-parser/stall.3ds"),
             ("keyframer-heavy", "assimp/models/3DS/RotatingCube.3DS")]


def sections(size_tool, path):
    """{object: {section: bytes}} for an archive or an object."""
    out = subprocess.run([size_tool, "-A", path], capture_output=True, text=True, check=True).stdout
    result, obj = {}, None
    for line in out.splitlines():
        m = re.match(r"(\S+?)\s+\(ex .*\):$", line) or re.match(r"(\S+)\s*:$", line)
        if m:
            obj = os.path.basename(m.group(1)).split(".")[0]
            result.setdefault(obj, {})
            continue
        f = line.split()
        if obj and len(f) >= 2 and f[0].startswith(".") and f[1].isdigit():
            name = "." + f[0].split(".")[1]  # .text.foo -> .text
            result[obj][name] = result[obj].get(name, 0) + int(f[1])
    return result


def call_graph(ci_files):
    """Frame size per function and the calls between them.  Static functions
    are keyed file:name, global ones by name alone."""
    frames, calls, qualifiers = {}, {}, {}
    node = re.compile(r'node: \{ title: "([^"]+)" label: "([^"\\]+)\\n[^"]*?(?:\\n(\d+) bytes \((\w+)\))?"')
    edge = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
    for path in ci_files:
        for line in open(path):
            m = node.search(line)
            if m:
                title, size, qual = m.group(1), m.group(3), m.group(4)
                if size is not None:
                    frames[key(title)] = int(size)
                    qualifiers[key(title)] = qual
                continue
            m = edge.search(line)
            if m:
                calls.setdefault(key(m.group(1)), set()).add(key(m.group(2)))
    return frames, calls, qualifiers


def key(title):
    """ "src/reader.c:step" stays as it is unless the name is global."""
    return title


def resolve(frames):
    """Map bare callee names (external references) to their definitions."""
    by_name = {}
    for k in frames:
        by_name.setdefault(k.rsplit(":", 1)[-1], []).append(k)
    return by_name


def deepest(fn, frames, calls, by_name, callback, stack, seen_unknown):
    """(bytes, path) of the deepest chain from fn; callback stands for the
    indirect call (the event function)."""
    if fn in stack:
        raise RuntimeError("recursion: " + " -> ".join(stack + [fn]))
    if fn == "__indirect_call":
        return (0, ["<callback>"]) if callback is None else deepest(
            callback, frames, calls, by_name, callback, stack, seen_unknown)
    if fn not in frames:
        cands = by_name.get(fn.rsplit(":", 1)[-1], [])
        if len(cands) == 1:
            fn = cands[0]
        else:
            seen_unknown.add(fn)  # libgcc helpers and the like: leaf routines
            return 0, [fn + " (0, not compiled here)"]
    best = (0, [])
    for callee in sorted(calls.get(fn, ())):
        got = deepest(callee, frames, calls, by_name, callback, stack + [fn], seen_unknown)
        if got[0] > best[0]:
            best = got
    return frames[fn] + best[0], [f"{fn.rsplit(':', 1)[-1]} ({frames[fn]})"] + best[1]


def to_callback(fn, frames, calls, by_name, stack=()):
    """Bytes in use when the event callback is entered from fn (None: never)."""
    if fn == "__indirect_call":
        return 0
    if fn not in frames:
        cands = by_name.get(fn.rsplit(":", 1)[-1], [])
        if len(cands) != 1 or cands[0] in stack:
            return None
        fn = cands[0]
    reach = [to_callback(c, frames, calls, by_name, stack + (fn,)) for c in calls.get(fn, ()) if c not in stack]
    reach = [r for r in reach if r is not None]
    return frames[fn] + max(reach) if reach else None


def stack_figures(ci):
    """The decoder's deepest stack (any entry point), its path, and the
    firmware's worst case from main (the callback included)."""
    frames, calls, quals = call_graph(ci)
    unbounded = sorted(k for k, q in quals.items() if q != "static")
    by_name = resolve(frames)
    unknown = set()
    callback = next((k for k in frames if k.endswith(":on_event")), None)
    feed, path = deepest("lib3dsc_feed", frames, calls, by_name, None, [], unknown)
    other = {e: deepest(e, frames, calls, by_name, None, [], unknown) for e in ENTRIES if e in frames}
    worst = max([(feed, path)] + list(other.values()))
    fw = deepest("main", frames, calls, by_name, callback, [], unknown)
    return {"stack": worst[0], "path": worst[1], "feed": feed, "firmware": fw[0], "firmware_path": fw[1],
            "at_callback": to_callback("lib3dsc_feed", frames, calls, by_name), "unbounded": unbounded,
            "unknown": sorted(unknown)}


def core_of(build):
    for line in open(os.path.join(build, "CMakeCache.txt")):
        if line.startswith("LIB3DSC_FIRMWARE_CORE:"):
            return line.split("=", 1)[1].strip()
    raise RuntimeError(f"{build}: not a cross build of the firmware (no LIB3DSC_FIRMWARE_CORE)")


def measure(build):
    """Every figure of one cross build, per variant, and its failures."""
    core = core_of(build)
    fw = os.path.join(build, "examples", "firmware")
    size_tool, nm = "arm-none-eabi-size", "arm-none-eabi-nm"
    out, failures = {"core": core, "variants": {}}, []
    for v in VARIANTS:
        objs = sections(size_tool, os.path.join(fw, f"liblib3dsc_{v}.a"))
        missing = DECODER - set(objs)
        if missing:
            failures.append(f"{core} {v}: decoder objects not in the library: {sorted(missing)}")
        text = sum(objs[o].get(".text", 0) for o in objs if o in DECODER)
        rodata = sum(objs[o].get(".rodata", 0) for o in objs if o in DECODER)
        data_bss = sum(objs[o].get(".data", 0) + objs[o].get(".bss", 0) for o in objs)
        elf = os.path.join(fw, f"firmware_{core}_{v}.elf")
        parser = None
        for line in subprocess.run([nm, "-S", elf], capture_output=True, text=True, check=True).stdout.splitlines():
            f = line.split()
            if len(f) == 4 and f[3] == "fw_parser":
                parser = int(f[1], 16)
        image = sections(size_tool, elf)
        image = image[next(iter(image))]
        ci = []
        for target in (f"lib3dsc_{v}", f"firmware_stats_{v}", f"firmware_{core}_{v}"):
            ci += glob.glob(os.path.join(fw, "CMakeFiles", target + ".dir", "**", "*.ci"), recursive=True)
        try:
            st = stack_figures(ci)
        except RuntimeError as e:
            failures.append(f"{core} {v}: {e}")
            st = {"stack": None, "path": [], "feed": None, "firmware": None, "firmware_path": [],
                  "at_callback": None, "unbounded": [], "unknown": []}
        if st["unbounded"]:
            failures.append(f"{core} {v}: frames gcc cannot bound: {st['unbounded']}")
        rec = {"text": text, "rodata": rodata, "sum": text + rodata, "data_bss": data_bss, "parser": parser,
               "flash": image.get(".isr_vector", 0) + image.get(".text", 0),
               "ram": image.get(".data", 0) + image.get(".bss", 0), **st}
        out["variants"][v] = rec
        budget = BUDGET[core].get(v)
        if budget is not None and rec["sum"] > budget:
            failures.append(f"{core} {v}: decoder .text + .rodata {rec['sum']} > {budget}")
        if v in TEXT_LIMIT and text > TEXT_LIMIT[v]:
            failures.append(f"{core} {v}: decoder .text {text} > {TEXT_LIMIT[v]}")
        if rec["stack"] is None or rec["stack"] > STACK[core]:
            failures.append(f"{core} {v}: deepest decoder stack {rec['stack']} > {STACK[core]}")
        if parser is None or parser > PARSER:
            failures.append(f"{core} {v}: sizeof(lib3dsc_parser) {parser} > {PARSER}")
        if data_bss != 0:
            failures.append(f"{core} {v}: .data + .bss {data_bss} != 0")
    # the writer and the other objects of the configured core, for reference
    lib = sections(size_tool, os.path.join(build, "lib3dsc", "lib3dsc.a"))
    out["others"] = {o: (lib[o].get(".text", 0), lib[o].get(".rodata", 0)) for o in sorted(lib) if o not in DECODER}
    # instructions per byte from the firmware:qemu runs, when there
    out["ipb"] = {}
    for v in VARIANTS:
        path = os.path.join(fw, f"qemu-{v}.json")
        if os.path.exists(path):
            runs = json.load(open(path))
            out["ipb"][v] = {f: runs[f]["instructions_per_byte"] for _, f in IPB_FILES if f in runs}
    return out, failures


def limit_text(core, v):
    b = BUDGET[core].get(v)
    if b is not None:
        return f"<= {b}"
    if v in TEXT_LIMIT:
        return f".text <= {TEXT_LIMIT[v]}"
    return ""


def readme_block(builds):
    """The README's generated tables, for builds in core order (cm4, cm0)."""
    label = {"full": "`full`", "full_nonames": "`full`, no names", "geometry": "`geometry`",
             "geometry_nonames": "`geometry`, no names"}
    lines = [BEGIN, "",
             "Decoder (reader, layout, table, error, pull) at `-Os`, gcc "
             + subprocess.run(["arm-none-eabi-gcc", "-dumpversion"], capture_output=True, text=True).stdout.strip()
             + "; `.text + .rodata`, its limit, and the deepest stack of any entry point (the callback's own "
             "use apart):", "",
             "| profile | " + " | ".join(f"{CORES[b['core']]} .text + .rodata | limit | stack" for b in builds) + " |",
             "|---|" + "---:|---:|---:|" * len(builds)]
    for v in VARIANTS:
        cells = []
        for b in builds:
            r = b["variants"][v]
            cells += [f"{r['text']} + {r['rodata']} = {r['sum']}", limit_text(b["core"], v), str(r["stack"])]
        lines.append(f"| {label[v]} | " + " | ".join(cells) + " |")
    lines += ["", "Every profile: `sizeof(lib3dsc_parser)` "
              + ", ".join(f"{b['variants']['full']['parser']} B ({CORES[b['core']]})" for b in builds)
              + f" (limit {PARSER}), no `.data` or `.bss`; stack limits "
              + ", ".join(f"{STACK[b['core']]} B ({CORES[b['core']]})" for b in builds) + ".", ""]
    lines += ["The firmware image (`firmware_<core>_<profile>.elf`: the example, the UART and the decoder):", "",
              "| profile | " + " | ".join(f"{CORES[b['core']]} flash / RAM | main() stack" for b in builds) + " |",
              "|---|" + "---:|---:|" * len(builds)]
    for v in VARIANTS:
        cells = []
        for b in builds:
            r = b["variants"][v]
            cells += [f"{r['flash']} / {r['ram']}", str(r["firmware"])]
        lines.append(f"| {label[v]} | " + " | ".join(cells) + " |")
    lines += ["", "Deepest decoder path (`full`, " + CORES[builds[0]["core"]] + "): "
              + " → ".join(builds[0]["variants"]["full"]["path"]) + ".", ""]
    lines += ["Instructions per input byte in `model_stats_byte` (the decoder and the example's callback, a byte "
              "at a time), counted by QEMU's `-icount`:", "",
              "| profile | " + " | ".join(f"{CORES[b['core']]} {kind}" for b in builds for kind, _ in IPB_FILES)
              + " |", "|---|" + "---:|" * (len(builds) * len(IPB_FILES))]
    for v in VARIANTS:
        cells = []
        for b in builds:
            for _, f in IPB_FILES:
                x = b["ipb"].get(v, {}).get(f)
                cells.append("?" if x is None else f"{x:.0f}")
        if any(c != "?" for c in cells):
            lines.append(f"| {label[v]} | " + " | ".join(cells) + " |")
    lines += ["", "(" + ", ".join(f"{kind}: `data/{f}`" for kind, f in IPB_FILES) + ".)", "", END]
    return "\n".join(lines) + "\n"


def print_build(b):
    core = CORES[b["core"]]
    print(f"== {core}")
    print(f"{'profile':18} {'.text':>7} {'.rodata':>7} {'sum':>7} {'limit':>14} {'stack':>6} {'parser':>6} "
          f"{'flash':>6} {'RAM':>6} {'main()':>6}")
    for v in VARIANTS:
        r = b["variants"][v]
        print(f"{v:18} {r['text']:>7} {r['rodata']:>7} {r['sum']:>7} {limit_text(b['core'], v):>14} "
              f"{r['stack']!s:>6} {r['parser']!s:>6} {r['flash']:>6} {r['ram']:>6} {r['firmware']!s:>6}")
    full = b["variants"]["full"]
    print("deepest decoder path (full): " + " -> ".join(full["path"]))
    print(f"in use when the callback is entered from lib3dsc_feed (full): {full['at_callback']}")
    print("firmware path (full): " + " -> ".join(full["firmware_path"]))
    if full["unknown"]:
        print("counted as 0 (leaf routines outside the build): " + ", ".join(full["unknown"]))
    for o, (t, r) in b["others"].items():
        print(f"(not decoder) {o} .text/.rodata {t} {r}")
    for v, files in b["ipb"].items():
        for f, x in files.items():
            print(f"instructions/byte {v} {f}: {x:.1f}")


def main():
    args = sys.argv[1:]
    readme, mode = None, None
    if "--readme" in args:
        i = args.index("--readme")
        readme = args[i + 1]
        del args[i:i + 2]
        for m in ("--write", "--check"):
            if m in args:
                mode = m
                args.remove(m)
        if mode is None:
            print(__doc__)
            return 2
    if not args or any(a.startswith("-") for a in args):
        print(__doc__)
        return 2
    builds, failures = [], []
    for build in args:
        b, f = measure(build)
        builds.append(b)
        failures += f
        print_build(b)
    builds.sort(key=lambda b: list(CORES).index(b["core"]))
    if readme:
        text = open(readme).read()
        if BEGIN not in text or END not in text:
            failures.append(f"{readme}: no check_sizes.py markers")
        else:
            block = readme_block(builds)
            new = text[:text.index(BEGIN)] + block + text[text.index(END) + len(END) + 1:]
            if mode == "--write":
                with open(readme, "w") as f:
                    f.write(new)
                print(f"{readme}: tables written")
            elif new != text:
                failures.append(f"{readme}: its tables differ from the build (run with --write)")
            if "?" in block.split("Instructions per input byte")[1]:
                failures.append(f"{readme}: instructions per byte missing (run ctest -L qemu in each build first)")
    for f in failures:
        print("FAIL " + f)
    print(f"{len(failures)} failures" if failures else "every figure within its limit")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
