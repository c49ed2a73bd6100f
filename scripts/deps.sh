#!/usr/bin/env bash
# Install the Debian 12 packages a build needs, if any is missing.
# Usage: scripts/deps.sh GROUP...   (groups: core, test, import, python, bench, gltf, openmesh, paraview, vtk, meshlab, blender, hardening, fresh)
set -euo pipefail

pkgs=()
for group in "$@"; do
  case "$group" in
    core)  pkgs+=(build-essential cmake ninja-build python3) ;;
    # libclang-rt-14-dev: clang's sanitizer and libFuzzer runtimes, only a Recommends (of libclang-common-14-dev)
    test)  pkgs+=(build-essential cmake ninja-build python3 pkg-config clang libclang-rt-14-dev llvm binutils) ;;
    # the glTF and OBJ readers `3dsc convert IN OUT.3ds` imports with (gltf/, obj/: built with the scene layer)
    import) pkgs+=(libtinygltf-dev libtinyobjloader-dev) ;;
    # the Python package's venv (from Debian's python3) and its headers; pip fills the venv
    # git: python:pip-install copies the tracked files, as a clean clone has them
    python) pkgs+=(python3 python3-venv python3-dev git) ;;
    bench) pkgs+=(lib3ds-dev libassimp-dev hyperfine time) ;;
    # test-only: node and npm for Khronos' glTF validator (gltf/tests); none when an npm
    # command exists already (a nodesource nodejs carries its own npm)
    gltf) command -v npm >/dev/null 2>&1 || pkgs+=(nodejs npm) ;;
    openmesh) pkgs+=(libopenmesh-dev libopenmesh-apps) ;;
    # VTK 9.1 and its Python modules, for vtk3DSReader and its wrapping
    # xvfb, xauth, libgl1-mesa-dri: the importer's render tests (vtk_importer/)
    vtk) pkgs+=(libvtk9-dev python3-vtk9 xvfb xauth libgl1-mesa-dri) ;;
    # python3-paraview is not installable next to python3-vtk9; the plugin build unpacks its .deb
    paraview) pkgs+=(paraview paraview-dev xvfb xauth openmpi-bin) ;;
    # MeshLab 2020.09 and what its IO plugin's build (headers via apt-get source) and tests need
    meshlab) pkgs+=(meshlab qtbase5-dev libqt5opengl5-dev libglew-dev libeigen3-dev dpkg-dev xz-utils xvfb xauth libgl1-mesa-dri) ;;
    # Debian's Blender (3.4) and the numpy the package needs in its Python (Blender does not
    # pull it in); python3-venv, python3-dev, build-essential, cmake, ninja-build: blender/install.sh
    # builds the package for Blender's Python; xvfb, xauth, libgl1-mesa-dri: the README's render
    blender) pkgs+=(blender python3-numpy python3-venv python3-dev build-essential cmake ninja-build xvfb xauth libgl1-mesa-dri) ;;
    # qemu-system-arm: the firmware example run bare metal on emulated Cortex-M4 and M0 boards
    hardening) pkgs+=(clang llvm valgrind qemu-user gcc-s390x-linux-gnu g++-s390x-linux-gnu libc6-dev-s390x-cross gcc-arm-none-eabi binutils-arm-none-eabi qemu-system-arm) ;;
    # scripts/fresh-check.sh: a bare Debian root to run demo.sh and test.sh in (gpg, a
    # Recommends of mmdebstrap, lets it write the signed-by of the root's sources)
    fresh) pkgs+=(mmdebstrap debian-archive-keyring gpg git) ;;
    *) echo "deps.sh: unknown group $group" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "deps.sh: missing packages: ${missing[*]} (run as root, or install them)" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
