"""Writes a safetensors file (core/nn/safetensors.h reads it) from NumPy arrays, atomically: a
temporary file beside the target, renamed over it once complete. NumPy only, so that converters
that do not need PyTorch (tools/convert_isnet.py) can share it with those that do."""
import json
import os
import struct
import tempfile

import numpy as np

DTYPES = {np.dtype("float32"): "F32", np.dtype("float16"): "F16"}


def write_safetensors(path, metadata, tensors):
    """metadata: {str: str}; tensors: ordered (name, array) with float32 or float16 arrays."""
    header = {"__metadata__": metadata}
    offset = 0
    arrays = []
    for name, array in tensors:
        array = np.asarray(array)
        if array.dtype not in DTYPES:
            raise ValueError(f"{name}: dtype {array.dtype} is neither float32 nor float16")
        array = np.ascontiguousarray(array, dtype=array.dtype.newbyteorder("<"))
        header[name] = {"dtype": DTYPES[np.dtype(array.dtype.name)], "shape": list(array.shape),
                        "data_offsets": [offset, offset + array.nbytes]}
        offset += array.nbytes
        arrays.append(array)
    text = json.dumps(header, separators=(",", ":")).encode()
    # Data starts 8-byte aligned, as the reference writer pads the header with spaces.
    text += b" " * ((8 - len(text) % 8) % 8)
    folder = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(dir=folder, suffix=".partial")
    try:
        with os.fdopen(handle, "wb") as out:
            out.write(struct.pack("<Q", len(text)))
            out.write(text)
            for array in arrays:
                out.write(array.tobytes())
        # mkstemp creates the file 0600; a model file is as readable as any other output.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise
