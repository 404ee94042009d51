#!/usr/bin/env bash
# The one set-up script of fb76. Each verb installs what is missing (Debian packages), then
# configures and builds what is out of date, then does its job:
#
#   ./fb76.sh figures [DIR]    render the paper's figures 2-10 and the plain teapot into DIR
#                              (default: out/figures) and say where they are
#   ./fb76.sh test [PRESET]    build and run every test; PRESET is release (the default),
#                              debug, asan (AddressSanitizer + UndefinedBehaviorSanitizer) or
#                              tsan (ThreadSanitizer: the tests whose code runs on several
#                              threads); the viewer's tests run under xvfb-run
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

packages=(cmake g++ make pkg-config libglm-dev libopenimageio-dev libtomlplusplus-dev libcli11-dev
          libgtest-dev libbenchmark-dev libfftw3-dev fonts-dejavu-core
          libglfw3-dev libgl-dev libimgui-dev libgl1-mesa-dri xvfb xauth)

install_missing() {
  local missing=() p
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "fb76: installing Debian packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  local preset=$1
  shift
  if [ ! -f "build/$preset/CMakeCache.txt" ]; then
    # CI treats warnings as errors; a developer's build only shows them.
    cmake --preset "$preset" -DFB76_WERROR="$([ "${CI:-}" = true ] && echo ON || echo OFF)"
  fi
  cmake --build --preset "$preset" ${1:+--target "$@"}
}

figures() {
  local out=${1:-out/figures}
  build release
  mkdir -p "$out"
  echo "fb76: rendering the paper's figures into $out"
  build/release/emu/fb76 figures --out "$out"
  echo "fb76: the figures are in $(cd "$out" && pwd)"
}

run_tests() {
  local preset=${1:-release}
  case "$preset" in release|debug|asan|tsan) ;; *) echo "fb76: unknown preset '$preset': expected release, debug, asan or tsan" >&2; exit 2 ;; esac
  if [ "$preset" = tsan ]; then
    # A data race can only show where threads run: ThreadSanitizer gets the tests labelled
    # `threads` (the viewer's window tests and the threaded units; tests/CMakeLists.txt).
    build tsan fb76 fb76_thread_tests fb76_viewer_tests
    ctest --preset tsan -j2 -L threads
  else
    build "$preset"
    ctest --preset "$preset" -j2
  fi
}

case "${1:-}" in
  figures) install_missing; shift; figures "$@" ;;
  test) install_missing; shift; run_tests "$@" ;;
  *) echo "usage: ./fb76.sh figures [DIR] | ./fb76.sh test [release|debug|asan|tsan]" >&2; exit 2 ;;
esac
