#!/bin/sh
# Usage: tools/keep_results.sh SRC DEST
# Copies what `aprl report` reads of every complete run folder under SRC (config.toml, metrics.csv,
# summary.json, limits.csv, shrinks.csv and eval/) to the same relative place under DEST, without the
# checkpoints and weights, so that results can be committed and their report rebuilt from the copy:
#   tools/keep_results.sh sweeps/crossq_flat_40k docs/results/learners/runs/crossq_flat_40k
# A run without summary.json (not finished) is skipped and named.
set -eu
if [ $# -ne 2 ] || [ ! -d "$1" ]; then
  echo "usage: tools/keep_results.sh SRC DEST (SRC: a run or sweep folder)" >&2
  exit 2
fi
src=$1
dest=$2
find "$src" -name config.toml -not -path '*/checkpoints/*' -not -path '*/final/*' | sort | while read -r config; do
  run=$(dirname "$config")
  rel=${run#"$src"}
  rel=${rel#/}
  if [ ! -f "$run/summary.json" ]; then
    echo "skipped $run: not finished (no summary.json)" >&2
    continue
  fi
  mkdir -p "$dest/$rel"
  for f in config.toml metrics.csv summary.json limits.csv shrinks.csv; do
    if [ -f "$run/$f" ]; then cp "$run/$f" "$dest/$rel/$f"; fi
  done
  if [ -d "$run/eval" ]; then cp -r "$run/eval" "$dest/$rel/"; fi
  echo "kept $run -> $dest/$rel"
done
