#!/usr/bin/env bash
# meshinv generate: writes the mesh, its texture, the mesh map and z for a given or sampled code,
# reproducibly, and fails cleanly on bad input. Usage: generate_command.sh MESHINV SCRATCH MODEL
# (MODEL: the small class-conditional generator the parity fixture converts: latent 8, 5
# classes, 8² mesh map, 128² texture).
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/generate_command
model=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
py=/usr/bin/python3

"$meshinv" generate --model "$model" --seed 3 --class 2 -o a > out.txt || fail "generate --seed exited $?"
for f in a/sample.obj a/sample.mtl a/sample.png a/mesh_map.npy a/z.npy; do [ -s "$f" ] || fail "$f missing"; done
[ "$(grep -c '^v ' a/sample.obj)" = 482 ] || fail "sample.obj vertex count"
"$py" -c "
import numpy as np, sys
m = np.load('a/mesh_map.npy'); z = np.load('a/z.npy')
assert m.shape == (1, 3, 8, 8) and z.shape == (1, 8), (m.shape, z.shape)
assert np.array_equal(m, m[..., [(3 - j) % 8 for j in range(8)]]), 'mesh map not symmetric'
" || fail "mesh_map.npy / z.npy content"

# The same z through --z gives the same files; another seed another mesh.
"$meshinv" generate --model "$model" --z a/z.npy --class 2 -o b > /dev/null || fail "generate --z"
cmp -s a/mesh_map.npy b/mesh_map.npy || fail "--z of the sampled code differs from --seed"
cmp -s a/sample.png b/sample.png || fail "texture differs between --seed and --z"
"$meshinv" generate --model "$model" --seed 4 --class 2 -o c > /dev/null || fail "seed 4"
cmp -s a/mesh_map.npy c/mesh_map.npy && fail "seeds 3 and 4 gave the same mesh map"

# Truncation: every component within σ.
"$meshinv" generate --model "$model" --seed 5 --truncation 0.25 --class 0 -o t > /dev/null || fail "truncation"
"$py" -c "
import numpy as np; z = np.load('t/z.npy'); assert np.abs(z).max() <= 0.25 and np.abs(z).max() > 0.05, z
" || fail "truncated z outside [-0.25, 0.25]"

"$py" -c "import numpy as np; np.save('short.npy', np.zeros(5, np.float32))"
expect_error "class-conditional: give --class" generate --model "$model" --seed 1 -o x
expect_error "class 5 (--class) is out of range \[0, 5)" generate --model "$model" --seed 1 --class 5 -o x
expect_error "exactly one of --z and --seed" generate --model "$model" --class 1 -o x
expect_error "short.npy: latent code must have shape (8,)" generate --model "$model" --z short.npy --class 1 -o x
expect_error "truncation must be positive" generate --model "$model" --seed 1 --truncation 0 --class 1 -o x
expect_error "expects a number" generate --model "$model" --seed 1 --truncation abc --class 1 -o x
expect_error "no such model file" generate --model missing.safetensors --seed 1 --class 1 -o x
head -c 1000 "$model" > truncated.safetensors
expect_error "truncated.safetensors: " generate --model truncated.safetensors --seed 1 --class 1 -o x
rm -f truncated.safetensors short.npy

[ "$failures" = 0 ] && echo "generate command: all checks passed"
exit "$failures"
