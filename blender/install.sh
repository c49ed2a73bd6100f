#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Install the 3D Studio add-on and the lib3dsc package for a user's Blender:
#   blender/install.sh [BLENDER]        (BLENDER: the blender program, default `blender`)
# The package is built with pip from this tree for the Python Blender embeds
# (Debian's Blender: Debian's python3.11; numpy from python3-numpy) and put
# with --target in Blender's user modules folder; the add-on is copied into
# the user add-ons folder and enabled in the user preferences.
# BLENDER_USER_SCRIPTS and BLENDER_USER_CONFIG, when set, are the scripts and
# preferences folders (Blender reads them too).
# Needs: scripts/deps.sh blender.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tree=$(dirname "$here")
blender=${1:-blender}

ask() {   # ask EXPR: what Blender's Python prints for EXPR
  "$blender" -b --factory-startup --python-expr "print('ANSWER=' + str($1))" 2>/dev/null | sed -n 's/^ANSWER=//p'
}
scripts=${BLENDER_USER_SCRIPTS:-$(ask "__import__('bpy').utils.user_resource('SCRIPTS')")}
python=$(ask "'/usr/bin/python%d.%d' % __import__('sys').version_info[:2]")
[ -n "$scripts" ] && [ -x "$python" ] || { echo "install.sh: cannot ask $blender for its scripts folder and Python" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$python" -m venv "$work/venv"
# --no-deps: numpy is Debian's python3-numpy, which Blender's Python sees
"$work/venv/bin/pip" install -q --no-deps --upgrade --target "$scripts/modules" "$tree"
rm -rf "$scripts/addons/io_scene_3ds_lib3dsc"
mkdir -p "$scripts/addons"
cp -r "$here/io_scene_3ds_lib3dsc" "$scripts/addons/"
find "$scripts/addons/io_scene_3ds_lib3dsc" -name __pycache__ -prune -exec rm -rf {} +
"$blender" -b --python-expr "import addon_utils, bpy
addon_utils.enable('io_scene_3ds_lib3dsc', default_set=True, handle_error=None)
bpy.ops.wm.save_userpref()" >/dev/null
echo "installed: $scripts/addons/io_scene_3ds_lib3dsc, lib3dsc in $scripts/modules; restart Blender:" \
     "File > Import > 3D Studio (.3ds, .prj)"
