#!/bin/sh
# Regenerates runtime/thesis/retuned/: Table 7.3.1's lateral controllers tuned for each speed (the
# thesis's protocol for the test), one `mpcsim tune` per spec of runtime/thesis/retune/, two at a
# time. Deterministic: every spec has its seed, so a rerun writes the same files. `mpcsim --thesis`
# reads the weights (docs/simulator.md "Table 7.3.1 retuned").
#
# Usage, from anywhere: runtime/thesis/retune.sh [MPCSIM]   (default: build/runtime/mpcsim)
#   JOBS=N runs N specs at a time (default 2).
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
mpcsim=${1:-build/runtime/mpcsim}
case $mpcsim in /*) ;; *) mpcsim=$(pwd)/$mpcsim ;; esac
if [ ! -x "$mpcsim" ]; then
  echo "retune.sh: $mpcsim is not an executable mpcsim (give its path: runtime/thesis/retune.sh BUILD/runtime/mpcsim)" >&2
  exit 1
fi
cd "$root"
mkdir -p runtime/thesis/retuned
# Each spec on one thread: the parallelism is across specs. Relative paths, so the command each
# weights file records is the same on every machine.
ls runtime/thesis/retune/*.yaml |
  xargs -P "${JOBS:-2}" -I SPEC sh -c \
    '"$0" tune "$1" -o runtime/thesis/retuned -j 1 | sed -n "s|^mpcsim tune: tuned|${1##*/}: tuned|p"' "$mpcsim" SPEC
# The search plots are not data; the weights and the search histories are.
rm -f runtime/thesis/retuned/*.history.png
echo "retune.sh: wrote $(ls runtime/thesis/retuned/*.weights.yaml | wc -l) weights files to runtime/thesis/retuned/"
