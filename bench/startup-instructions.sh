#!/bin/bash
# Instructions of a whole cold run (callgrind, every thread: the launcher, main, the JIT's
# compilers, GC), for builds of rt and for the JVM floor: the load-independent view of
# bench/startup.py's wall and CPU figures.
#   bench/startup-instructions.sh "A.jar B.jar ..." [SCENE.rts ...]   (default: the empty scene)
# Prints per command: all threads, and the main thread alone (the one the wall clock waits
# for). Under valgrind the threads take turns, so the JIT compiles at other moments than on
# two free cores: compare builds on the same scene, not with wall-clock figures.
set -e
cd "$(dirname "$0")/.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mkdir -p bench-out
printf 'vv 0 0 4 0 0 -1\ncc 0\n' > bench-out/empty.rts
javac -d bench-out ../shared/tools/JvmFloor.java 2>/dev/null || javac -d bench-out "$(dirname "$0")/../../shared/tools/JvmFloor.java"
scenes=("${@:2}")
[ ${#scenes[@]} -gt 0 ] || scenes=(bench-out/empty.rts)
count() { # command...; prints "all main"
  valgrind --tool=callgrind --separate-threads=yes --callgrind-out-file="$out/cg" "$@" > /dev/null 2> "$out/err" < /dev/null
  all=$(sed -n 's/.*Collected : //p' "$out/err")
  main=$(sed -n 's/^summary: //p' "$out/cg-02")
  rm -f "$out"/cg-*
  printf '%14s %14s' "$all" "$main"
}
printf '%-60s %14s %14s\n' command 'all threads' 'main thread'
printf '%-60s %s\n' "JVM floor (java -cp bench-out JvmFloor)" "$(count java -cp bench-out JvmFloor)"
for scene in "${scenes[@]}"; do
  for jar in $1; do
    printf '%-60s %s\n' "$(basename "$jar") $(basename "$scene")" "$(count java -jar "$jar" -o "$out/x.png" "$scene")"
  done
done
