#!/usr/bin/env python3
"""IS-Net parity: an ONNX graph evaluated node by node in PyTorch (F.conv2d, F.max_pool2d,
F.interpolate, ...), independently of tools/convert_isnet.py, against our C++ output; and a tiny
random-weights network laid out like IS-Net's export, so that CI needs no download.

The tiny network has what the real export has: fp16 initializers behind a Cast of the input, a
stride-2 input convolution, 2 x 2 ceil-mode pools on odd sizes, dilated 3 x 3 convolutions
(2, 4, 8), Resize (linear, half_pixel) whose sizes come from Shape / Slice / Concat arithmetic and
which is wrapped in Casts to float32, channel concatenations, a residual Add, side outputs that
must be pruned, and Cast nodes appended after their readers (the file's order is not topological).

Usage: reference_isnet.py make FOLDER            tiny model.onnx + input.npy in FOLDER, and
                                                  unknown_op.onnx (one ReLU a LeakyRelu)
       reference_isnet.py compare MODEL.onnx INPUT.npy OURS.npy [TOLERANCE]
                                                  max |ours - torch| on the output, exit 1 above
       reference_isnet.py fp32 MODEL.onnx OUT.onnx the same graph with float32 weights and casts
                                                  (for ONNX Runtime to run the model in fp32)
"""
import os
import sys

import numpy as np
import onnx
import torch
import torch.nn.functional as F
from onnx import helper, numpy_helper, TensorProto

SKIP = 77  # ctest's SKIP_RETURN_CODE
SIZE = 46  # conv_in halves it to 23: every pool below sees an odd size at least once


def attributes(node):
    return {a.name: helper.get_attribute_value(a) for a in node.attribute}


def run_onnx(model, x, output="output"):
    """The value of `output` for input x (float32 numpy), every tensor computed in float32."""
    graph = model.graph
    values = {t.name: torch.from_numpy(numpy_helper.to_array(t).astype(
        np.float32 if numpy_helper.to_array(t).dtype.kind == "f" else np.int64))
        for t in graph.initializer}
    graph_input = next(i for i in graph.input if i.name not in values)
    values[graph_input.name] = torch.from_numpy(x)
    producer = {name: node for node in graph.node for name in node.output}

    def get(name):
        if name in values:
            return values[name]
        node = producer[name]
        inputs = [get(i) if i else None for i in node.input]
        attrs, op = attributes(node), node.op_type
        if op == "Conv":
            pads = attrs.get("pads", [0, 0, 0, 0])
            result = F.conv2d(inputs[0], inputs[1], inputs[2], stride=attrs.get("strides", 1),
                              padding=pads[:2], dilation=attrs.get("dilations", 1),
                              groups=attrs.get("group", 1))
        elif op == "Relu":
            result = torch.relu(inputs[0])
        elif op == "Sigmoid":
            result = torch.sigmoid(inputs[0])
        elif op == "Add":
            result = inputs[0] + inputs[1]
        elif op == "MaxPool":
            result = F.max_pool2d(inputs[0], attrs["kernel_shape"], attrs["strides"],
                                  ceil_mode=bool(attrs.get("ceil_mode", 0)))
        elif op == "Resize":
            assert attrs["mode"] == b"linear"
            assert attrs["coordinate_transformation_mode"] == b"half_pixel"
            size = [int(s) for s in inputs[3][2:]]
            result = F.interpolate(inputs[0], size=size, mode="bilinear", align_corners=False)
        elif op == "Concat":
            result = torch.cat(inputs, dim=attrs["axis"])
        elif op == "Cast":
            result = inputs[0]  # float32 throughout; integer shape tensors stay integers
        elif op == "Constant":
            array = numpy_helper.to_array(attrs["value"])
            result = torch.from_numpy(array.astype(np.int64 if array.dtype.kind in "iu"
                                                   else np.float32))
        elif op == "Shape":
            result = torch.tensor(list(inputs[0].shape), dtype=torch.int64)
        elif op == "Slice":
            result = inputs[0][int(inputs[1][0]):int(inputs[2][0])]
        else:
            raise SystemExit(f"reference_isnet: op {op} not supported")
        values[name] = result
        return result

    with torch.no_grad():
        return get(output).numpy()


