#!/usr/bin/env bash
# Installs the Debian packages of scripts/packages.txt (as root, or through sudo), then configures
# and builds KeyScope in build/. Safe to run again: it installs only what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

mapfile -t packages < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' scripts/packages.txt)
# Installed: dpkg has the package, or an installed package provides it (nodesource's nodejs
# provides npm and conflicts with Debian's: asking apt for npm there would replace that nodejs).
# (Each listing is read whole before grep looks at it: with pipefail, grep -q leaving early would
# fail the pipeline by SIGPIPE.)
provided=$(dpkg-query -W -f='${Status}|${Provides}\n' 2>/dev/null | grep '^install ok installed|' || true)
installed() {
  local status
  status=$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null || true)
  [[ $status == "install ok installed" ]] && return 0
  grep -Eq "(\||, )$1( \(|,|\$)" <<<"$provided"
}
missing=()
for p in "${packages[@]}"; do
  installed "$p" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "setup: installing ${missing[*]}"
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The glTF export's outside checks (tests/gltf): the Khronos validator and three.js, the versions
# tests/gltf/js/package-lock.json pins, into tests/gltf/js/node_modules (git ignores it).
npm ci --prefix tests/gltf/js --no-audit --no-fund

build_dir=${KEYSCOPE_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release ${KEYSCOPE_CMAKE_ARGS:-}
cmake --build "$build_dir" --parallel "$(nproc)"
