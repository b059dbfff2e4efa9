#!/usr/bin/env bash
# ground_response on one process and under mpirun with 2 ranks on the same case (the quick 10 Hz box with
# the road under local time stepping, the validation truck's forces): receivers.csv byte for byte equal; a
# 2-rank run interrupted by SIGINT and resumed equals the uninterrupted one, its surface snapshots (a .vtu
# piece per rank and a .pvtu) included; a rank's failure stops the run with its error.
# Usage: ground_response_ranks.sh BIN_DIR MPIEXEC WORK_DIR
set -euo pipefail
bin=$1 mpiexec=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$bin/truck_over_bump" --out vehicle > /dev/null
args=(--forces vehicle/contact_forces.csv --fmax-hz 10 --duration-s 1.5 --receivers-m 2,8,16 --output-dt-s 0
      --absorbing-layer-m none --order 4)
"$bin/ground_response" "${args[@]}" --snapshot-every 0 --out one > one.log
"$mpiexec" -np 2 --oversubscribe "$bin/ground_response" "${args[@]}" --snapshot-every 0 --out two > two.log
grep -q "slab 1 of 2" two.log || { echo "no slab report in the 2-rank log"; exit 1; }
cmp one/receivers.csv two/receivers.csv || { echo "2 ranks differ from one process"; exit 1; }
echo "2 ranks: receivers.csv equal to the one-process run byte for byte"
# With surface snapshots: one piece per rank and a .pvtu per snapshot, listed by surface.pvd.
snap=(--snapshot-every 40)
"$mpiexec" -np 2 --oversubscribe "$bin/ground_response" "${args[@]}" "${snap[@]}" --out snaps > snaps.log
cmp one/receivers.csv snaps/receivers.csv || { echo "snapshots changed the 2-rank receivers"; exit 1; }
n_pvtu=$(ls snaps/snapshots/*.pvtu | wc -l)
[ "$n_pvtu" -gt 2 ] && [ "$(ls snaps/snapshots/*_p0.vtu | wc -l)" -eq "$n_pvtu" ] &&
  [ "$(ls snaps/snapshots/*_p1.vtu | wc -l)" -eq "$n_pvtu" ] || { echo "not one piece per rank and snapshot"; ls snaps/snapshots; exit 1; }
[ "$(grep -c '\.pvtu"' snaps/surface.pvd)" -eq "$n_pvtu" ] || { echo "surface.pvd does not list the .pvtu files"; exit 1; }
grep -q 'Source="surface_00001_p1.vtu"' snaps/snapshots/surface_00001.pvtu || { echo "a .pvtu without its pieces"; exit 1; }
echo "2 ranks: $n_pvtu surface snapshots, each a .pvtu over one piece per rank"
# Interrupted and resumed: SIGINT to mpirun (forwarded to the ranks) part-way through the stepping.
"$mpiexec" -np 2 --oversubscribe "$bin/ground_response" "${args[@]}" "${snap[@]}" --checkpoint-every-s 1000 --out cut > cut.log 2>&1 &
pid=$!
for _ in $(seq 1 600); do grep -q "^ground model: order" cut.log 2>/dev/null && break; sleep 0.05; done  # set up
sleep 0.5
kill -INT "$pid" || true
wait "$pid" && { echo "the interrupted run did not stop"; exit 1; } || true
ls cut.checkpoint/*.rank0of2.ckpt cut.checkpoint/*.rank1of2.ckpt > /dev/null || { echo "no per-rank checkpoints"; cat cut.log; exit 1; }
"$mpiexec" -np 2 --oversubscribe "$bin/ground_response" "${args[@]}" "${snap[@]}" --checkpoint-every-s 1000 --resume cut.checkpoint --out cut > resumed.log
grep -q "resumed from the checkpoint" resumed.log || { echo "the run did not resume"; cat resumed.log; exit 1; }
cmp one/receivers.csv cut/receivers.csv || { echo "the resumed 2-rank run differs"; exit 1; }
for f in snaps/surface.pvd snaps/snapshots/*; do
  cmp "$f" "cut/${f#snaps/}" || { echo "the resumed run's $f differs"; exit 1; }
done
echo "2 ranks interrupted and resumed: receivers.csv and the snapshots equal byte for byte"
# A bad option fails on every rank with the option's name, and mpirun returns non-zero.
if "$mpiexec" -np 2 --oversubscribe "$bin/ground_response" "${args[@]}" --method green --out bad > bad.log 2>&1; then
  echo "a 2-rank run of the Green's-function route did not fail"; exit 1
fi
grep -q -- "--method" bad.log || { echo "the failure does not name the option"; cat bad.log; exit 1; }
[ ! -e bad ] || { echo "the failed run left an output folder"; exit 1; }
echo "a 2-rank run with a bad option stops, naming it"
