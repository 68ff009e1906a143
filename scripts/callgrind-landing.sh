#!/bin/bash
# Instructions per landing of one bench scenario (load-independent): (n 40 − n 10) / 30.
# usage: scripts/callgrind-landing.sh BENCH_BIN NAME -> instructions per landing (n40 - n10)/30
B=$1; N=$2
a=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null $B --quick --no-error --n 10 --only $N 2>&1 | grep "I   refs" | awk '{print $NF}' | tr -d ,)
b=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null $B --quick --no-error --n 40 --only $N 2>&1 | grep "I   refs" | awk '{print $NF}' | tr -d ,)
echo "$N $(echo "($b-$a)/30/1000000" | bc -l | cut -c1-6) M"
