#!/usr/bin/env bash
# Installs every Debian package multimat needs to build, test, benchmark and fuzz.
# Idempotent: packages already present are skipped; nothing is downloaded outside Debian's archive.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git python3 ccache
  clang libclang-rt-14-dev clang-format
  libyaml-cpp-dev libpugixml-dev nlohmann-json3-dev
  libpng-dev zlib1g-dev libopenexr-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcairo2-dev libfreetype-dev libgraphviz-dev fonts-dejavu-core
  libcpp-httplib-dev libssl-dev libbrotli-dev python3-lark
  libnlopt-dev python3-pil
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
