#!/usr/bin/env bash
# Seed corpora of the fuzz targets (docs/robustness.md), into DIR/<target>/ (default
# build/fuzz/seeds): every scene of fixtures/scenes with its first patch file and its first
# picture as the parts of one input (tests/fuzz/fuzz_files.hpp), the scene's file names changed
# to the parts' names; every patch file of fixtures/; the dump descriptions of tests/fuzz/seeds
# each with words of a band's planes. The render target also gets each scene with the direct scan
# (subdivision = "scan"). The findings kept in tests/fuzz/regressions join them.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
out=${1:-build/fuzz/seeds}
sep=$'\n----8<----\n'
rm -rf "$out"
mkdir -p "$out"/{scene,patches,dump,render}

# One input of a scene: its TOML (with `extra` appended), its first patch file, its first picture.
scene_input() {
  local scene=$1 extra=$2 patches picture
  patches=$(sed -n 's/^patches *= *"\([^"]*\)".*/\1/p' "$scene" | head -1)
  picture=$(sed -n 's/^file *= *"\([^"]*\)".*/\1/p' "$scene" | head -1)
  sed -e 's/^patches *= *"[^"]*"/patches = "patches.txt"/' -e 's/^file *= *"[^"]*"/file = "picture.png"/' "$scene"
  printf '%s' "$extra"
  printf '%s' "$sep"
  cat "fixtures/scenes/$patches"
  printf '%s' "$sep"
  if [ -n "$picture" ]; then cat "fixtures/scenes/$picture"; fi
}

for scene in fixtures/scenes/*.toml; do
  name=$(basename "$scene" .toml)
  scene_input "$scene" "" > "$out/scene/$name"
  cp "$out/scene/$name" "$out/render/$name"
  if ! grep -q '^\[render\]' "$scene"; then
    scene_input "$scene" $'\n[render]\nsubdivision = "scan"\n' > "$out/render/$name-scan"
  fi
done
for patches in fixtures/*.txt; do
  cp "$patches" "$out/patches/$(basename "$patches" .txt)"
done
for description in tests/fuzz/seeds/dump/*.toml; do
  { cat "$description"; printf '%s' "$sep"; cat tests/fuzz/seeds/dump/planes-words.bin; } \
    > "$out/dump/$(basename "$description" .toml)"
done
for target in scene patches dump render; do
  [ -d "tests/fuzz/regressions/$target" ] && cp tests/fuzz/regressions/$target/* "$out/$target/" 2>/dev/null || true
done
echo "fb76: seed corpora in $out (with the kept findings): $(ls "$out"/scene | wc -l) scene inputs, $(ls "$out"/patches | wc -l) patch files, $(ls "$out"/dump | wc -l) dumps, $(ls "$out"/render | wc -l) renders"
