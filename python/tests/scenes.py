"""Field-by-field comparison of two lib3dsc Scenes, for the write tests."""
import dataclasses
import difflib
import warnings

import numpy as np

import lib3dsc

# what a read reports about itself rather than the file's content
_NOT_CONTENT = {"warnings", "warning_count", "frame", "placement", "mesh_index"}


def read_quiet(source, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", lib3dsc.ParseWarning)
        return lib3dsc.read(source, **kw)


def _same(x, y, where):
    if isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
        assert x is not None and y is not None, where
        assert x.dtype == y.dtype and x.shape == y.shape, where
        assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), where
    elif dataclasses.is_dataclass(x):
        assert type(x) is type(y), where
        for f in dataclasses.fields(x):
            if not f.name.startswith("_") and f.name not in _NOT_CONTENT:
                _same(getattr(x, f.name), getattr(y, f.name), f"{where}.{f.name}")
    elif isinstance(x, (list, tuple)):
        assert y is not None and len(x) == len(y), f"{where}: {x!r} != {y!r}"
        for i, (a, b) in enumerate(zip(x, y)):
            _same(a, b, f"{where}[{i}]")
    elif isinstance(x, float) and np.isnan(x):
        assert np.isnan(y), where
    else:
        assert x == y, f"{where}: {x!r} != {y!r}"


def assert_same_scene(a, b):
    """Every field of every mesh, material, map, camera, light, node, track and key."""
    _same(a, b, "scene")


def chunk_rows(data):
    """(id, depth, own bytes, length) per chunk in file order; its own bytes are its header and the data before
    its first sub-chunk (all of it for a leaf), without the length field."""
    chunks = list(lib3dsc.iter_chunks(data))
    rows = []
    for i, c in enumerate(chunks):
        nxt = chunks[i + 1] if i + 1 < len(chunks) else None
        end = nxt["offset"] if nxt is not None and nxt["depth"] > c["depth"] else c["offset"] + c["length"]
        own = data[c["offset"]:c["offset"] + 2] + data[c["offset"] + 6:end]
        rows.append((c["id"], c["depth"], own, c["length"]))
    return rows


def changed_chunks(a, b):
    """What differs between two files, chunk by chunk: (ids of chunks whose own bytes differ or that one file
    has and the other not, ids of chunks that differ in their length only)."""
    ra, rb = chunk_rows(a), chunk_rows(b)
    keys_a, keys_b = [r[:3] for r in ra], [r[:3] for r in rb]
    content, length = set(), set()
    for op, i1, i2, j1, j2 in difflib.SequenceMatcher(None, keys_a, keys_b, autojunk=False).get_opcodes():
        if op == "equal":
            length |= {ra[i][0] for i in range(i1, i2) if ra[i][3] != rb[j1 + i - i1][3]}
        else:
            content |= {r[0] for r in ra[i1:i2]} | {r[0] for r in rb[j1:j2]}
    return sorted(content), sorted(length)
