#!/bin/sh
# The whole job of issue #17, timed: Wigley I with 42 stations x 33 offsets and sectional mass
# (configs/hulls/wigley-1-42-loads.toml, from scripts/python/make_hulls.py) written as an SMP deck by
# `seasweep convert`, then `seasweep run DECK --threads 2` (30 wavelengths x 7 headings x 3 Froude
# numbers, loads at every cut) timed by `seasweep bench --kind job`: wall and CPU, median of 3.
# `seasweep bench configs/sweeps/91-job.toml --job configs/decks/wigley-1-42-loads.dck` gives it with
# the cell, table and condition figures.
# Run from a Release build: bench/job_bench.sh [path/to/seasweep]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
seasweep=${1:-$root/build/apps/seasweep/seasweep}
folder=$(mktemp -d)
trap 'rm -rf "$folder"' EXIT
"$seasweep" convert "$root/configs/hulls/wigley-1-42-loads.toml" --to deck --out "$folder/wigley-1-42-loads.dck"
"$seasweep" bench "$root/configs/sweeps/91-job.toml" --kind job --job "$folder/wigley-1-42-loads.dck" --threads 2 --repeats 3
