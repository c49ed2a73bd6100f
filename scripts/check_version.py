#!/usr/bin/env python3
"""The version's one home is lib3dsc.h; every other place takes it from there.

    check_version.py SOURCE_DIR CMAKE_PROJECT_VERSION

Fails unless CMake's project version (read from the header by CMakeLists.txt)
and the version pyproject.toml's regex metadata provider reads from the header
are the header's, pyproject.toml and python/lib3dsc/__init__.py state no
version of their own, and the changelog's latest release is not newer.
"""
import re
import sys
import tomllib
from pathlib import Path

HEADER = "lib3dsc/include/lib3dsc/lib3dsc.h"


def header_version(text):
    parts = []
    for part in ("MAJOR", "MINOR", "PATCH"):
        found = re.findall(rf"^#define LIB3DSC_VERSION_{part} (\d+)$", text, re.MULTILINE)
        if len(found) != 1:
            sys.exit(f"{HEADER}: {len(found)} definitions of LIB3DSC_VERSION_{part}")
        parts.append(found[0])
    return ".".join(parts)


def pyproject_version(source, header_text):
    """What scikit-build-core's regex provider makes of the header."""
    meta = tomllib.loads((source / "pyproject.toml").read_text())
    project = meta["project"]
    if "version" in project or "version" not in project.get("dynamic", []):
        sys.exit("pyproject.toml: the version must be dynamic, not stated")
    provider = meta["tool"]["scikit-build"]["metadata"]["version"]
    if provider.get("provider") != "scikit_build_core.metadata.regex" or provider.get("input") != HEADER:
        sys.exit(f"pyproject.toml: the version must come from {HEADER} by the regex provider")
    match = re.search(provider["regex"], header_text, re.MULTILINE)
    if not match:
        sys.exit(f"pyproject.toml: its version regex does not match {HEADER}")
    return provider.get("result", "{value}").format(*match.groups(), **match.groupdict())


def main():
    source, cmake_version = Path(sys.argv[1]), sys.argv[2]
    header_text = (source / HEADER).read_text()
    version = header_version(header_text)
    problems = []
    if cmake_version != version:
        problems.append(f"CMake's project version {cmake_version} is not lib3dsc.h's {version}")
    py = pyproject_version(source, header_text)
    if py != version:
        problems.append(f"pyproject.toml's version {py} is not lib3dsc.h's {version}")
    init = (source / "python/lib3dsc/__init__.py").read_text()
    if not re.search(r"^__version__: str = _lib3dsc\.__version__\b", init, re.MULTILINE):
        problems.append("python/lib3dsc/__init__.py: __version__ must be the native module's")
    released = re.findall(r"^## \[(\d+\.\d+\.\d+)\]", (source / "CHANGELOG.md").read_text(), re.MULTILINE)
    newest = max(released, key=lambda v: tuple(map(int, v.split("."))), default=None)
    if newest and tuple(map(int, newest.split("."))) > tuple(map(int, version.split("."))):
        problems.append(f"CHANGELOG.md has release {newest}, newer than lib3dsc.h's {version}")
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"version {version}: CMake and pyproject.toml read it from {HEADER}; __init__.py from the module")
    return 0


if __name__ == "__main__":
    sys.exit(main())
