#!/usr/bin/env bash
# ridersim set-up: install the Debian packages it needs, build it (Release), then
#   ./setup.sh run [SCENARIO] [run options]  -- run the main job (default: scenario D, the panic crouch)
#   ./setup.sh test                          -- run everything CI runs: the loaders' fuzzers (briefly),
#                                               the test suite under ASan + UBSan, then the test suite
#                                               in Release
# Safe to run again: it installs only what is missing and rebuilds only what changed.
# FUZZ_SECONDS (default 3) sets how long each loader is fuzzed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

packages=(
  build-essential cmake ninja-build pkg-config
  libsimbody-dev libeigen3-dev libyaml-cpp-dev libosmesa6-dev libpng-dev
  libgtest-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  gnuplot-nox ffmpeg clang libclang-rt-14-dev
  libopenmpi-dev openmpi-bin
  libjs-three                       # three.js, inlined into report.html for the 3D replay
  pybind11-dev python3-pybind11 python3-numpy python3-pandas python3-matplotlib   # the Python package
)
# Only for `./setup.sh test`: the browser the report tests open pages in, and pytest.
test_packages=(chromium python3-pytest)

# install_missing PACKAGE...: installs those of them that are missing.
install_missing() {
  local missing=()
  for p in "$@"; do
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
  install_python_path
}

# `import ridersim` for Debian's /usr/bin/python3: a .pth file in its site-packages naming the
# build's package folder (build/release/python; src/python/README.md). As root, the machine's
# site-packages (/usr/local/lib/python3.*/dist-packages), else the user's (python3 -m site --user-site).
install_python_path() {
  local site
  if [ "$(id -u)" -eq 0 ]; then
    site="$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')"
  else
    site="$(/usr/bin/python3 -m site --user-site)"
  fi
  mkdir -p "$site"
  printf '%s\n' "$PWD/build/release/python" > "$site/ridersim.pth"
}

stage() { printf '\n=== %s\n' "$*"; }

mode="${1:-run}"
case "$mode" in
  run)
    install_missing "${packages[@]}"
    build
    shift || true
    scenario="scenarios/D-panic-crouch-safety.yaml"
    if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then scenario="$1"; shift; fi
    ./build/release/src/cli/ridersim run "$scenario" "$@"
    ;;
  test)
    install_missing "${packages[@]}" "${test_packages[@]}"
    build
    stage "sanitizer build (clang, ASan + UBSan): the test suite and the loaders' fuzzers"
    cmake --preset sanitize >/dev/null
    cmake --build --preset sanitize
    stage "fuzzing every file loader (${FUZZ_SECONDS:-3} s each)"
    FUZZ_SECONDS="${FUZZ_SECONDS:-3}" tests/fuzz/run.sh build/sanitize
    stage "test suite under AddressSanitizer + UndefinedBehaviorSanitizer"
    ctest --preset sanitize
    stage "test suite (Release)"
    ctest --preset release
    ;;
  *)
    echo "usage: ./setup.sh run | ./setup.sh test" >&2
    exit 2
    ;;
esac
