#!/usr/bin/env python3
"""Odd input files for the fault tests (standard library only: no numpy on the test machines).

  fault_inputs.py png-header W H CHANNELS OUT.png   a valid PNG header claiming W x H, no pixels
  fault_inputs.py npy-header SHAPE OUT.npy           a float32 .npy whose header claims SHAPE
                                                     ("1000000,1000000") over 64 values of data
  fault_inputs.py npy-values VALUE COUNT OUT.npy     COUNT float32 copies of VALUE, shape (COUNT,)
  fault_inputs.py model IN OUT [--metadata KEY=VALUE]... [--fill SUFFIX=VALUE]...
      a copy of the safetensors model IN with metadata entries replaced and every float32 tensor
      whose name ends in SUFFIX filled with VALUE
"""
import json
import struct
import sys
import zlib


def png_chunk(kind, data):
    return (struct.pack(">I", len(data)) + kind + data +
            struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def png_header(width, height, channels, out):
    colour = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    ihdr = struct.pack(">IIBBBBB", width, height, 8, colour, 0, 0, 0)
    row = b"\0" + b"\0" * channels * 16  # a row's worth of data; the header lies about the rest
    with open(out, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) +
                png_chunk(b"IDAT", zlib.compress(row)) + png_chunk(b"IEND", b""))


def npy(shape_text, payload, out):
    header = "{'descr': '<f4', 'fortran_order': False, 'shape': (%s), }" % shape_text
    header += " " * ((64 - (10 + len(header) + 1) % 64) % 64) + "\n"
    with open(out, "wb") as f:
        f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + payload)


def model(source, out, options):
    data = open(source, "rb").read()
    length = struct.unpack("<Q", data[:8])[0]
    header = json.loads(data[8:8 + length])
    body = bytearray(data[8 + length:])
    for i in range(0, len(options), 2):
        key, value = options[i + 1].split("=", 1)
        if options[i] == "--metadata":
            header["__metadata__"][key] = value
        elif options[i] == "--fill":
            for name, entry in header.items():
                if name != "__metadata__" and name.endswith(key) and entry["dtype"] == "F32":
                    begin, end = entry["data_offsets"]
                    body[begin:end] = struct.pack("<f", float(value)) * ((end - begin) // 4)
        else:
            sys.exit("unknown option " + options[i])
    text = json.dumps(header).encode()
    with open(out, "wb") as f:
        f.write(struct.pack("<Q", len(text)) + text + bytes(body))


def main(argv):
    if argv[0] == "png-header":
        png_header(int(argv[1]), int(argv[2]), int(argv[3]), argv[4])
    elif argv[0] == "npy-header":
        npy(argv[1], b"\0" * 256, argv[2])
    elif argv[0] == "npy-values":
        npy(argv[2] + ",", struct.pack("<f", float(argv[1])) * int(argv[2]), argv[3])
    elif argv[0] == "model":
        model(argv[1], argv[2], argv[3:])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
