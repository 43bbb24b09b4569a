#!/usr/bin/env bash
# Do two builds of rt render the same pictures and say the same things?
#
#   scripts/same-pixels.sh BEFORE.jar AFTER.jar [SCENE.rts | DIR]...
#
# Renders every scene (default: scenes/**/*.rts, ../shared/reference/*.rts where it exists,
# and a few generated ones: a tessellated sphere, a checkerboard, instances, and every OBJ of
# ../shared/models staged) with both jars in each mode below, and compares the decoded pixels
# (AFTER's own `compare --max 0`, so a changed PNG encoder is no difference), standard error
# and the exit status. Prints one line per difference and a summary; exits 1 if any.
# A speed-up must leave this silent (DEVELOPERS.md: "a speed-up keeps every pixel and every
# message"). RT_MODES overrides the modes (one per line).
set -uo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { sed -n '2,13p' "$0"; exit 2; }
a=$(realpath "$1") b=$(realpath "$2")
shift 2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

scenes=()
if [ $# -gt 0 ]; then
  for s in "$@"; do
    if [ -d "$s" ]; then scenes+=("$s"/*.rts); else scenes+=("$s"); fi
  done
else
  scenes+=(scenes/*.rts scenes/*/*.rts)
  [ -d ../shared/reference ] && scenes+=(../shared/reference/*.rts)
  gen=$out/gen
  mkdir -p "$gen"
  java -cp "$a" rt.tools.Generate sphere 20000 > "$gen/sphere.rts"
  java -cp "$a" rt.tools.Generate checkerboard 40 > "$gen/checkerboard.rts"
  java -cp "$a" rt.tools.Generate instances 6 2000 > "$gen/instances.rts"
  java -cp "$a" rt.tools.Generate spheres 300 > "$gen/spheres.rts"
  if [ -d ../shared/models ]; then
    for m in ../shared/models/*.obj; do
      java -cp "$a" rt.tools.Generate obj --stage "$m" > "$gen/staged-$(basename "$m" .obj).rts" 2>/dev/null
    done
  fi
  scenes+=("$gen"/*.rts)
fi

if [ -n "${RT_MODES:-}" ]; then
  mapfile -t modes <<< "$RT_MODES"
else
  modes=("" "--precise" "--spp 4" "--precise --spp 4" "--adaptive --spp 16" "--threads 1" "--size 300x200")
fi

renders=0 differ=0
for s in "${scenes[@]}"; do
  [ -f "$s" ] || continue
  extra=()
  args_file="${s%.rts}.args"
  [ -f "$args_file" ] && read -r -a extra < "$args_file"
  for mode in "${modes[@]}"; do
    read -r -a m <<< "$mode"
    java -jar "$a" "${extra[@]}" "${m[@]}" -o "$out/a.png" "$s" 2> "$out/a.err"; ea=$?
    java -jar "$b" "${extra[@]}" "${m[@]}" -o "$out/b.png" "$s" 2> "$out/b.err"; eb=$?
    renders=$((renders + 1))
    what=()
    [ "$ea" = "$eb" ] || what+=("exit $ea -> $eb")
    cmp -s "$out/a.err" "$out/b.err" || what+=("messages differ")
    if [ -f "$out/a.png" ] && [ -f "$out/b.png" ]; then
      java -jar "$b" compare --max 0 "$out/a.png" "$out/b.png" > "$out/cmp" 2>&1 || what+=("pixels: $(head -1 "$out/cmp")")
    elif [ -f "$out/a.png" ] || [ -f "$out/b.png" ]; then
      what+=("only one wrote an image")
    fi
    if [ ${#what[@]} -gt 0 ]; then
      differ=$((differ + 1))
      echo "DIFFERS $s [$mode]: ${what[*]}"
    fi
    rm -f "$out/a.png" "$out/b.png"
  done
done
echo "$renders renders ($(( ${#scenes[@]} )) scenes x ${#modes[@]} modes): $differ differ"
[ "$differ" = 0 ]