def fp32_model(model):
    """model with float32 initializers and every Cast to float16 turned into one to float32."""
    for tensor in model.graph.initializer:
        if tensor.data_type == TensorProto.FLOAT16:
            tensor.CopyFrom(numpy_helper.from_array(
                numpy_helper.to_array(tensor).astype(np.float32), tensor.name))
    for info in list(model.graph.value_info) + list(model.graph.output):
        if info.type.tensor_type.elem_type == TensorProto.FLOAT16:
            info.type.tensor_type.elem_type = TensorProto.FLOAT
    for node in model.graph.node:
        if node.op_type == "Cast":
            for a in node.attribute:
                if a.name == "to" and a.i == TensorProto.FLOAT16:
                    a.i = TensorProto.FLOAT
    return model


class TinyNet:
    """Builds the tiny IS-Net-like graph with fp16 weights, in the export's style."""

    def __init__(self, rng):
        self.rng, self.nodes, self.initializers, self.casts, self.count = rng, [], [], [], 0

    def name(self, prefix):
        self.count += 1
        return f"/{prefix}_{self.count}"

    def conv(self, x, cin, cout, dilation=1, stride=1, relu=True):
        out = self.name("conv")
        weight = (self.rng.standard_normal((cout, cin, 3, 3)) * (2.0 / (9 * cin)) ** 0.5)
        bias = self.rng.uniform(-0.1, 0.1, cout)
        for suffix, array in (("weight", weight), ("bias", bias)):
            self.initializers.append(numpy_helper.from_array(array.astype(np.float16),
                                                             f"{out}.{suffix}"))
        self.nodes.append(helper.make_node(
            "Conv", [x, f"{out}.weight", f"{out}.bias"], [out + "_output"], name=out,
            dilations=[dilation, dilation], group=1, kernel_shape=[3, 3],
            pads=[dilation] * 4, strides=[stride, stride]))
        if not relu:
            return out + "_output"
        self.nodes.append(helper.make_node("Relu", [out + "_output"], [out + "_relu"]))
        return out + "_relu"

    def pool(self, x):
        out = self.name("pool")
        self.nodes.append(helper.make_node("MaxPool", [x], [out], ceil_mode=1,
                                           kernel_shape=[2, 2], pads=[0, 0, 0, 0],
                                           strides=[2, 2]))
        return out

    def resize_like(self, x, target_hw):
        """Resize x to target_hw through the exporter's Shape/Slice/Concat sizes, in fp32."""
        base = self.name("resize")
        constant = lambda name, values: helper.make_node(  # noqa: E731
            "Constant", [], [name], value=numpy_helper.from_array(np.array(values, np.int64)))
        self.nodes += [
            helper.make_node("Shape", [x], [base + "_shape"]),
            constant(base + "_zero", [0]), constant(base + "_two", [2]),
            helper.make_node("Slice", [base + "_shape", base + "_zero", base + "_two",
                                       base + "_zero"], [base + "_nc"]),
            constant(base + "_hw", list(target_hw)),
            helper.make_node("Concat", [base + "_nc", base + "_hw"], [base + "_sizes"], axis=0),
            helper.make_node("Resize", [base + "_in32", "", "", base + "_sizes"],
                             [base + "_out32"], coordinate_transformation_mode="half_pixel",
                             cubic_coeff_a=-0.75, mode="linear", nearest_mode="floor")]
        # Appended last, as the fp16 conversion of the real export does.
        self.casts += [helper.make_node("Cast", [x], [base + "_in32"], to=TensorProto.FLOAT),
                       helper.make_node("Cast", [base + "_out32"], [base + "_out"],
                                        to=TensorProto.FLOAT16)]
        return base + "_out"

    def concat(self, a, b):
        out = self.name("cat")
        self.nodes.append(helper.make_node("Concat", [a, b], [out], axis=1))
        return out

    def build(self):
        self.casts.append(helper.make_node("Cast", ["input"], ["input16"], to=TensorProto.FLOAT16))
        x = self.conv("input16", 3, 8, stride=2, relu=False)   # 23 x 23
        hxin = self.conv(x, 8, 8)                               # RSU's input conv
        e1 = self.conv(hxin, 8, 4)                              # 23
        e2 = self.conv(self.pool(e1), 4, 4)                     # 12
        e3 = self.conv(self.pool(e2), 4, 4, dilation=2)         # 6
        e4 = self.conv(self.pool(e3), 4, 4)                     # 3
        bottom = self.conv(e4, 4, 4, dilation=4)
        bottom = self.conv(bottom, 4, 4, dilation=8)
        d4 = self.conv(self.concat(bottom, e4), 8, 4)
        d3 = self.conv(self.concat(self.resize_like(d4, (6, 6)), e3), 8, 4)
        d2 = self.conv(self.concat(self.resize_like(d3, (12, 12)), e2), 8, 4)
        d1 = self.conv(self.concat(self.resize_like(d2, (23, 23)), e1), 8, 8)
        residual = self.name("add")
        self.nodes.append(helper.make_node("Add", [d1, hxin], [residual]))
        side = self.conv(residual, 8, 1, relu=False)
        side_full = self.resize_like(side, (SIZE, SIZE))
        self.nodes.append(helper.make_node("Sigmoid", [side_full], ["output16"]))
        # A side output the converter must prune: its own head on the deeper decoder map.
        side2 = self.conv(d2, 4, 1, relu=False)
        self.nodes.append(helper.make_node("Sigmoid", [side2], ["side16"]))
        self.casts += [helper.make_node("Cast", ["output16"], ["output"], to=TensorProto.FLOAT),
                       helper.make_node("Cast", ["side16"], ["side"], to=TensorProto.FLOAT)]
        graph = helper.make_graph(
            self.nodes + self.casts, "tiny_isnet",
            [helper.make_tensor_value_info("input", TensorProto.FLOAT, [1, 3, SIZE, SIZE])],
            [helper.make_tensor_value_info("output", TensorProto.FLOAT, [1, 1, SIZE, SIZE]),
             helper.make_tensor_value_info("side", TensorProto.FLOAT, None)],
            self.initializers)
        return helper.make_model(graph, opset_imports=[helper.make_opsetid("", 15)])


