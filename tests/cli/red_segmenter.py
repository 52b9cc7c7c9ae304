"""The known-output segmenter of the CLI tests (the same as tests/core/segment/red_segmenter.h):
a 1 x 1 convolution reading the red channel, then the sigmoid, on a 64² input, so a photo's red
channel draws the mask. No download is needed.
Usage: red_segmenter.py TOOLS_DIR OUTPUT.safetensors"""
import json
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
from safetensors_file import write_safetensors  # noqa: E402

graph = {"values": 3, "input": 0, "input_shape": [1, 3, 64, 64], "output": 2, "nodes": [
    {"op": "conv", "name": "red", "inputs": [0], "output": 1, "weight": "red.weight",
     "bias": "red.bias", "stride": 1, "padding": 0, "dilation": 1, "relu": False},
    {"op": "sigmoid", "name": "out", "inputs": [1], "output": 2}]}
write_safetensors(sys.argv[2], {"architecture": "isnet", "graph": json.dumps(graph)},
                  [("red.weight", np.array([20, 0, 0], np.float32).reshape(1, 3, 1, 1)),
                   ("red.bias", np.array([-0.3], np.float32))])
