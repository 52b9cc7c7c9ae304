#!/usr/bin/env python3
"""Converts the IS-Net (DIS) ONNX export of @imgly/background-removal-data (scripts/
fetch-segmenter.sh assembles it) into meshinv's segmenter file (core/segment/isnet.h): the
convolution weights and biases as stored (fp16 stays fp16: meshinv upcasts them once at load) and,
in the metadata, the layer graph that leads to the graph output `output` (the final sigmoid),
pruned of the side outputs, in topological order, with every shape resolved.

The graph is read as ONNX states it, with the few ops IS-Net uses (Conv, Relu, MaxPool, Resize,
Concat, Add, Sigmoid, Cast) and the shape arithmetic PyTorch's exporter emits for Resize's sizes
(Shape, Slice, Concat, Constant), which is folded here because the input size is fixed. Casts
vanish (meshinv computes in fp32); a Relu that alone reads a Conv becomes that Conv's `relu` flag.
Anything else is refused, naming the node.

Metadata: architecture = isnet, graph = JSON {"values": V, "input": id, "input_shape": [n, c, h,
w], "output": id, "nodes": [...]} with value ids 0 … V−1, each node {"op", "name", "inputs",
"output"} and, per op: conv {"weight", "bias", "stride", "padding", "dilation", "relu"}, max_pool
{"kernel", "stride", "ceil"}, resize {"size": [h, w]}, concat / add / sigmoid nothing more.

Runs with Debian's python3 (python3-onnx, numpy); the meshinv tool itself never imports onnx.

Usage: convert_isnet.py MODEL.onnx OUTPUT.safetensors [--output-name output]
"""
import argparse
import json
import os
import sys

import numpy as np
import onnx
from onnx import numpy_helper

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from safetensors_file import write_safetensors  # noqa: E402

ARCHITECTURE = "isnet"
FLOAT_TYPES = (onnx.TensorProto.FLOAT, onnx.TensorProto.FLOAT16)


class ConversionError(Exception):
    pass


def attributes(node):
    return {a.name: onnx.helper.get_attribute_value(a) for a in node.attribute}


def describe(node):
    return f"node {node.name or node.output[0]} ({node.op_type})"


def needed_nodes(graph, output_name):
    """The nodes `output_name` depends on, in a topological order (the export appends its Cast
    nodes at the end, so the file's own order is not one)."""
    producer = {name: node for node in graph.node for name in node.output}
    order, state = [], {}

    def visit(name):
        node = producer.get(name)
        if node is None:
            return
        key = id(node)
        if state.get(key) == "done":
            return
        if state.get(key) == "open":
            raise ConversionError(f"{describe(node)} is part of a cycle")
        state[key] = "open"
        for source in node.input:
            if source:
                visit(source)
        state[key] = "done"
        order.append(node)

    if output_name not in producer:
        raise ConversionError(f"no node produces the graph output {output_name!r}")
    # Recursion as deep as the longest path: a few hundred nodes in IS-Net, under this limit.
    sys.setrecursionlimit(max(10000, 4 * len(graph.node)))
    visit(output_name)
    return order


