#!/usr/bin/env bash
# Install what is needed, build everything that exists, run every test.
# Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
scripts/deps.sh test bench
scripts/deps.sh openmesh   # the OpenMesh IO module, main build only
scripts/deps.sh vtk        # vtk3DSReader and 3dsc convert, main build only
scripts/deps.sh paraview   # the ParaView plugin and its pvbatch/MPI/Xvfb tests, main build only

step() { printf '\n==== %s\n' "$*"; }

# 1. The main build (gcc) with every component this tree has, and its tests.
step "gcc build and tests"
cmake -S . -B build/test -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIB3DSC_BUILD_BENCH=ON -DLIB3DSC_REQUIRE_PEERS=ON \
  -DLIB3DSC_BUILD_OPENMESH=ON -DLIB3DSC_BUILD_VTK=ON -DLIB3DSC_BUILD_PARAVIEW=ON
cmake --build build/test -j "$jobs"
(cd build/test && ctest --output-on-failure -j "$jobs")

# 2. The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer.
step "gcc ASan+UBSan build and tests"
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DLIB3DSC_BUILD_BENCH=ON -DLIB3DSC_REQUIRE_PEERS=ON \
  -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build build/asan -j "$jobs"
(cd build/asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --output-on-failure -j "$jobs")

# 3. clang, with its own warnings as errors, and its sanitizers.
step "clang ASan+UBSan build and tests"
CC=clang CXX=clang++ cmake -S . -B build/clang -G Ninja -DCMAKE_BUILD_TYPE=Debug -DLIB3DSC_REQUIRE_PEERS=ON \
  -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build build/clang -j "$jobs"
(cd build/clang && ctest --output-on-failure -j "$jobs")

step "all test runs passed"
