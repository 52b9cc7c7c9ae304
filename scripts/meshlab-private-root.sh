#!/usr/bin/env bash
# A private copy of Debian's MeshLab layout that loads the given plugins beside MeshLab's own,
# without writing to the system. MeshLab 2020.09 looks for plugins only relative to its
# executable's real path (<exe dir>/../lib/x86_64-linux-gnu/meshlab/plugins), with no variable or
# option to change it, so the two executables are copied (a symlink resolves back to /usr/bin);
# the shared library and the stock plugins are linked. See docs/meshlab-plugin.md.
# Usage: scripts/meshlab-private-root.sh ROOT PLUGIN.so...
#   then: xvfb-run -a ROOT/bin/meshlabserver ...   or   ROOT/bin/meshlab
# MESHLAB_STOCK_PLUGINS: which of MeshLab's own plugins to link (default: all; the tests take
# only libio_base.so, the PLY/OBJ reader and writer, which starts faster).
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 ROOT [PLUGIN.so...]" >&2; exit 2; }
root=$1
shift
system=${MESHLAB_LIBRARY_DIR:-/usr/lib/x86_64-linux-gnu/meshlab}
private=$root/lib/x86_64-linux-gnu/meshlab
rm -rf "$root"
mkdir -p "$root/bin" "$private/plugins"
cp /usr/bin/meshlabserver /usr/bin/meshlab "$root/bin/"
ln -s "$system/libmeshlab-common.so" "$private/"
for stock in ${MESHLAB_STOCK_PLUGINS:-"$system"/plugins/*.so}; do
  case $stock in /*) ;; *) stock=$system/plugins/$stock ;; esac
  [ -e "$stock" ] || { echo "$0: no MeshLab plugin $stock" >&2; exit 1; }
  ln -s "$stock" "$private/plugins/"
done
for plugin in "$@"; do
  # Replaces an installed copy of the same plugin, if any.
  rm -f "$private/plugins/$(basename "$plugin")"
  cp "$plugin" "$private/plugins/"
done
