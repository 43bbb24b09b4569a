#!/usr/bin/env bash
# Re-renders every scenes/[SUB/]NAME.rts (options from scenes/[SUB/]NAME.args) into
# expected-images/[SUB/]NAME.png: the project's own scenes, and scenes/course/ (the course
# suite, whose images ReferenceConformanceTest proves equal to the course's renders).
# The golden-image test compares against these files; run this only when a change of the
# pictures is intended, look at every changed image, and commit them with the reason.
set -euo pipefail
cd "$(dirname "$0")/.."
mvn -q -B package -DskipTests
for scene in scenes/*.rts scenes/*/*.rts; do
  rel=${scene#scenes/}
  name=${rel%.rts}
  args=()
  if [ -f "scenes/$name.args" ]; then read -r -a args < "scenes/$name.args"; fi
  mkdir -p "$(dirname "expected-images/$name.png")"
  java -jar target/rt.jar "${args[@]}" -o "expected-images/$name.png" "$scene" 2>/dev/null
  echo "expected-images/$name.png"
done
