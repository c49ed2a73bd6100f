# Type hints of the lib3dsc package.  The classes are typed where they are
# defined (_scene.py, annotated dataclasses); the functions here.
import os
from typing import Any, BinaryIO, Iterator, Mapping, Optional, Sequence, Union

from ._scene import (Camera as Camera, Error as Error, Light as Light, Map as Map, Material as Material,
                     Mesh as Mesh, Node as Node, ParseWarning as ParseWarning, Scene as Scene, Track as Track)
from .keyframer import Keyframer as Keyframer, rotation_keys as rotation_keys
from .shading import smooth_normals as smooth_normals, uv_transform as uv_transform

__version__: str

PathLike = Union[str, "os.PathLike[str]"]
Source = Union[PathLike, bytes, bytearray, memoryview, BinaryIO]

def read(source: Source, *, strict: bool = ..., placement: str = ..., frame: Optional[float] = ...) -> Scene: ...
def info(path: PathLike, *, strict: bool = ...) -> dict: ...
def find_texture(model_dir: PathLike, stored: str, search_path: Sequence[PathLike] = ...) -> Optional[str]: ...
def iter_chunks(source: Source, *, strict: bool = ...) -> Iterator[dict]: ...
# A Scene: all of it through the scene layer's writer; flatten=True: a keyframer-placed
# scene's drawn meshes as they are, without keyframer (else its stored meshes and keyframer).
def write(target: Union[PathLike, BinaryIO], scene_or_arrays: Union[Scene, Mapping[str, Any], None] = ..., *,
          flatten: bool = ..., **arrays: Any) -> None: ...

# Node kinds (Node.chunk_id)
AMBIENT_NODE: int          # 0xB001
OBJECT_NODE: int           # 0xB002: a mesh's or a dummy's ("$$$DUMMY")
CAMERA_NODE: int           # 0xB003
CAMERA_TARGET_NODE: int    # 0xB004: a camera's target (the node's name: the camera's)
LIGHT_NODE: int            # 0xB005: an omni light
LIGHT_TARGET_NODE: int     # 0xB006: a spotlight's target
SPOTLIGHT_NODE: int        # 0xB007
# Track kinds (Track.chunk_id); Track.values per key (K, 4), as the file stores them:
POSITION_TRACK: int        # 0xB020: x y z
ROTATION_TRACK: int        # 0xB021: angle (radians), axis x y z; each key relative to the one before
SCALE_TRACK: int           # 0xB022: x y z
FOV_TRACK: int             # 0xB023: degrees in value[0]
ROLL_TRACK: int            # 0xB024: degrees in value[0]
COLOR_TRACK: int           # 0xB025: r g b, 0..1
MORPH_TRACK: int           # 0xB026: Track.morph_names, one per key
HOTSPOT_TRACK: int         # 0xB027: degrees in value[0]
FALLOFF_TRACK: int         # 0xB028: degrees in value[0]
HIDE_TRACK: int            # 0xB029: no value; each key toggles
MAP_KINDS: dict            # map block chunk id -> Map.kind
OBJECT_FLAGS: frozenset    # the names Mesh/Light/Camera.object_flags may hold
