#!/usr/bin/env python3
"""Checks on the core library's symbols.

- No writable globals: nothing in .data or .bss (const tables holding
  pointers may sit in .data.rel.ro, read-only after relocation).
- Imports: nothing from a C library but memcpy, and the stdio helpers' calls
  in file_stdio.o only.
- Exports: the global symbols of default visibility are exactly the ones in
  tests/core/exported-symbols.txt (a second column `stdio` marks those that
  only a LIB3DSC_WITH_STDIO build has); every exported name starts with
  lib3dsc_, every hidden global with lib3dsc__.

Usage: check_symbols.py NM LIB          check
       check_symbols.py NM LIB --write  rewrite the committed list from LIB
"""
import os
import subprocess
import sys

# file_stdio.o is the one hosted object; its imports are allowed there only.
STDIO_OBJECT = "file_stdio.c.o"
ALLOWED_STDIO = {"fopen", "fclose", "fread", "ferror", "stdin"}
# _GLOBAL_OFFSET_TABLE_ is made by the linker for position-independent
# objects (the adapters build the core with -fPIC), not taken from a library.
ALLOWED_CORE = {"memcpy", "_GLOBAL_OFFSET_TABLE_"}
EXPORTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "core", "exported-symbols.txt")


def object_symbols(objdump, lib):
    """(object, name, section, hidden, global) for each defined symbol."""
    out = subprocess.run([objdump, "-t", lib], capture_output=True, text=True, check=True).stdout
    obj = None
    for line in out.splitlines():
        if ":     file format " in line:
            obj = line.split(":")[0]
            continue
        f = line.split()
        # addr flags... section size [.hidden] name
        if obj is None or len(f) < 4 or "\t" not in line:
            continue
        head, tail = line.split("\t", 1)
        section = head.split()[-1]
        rest = tail.split()
        if section == "*UND*" or len(rest) < 2:
            continue
        hidden = rest[1] == ".hidden"
        flags = head[len(head.split()[0]):]
        yield obj, rest[-1], section, hidden, " g " in flags or " u " in flags


def read_exports():
    want = {}
    for line in open(EXPORTS):
        line = line.split("#", 1)[0].split()
        if line:
            want[line[0]] = line[1:2] == ["stdio"]
    return want


def write_exports(exported):
    with open(EXPORTS, "w") as f:
        f.write("# Exported symbols of the core library, one a line; `stdio`: only with\n"
                "# LIB3DSC_WITH_STDIO.  Written by: python3 tests/check_symbols.py NM LIB --write\n")
        for name in sorted(exported):
            f.write(f"{name} stdio\n" if exported[name] else f"{name}\n")
    print(f"wrote {len(exported)} symbols to {EXPORTS}")


def main():
    if len(sys.argv) not in (3, 4) or sys.argv[3:] not in ([], ["--write"]):
        print(__doc__)
        return 2
    nm, lib = sys.argv[1], sys.argv[2]
    objdump = nm[:-2] + "objdump" if nm.endswith("nm") else "objdump"
    relro = set()
    exported = {}
    bad = []
    has_stdio = False
    for obj, name, section, hidden, is_global in object_symbols(objdump, lib):
        if section.startswith(".data.rel.ro"):
            relro.add(name)
        has_stdio |= obj.endswith(STDIO_OBJECT)
        if not is_global:
            continue
        if hidden:
            if not name.startswith("lib3dsc__"):
                bad.append(f"{obj}: hidden global {name} is not in the lib3dsc__ namespace")
        elif name.startswith("lib3dsc_") and not name.startswith("lib3dsc__"):
            exported[name] = obj.endswith(STDIO_OBJECT)
        else:
            bad.append(f"{obj}: exports {name}, outside the lib3dsc_ namespace")

    out = subprocess.run([nm, "-A", lib], capture_output=True, text=True, check=True).stdout
    objects = set()
    for line in out.splitlines():
        # lib.a:obj.o: [addr] T name
        parts = line.split(":")
        if len(parts) < 3:
            continue
        obj = parts[1]
        fields = parts[-1].split()
        if len(fields) < 2:
            continue
        kind, name = fields[-2], fields[-1]
        objects.add(obj)
        if kind in "BbCGgSs" or (kind in "Dd" and name not in relro):
            bad.append(f"{obj}: writable global {name} ({kind})")
        if kind == "U":
            allowed = ALLOWED_CORE | (ALLOWED_STDIO if obj.endswith(STDIO_OBJECT) else set())
            if name not in allowed and not name.startswith("lib3dsc"):
                bad.append(f"{obj}: needs {name}")

    if len(sys.argv) == 4:
        if not has_stdio:
            print("--write needs a library built with LIB3DSC_WITH_STDIO=ON")
            return 2
        write_exports(exported)
        return 0
    want = read_exports()
    expected = {n for n, stdio_only in want.items() if has_stdio or not stdio_only}
    added, removed = sorted(set(exported) - expected), sorted(expected - set(exported))
    for name in added:
        bad.append(f"exported but not in the list: {name}")
    for name in removed:
        bad.append(f"in the list but not exported: {name}")
    for b in bad:
        print(b)
    if added or removed:
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        print("If the API change is intended, regenerate the list from a default\n"
              "(LIB3DSC_WITH_STDIO=ON) build and commit it with the change:\n"
              f"  cd {root} && python3 tests/check_symbols.py {nm} {os.path.abspath(lib)} --write")
    print(f"{len(objects)} objects, {len(exported)} exported symbols checked")
    print(f"{0 if bad else 1} passed, {1 if bad else 0} failed")
    return 1 if bad or not objects else 0


if __name__ == "__main__":
    sys.exit(main())
