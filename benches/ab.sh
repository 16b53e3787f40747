#!/usr/bin/env bash
# Side by side: the frame times of two or more builds of `xtask`, alternated.
#
#   benches/ab.sh ROUNDS FRAMES "SCENE..." XTASK_A XTASK_B [XTASK_C...]
#
# For each bench scene (benches/scenes/SCENE.toml, or SCENEDIR/SCENE.toml) and each of
# ROUNDS rounds, every binary runs `render SCENE --time FRAMES` once, the order rotated
# from round to round, so that all see the same spells of this noisy machine. It prints,
# per scene and binary, the fastest and the median ms/frame, and for every binary after
# the first the median of the per-round ratios to the first: the figure the README
# quotes as "ratio" (below 1: faster than the first).
#
# Example: two builds of xtask copied aside, then
#   benches/ab.sh 8 40 "eight-lights phong-spot" /tmp/xtask-before /tmp/xtask-after
set -euo pipefail
if [ $# -lt 5 ]; then
  sed -n 2,13p "$0" >&2
  exit 2
fi
rounds=$1 frames=$2 scenes=$3
shift 3
bins=("$@")
dir=${SCENEDIR:-$(cd "$(dirname "$0")" && pwd)/scenes}
out=$(mktemp)
trap 'rm -f "$out"' EXIT
n=${#bins[@]}
for s in $scenes; do
  for r in $(seq "$rounds"); do
    for k in $(seq 0 $((n - 1))); do
      i=$(((k + r) % n))
      png=$(mktemp --suffix=.png)
      t=$("${bins[$i]}" render "$dir/$s.toml" -o "$png" --time "$frames" 2>&1 |
        grep -o '[0-9.]* ms/frame' | cut -d' ' -f1)
      rm -f "$png"
      echo "$s $r $i $t" >>"$out"
    done
  done
done
python3 - "$out" "${bins[@]}" <<'PY'
import collections, os, statistics as st, sys
path, bins = sys.argv[1], sys.argv[2:]
d = collections.defaultdict(dict)
for line in open(path):
    s, r, i, t = line.split()
    d[(s, int(r))][int(i)] = float(t)
for s in sorted({k[0] for k in d}):
    rows = [v for k, v in d.items() if k[0] == s]
    parts = []
    for i, b in enumerate(bins):
        xs = [v[i] for v in rows]
        part = f"{os.path.basename(b)} {min(xs):.2f}/{st.median(xs):.2f}"
        if i:
            part += f" ratio {st.median([v[i] / v[0] for v in rows]):.3f}"
        parts.append(part)
    print(s, " | ".join(parts))
PY
