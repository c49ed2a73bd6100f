"""lib3dsc.info equals `3dsc info --json`; lib3dsc.iter_chunks walks every chunk."""
import json
import os
import re
import subprocess
import warnings

import numpy as np
import pytest

import lib3dsc
from conftest import EXPECTED, INVALID, by_file, data_path, tool

ALL = [r["file"] for r in EXPECTED] + INVALID


@pytest.mark.parametrize("rel", ALL)
def test_info_is_the_cli_record(rel):
    path = data_path(rel)
    cli = json.loads(subprocess.run([tool("LIB3DSC_TOOL"), "info", "--json", path],
                                    capture_output=True, text=True).stdout)
    got = lib3dsc.info(path)
    got.pop("error_detail", None)
    assert set(got) == set(cli)
    for key, want in cli.items():
        value = got[key]
        if key == "bbox" and want is not None:
            assert [np.float32(x) for x in want] == list(value)
        elif isinstance(value, tuple):
            assert list(value) == want
        else:
            assert value == want, key


def test_version_is_the_core_header():
    header = os.path.join(os.path.dirname(__file__), "..", "..", "lib3dsc", "include", "lib3dsc", "lib3dsc.h")
    with open(header) as f:
        text = f.read()
    parts = [re.search(rf"^#define LIB3DSC_VERSION_{p} (\d+)$", text, re.MULTILINE).group(1)
             for p in ("MAJOR", "MINOR", "PATCH")]
    assert lib3dsc.__version__ == ".".join(parts)
    assert re.fullmatch(r"\d+\.\d+\.\d+", lib3dsc.__version__)


@by_file()
def test_iter_chunks_walks_every_chunk(row):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", lib3dsc.ParseWarning)
        chunks = list(lib3dsc.iter_chunks(data_path(row["file"])))
    info = lib3dsc.info(data_path(row["file"]))
    assert len(chunks) == info["chunks"]
    assert chunks[0]["offset"] == 0 and chunks[0]["depth"] == 0
    assert sum(not c["known"] for c in chunks) == info["unknown_chunks"]
    points = [c for c in chunks if c["name"] == "POINT_ARRAY"]
    assert sum(c["value"] for c in points) == row["vertices"]
    assert sum(c["name"] == "MAT_ENTRY" for c in chunks) == row["materials"]


def test_iter_chunks_decodes_values_and_is_lazy():
    it = lib3dsc.iter_chunks(data_path("irrlicht/media/room.3ds"))
    first = next(it)
    assert (first["id"], first["name"], first["offset"]) == (0x4D4D, "M3DMAGIC", 0)
    version = next(it)
    assert (version["name"], version["value"]) == ("M3D_VERSION", 3)
    names = [c["value"] for c in it if c["name"] == "NAMED_OBJECT"]
    assert names == [m.name for m in lib3dsc.read(data_path("irrlicht/media/room.3ds"), placement="as_stored").meshes]


@pytest.mark.parametrize("rel", INVALID)
def test_iter_chunks_raises_on_invalid(rel):
    with pytest.raises(lib3dsc.Error) as e:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", lib3dsc.ParseWarning)
            list(lib3dsc.iter_chunks(data_path(rel), strict=True))
    assert e.value.offset >= 0 and e.value.code < 0
