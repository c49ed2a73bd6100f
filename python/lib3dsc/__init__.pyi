# Type hints of the lib3dsc package.  The classes are typed where they are
# defined (_scene.py, annotated dataclasses); the functions here.
import os
from typing import Any, BinaryIO, Iterator, Mapping, Optional, Sequence, Union

from ._scene import (Camera as Camera, Error as Error, Light as Light, Map as Map, Material as Material,
                     Mesh as Mesh, Node as Node, ParseWarning as ParseWarning, Scene as Scene, Track as Track)
from .keyframer import Keyframer as Keyframer
from .shading import smooth_normals as smooth_normals, uv_transform as uv_transform

__version__: str

PathLike = Union[str, "os.PathLike[str]"]
Source = Union[PathLike, bytes, bytearray, memoryview, BinaryIO]

def read(source: Source, *, strict: bool = ..., placement: str = ..., frame: Optional[float] = ...) -> Scene: ...
def info(path: PathLike, *, strict: bool = ...) -> dict: ...
def find_texture(model_dir: PathLike, stored: str, search_path: Sequence[PathLike] = ...) -> Optional[str]: ...
def iter_chunks(source: Source, *, strict: bool = ...) -> Iterator[dict]: ...
def write(target: Union[PathLike, BinaryIO], scene_or_arrays: Union[Scene, Mapping[str, Any], None] = ...,
          **arrays: Any) -> None: ...
