#!/bin/sh
# Reproduces the tables of docs/performance.md: builds rt.jar, generates the scenes into
# bench-out/, and prints markdown tables. Options after the first are passed to bench/suite.py.
#   bench/run-suite.sh            scene table, POV-Ray comparison, staged real models, thread scaling, heap check
#   bench/run-suite.sh suite      only the scene table (also: povray, models, scaling, xmx; --runs N)
set -e
cd "$(dirname "$0")/.."
mvn -q -B clean package -DskipTests  # clean: a -Pbench build leaves benchmark classes in target/classes
if [ $# -gt 0 ]; then exec python3 bench/suite.py "$@"; fi
date -u; uname -srm; nproc; java -version 2>&1 | head -1
python3 bench/suite.py suite
python3 bench/suite.py povray
python3 bench/suite.py models
python3 bench/suite.py scaling
python3 bench/suite.py xmx
