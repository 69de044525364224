#!/bin/sh
# Peak RSS of a sweep of many small hulls (issue #17 item 5: it must stay flat in the hull count).
# Each hull is Wigley I with 11 stations x 9 offsets (scripts/python/make_hulls.py) under its own
# name; the sweep has 2 headings x 1 Froude number x 1 steepness x 4 wavelengths and a 2-D grid of
# 16 frequencies, so the store writer, not the engine, is what could grow with the hulls.
# Prints "hulls  peak RSS (MiB)  wall (s)" per hull count, measured by /usr/bin/time -v.
# Run from a Release build: bench/many_hulls_rss.sh [path/to/seasweep] [hull counts...] (default 10 200)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
seasweep=${1:-$root/build/apps/seasweep/seasweep}
[ $# -gt 0 ] && shift
counts=${*:-10 200}
folder=$(mktemp -d)
trap 'rm -rf "$folder"' EXIT
python3 "$root/scripts/python/make_hulls.py" --out "$folder/generated" --wigley-stations 11 --wigley-offsets 9 >/dev/null
for n in $counts; do
  rm -rf "$folder/hulls" && mkdir "$folder/hulls"
  i=1
  while [ "$i" -le "$n" ]; do
    sed "s/^name = \"wigley-1\"/name = \"wigley-1-$i\"/" "$folder/generated/wigley-1.toml" >"$folder/hulls/wigley-1-$i.toml"
    i=$((i + 1))
  done
  cat >"$folder/sweep.toml" <<TOML
[sweep]
name = "many-hulls"
hulls = ["hulls/*.toml"]

[conditions]
headings_deg = [180.0, 90.0]
froude_numbers = [0.2]
wave_steepness = [50.0]
wavelength_ratios = [0.5, 1.0, 1.5, 2.0]

[numerics]
frequency_count = 16
TOML
  /usr/bin/time -v "$seasweep" sweep "$folder/sweep.toml" --out "$folder/store.h5" --overwrite --threads 2 \
    >/dev/null 2>"$folder/time.txt" || { cat "$folder/time.txt" >&2; exit 1; }
  awk -v n="$n" '/Maximum resident set size/ {rss = $NF} /Elapsed \(wall clock\)/ {wall = $NF}
    END {printf "%5d hulls  peak RSS %6.1f MiB  wall %s\n", n, rss / 1024, wall}' "$folder/time.txt"
  if [ -n "${KEEP_STORE_DIR:-}" ]; then cp "$folder/store.h5" "$KEEP_STORE_DIR/many-hulls-$n.h5"; fi
done
