#!/usr/bin/env bash
# Converts the oracle's official-layout checkpoint into our model format, or reports the test
# skipped (exit 77, ctest's SKIP_RETURN_CODE) when the oracle folder is absent: it lives outside
# the repository (../shared/oracle) and a clean clone does not have it.
# Usage: convert_oracle.sh PYTHON CONVERTER ORACLE_FOLDER OUTPUT.safetensors
set -u
python=$1 converter=$2 oracle=$3 output=$4
rm -f "$output"
if [ ! -f "$oracle/checkpoint_latest.pth" ]; then
  echo "SKIPPED: $oracle/checkpoint_latest.pth not found (reference data outside the repository)"
  exit 77
fi
mkdir -p "$(dirname "$output")" && exec "$python" "$converter" "$oracle/checkpoint_latest.pth" "$output"
