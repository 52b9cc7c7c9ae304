#!/usr/bin/env bash
# Fetches the IS-Net segmentation model (the "medium" fp16 ONNX export that npm's
# @imgly/background-removal-data 1.4.5 ships as 4 MiB chunks) and converts it into meshinv's
# segmenter file, DEST/isnet.safetensors, with tools/convert_isnet.py (docs/segmentation.md).
#
# The package tarball is kept in a cache folder (MESHINV_CACHE, default
# ${XDG_CACHE_HOME:-~/.cache}/meshinv), so a second run downloads nothing; its sha512 is checked
# against the registry's integrity value pinned below, each chunk's sha256 against its file name
# and the chunks' offsets and total size against package/dist/resources.json. DEST also gets the
# assembled isnet.onnx (the parity tests run it), the package's LICENSE.md (AGPL-3.0) and
# ThirdPartyLicenses.json (the model's upstream, xuebinqin/DIS, MIT). Nothing here is committed.
#
# Usage: scripts/fetch-segmenter.sh [DEST]     (default: data/models/, where meshinv looks)
# Needs npm or curl (only when the tarball is not cached), tar, sha256sum, openssl and python3-onnx.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
package=@imgly/background-removal-data
version=1.4.5
integrity=sha512-iRXZpPd7YirbJ4eOZ3SlvbdJkAc/LxVjzWLMHOezmRrVThPJPdPc+Y2kHEAVFEVvpDIuvBDyOfTTFBSJT2QR5w==
tarball_name=imgly-background-removal-data-$version.tgz
registry_tarball=https://registry.npmjs.org/$package/-/background-removal-data-$version.tgz
model_key=/models/medium

case "${1:-}" in
  -h | --help)
    sed -n '2,14p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
esac
dest=${1:-"$repo/data/models"}
cache=${MESHINV_CACHE:-"${XDG_CACHE_HOME:-$HOME/.cache}/meshinv"}
python=/usr/bin/python3
mkdir -p "$dest" "$cache"
dest=$(cd "$dest" && pwd)

tarball_integrity() { echo "sha512-$(openssl dgst -sha512 -binary "$1" | base64 -w0)"; }

# The converter's hash is part of the stamp: a changed converter rewrites the model.
stamp_text="$package@$version $integrity converter $(sha256sum "$repo/tools/convert_isnet.py" | cut -d' ' -f1)"
if [ -f "$dest/isnet.safetensors" ] && [ "$(cat "$dest/.fetched-isnet" 2>/dev/null)" = "$stamp_text" ]; then
  echo "fetch-segmenter: $dest/isnet.safetensors is up to date (remove $dest/.fetched-isnet to redo)"
  exit 0
fi

tarball=$cache/$tarball_name
if [ -f "$tarball" ] && [ "$(tarball_integrity "$tarball")" != "$integrity" ]; then
  echo "fetch-segmenter: cached $tarball fails its integrity check; fetching it again"
  rm -f "$tarball"
fi
scratch=$(mktemp -d "$cache/.fetch-segmenter.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
if [ ! -f "$tarball" ]; then
  echo "fetch-segmenter: downloading $package@$version (136 MB) into $cache"
  if command -v npm > /dev/null; then
    (cd "$scratch" && npm pack --silent "$package@$version" > /dev/null)
  elif command -v curl > /dev/null; then
    curl --fail --silent --show-error --location -o "$scratch/$tarball_name" "$registry_tarball"
  else
    echo "fetch-segmenter: needs npm or curl to download $registry_tarball" >&2
    exit 1
  fi
  got=$(tarball_integrity "$scratch/$tarball_name")
  if [ "$got" != "$integrity" ]; then
    echo "fetch-segmenter: downloaded $tarball_name has integrity $got, expected $integrity" >&2
    exit 1
  fi
  mv "$scratch/$tarball_name" "$tarball"
else
  echo "fetch-segmenter: using the cached $tarball"
fi

tar -xzf "$tarball" -C "$scratch" package/dist/resources.json package/LICENSE.md \
  package/ThirdPartyLicenses.json
# The chunks of the model only (88 of the package's 221 MB).
"$python" - "$tarball" "$scratch" "$model_key" <<'EOF'
import hashlib, json, sys, tarfile
tarball, scratch, key = sys.argv[1:]
with open(f"{scratch}/package/dist/resources.json") as f:
    resources = json.load(f)
if key not in resources:
    sys.exit(f"fetch-segmenter: {tarball}: resources.json has no {key}")
entry = resources[key]
chunks = entry["chunks"]
with tarfile.open(tarball) as archive, open(f"{scratch}/isnet.onnx", "wb") as out:
    offset = 0
    for chunk in chunks:
        name = f"package/dist/{chunk['hash']}"
        data = archive.extractfile(name).read()
        digest = hashlib.sha256(data).hexdigest()
        if digest != chunk["hash"]:
            sys.exit(f"fetch-segmenter: {tarball}: chunk {name} has sha256 {digest}")
        if chunk["offsets"] != [offset, offset + len(data)]:
            sys.exit(f"fetch-segmenter: {tarball}: chunk {name} does not start at {offset}")
        out.write(data)
        offset += len(data)
if offset != entry["size"]:
    sys.exit(f"fetch-segmenter: {tarball}: {key} has {offset} bytes, resources.json says {entry['size']}")
print(f"fetch-segmenter: {len(chunks)} chunks checked, {offset} bytes of ONNX")
EOF

"$python" "$repo/tools/convert_isnet.py" "$scratch/isnet.onnx" "$scratch/isnet.safetensors"
cp "$scratch/package/LICENSE.md" "$dest/LICENSE.md"
cp "$scratch/package/ThirdPartyLicenses.json" "$dest/ThirdPartyLicenses.json"
# Renamed into place, the model last, so an interrupted run leaves no half file under its name.
mv "$scratch/isnet.onnx" "$dest/isnet.onnx"
mv "$scratch/isnet.safetensors" "$dest/isnet.safetensors"
echo "$stamp_text" > "$dest/.fetched-isnet"
echo "fetch-segmenter: done ($dest/isnet.safetensors; licences: $dest/LICENSE.md, ThirdPartyLicenses.json)"
