"""FeudalNav's weight files (models/*.pt) in NumPy, for PyTorch or anything else.

A weight file holds no code: the magic "FNWEIGHT", a format version (1), a JSON header (`meta`: the
network's kind, variant, width, input size and head; `tensors`: each tensor's name, dtype f32 or
i64, shape, offset and length) and the raw little-endian data. Every size is checked against the
file before anything is read, as the C++ reader does.

    meta, tensors = feudalnav.weights.read_weights("models/waynet-rgbd.pt")
    model.load_state_dict({k: torch.from_numpy(v) for k, v in tensors.items()})
"""
import collections
import json
import os
import struct

import numpy as np

__all__ = ["read_weights"]

_MAGIC = b"FNWEIGHT"
_VERSION = 1
_MAX_FILE = 512 << 20
_MAX_HEADER = 1 << 20
_DTYPES = {"f32": np.dtype("<f4"), "i64": np.dtype("<i8")}


def read_weights(path):
    """(meta, tensors) of the weight file at `path`: its header's meta dict, and its tensors by
    name as read-only NumPy arrays, in the file's order. Raises ValueError naming the file and
    what is wrong (not a weight file, another version, a size that does not fit)."""
    def bad(why):
        return ValueError(f"{path}: {why}")

    size = os.path.getsize(path)
    if size > _MAX_FILE:
        raise bad(f"{size} bytes, more than a weight file may hold ({_MAX_FILE})")
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != _MAGIC:
        hint = " (a PyTorch zip archive: convert it with feudalnav convert-model)" if data[:2] == b"PK" else ""
        raise bad("not a FeudalNav weight file" + hint)
    if len(data) < 16:
        raise bad("cut short in its prefix")
    version, header_bytes = struct.unpack_from("<II", data, 8)
    if version != _VERSION:
        raise bad(f"format version {version}; this reader knows {_VERSION}")
    if header_bytes > _MAX_HEADER or 16 + header_bytes > len(data):
        raise bad(f"a header of {header_bytes} bytes does not fit the file")
    try:
        header = json.loads(data[16:16 + header_bytes])
        meta, entries = header["meta"], header["tensors"]
    except (ValueError, KeyError, TypeError) as e:
        raise bad(f"its header is not a weight file's JSON ({e})") from None
    body = memoryview(data)[16 + header_bytes:]
    tensors = collections.OrderedDict()
    for e in entries:
        name, dtype, shape = e.get("name"), _DTYPES.get(e.get("dtype")), e.get("shape")
        offset, length = e.get("offset"), e.get("bytes")
        if not isinstance(name, str) or dtype is None or not isinstance(shape, list) or name in tensors:
            raise bad(f"tensor entry {e!r} is not a name, dtype f32/i64 and shape given once")
        if not all(isinstance(v, int) and v >= 0 for v in shape + [offset, length]):
            raise bad(f"tensor {name}: shape, offset and bytes must be counts")
        count = int(np.prod(shape, dtype=np.int64)) if shape else 1
        if count * dtype.itemsize != length or offset + length > len(body):
            raise bad(f"tensor {name}: {length} bytes at {offset} do not hold shape {shape} within the data")
        a = np.frombuffer(body, dtype=dtype, count=count, offset=offset).reshape(shape)
        tensors[name] = a
    return meta, tensors
