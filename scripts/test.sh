#!/usr/bin/env bash
# Install what is needed, build everything that exists, run every test.
# Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
scripts/deps.sh test bench
scripts/deps.sh import     # libtinygltf-dev, libtinyobjloader-dev: the glTF and OBJ importers (every scene-layer build)
scripts/deps.sh openmesh   # the OpenMesh IO module, main build only
scripts/deps.sh vtk        # vtk3DSReader and 3dsc convert, main build only
scripts/deps.sh paraview   # the ParaView plugin and its pvbatch/MPI/Xvfb tests, main build only
scripts/deps.sh meshlab    # the MeshLab plugin and its meshlabserver/Xvfb tests, main build only
scripts/deps.sh python     # the Python package: a venv from Debian's python3 with the pinned test packages
scripts/deps.sh blender    # Blender and what blender/install.sh needs: the add-on's tests, main build only
[ -x build/venv/bin/python ] || /usr/bin/python3 -m venv build/venv
build/venv/bin/pip install -q -r python/requirements-test.txt
scripts/deps.sh gltf       # node and npm for Khronos' glTF validator (test-only), pinned by its lock file
mkdir -p build/npm
cp gltf/tests/package.json gltf/tests/package-lock.json build/npm/
(cd build/npm && npm ci --no-audit --no-fund --loglevel=error)

# The scripted tests run here directly import the shared check tally.
export PYTHONPATH="$PWD/tests/support${PYTHONPATH:+:$PYTHONPATH}"

step() { printf '\n==== %s (%s, %d s in)\n' "$*" "$(date +%T)" "$SECONDS"; }
ctest_summaries=()
# run_ctest NAME DIR CTEST-ARGS...: ctest in DIR; its summary line is repeated at the end.
# A run that selects no test fails (--no-tests=error): a filter that matches nothing tests nothing.
run_ctest() {
  local name=$1 dir=$2 status=0
  shift 2
  (cd "$dir" && ctest --no-tests=error "$@") 2>&1 | tee "$dir/ctest-output.txt" || status=$?
  ctest_summaries+=("$name: $(grep -E '^[0-9]+% tests passed' "$dir/ctest-output.txt" | tail -n 1)")
  return $status
}

# 1. The main build (gcc) with every component this tree has, and its tests.
step "gcc build and tests"
cmake -S . -B build/test -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIB3DSC_BUILD_BENCH=ON -DLIB3DSC_REQUIRE_PEERS=ON \
  -DLIB3DSC_BUILD_OPENMESH=ON -DLIB3DSC_BUILD_VTK=ON -DLIB3DSC_BUILD_PARAVIEW=ON \
  -DLIB3DSC_BUILD_MESHLAB=ON -DLIB3DSC_BUILD_PYTHON=ON -DLIB3DSC_REQUIRE_BLENDER=ON
cmake --build build/test -j "$jobs"
run_ctest "gcc" build/test --output-on-failure -j "$jobs"

# 2. The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer.
step "gcc ASan+UBSan build and tests"
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DLIB3DSC_BUILD_BENCH=ON -DLIB3DSC_REQUIRE_PEERS=ON \
  -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build build/asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  run_ctest "gcc ASan+UBSan" build/asan --output-on-failure -j "$jobs"

# 3. clang, with its own warnings as errors, and its sanitizers.
step "clang ASan+UBSan build and tests"
CC=clang CXX=clang++ cmake -S . -B build/clang -G Ninja -DCMAKE_BUILD_TYPE=Debug -DLIB3DSC_REQUIRE_PEERS=ON \
  -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build build/clang -j "$jobs"
run_ctest "clang ASan+UBSan" build/clang --output-on-failure -j "$jobs"

# ---- hardening: fuzzing, big-endian, Cortex-M (built, and run under
# qemu-system-arm), valgrind (tests/fuzz,
# cmake/toolchains, examples/firmware; see tests/fuzz/README.md and examples/firmware/README.md)
scripts/deps.sh hardening
# wrap OUT CMD...: OUT becomes a program that runs CMD with its arguments,
# so scripts that take a tool path can run it under qemu or valgrind.
wrap() { local out=$1; shift; printf '#!/bin/sh\nexec %s "$@"\n' "$*" >"$out"; chmod +x "$out"; }

