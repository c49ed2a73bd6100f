#!/usr/bin/env python3
"""Sizes of the core on Cortex-M, from a build with the arm-none-eabi
toolchain file, checked against the firmware budget:

  .text of the decoder (reader, layout, table, error, pull)   <= 16 KiB
  .data + .bss of the whole core library                       == 0
  sizeof(lib3dsc_parser) (the example's static fw_parser)      <= 1 KiB
  deepest decoder stack (lib3dsc_feed and the other entry
  points, the event callback's own use apart)                  <= 512 B

The stack figure sums, along every call path, the frame sizes gcc reports
with -fstack-usage; the paths come from -fcallgraph-info=su.  A cycle in
the graph (recursion) or a frame gcc cannot bound fails the check.

Usage: check_sizes.py BUILD_DIR [--markdown]"""
import glob
import os
import re
import subprocess
import sys

DECODER = {"reader", "layout", "table", "error", "pull"}
LIMITS = {"text": 16 * 1024, "data_bss": 0, "parser": 1024, "stack": 512}
ENTRIES = ["lib3dsc_feed", "lib3dsc_finish", "lib3dsc_parse_buffer", "lib3dsc_parse_reader",
           "lib3dsc_init", "lib3dsc_format_error"]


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


def main():
    if len(sys.argv) not in (2, 3):
        print(__doc__)
        return 2
    build = sys.argv[1]
    lib = os.path.join(build, "lib3dsc", "lib3dsc.a")
    elf = os.path.join(build, "examples", "firmware", "firmware_cm4.elf")
    size_tool, nm = "arm-none-eabi-size", "arm-none-eabi-nm"
    failures = []

    objs = sections(size_tool, lib)
    dec = {s: sum(objs[o].get(s, 0) for o in objs if o in DECODER) for s in (".text", ".rodata")}
    rest = sorted(o for o in objs if o not in DECODER)
    data_bss = sum(objs[o].get(".data", 0) + objs[o].get(".bss", 0) for o in objs)
    missing = DECODER - set(objs)
    if missing:
        failures.append(f"decoder objects not in the library: {sorted(missing)}")

    parser = None
    for line in subprocess.run([nm, "-S", elf], capture_output=True, text=True, check=True).stdout.splitlines():
        f = line.split()
        if len(f) == 4 and f[3] == "fw_parser":
            parser = int(f[1], 16)
    image = sections(size_tool, elf)
    image = image[next(iter(image))]

    ci = glob.glob(os.path.join(build, "lib3dsc", "**", "*.ci"), recursive=True)
    ci += glob.glob(os.path.join(build, "examples", "firmware", "**", "*.ci"), recursive=True)
    frames, calls, quals = call_graph(ci)
    unbounded = sorted(k for k, q in quals.items() if q != "static")
    by_name = resolve(frames)
    unknown = set()
    callback = next((k for k in frames if k.endswith(":on_event")), None)
    try:
        lib_stack, lib_path = deepest("lib3dsc_feed", frames, calls, by_name, None, [], unknown)
        other = {e: deepest(e, frames, calls, by_name, None, [], unknown)[0] for e in ENTRIES if e in frames}
        cb_stack, cb_path = deepest(callback, frames, calls, by_name, None, [], unknown) if callback else (0, [])
        fw_stack, fw_path = deepest("main", frames, calls, by_name, callback, [], unknown)
        at_callback = to_callback("lib3dsc_feed", frames, calls, by_name)
    except RuntimeError as e:
        failures.append(str(e))
        lib_stack, lib_path, other, cb_stack, fw_stack, fw_path, at_callback = 0, [], {}, 0, 0, [], None
    if unbounded:
        failures.append(f"frames gcc cannot bound: {unbounded}")

    figures = [
        ("decoder .text (reader, layout, table, error, pull)", dec[".text"], LIMITS["text"]),
        ("decoder .rodata (chunk table, names, layouts, messages)", dec[".rodata"], None),
        ("core library .data + .bss (every object)", data_bss, LIMITS["data_bss"]),
        ("sizeof(lib3dsc_parser)", parser, LIMITS["parser"]),
        ("deepest decoder stack, any entry point (callback apart)", max([lib_stack] + list(other.values())),
         LIMITS["stack"]),
        ("  under lib3dsc_feed", lib_stack, None),
        ("  in use when the callback is entered from lib3dsc_feed", at_callback, None),
        ("the example's callback (on_event and its callees)", cb_stack, None),
        ("firmware image main() worst case, callback included", fw_stack, None),
        ("firmware image flash (.isr_vector + .text incl. rodata)",
         image.get(".isr_vector", 0) + image.get(".text", 0), None),
        ("firmware image RAM (.data + .bss, parser and results)", image.get(".data", 0) + image.get(".bss", 0), None),
    ]
    md = "--markdown" in sys.argv
    if md:
        print("| figure | bytes | limit |\n|---|---:|---:|")
    for name, value, limit in figures:
        ok = value is not None and (limit is None or value <= limit)
        if not ok:
            failures.append(f"{name}: {value} (limit {limit})")
        lim = "" if limit is None else str(limit)
        print(f"| {name} | {value} | {lim} |" if md else f"{name:58} {value!s:>7} {lim:>7}")
    for o in rest:
        print(f"{'(not decoder) ' + o + ' .text/.rodata':58} {objs[o].get('.text', 0):>7} {objs[o].get('.rodata', 0):>7}")
    print("deepest decoder path: " + " -> ".join(lib_path))
    print("other entry points: " + ", ".join(f"{e} {v}" for e, v in other.items()))
    print("firmware path: " + " -> ".join(fw_path))
    if unknown:
        print("counted as 0 (leaf routines outside the build): " + ", ".join(sorted(unknown)))
    for f in failures:
        print("FAIL " + f)
    print(f"{len(failures)} of {len([f for f in figures if f[2] is not None])} limits exceeded"
          if failures else "every figure within its limit")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
