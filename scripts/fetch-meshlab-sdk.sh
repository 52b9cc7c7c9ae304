#!/usr/bin/env bash
# Fetches MeshLab 2020.09's headers (src/common, vcglib) from Debian's source package, the version
# of the installed `meshlab` package, into a gitignored folder, for building plugin/. The system's
# apt configuration is untouched: a private source list and lists folder are used
# (docs/meshlab-plugin.md). The headers are MeshLab's (GPL-3): fetched at build time, never committed.
# Usage: scripts/fetch-meshlab-sdk.sh [folder]   (default: third_party/meshlab-sdk; idempotent)
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sdk=${1:-"$repo/third_party/meshlab-sdk"}
headers=$sdk/hdr

if [ -f "$headers/src/common/interfaces.h" ] && [ -d "$headers/vcglib/vcg" ]; then
  echo "fetch-meshlab-sdk: headers already in $headers"
  exit 0
fi
command -v apt-get > /dev/null || { echo "fetch-meshlab-sdk: needs apt-get (Debian)" >&2; exit 1; }
sources=/etc/apt/sources.list.d/debian.sources
[ -f "$sources" ] || { echo "fetch-meshlab-sdk: $sources not found (needs Debian 12's deb822 sources)" >&2; exit 1; }

mkdir -p "$sdk/apt/lists/partial"
sed 's/^Types: deb$/Types: deb deb-src/' "$sources" > "$sdk/apt/src.sources"
apt_options=(-o "Dir::Etc::SourceList=$sdk/apt/src.sources" -o Dir::Etc::SourceParts=/dev/null
  -o "Dir::State::Lists=$sdk/apt/lists")
echo "fetch-meshlab-sdk: reading Debian's source index (private lists in $sdk/apt)"
apt-get "${apt_options[@]}" -qq update
# The source of the installed binary package when there is one, so headers and library agree.
version=$(dpkg-query -W -f='${Version}' meshlab 2> /dev/null || true)
package=meshlab${version:+=$version}
(cd "$sdk" && { apt-get "${apt_options[@]}" -qq source --download-only "$package" \
  || apt-get "${apt_options[@]}" -qq source --download-only meshlab; })
tarball=$(ls "$sdk"/meshlab_*.orig.tar.xz | head -n 1)

# Headers only (8 MB of the 45 MB tree): the plugin builds and runs against these. Unpacked next to
# the final folder and renamed into place, so an interrupted run leaves no half folder.
rm -rf "$headers.partial" && mkdir -p "$headers.partial"
tar -xJf "$tarball" -C "$headers.partial" --strip-components=1 \
  --wildcards '*/src/common' '*/vcglib/vcg' '*/vcglib/wrap'
rm -rf "$headers" && mv "$headers.partial" "$headers"
rm -rf "$sdk"/meshlab_*.tar.xz "$sdk"/meshlab_*.dsc "$sdk/apt"
echo "fetch-meshlab-sdk: MeshLab headers in $headers ($(basename "$tarball"))"
