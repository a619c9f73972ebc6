#!/usr/bin/env bash
# Interleaved A/B timing of two builds of the pipeline bench, for machines whose speed drifts
# between sittings (a shared physical core): ROUNDS short runs of each, alternating A, B, A, B …,
# then the quartiles of each one's M samples/s. Compare the two only within one call.
#
#   bench/interleave.sh ROUNDS BIN_A BIN_B [bench arguments, e.g. --hours 0.1 --repeat 1]
#
# BIN_A, BIN_B: target/release/deps/pipeline-<hash> of the two builds (for example one built with
# CARGO_TARGET_DIR=/tmp/other cargo bench --no-run --bench pipeline).
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,9p' "$0" >&2
  exit 2
fi
rounds=$1 a=$2 b=$3
shift 3
for x in "$a" "$b"; do
  [ -x "$x" ] || { echo "interleave.sh: not an executable: $x" >&2; exit 2; }
done
rates() { "$1" "${@:2}" 2>&1 | grep -o '= [0-9.]* M samples' | grep -o '[0-9.]*' || true; }
for _ in $(seq "$rounds"); do
  rates "$a" "$@" | sed 's/^/A /'
  rates "$b" "$@" | sed 's/^/B /'
done | sort -k1,1 -k2,2n | awk '
  { v[$1, ++n[$1]] = $2 }
  END {
    for (k = 0; k < 2; k++) {
      id = k ? "B" : "A"; m = n[id]
      if (!m) { print id ": no figures (does the binary run?)"; continue }
      q3 = int(3 * m / 4); if (q3 < 1) q3 = 1
      printf "%s: %d runs, M samples/s: p25 %s  median %s  p75 %s  best %s\n", id, m,
        v[id, int(m / 4) + 1], v[id, int((m + 1) / 2)], v[id, q3], v[id, m]
    }
  }'