class Converter:
    def __init__(self, model, output_name):
        self.graph = model.graph
        self.output_name = output_name
        self.initializers = {t.name: numpy_helper.to_array(t) for t in self.graph.initializer}
        self.constants = {}  # folded values: name -> numpy array
        self.ids = {}  # tensor name -> value id
        self.shapes = []  # value id -> [n, c, h, w]
        self.aliases = {}  # Cast outputs and fused Relu outputs -> the value they are
        self.nodes = []
        self.tensors = []

    def value(self, name, node):
        name = self.aliases.get(name, name)
        if name not in self.ids:
            raise ConversionError(f"{describe(node)} reads {name!r}, which is not a feature map")
        return self.ids[name]

    def new_value(self, name, shape):
        self.ids[name] = len(self.shapes)
        self.shapes.append([int(d) for d in shape])
        return self.ids[name]

    def constant(self, name, node):
        if name in self.initializers:
            return self.initializers[name]
        if name in self.constants:
            return self.constants[name]
        raise ConversionError(f"{describe(node)}: input {name!r} is not a constant")

    def fold(self, node):
        """Evaluates the shape arithmetic; returns False for a node that computes on maps."""
        op = node.op_type
        if op == "Constant":
            self.constants[node.output[0]] = numpy_helper.to_array(attributes(node)["value"])
        elif op == "Shape":
            source = self.aliases.get(node.input[0], node.input[0])
            if source not in self.ids:
                raise ConversionError(f"{describe(node)} reads an unknown tensor {source!r}")
            self.constants[node.output[0]] = np.array(self.shapes[self.ids[source]], np.int64)
        elif op == "Slice":
            data = self.constant(node.input[0], node)
            starts, ends = (self.constant(node.input[i], node) for i in (1, 2))
            axes = self.constant(node.input[3], node) if len(node.input) > 3 else [0]
            if len(node.input) > 4 or list(axes) != [0] or len(starts) != 1:
                raise ConversionError(f"{describe(node)}: only 1-D slices of constants fold")
            self.constants[node.output[0]] = data[int(starts[0]):int(ends[0])]
        elif op == "Concat" and all(i in self.constants or i in self.initializers
                                    for i in node.input):
            self.constants[node.output[0]] = np.concatenate(
                [np.atleast_1d(self.constant(i, node)) for i in node.input])
        else:
            return False
        return True

    def convert(self):
        graph_input = next((i for i in self.graph.input if i.name not in self.initializers), None)
        if graph_input is None:
            raise ConversionError("the graph has no input")
        tensor_type = graph_input.type.tensor_type
        shape = [d.dim_value for d in tensor_type.shape.dim]
        if tensor_type.elem_type not in FLOAT_TYPES or len(shape) != 4 or min(shape) < 1:
            raise ConversionError(f"input {graph_input.name!r} is not a float tensor of fixed "
                                  f"shape N x C x H x W (got {shape})")
        input_id = self.new_value(graph_input.name, shape)
        order = needed_nodes(self.graph, self.output_name)
        readers = {}
        for node in order:
            for name in node.input:
                readers[name] = readers.get(name, 0) + 1
        for node in order:
            if not self.fold(node):
                self.layer(node, readers)
        return {"values": len(self.shapes), "input": input_id, "input_shape": shape,
                "output": self.value(self.output_name, order[-1]), "nodes": self.nodes}

    def layer(self, node, readers):
        op, attrs = node.op_type, attributes(node)
        if op == "Cast":
            if attrs.get("to") not in FLOAT_TYPES:
                raise ConversionError(f"{describe(node)} casts to a non-float type")
            self.aliases[node.output[0]] = self.aliases.get(node.input[0], node.input[0])
            return
        if op == "Relu" and self.nodes and self.nodes[-1]["op"] == "conv" \
                and self.ids.get(self.aliases.get(node.input[0], node.input[0])) \
                == self.nodes[-1]["output"] and readers.get(node.input[0]) == 1:
            self.nodes[-1]["relu"] = True
            self.aliases[node.output[0]] = self.aliases.get(node.input[0], node.input[0])
            return
        inputs = [self.value(name, node) for name in node.input if name and (
            op not in ("Conv", "Resize") or name == node.input[0])]
        entry = {"op": None, "name": node.name or node.output[0], "inputs": inputs}
        n, c, h, w = self.shapes[inputs[0]]
        if op == "Conv":
            shape = self.conv(node, attrs, entry)
        elif op == "Relu":
            entry["op"], shape = "relu", [n, c, h, w]
        elif op == "Sigmoid":
            entry["op"], shape = "sigmoid", [n, c, h, w]
        elif op == "Add":
            if len(inputs) != 2 or self.shapes[inputs[1]] != [n, c, h, w]:
                raise ConversionError(f"{describe(node)}: only the sum of two same-shaped maps")
            entry["op"], shape = "add", [n, c, h, w]
        elif op == "Concat":
            others = [self.shapes[i] for i in inputs]
            if attrs.get("axis") != 1 or any(s[0] != n or s[2:] != [h, w] for s in others):
                raise ConversionError(f"{describe(node)}: only channel concatenation of maps of "
                                      "one size")
            entry["op"], shape = "concat", [n, sum(s[1] for s in others), h, w]
        elif op == "MaxPool":
            shape = self.max_pool(node, attrs, entry, [n, c, h, w])
        elif op == "Resize":
            shape = self.resize(node, attrs, entry, [n, c, h, w])
        else:
            raise ConversionError(f"{describe(node)}: op {op} is not one meshinv's IS-Net knows")
        entry["output"] = self.new_value(node.output[0], shape)
        self.nodes.append(entry)

    def conv(self, node, attrs, entry):
        n, c, h, w = self.shapes[entry["inputs"][0]]
        weight = self.constant(node.input[1], node)
        bias = self.constant(node.input[2], node) if len(node.input) > 2 and node.input[2] else None
        if weight.ndim != 4 or weight.shape[1] != c or weight.shape[2] != weight.shape[3]:
            raise ConversionError(f"{describe(node)}: weight {weight.shape} is not a square "
                                  f"kernel over {c} channels")
        kernel = weight.shape[2]
        strides = attrs.get("strides", [1, 1])
        dilations = attrs.get("dilations", [1, 1])
        pads = attrs.get("pads", [0, 0, 0, 0])
        if attrs.get("group", 1) != 1 or len(set(strides)) != 1 or len(set(dilations)) != 1 \
                or len(set(pads)) != 1 or attrs.get("auto_pad", b"NOTSET") != b"NOTSET":
            raise ConversionError(f"{describe(node)}: only ungrouped convolutions with equal "
                                  "strides, dilations and pads on every side")
        if bias is None or bias.shape != (weight.shape[0],):
            raise ConversionError(f"{describe(node)}: needs a bias of {weight.shape[0]} values")
        stride, dilation, padding = strides[0], dilations[0], pads[0]
        name = (node.name.strip("/").replace("/", ".") or f"conv{len(self.tensors) // 2}")
        for suffix, array in (("weight", weight), ("bias", bias)):
            if not np.isfinite(array).all():
                raise ConversionError(f"{describe(node)}: {suffix} holds non-finite values")
            if array.dtype not in (np.float16, np.float32):
                raise ConversionError(f"{describe(node)}: {suffix} has dtype {array.dtype}")
            self.tensors.append((f"{name}.{suffix}", array))
        entry.update(op="conv", weight=f"{name}.weight", bias=f"{name}.bias", stride=stride,
                     padding=padding, dilation=dilation, relu=False)
        extent = dilation * (kernel - 1) + 1
        return [n, weight.shape[0], (h + 2 * padding - extent) // stride + 1,
                (w + 2 * padding - extent) // stride + 1]

    def max_pool(self, node, attrs, entry, shape):
        kernel, strides = attrs.get("kernel_shape"), attrs.get("strides", [1, 1])
        if len(set(kernel)) != 1 or len(set(strides)) != 1 or any(attrs.get("pads", [0])) \
                or any(d != 1 for d in attrs.get("dilations", [1])) \
                or attrs.get("auto_pad", b"NOTSET") != b"NOTSET":
            raise ConversionError(f"{describe(node)}: only square, unpadded max pooling")
        k, s, ceil = kernel[0], strides[0], bool(attrs.get("ceil_mode", 0))
        entry.update(op="max_pool", kernel=k, stride=s, ceil=ceil)

        def pooled(size):
            return (size - k + (s - 1 if ceil else 0)) // s + 1

        return shape[:2] + [pooled(shape[2]), pooled(shape[3])]

    def resize(self, node, attrs, entry, shape):
        if attrs.get("mode") != b"linear" \
                or attrs.get("coordinate_transformation_mode") != b"half_pixel":
            raise ConversionError(f"{describe(node)}: only linear half-pixel resizing")
        if len(node.input) > 3 and node.input[3]:
            size = [int(d) for d in self.constant(node.input[3], node)]
        elif len(node.input) > 2 and node.input[2]:
            scales = self.constant(node.input[2], node)
            size = [int(np.floor(d * float(f))) for d, f in zip(shape, scales)]
        else:
            raise ConversionError(f"{describe(node)}: neither sizes nor scales")
        if len(size) != 4 or size[:2] != shape[:2] or min(size) < 1:
            raise ConversionError(f"{describe(node)}: resizes {shape} to {size}; only height "
                                  "and width may change")
        entry.update(op="resize", size=size[2:])
        return size


def convert(path, output_name):
    try:
        model = onnx.load(path)
    except Exception as error:  # onnx raises protobuf's DecodeError and others
        raise ConversionError(f"not an ONNX model ({error})")
    converter = Converter(model, output_name)
    graph = converter.convert()
    metadata = {"architecture": ARCHITECTURE,
                "graph": json.dumps(graph, separators=(",", ":"))}
    return metadata, converter.tensors, graph


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model")
    parser.add_argument("output")
    parser.add_argument("--output-name", default="output",
                        help="the graph output to keep (default: output, the final sigmoid)")
    args = parser.parse_args()
    try:
        metadata, tensors, graph = convert(args.model, args.output_name)
    except (ConversionError, OSError) as error:
        sys.exit(f"convert_isnet: {args.model}: {error}")
    write_safetensors(args.output, metadata, tensors)
    ops = {}
    for node in graph["nodes"]:
        ops[node["op"]] = ops.get(node["op"], 0) + 1
    print(f"wrote {args.output}: {len(tensors)} tensors, {sum(a.size for _, a in tensors)} "
          f"parameters, {len(graph['nodes'])} layers ("
          + ", ".join(f"{k} {v}" for k, v in sorted(ops.items())) + ")")


if __name__ == "__main__":
    main()
