#!/usr/bin/env bash
# The whole-run case under mpirun: `validation --direct` on one process and on 2 ranks (the ground stage's
# slabs; rank 0 runs the vehicle step and the post-processing and writes every file) give the same
# receivers.csv and ppv.csv byte for byte, and the same files; the Green's-function route and sensitivity
# are refused on several processes, naming what to change, before anything is written.
# Usage: validation_ranks.sh BIN_DIR MPIEXEC WORK_DIR
set -euo pipefail
bin=$1 mpiexec=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
quick=(--set ground.fmax_hz=10 --set ground.duration_s=1.5 --set ground.absorbing_layer_m=none --set ground.order=4)
"$bin/validation" --direct "${quick[@]}" --out one > one.log
"$mpiexec" -np 2 --oversubscribe "$bin/validation" "${quick[@]}" --out two > two.log
grep -q "2 MPI ranks" two.log || { echo "no ranks line in the 2-rank log"; cat two.log; exit 1; }
for f in ground/receivers.csv post/ppv.csv; do
  cmp "one/$f" "two/$f" || { echo "2 ranks: $f differs from the one-process run"; exit 1; }
done
# The same files, snapshots as one .pvtu over a piece per rank where one process writes a .vtu.
list() { (cd "$1" && find . -type f | sed -E '/_p[0-9]+\.vtu$/d; s/\.pvtu$/.vtu/' | sort); }
[ "$(ls two/ground/snapshots/*_p1.vtu | wc -l)" -eq "$(ls two/ground/snapshots/*.pvtu | wc -l)" ] ||
  { echo "not one piece per rank and snapshot"; exit 1; }
diff <(list one) <(list two) || { echo "2 ranks wrote other files"; exit 1; }
echo "validation on 2 ranks: receivers.csv and ppv.csv equal to the one-process run byte for byte"
printf '[ground]\nmethod = "green"\n' > green.toml
if "$mpiexec" -np 2 --oversubscribe "$bin/validation" --case green.toml "${quick[@]}" --out green > green.log 2>&1; then
  echo "validation with the Green's-function route ran on 2 ranks"; exit 1
fi
grep -q "green.toml:2" green.log && grep -q "ground.method" green.log || { echo "the refusal does not name the key"; cat green.log; exit 1; }
if "$mpiexec" -np 2 --oversubscribe "$bin/sensitivity" "${quick[@]}" --out sens > sens.log 2>&1; then
  echo "sensitivity ran on 2 ranks"; exit 1
fi
grep -q -- "--slurm" sens.log || { echo "the refusal does not say what to use"; cat sens.log; exit 1; }
[ ! -e green ] && [ ! -e sens ] || { echo "a refused run left an output folder"; exit 1; }
echo "the Green's-function route and sensitivity are refused on 2 ranks"
