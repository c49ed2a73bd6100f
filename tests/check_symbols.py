#!/usr/bin/env python3
"""The core library has no writable globals (nothing in .data or .bss; const
tables holding pointers may sit in .data.rel.ro, read-only after relocation),
and needs nothing from a C library but memcpy and the stdio helpers' calls."""
import subprocess
import sys

# file_stdio.o is the one hosted object; its imports are allowed there only.
STDIO_OBJECT = "file_stdio.c.o"
ALLOWED_STDIO = {"fopen", "fclose", "fread", "ferror", "stdin"}
ALLOWED_CORE = {"memcpy"}


def main():
    nm, lib = sys.argv[1], sys.argv[2]
    objdump = nm.replace("nm", "objdump")
    relro = set()
    for line in subprocess.run([objdump, "-t", lib], capture_output=True, text=True).stdout.splitlines():
        f = line.split()
        if len(f) >= 6 and any(x.startswith(".data.rel.ro") for x in f[3:-2]):
            relro.add(f[-1])
    out = subprocess.run([nm, "-A", lib], capture_output=True, text=True, check=True).stdout
    bad = []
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
    for b in bad:
        print(b)
    print(f"{len(objects)} objects checked")
    print(f"{0 if bad else 1} passed, {1 if bad else 0} failed")
    return 1 if bad or not objects else 0


if __name__ == "__main__":
    sys.exit(main())