# 4. About a minute of coverage-guided fuzzing of each target (the reader, the
#    writer round trip), from the seeds, the merged corpus of the long runs
#    and the regression files; any invariant broken or memory error fails.
step "fuzz smoke: reader and writer targets, a fixed seed and run count each"
# wait_smokes PID:LOG...: each run's statistics (its whole log if it failed); fails if one did.
wait_smokes() {
  local entry failed=0
  for entry in "$@"; do
    if wait "${entry%%:*}"; then grep -E '^(stat::|Done )' "${entry#*:}"; else cat "${entry#*:}"; failed=1; fi
  done
  return $failed
}
if command -v clang >/dev/null; then
  CC=clang cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIB3DSC_BUILD_FUZZ=ON \
    -DLIB3DSC_BUILD_TOOLS=OFF -DCMAKE_C_FLAGS="$san -g" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
  cmake --build build/fuzz -j "$jobs" --target fuzz_reader fuzz_writer
  # A fixed seed, a number of runs rather than a time, no corpus reload (timed)
  # and no address randomisation (comparisons of stack addresses feed the
  # mutator): the same tree, built in the same place, fuzzes the same inputs on
  # every run, so a finding is a defect of that tree that a rerun finds again,
  # never a chance failure.
  # Long runs: tests/fuzz/README.md.
  # The same targets over the geometry profile (LIB3DSC_PROFILE=geometry), fewer runs.
  CC=clang cmake -S . -B build/fuzz-geometry -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIB3DSC_BUILD_FUZZ=ON \
    -DLIB3DSC_PROFILE=geometry -DLIB3DSC_BUILD_TOOLS=OFF -DCMAKE_C_FLAGS="$san -g" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
  cmake --build build/fuzz-geometry -j "$jobs" --target fuzz_reader fuzz_writer
  # smoke DIR RUNS TARGET: one run, its output in build/DIR/smoke-TARGET.log.
  smoke() {
    local dir=$1 runs=$2 target=$3
    rm -rf "build/$dir/smoke-$target" && mkdir -p "build/$dir/smoke-$target/corpus"
    setarch "$(uname -m)" -R build/$dir/tests/fuzz/$target -seed=1 -runs="$runs" -reload=0 -max_len=8192 -dict=tests/fuzz/3ds.dict \
      -print_final_stats=1 -artifact_prefix="build/$dir/smoke-$target/" "build/$dir/smoke-$target/corpus" \
      tests/fuzz/corpus build/$dir/tests/fuzz/merged tests/fuzz/regressions >"build/$dir/smoke-$target.log" 2>&1
  }
  # The runs are single-threaded and each is fixed by its seed and count, so
  # they run side by side, one per core, and still fuzz the same inputs.
  pids=()
  for run in "fuzz 750000 fuzz_reader" "fuzz 500000 fuzz_writer" "fuzz-geometry 200000 fuzz_reader" \
             "fuzz-geometry 120000 fuzz_writer"; do
    read -r dir runs target <<<"$run"
    smoke "$dir" "$runs" "$target" & pids+=("$!:build/$dir/smoke-$target.log")
    if [ ${#pids[@]} -ge "$jobs" ]; then wait_smokes "${pids[@]}"; pids=(); fi
  done
  wait_smokes "${pids[@]}"
else
  echo "clang not found: no fuzz smoke"
fi

# 5. Big-endian: the core, 3dsc and the tests built for s390x and run under
#    qemu-user; 3dsc's output must be byte for byte the x86-64 one.
step "s390x cross build, tests under qemu"
s390=build/s390x
cmake -S . -B $s390 -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/s390x-linux-gnu.cmake -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build $s390 -j "$jobs"
qemu="qemu-s390x -L /usr/s390x-linux-gnu"
wrap $s390/3dsc-qemu "$qemu" "$PWD/$s390/bin/3dsc"
wrap $s390/firmware-qemu "$qemu" "$PWD/$s390/examples/firmware/firmware_host"
# scripted tests run target programs themselves: run them through the wrappers
run_ctest "s390x under qemu" $s390 --output-on-failure -j "$jobs" -E '^(tool:|install:|firmware:)'
python3 tests/check_reference.py $s390/3dsc-qemu data
python3 tests/check_cli.py $s390/3dsc-qemu data
python3 examples/firmware/check_firmware.py $s390/firmware-qemu data $s390/3dsc-qemu
n=0
while IFS= read -r -d '' f; do
  for cmd in "info --json" dump; do
    # shellcheck disable=SC2086
    if ! cmp -s <(build/test/bin/3dsc $cmd "$f" 2>&1; echo "exit $?") \
                <($s390/3dsc-qemu $cmd "$f" 2>&1; echo "exit $?"); then
      echo "s390x and x86-64 differ: 3dsc $cmd $f"; exit 1
    fi
  done
  n=$((n + 1))
done < <(find data -type f \( -iname '*.3ds' -o -iname '*.prj' -o -iname '*.mli' \) -print0 | sort -z)
echo "3dsc info --json and dump identical on s390x and x86-64 for $n data files"

# 6. Cortex-M4 and Cortex-M0+: the core alone and the firmware example, the
#    decoder in every profile and its budget (.text + .rodata, stack, parser
#    size, .data + .bss: firmware:sizes), and the example run bare metal on
#    QEMU's netduinoplus2 (STM32F405) and microbit (nRF51): files streamed
#    over the emulated UART a byte at a time, the answers checked against
#    data/expected.jsonl and the host's firmware_host (firmware:qemu:*, -icount,
#    under 3 minutes a board).  Then the README's generated tables against both.
step "the core's tests in the other profiles (geometry, no names) on the host"
for profile in geometry:OFF geometry:ON full:OFF; do
  dir="build/profile-${profile%:*}-names${profile#*:}"
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIB3DSC_BUILD_TOOLS=OFF \
    -DLIB3DSC_PROFILE="${profile%:*}" -DLIB3DSC_NAMES="${profile#*:}"
  cmake --build "$dir" -j "$jobs"
  run_ctest "${profile%:*}, names ${profile#*:}" "$dir" --output-on-failure -j "$jobs" -R '^(core:|feed:|fuzz:|firmware:host)'
done
step "Cortex-M4 and Cortex-M0+ builds, budgets, the firmware under QEMU"
for core in cm4:m4 cm0:m0plus; do
  cmake -S . -B "build/${core%:*}" -G Ninja -DCMAKE_TOOLCHAIN_FILE="cmake/toolchains/arm-none-eabi-cortex-${core#*:}.cmake" \
    -DCMAKE_BUILD_TYPE=MinSizeRel -DLIB3DSC_FIRMWARE_REFERENCE="$PWD/build/test/examples/firmware/firmware_host"
  cmake --build "build/${core%:*}" -j "$jobs" --target lib3dsc_core "firmware_${core%:*}" firmware_variants
done
run_ctest "Cortex-M4, netduinoplus2 under qemu" build/cm4 --output-on-failure -j 2
run_ctest "Cortex-M0+, microbit under qemu" build/cm0 --output-on-failure -j 2
python3 examples/firmware/check_sizes.py build/cm4 build/cm0 --readme examples/firmware/README.md --check

# 7. valgrind memcheck on the main build: the core's unit tests, the fuzz
#    replays, test_feed and test_writer on the data files under 16 KiB (a
#    x40-x160 slowdown rules out the large ones; ASan covers those), 3dsc
#    through the scripted tool tests, and every test labelled `adapter`.
#    Errors and definite or indirect leaks fail.  (--track-origins=yes
#    explains an uninitialised read, at twice the time.)
step "valgrind memcheck"
vg_opts="-q --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect"
vg_opts="$vg_opts --errors-for-leak-kinds=definite,indirect"
memcheck() {   # memcheck NAME CTEST-ARGS...
  local name=$1
  shift
  run_ctest "valgrind, $name" build/test --output-on-failure -j "$jobs" -T memcheck \
     --overwrite MemoryCheckCommand="$(command -v valgrind)" --overwrite MemoryCheckCommandOptions="$vg_opts" "$@" ||
    { cat build/test/Testing/Temporary/MemoryChecker.*.log; exit 1; }
}
memcheck "core and fuzz tests" -R '^(core:test_|core:header_cxx$|fuzz:)' -E '^core:test_(writer|profiles)$'
memcheck "adapter tests" -L adapter   # build/test has every adapter: none selected is an error
mapfile -d '' small < <(find data -type f -size -16k \( -iname '*.3ds' -o -iname '*.prj' \) -print0 | sort -z)
mapfile -d '' small_good < <(printf '%s\0' "${small[@]}" | grep -zv '^data/invalid/')
# shellcheck disable=SC2086
valgrind $vg_opts build/test/tests/test_feed "${small[@]}" & feed_pid=$!
# shellcheck disable=SC2086
valgrind $vg_opts build/test/tests/test_writer "${small_good[@]}"
wait $feed_pid
wrap build/test/3dsc-valgrind valgrind "$vg_opts" "$PWD/build/test/bin/3dsc"
python3 tests/check_reference.py build/test/3dsc-valgrind data & ref_pid=$!
python3 tests/check_cli.py build/test/3dsc-valgrind data
wait $ref_pid

step "all test runs passed; the ctest runs:"
printf '  %s\n' "${ctest_summaries[@]}"
