#!/bin/sh
# The images of docs/authoring.md, each from a command of the walkthrough:
#
#     tools/authoring_images.sh [BUILD_DIR] [OUT_DIR]
#
# BUILD_DIR (default build/release) holds ryanrender and tools/make_character; OUT_DIR
# (default docs/images) gets authoring-*.png. The character is generated afresh
# (tools/make_character.cpp) and the shots are scenes/character/*.yaml, run beside it, so the
# images are what a user running the same commands sees. tests/e2e/authoring_test.cpp runs
# this script into a scratch folder and checks each image. Needs oiiotool (the strip of step 5).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
out=${2:-$root/docs/images}
ryan="$build/ryanrender"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

"$build/tools/make_character" "$work/character.glb"
cp "$root"/scenes/character/*.yaml "$work/"

# Step 1: the bare model, no shot: framed from its front, lit by the default rig.
"$ryan" "$work/character.glb" -o "$work/1" --format png --resolution 480x360 --spp 16 -q
cp "$work/1/character.0001.png" "$out/authoring-1-first-look.png"

# Step 2: inspect (text, not an image), then the boss camera of shot.yaml.
"$ryan" inspect "$work/character.glb" > "$work/inspect.txt"
"$ryan" "$work/shot.yaml" -o "$work/2" -q
cp "$work/2/shot.0001.png" "$out/authoring-2-boss.png"

# Step 3: the orbit lackey on the head joint, the overview of its cameras, where it acts.
"$ryan" "$work/face.yaml" -o "$work/3" -q
cp "$work/3/face.0001.png" "$out/authoring-3-face.png"
"$ryan" "$work/face.yaml" -o "$work/3o" --view overview -q
cp "$work/3o/face.0001.png" "$out/authoring-3-overview.png"
"$ryan" "$work/face.yaml" -o "$work/3w" --view weights -q
cp "$work/3w/face.0001.png" "$out/authoring-3-weights.png"

# Step 4: a lackey aimed by hand moves the head off the neck; a position constraint pins it.
"$ryan" "$work/aimed.yaml" -o "$work/4a" -q
cp "$work/4a/aimed.0001.png" "$out/authoring-4-aimed.png"
"$ryan" "$work/pinned.yaml" -o "$work/4p" -q
cp "$work/4p/pinned.0001.png" "$out/authoring-4-pinned.png"

# Step 5: the keyed gain, frames 1, 12 and 24 side by side.
"$ryan" "$work/keyed.yaml" -o "$work/5" --frames 1,12,24 -q
oiiotool "$work/5/keyed.0001.png" "$work/5/keyed.0012.png" "$work/5/keyed.0024.png" \
  --mosaic 3x1 -o "$out/authoring-5-keyed.png"
echo "authoring images written to $out"
