#!/bin/sh
# Builds the JMH micro-benchmarks (profile "bench", bench/java/rt/accel) and runs them.
#   bench/run-jmh.sh                 all: single tests, threshold crossover, mesh traversal
#   bench/run-jmh.sh ARGS...         passed to JMH (e.g. IntersectionBench -f 1)
set -e
cd "$(dirname "$0")/.."
mvn -q -B -Pbench compile dependency:build-classpath -Dmdep.outputFile=target/bench.classpath
CP="target/classes:$(cat target/bench.classpath)"
if [ $# -gt 0 ]; then exec java -cp "$CP" org.openjdk.jmh.Main "$@"; fi
java -cp "$CP" org.openjdk.jmh.Main IntersectionBench
# linear search against the BVH for a few spheres: where the curves cross is BVH_THRESHOLD
java -cp "$CP" org.openjdk.jmh.Main TraversalBench -p kind=spheres -p n=2,4,8,16,32 -p search=bvh,linear
java -cp "$CP" org.openjdk.jmh.Main TraversalBench -p kind=mesh -p n=1000,100000 -p search=bvh
