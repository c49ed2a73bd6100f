# SPDX-License-Identifier: BSD-3-Clause
"""The include rule of docs/architecture.md, enforced.

python3 check_includes.py ROOT       check every C/C++ file git tracks under ROOT
python3 check_includes.py --self-test

The rule and the public headers are read from the marked tables of
ROOT/docs/architecture.md, so the document is their one home.  An include is
resolved to the files of the tree whose path ends with it (the including file's
own folder first); one that names no file of the tree (system, VTK, Qt...) is
not ours to judge."""
import os
import re
import subprocess
import sys
import tempfile

SOURCE = re.compile(r"\.(c|h|cc|cpp|cxx|hpp|hxx|inl)$")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
CELL = re.compile(r"`([^`]+)`")


def block(text, name):
    m = re.search(r"<!-- %s: begin -->(.*?)<!-- %s: end -->" % (name, name), text, re.S)
    if not m:
        raise SystemExit("docs/architecture.md has no '%s' block" % name)
    return m.group(1)


def read_rules(doc):
    text = open(doc, encoding="utf-8").read()
    public = CELL.findall(block(text, "public headers"))
    rules = {}
    for line in block(text, "include rule").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 3 or not cells[0].startswith("`"):
            continue
        folder = CELL.findall(cells[0])[0]
        allowed = CELL.findall(cells[2])
        if re.search(r"(^|,\s*)public(,|$)", cells[2]):
            allowed += public
        rules[folder] = allowed
    if not rules or not public:
        raise SystemExit("docs/architecture.md: empty include rule")
    return rules, public


def tracked(root):
    out = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True,
                         capture_output=True).stdout.decode()
    return [f for f in out.split("\0") if f and not f.startswith("data/")]


def folder_of(path, rules):
    best = None
    for folder in rules:
        if path.startswith(folder) and (best is None or len(folder) > len(best)):
            best = folder
    return best


def covered(target, prefixes):
    return any(target == p or (p.endswith("/") and target.startswith(p)) for p in prefixes)


def check(root):
    """Returns (files read, includes resolved, violations)."""
    rules, _ = read_rules(os.path.join(root, "docs", "architecture.md"))
    files = tracked(root)
    by_suffix = {}
    for f in files:
        parts = f.split("/")
        for i in range(len(parts)):
            by_suffix.setdefault("/".join(parts[i:]), []).append(f)
    read = resolved = 0
    violations = []
    for f in files:
        if not SOURCE.search(f):
            continue
        own = folder_of(f, rules)
        if own is None:
            violations.append("%s: its folder has no row in the include rule" % f)
            continue
        read += 1
        text = open(os.path.join(root, f), encoding="utf-8", errors="replace").read()
        for name in INCLUDE.findall(text):
            beside = os.path.normpath(os.path.join(os.path.dirname(f), name))
            candidates = [beside] if beside in by_suffix.get(os.path.basename(name), []) \
                else by_suffix.get(name, [])
            if not candidates:
                continue
            resolved += 1
            allowed = [own] + rules[own]
            if not any(covered(c, allowed) for c in candidates):
                violations.append("%s includes %s (%s): not allowed for %s" %
                                  (f, name, " or ".join(candidates), own))
    return read, resolved, violations


def self_test():
    """The check on a small tree: it must find what is planted, and only that."""
    doc = """<!-- include rule: begin -->
| folder | floor | may include |
|---|---|---|
| `core/` | core | |
| `scene/` | scene | `core/include/` |
| `a/` | adapter | public |
| `b/` | adapter | `core/include/` |
<!-- include rule: end -->
<!-- public headers: begin -->
- `core/include/`, `scene/include/`
<!-- public headers: end -->
"""
    tree = {
        "docs/architecture.md": doc,
        "core/include/x/core.h": "",
        "core/src/internal.h": "",
        "core/src/core.c": '#include "internal.h"\n#include "x/core.h"\n',
        "scene/include/x/scene.hpp": '#include "x/core.h"\n',
        "scene/src/scene.cpp": '#include "x/scene.hpp"\n#include <vector>\n',
        "a/a.cpp": '#include "x/scene.hpp"\n#include "a_private.h"\n',
        "a/a_private.h": "",
        "b/b.cpp": '#include "x/scene.hpp"\n#include "a_private.h"\n#include "internal.h"\n',
    }
    with tempfile.TemporaryDirectory() as root:
        for path, text in tree.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), "w") as out:
                out.write(text)
        subprocess.run(["git", "init", "-q", root], check=True)
        subprocess.run(["git", "-C", root, "add", "."], check=True)
        read, resolved, violations = check(root)
    expected = ["b/b.cpp includes %s" % n for n in ("x/scene.hpp", "a_private.h", "internal.h")]
    found = [v.split(" (")[0] for v in violations]
    ok = read == 8 and resolved == 9 and found == expected
    print("self-test: %d files, %d includes, violations %s: %s" %
          (read, resolved, found, "ok" if ok else "WRONG"))
    return ok


def main(argv):
    if argv[1:] == ["--self-test"]:
        return 0 if self_test() else 1
    if len(argv) != 2:
        print(__doc__)
        return 2
    read, resolved, violations = check(argv[1])
    for v in violations:
        print("FAIL:", v)
    print("include rule: %d files, %d includes of the tree's own files, %d not allowed"
          % (read, resolved, len(violations)))
    return 1 if violations or not read or not resolved else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
