#!/bin/bash
# Instructions executed by the render alone (callgrind, load-independent), for builds of rt:
#   bench/render-instructions.sh "A.jar B.jar ..." scene.rts...
# Each scene is rendered at 128x128 on one thread, 8 times to warm up (with -Xbatch, so the
# JIT's decisions are the same every run), then 4 times with callgrind's instrumentation on.
# The count is reproducible to about 0.05 % from run to run. RT_C1=1 keeps the per-ray code to
# C1 first, as rt does for renders of up to 4e6 rays (CompilerChoice); by default it is C2's.
# --smc-check=all-non-file: the JIT patches code it has made (a method made not entrant), which
# valgrind's default check misses on the heap (one such run died in C1's code; the counts of
# the runs that end are the same with it, 6.4949 G and 4.1962 G on the 24-deep sphere cloud).
set -e
cd "$(dirname "$0")/.."
out=$(mktemp -d)
javac -d "$out" -cp target/rt.jar bench/RenderInstructions.java
for scene in "${@:2}"; do
  for jar in $1; do
    mkfifo "$out/in"
    valgrind --tool=callgrind --smc-check=all-non-file --instr-atstart=no --callgrind-out-file="$out/cg" \
        java -Xbatch -XX:+UseSerialGC ${RT_C1:+-Drt.c1=true} -cp "$jar:$out" RenderInstructions "$scene" 128 8 4 \
        < "$out/in" > "$out/log" 2> "$out/err" &
    exec 3> "$out/in"
    until grep -q ready "$out/log" 2>/dev/null; do sleep 1; done
    pid=$(pgrep -f "callgrind-out-file=$out/cg" | head -1)
    callgrind_control -i on "$pid" > /dev/null
    echo go >&3
    until grep -q done "$out/log" 2>/dev/null; do sleep 1; done
    callgrind_control -i off "$pid" > /dev/null
    echo bye >&3
    exec 3>&-
    wait
    printf '%-40s %-28s %s instructions\n' "$jar" "$(basename "$scene")" "$(sed -n 's/.*Collected : //p' "$out/err")"
    rm -f "$out/in" "$out/cg" "$out/log" "$out/err"
  done
done
rm -rf "$out"
