#!/usr/bin/env bash
# Run time against error of uniform and adaptive anti-aliasing (docs/accuracy.md).
# Builds rt.jar and the benchmark (bench/java/rt/bench, profile "bench"), then runs it; extra
# arguments go to the benchmark, e.g. --size 160x160 --repeats 1. Ground truths are cached in
# bench-out/truth.
set -euo pipefail
cd "$(dirname "$0")/.."
mvn -q -B clean package -DskipTests  # clean: a -Pbench build leaves benchmark classes in target/classes
mvn -q -B -Pbench compile dependency:build-classpath -Dmdep.outputFile=target/bench.classpath
java -Djava.awt.headless=true -cp "target/classes:$(cat target/bench.classpath)" \
  rt.bench.AccuracyBenchmark "$@"
