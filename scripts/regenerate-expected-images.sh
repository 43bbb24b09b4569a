#!/usr/bin/env bash
# Re-renders every scenes/NAME.rts (options from scenes/NAME.args) into expected-images/NAME.png.
# The golden-image test compares against these files; run this only when a change of the
# pictures is intended, look at every changed image, and commit them with the reason.
set -euo pipefail
cd "$(dirname "$0")/.."
mvn -q -B package -DskipTests
mkdir -p expected-images
for scene in scenes/*.rts; do
  name=$(basename "$scene" .rts)
  args=()
  if [ -f "scenes/$name.args" ]; then read -r -a args < "scenes/$name.args"; fi
  java -jar target/rt.jar "${args[@]}" -o "expected-images/$name.png" "$scene" 2>/dev/null
  echo "expected-images/$name.png"
done
