#!/usr/bin/env bash
# Install what is needed, build, and run 3dsc on a bundled file.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh core
cmake -S . -B build/demo -G Ninja -DCMAKE_BUILD_TYPE=Release -DLIB3DSC_BUILD_TESTS=OFF
cmake --build build/demo
file=data/secondreality/3DS/PEILI.PRJ
echo "== 3dsc info $file"
build/demo/bin/3dsc info "$file"
echo
echo "== 3dsc info --json $file"
build/demo/bin/3dsc info --json "$file"
echo
scene=data/assimp/models/3DS/cube_with_diffuse_texture.3DS
echo "== 3dsc dump $scene"
build/demo/bin/3dsc dump "$scene"
echo
echo "== 3dsc validate --strict $scene $file"
build/demo/bin/3dsc validate --strict "$scene" "$file" && echo "both valid"
echo
echo "== 3dsc repair $scene: every chunk re-encoded through the writer"
build/demo/bin/3dsc repair "$scene" build/demo/copy.3ds
cmp "$scene" build/demo/copy.3ds && echo "byte-identical to the input"
echo
echo "== examples/write_scene: a scene written from scratch into a pipe"
build/demo/examples/write_scene | cat > build/demo/scene.3ds
build/demo/bin/3dsc info build/demo/scene.3ds
