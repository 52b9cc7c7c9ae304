#!/usr/bin/env node
// ONNX Runtime peer of bench/segment_bench.cpp: the same IS-Net ONNX file (data/models/isnet.onnx
// from scripts/fetch-segmenter.sh, or its fp32 form from tests/parity/reference_isnet.py fp32) on
// the same input, with onnxruntime-node on the CPU (intra-op threads: the second argument, default
// 2). Prints the load time and the wall time of each run as JSON, and writes the output map as an
// .npy (float32) for parity. onnxruntime-node is not a dependency of meshinv: install it beside
// this script's caller with
//   ONNXRUNTIME_NODE_INSTALL=skip npm install --prefix FOLDER onnxruntime-node@1.31.1
// and run  NODE_PATH=FOLDER/node_modules node bench/isnet_onnxruntime_peer.js MODEL.onnx THREADS \
//   INPUT.npy OUTPUT.npy [RUNS]
'use strict';
const fs = require('fs');
const ort = require('onnxruntime-node');

function readNpy(path) {
  const bytes = fs.readFileSync(path);
  const headerLength = bytes.readUInt16LE(8);
  const header = bytes.toString('latin1', 10, 10 + headerLength);
  if (!header.includes("'descr': '<f4'") || header.includes("'fortran_order': True")) {
    throw new Error(`${path}: not a C-order float32 .npy`);
  }
  const shape = header.match(/'shape': \(([^)]*)\)/)[1].split(',').filter((s) => s.trim())
    .map(Number);
  const data = new Float32Array(bytes.buffer.slice(bytes.byteOffset + 10 + headerLength,
    bytes.byteOffset + bytes.length));
  return { shape, data };
}

function writeNpy(path, shape, data) {
  let header = `{'descr': '<f4', 'fortran_order': False, 'shape': (${shape.join(', ')}${shape.length === 1 ? ',' : ''}), }`;
  header += ' '.repeat(64 - ((10 + header.length + 1) % 64)) + '\n';
  const prefix = Buffer.alloc(10);
  prefix.write('\x93NUMPY', 0, 'latin1');
  prefix[6] = 1;
  prefix[7] = 0;
  prefix.writeUInt16LE(header.length, 8);
  const temporary = `${path}.partial`;
  fs.writeFileSync(temporary, Buffer.concat([prefix, Buffer.from(header, 'latin1'),
    Buffer.from(data.buffer, data.byteOffset, data.byteLength)]));
  fs.renameSync(temporary, path);
}

async function main() {
  const [model, threads = '2', inputPath, outputPath, runs = '3'] = process.argv.slice(2);
  if (!model || !inputPath || !outputPath) {
    console.error('usage: isnet_onnxruntime_peer.js MODEL.onnx THREADS INPUT.npy OUTPUT.npy [RUNS]');
    process.exit(2);
  }
  const input = readNpy(inputPath);
  let start = process.hrtime.bigint();
  const session = await ort.InferenceSession.create(model, {
    intraOpNumThreads: Number(threads), interOpNumThreads: 1, executionProviders: ['cpu'],
  });
  const loadSeconds = Number(process.hrtime.bigint() - start) / 1e9;
  const feeds = { [session.inputNames[0]]: new ort.Tensor('float32', input.data, input.shape) };
  const runSeconds = [];
  let output = null;
  for (let r = 0; r < Number(runs); ++r) {
    start = process.hrtime.bigint();
    const results = await session.run(feeds, ['output']);
    runSeconds.push(Number(process.hrtime.bigint() - start) / 1e9);
    output = results.output;
  }
  writeNpy(outputPath, output.dims, output.data);
  console.log(JSON.stringify({ model, threads: Number(threads), onnxruntime: ort.env.versions,
    load_s: loadSeconds, run_s: runSeconds }));
}

main().catch((error) => { console.error(`isnet_onnxruntime_peer: ${error.message}`); process.exit(1); });
