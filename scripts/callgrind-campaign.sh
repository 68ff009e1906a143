#!/bin/bash
# Instructions per landing of the campaign path (load-independent).
# usage: scripts/callgrind-campaign.sh ELEKTRAIL_BIN REPO -> instructions per landing of the campaign path
# (examples/scenarios/small.toml, 1 thread, 160 minus 40 landings under callgrind)
B=$1; R=$2; w=$(mktemp -d)
for n in 10 40; do
  sed -e "s/^samples_per_sea_state = .*/samples_per_sea_state = $n/" -e "s/^chunk_size = .*/chunk_size = 10/" $R/examples/scenarios/small.toml > $w/s$n.toml
  valgrind --tool=callgrind --callgrind-out-file=/dev/null $B campaign $w/s$n.toml --out $w/o$n --threads 1 --quiet 2>&1 | grep "I   refs" | awk '{print $NF}' | tr -d , > $w/r$n
done
echo "campaign $(echo "($(cat $w/r40)-$(cat $w/r10))/120/1000000" | bc -l | cut -c1-6) M"
rm -rf $w
