#!/usr/bin/env bash
# Fetches the real 3D car models and background photos that `meshinv dataset render` uses, from
# Debian packages, without installing anything: `apt-get download` + `dpkg -x` into a scratch
# folder, then only the files we use are kept under DEST (default data/assets/, gitignored).
# Idempotent: a package already fetched (its stamp file exists) is skipped. Each package's Debian
# copyright file is copied to DEST/licences/ and DEST/ATTRIBUTION.md lists what came from where.
#
# Usage: scripts/fetch-assets.sh [--only PKG]... [DEST]
#   PKG: trigger-rally-data (9 cars: 3 bodies x 3 paints, OBJ+PNG), torcs-data (17 cars,
#        AC3D + SGI .rgb; a 333 MB download), assimp-testmodels (CesiumMilkTruck glTF, MS3D jeep), darknet and
#        python3-skimage (real photos for backgrounds). Default: all of them.
# Needs apt-get (with a reachable Debian archive), dpkg-deb and unzip; no root.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
all_packages=(trigger-rally-data torcs-data assimp-testmodels darknet python3-skimage)
selected=()
dest=""
while [ $# -gt 0 ]; do
  case "$1" in
    --only)
      [ $# -ge 2 ] || { echo "fetch-assets: --only needs a package name" >&2; exit 2; }
      selected+=("$2")
      shift 2
      ;;
    -h | --help)
      sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    -*)
      echo "fetch-assets: unknown option $1" >&2
      exit 2
      ;;
    *)
      dest="$1"
      shift
      ;;
  esac
done
[ ${#selected[@]} -gt 0 ] || selected=("${all_packages[@]}")
for p in "${selected[@]}"; do
  case " ${all_packages[*]} " in
    *" $p "*) ;;
    *)
      echo "fetch-assets: unknown package '$p' (choose from: ${all_packages[*]})" >&2
      exit 2
      ;;
  esac
done
dest=${dest:-"$repo/data/assets"}
mkdir -p "$dest/licences"
dest=$(cd "$dest" && pwd)

# Extracts package $1 into a fresh scratch folder and prints its path.
download_and_extract() {
  local package=$1 scratch
  scratch=$(mktemp -d "$dest/.fetch-$package.XXXXXX")
  (cd "$scratch" && apt-get download "$package" >&2)
  dpkg-deb -x "$scratch"/"$package"_*.deb "$scratch/root"
  echo "$scratch"
}

# Moves the staged folder $2 to $dest/$1 (replacing an incomplete earlier attempt).
place() {
  rm -rf "${dest:?}/$1"
  mkdir -p "$(dirname "$dest/$1")"
  mv "$2" "$dest/$1"
}

copy_licence() {  # package, scratch
  cp "$2/root/usr/share/doc/$1/copyright" "$dest/licences/$1.copyright"
}

fetch_trigger_rally_data() {
  local scratch=$1
  mkdir -p "$scratch/out"
  unzip -q "$scratch/root/usr/share/games/trigger-rally/data.zip" 'vehicles/*' -d "$scratch/out"
  place trigger-rally "$scratch/out"
}

fetch_torcs_data() {
  local scratch=$1
  mkdir -p "$scratch/out"
  # The cars only (19 MB of the 545 MB of tracks and cars).
  mv "$scratch/root/usr/share/games/torcs/cars" "$scratch/out/cars"
  place torcs "$scratch/out"
}

fetch_assimp_testmodels() {
  local scratch=$1 models=$scratch/root/usr/share/assimp/models
  mkdir -p "$scratch/out/glTF" "$scratch/out/MS3D"
  mv "$models/glTF/CesiumMilkTruck" "$scratch/out/glTF/"
  mv "$models/MS3D/jeep1.ms3d" "$models/MS3D/jeep1.jpg" "$models/MS3D/jeep1.readme.txt" \
    "$scratch/out/MS3D/"
  place assimp-testmodels "$scratch/out"
}

# Real photographs (no synthetic patterns) for backgrounds, named by their source.
fetch_darknet() {
  local scratch=$1
  mkdir -p "$scratch/out"
  for f in dog eagle giraffe horses kite person scream; do
    cp "$scratch/root/usr/share/darknet/data/$f.jpg" "$scratch/out/darknet-$f.jpg"
  done
  place backgrounds/darknet "$scratch/out"
}

fetch_python3_skimage() {
  local scratch=$1 data=$scratch/root/usr/lib/python3/dist-packages/skimage/data
  mkdir -p "$scratch/out"
  for f in astronaut.png chelsea.png coffee.png motorcycle_left.png rocket.jpg hubble_deep_field.jpg \
    grass.png gravel.png brick.png; do
    cp "$data/$f" "$scratch/out/skimage-$f"
  done
  place backgrounds/skimage "$scratch/out"
}

write_attribution() {
  cat >"$dest/ATTRIBUTION.md" <<'EOF'
# Third-party data fetched by scripts/fetch-assets.sh (not part of meshinv, never committed)

Each folder comes from one Debian package (bookworm); the package's copyright file, with the full
licence texts, is in licences/<package>.copyright.

| folder | Debian package | what | licence as the copyright file states it |
|---|---|---|---|
| trigger-rally/vehicles/ | trigger-rally-data | Trigger Rally car models (OBJ + PNG), by J. and R. Langridge et al. | GPL-2+ (`Files: data/data.zip`) |
| torcs/cars/ | torcs-data | TORCS race cars (AC3D .acc + SGI .rgb) | per car: Free-Art-License or GPL-2+ |
| assimp-testmodels/glTF/CesiumMilkTruck/ | assimp-testmodels | Cesium Milk Truck glTF sample | package: BSD-3-clause (`Files: *`) |
| assimp-testmodels/MS3D/ | assimp-testmodels | jeep1 by Psionic | "FREE for use however you like" (jeep1.readme.txt) |
| backgrounds/darknet/ | darknet | photos of darknet's data/ folder | GPL-3.0+ or MIT or WTFPL (`Files: *`) |
| backgrounds/skimage/ | python3-skimage | scikit-image sample photos | BSD-3-clause (`Files: *`); per-image sources in skimage's data README |
EOF
}

scratch=""
trap '[ -z "$scratch" ] || rm -rf "$scratch"' EXIT
for package in "${selected[@]}"; do
  stamp="$dest/.fetched-$package"
  if [ -f "$stamp" ]; then
    echo "fetch-assets: $package already in $dest (remove $stamp to fetch again)"
    continue
  fi
  echo "fetch-assets: fetching $package"
  scratch=$(download_and_extract "$package")
  copy_licence "$package" "$scratch"
  "fetch_${package//-/_}" "$scratch"
  rm -rf "$scratch"
  scratch=""
  date -u +%Y-%m-%dT%H:%M:%SZ >"$stamp"
done
write_attribution
echo "fetch-assets: done ($dest)"
