#!/usr/bin/env bash
# Installs the Debian 12 packages ryanrender builds with, only those missing.
# Idempotent: a second run installs nothing and takes about a second.
set -euo pipefail

packages=(
  g++ cmake ninja-build
  libembree-dev libtbb-dev
  libopenimageio-dev openimageio-tools libopenexr-dev libimath-dev libopencolorio-dev
  libglm-dev libtinygltf-dev libstb-dev nlohmann-json3-dev libosd-dev libyaml-cpp-dev libyaml-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libfmt-dev libeigen3-dev
  python3 python3-venv clang-format
  # The Blender add-on's tests (tests/blender/): Blender, numpy for its glTF exporter,
  # pytest for the add-on's plain-Python parts.
  blender python3-numpy python3-pytest
  # Previews and packaging (docs/preview.md, README "Install"): the MP4 encoder and its
  # ffprobe, the font contact_sheet.py --labels draws with, the man page generator.
  ffmpeg fonts-dejavu-core help2man
  # The fuzz preset (./dev fuzz; ./dev test runs it): clang's libFuzzer and OpenMP.
  clang-14 libclang-rt-14-dev libomp-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
