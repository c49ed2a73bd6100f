# data/expected.jsonl lookups, for pvbatch scripts and plain-Python drivers alike.
import json
import os


def expected(jsonl, data_dir, path):
    """The data/expected.jsonl record of a file under data/ (KeyError if it has none)."""
    relative = os.path.relpath(os.path.abspath(path), os.path.abspath(data_dir))
    with open(jsonl) as lines:
        for line in lines:
            record = json.loads(line)
            if record["file"] == relative:
                return record
    raise KeyError("%s is not in %s" % (relative, jsonl))


def close(a, b):
    """Equal to float precision, as bounds read back from float32 vertices."""
    return abs(a - b) <= 1e-5 * max(1.0, abs(a), abs(b))
