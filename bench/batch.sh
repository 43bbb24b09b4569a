#!/usr/bin/env bash
# Batch rendering against separate runs: the nine course scenes rendered by one process
# (--output-dir) and by nine processes, one after the other. The two are interleaved
# (batch, separate, batch, ...) so that machine load falls on both alike. Prints each
# round's wall-clock and CPU (user + system) seconds, then the medians and their ratios;
# on a shared machine the CPU ratio is the steadier figure.
#   bench/batch.sh [ROUNDS]     (default 7; builds target/rt.jar first)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-7}
mvn -q -B package -DskipTests
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export RT_OUT=$out
timed() { /usr/bin/time -f "%e %U %S" -o "$out/time" "$@"; awk '{printf "%.2f %.2f", $1, $2 + $3}' "$out/time"; }
bw=() bc=() sw=() sc=()
for r in $(seq "$rounds"); do
  read -r w c < <(timed java -jar target/rt.jar --output-dir "$out/batch" scenes/course/*.rts; echo)
  bw+=("$w") bc+=("$c")
  read -r w2 c2 < <(timed sh -c 'for s in scenes/course/*.rts; do java -jar target/rt.jar -o "$RT_OUT/$(basename "$s" .rts).png" "$s"; done'; echo)
  sw+=("$w2") sc+=("$c2")
  echo "round $r: batch ${w} s wall, ${c} s CPU;  9 separate runs ${w2} s wall, ${c2} s CPU"
done
for s in scenes/course/*.rts; do cmp "$out/batch/$(basename "$s" .rts).png" "$out/$(basename "$s" .rts).png"; done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }
mbw=$(median "${bw[@]}") msw=$(median "${sw[@]}") mbc=$(median "${bc[@]}") msc=$(median "${sc[@]}")
echo "median wall: batch $mbw s, separate $msw s, ratio $(ratio "$mbw" "$msw")"
echo "median CPU:  batch $mbc s, separate $msc s, ratio $(ratio "$mbc" "$msc")"
echo "(every batch image byte-identical to its separate run; load average: $(cut -d' ' -f1-3 /proc/loadavg))"
