#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with; apt-get update runs only
# when something is missing.
set -euo pipefail
packages=(
  g++ cmake ninja-build pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
  glslang-tools glslang-dev
  libglfw3-dev libx11-dev libxrandr-dev libxcb1-dev libxcb-shm0-dev libglm-dev libstb-dev nlohmann-json3-dev libspng-dev libtinyexr-dev libcli11-dev
  libgtest-dev xvfb xdotool python3-matplotlib python3-yaml
  clang-14 libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
