#!/usr/bin/env bash
# Installs the Debian packages stylevo needs; does nothing when all of them are present.
set -euo pipefail
packages=(build-essential cmake pkg-config ccache
  libeigen3-dev libopenmesh-dev libtinygltf-dev nlohmann-json3-dev
  libglfw3-dev libglm-dev libimgui-dev libstb-dev libgl-dev libgl1-mesa-dri
  libcli11-dev libcgal-dev libpolyclipping-dev libcairo2-dev
  libgtest-dev libgmock-dev libbenchmark-dev python3-ezdxf librsvg2-bin poppler-utils
  xvfb xauth)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
