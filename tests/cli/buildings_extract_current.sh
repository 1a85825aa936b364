#!/usr/bin/env bash
# The shipped building footprints (scenarios/buildings/) are the input data
# of a shipped scenario, kept in the tree so that it runs without the
# package they come from; this checks that they are still exactly what
# make_kirchberg_extract.py makes from Debian's python-osmnx-doc.
set -euo pipefail
dir="$1"
osm="/usr/share/doc/python-osmnx-doc/examples/tests/input_data/planet_10.068,48.135_10.071,48.137.osm"
[ -f "$osm" ] || { echo "FAIL: $osm missing (install python-osmnx-doc, as .ci/setup does)"; exit 1; }
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
/usr/bin/python3 "$dir/make_kirchberg_extract.py" "$osm" >"$out"
if ! cmp -s "$out" "$dir/kirchberg_buildings.geojson"; then
  echo "FAIL: $dir/kirchberg_buildings.geojson differs from make_kirchberg_extract.py's output; rerun it"
  exit 1
fi
echo "kirchberg_buildings.geojson is make_kirchberg_extract.py's output"
