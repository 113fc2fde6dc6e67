#!/usr/bin/env bash
# recur's two set-up commands (README "Quick start"):
#   tools/quickstart.sh main   install what is missing, build, run `recur synth` on the school example
#   tools/quickstart.sh test   install what is missing, build, run every test
# Everything comes from Debian packages; nothing is downloaded at build time.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake ninja-build g++ python3 libcli11-dev libfmt-dev nlohmann-json3-dev libyaml-cpp-dev
          libgtest-dev libgmock-dev libgmp-dev libbenchmark-dev cppcheck clang libclang-rt-14-dev graphviz gnuplot-nox libtbb-dev
          coinor-libcbc-dev pkg-config python3-icalendar
          chromium)  # chromium: only the report page test, which is skipped without it

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "quickstart: installing ${missing[*]}" >&2
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -q >&2
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${missing[@]}" >&2
  fi
}

build() {
  cmake --preset release >/dev/null
  cmake --build --preset release -j "$(nproc)"
}

case "${1:-}" in
  main)
    install_missing
    build
    ./build/release/src/cli/recur synth examples/school-one-robot.yaml --out out/school-one-robot
    ;;
  test)
    install_missing
    build
    ctest --preset release
    ;;
  *)
    echo "usage: tools/quickstart.sh main|test" >&2
    exit 2
    ;;
esac