def make(folder):
    rng = np.random.default_rng(20)
    onnx.save(TinyNet(rng).build(), f"{folder}/model.onnx")
    # The same with one ReLU a LeakyRelu: the converter must refuse it, naming the node.
    model = TinyNet(np.random.default_rng(20)).build()
    relu = next(n for n in model.graph.node if n.op_type == "Relu")
    relu.op_type, relu.name = "LeakyRelu", "/stage1/leaky"
    onnx.save(model, f"{folder}/unknown_op.onnx")
    np.save(f"{folder}/input.npy",
            ((rng.uniform(0, 255, (1, 3, SIZE, SIZE)) - 128) / 256).astype(np.float32))


def compare(model_path, input_path, ours_path, tolerance):
    if not os.path.exists(model_path):
        print(f"skipped: {model_path} does not exist (scripts/fetch-segmenter.sh)")
        sys.exit(SKIP)
    reference = run_onnx(onnx.load(model_path), np.load(input_path))
    ours = np.load(ours_path)
    if ours.shape != reference.shape:
        sys.exit(f"FAIL output shape {ours.shape}, PyTorch's {reference.shape}")
    error = float(np.abs(ours.astype(np.float64) - reference).max())
    status = "ok" if error <= tolerance else "FAIL"
    print(f"{status:4} IS-Net output {reference.shape}: max |ours - torch| = {error:.3g} "
          f"(tolerance {tolerance:g}; torch output in [{reference.min():.3g}, "
          f"{reference.max():.3g}], mean {reference.mean():.3g})")
    if error > tolerance:
        sys.exit(1)


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "make":
        make(sys.argv[2])
    elif len(sys.argv) in (5, 6) and sys.argv[1] == "compare":
        compare(sys.argv[2], sys.argv[3], sys.argv[4],
                float(sys.argv[5]) if len(sys.argv) == 6 else 1e-4)
    elif len(sys.argv) == 4 and sys.argv[1] == "fp32":
        onnx.save(fp32_model(onnx.load(sys.argv[2])), sys.argv[3])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
