#!/usr/bin/env bash
# ridersim set-up: install the Debian packages it needs, build it (Release), then
#   ./setup.sh run [SCENARIO] -- run the main job (the default scenario)
#   ./setup.sh test           -- run the whole test suite
# Safe to run again: it installs only what is missing and rebuilds only what changed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

packages=(
  build-essential cmake ninja-build pkg-config
  libsimbody-dev libeigen3-dev libyaml-cpp-dev libosmesa6-dev libpng-dev
  libgtest-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  gnuplot-nox
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "ridersim needs these Debian packages:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
    echo "Run that line, then this script again." >&2
    exit 1
  fi
  echo "Installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  cmake --preset release >/dev/null
  cmake --build --preset release
}

mode="${1:-run}"
case "$mode" in
  run)
    install_missing
    build
    shift || true
    ./build/release/src/cli/ridersim design "$@"
    ;;
  test)
    install_missing
    build
    ctest --preset release
    ;;
  *)
    echo "usage: ./setup.sh run | ./setup.sh test" >&2
    exit 2
    ;;
esac
