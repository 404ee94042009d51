#!/usr/bin/env bash
# The one set-up script of fb76. Each verb installs what is missing (Debian packages), then
# configures and builds what is out of date, then does its job:
#
#   ./fb76.sh figures [DIR]    render the paper's figures 2-10 and the plain teapot into DIR
#                              (relative to where it is run; default: out/figures in the
#                              checkout) and say where they are
#   ./fb76.sh test [PRESET]    build and run every test; PRESET is release (the default),
#                              debug, asan (clang's AddressSanitizer + UndefinedBehaviorSanitizer)
#                              or tsan (clang's ThreadSanitizer: the tests whose code runs on
#                              several threads); the viewer's tests each get an Xvfb of their own
#   ./fb76.sh fuzz [SECONDS [JOBS]]
#                              build the libFuzzer targets of the readers (in the asan preset's
#                              build, which compiles everything for them) and run each for SECONDS
#                              (default 60) or 10^6 inputs, whichever comes first, JOBS at a time
#                              (default 1), niced, from the seeds of
#                              fixtures/ and the corpus of earlier runs (build/fuzz/corpus); what a
#                              target finds is kept in build/fuzz/findings/TARGET
#                              (docs/robustness.md)
set -euo pipefail
caller=$PWD  # a DIR the user names is theirs: relative to where they ran the script
cd "$(dirname "${BASH_SOURCE[0]}")"

packages=(cmake g++ make pkg-config libglm-dev libopenimageio-dev libtomlplusplus-dev libcli11-dev
          libpng-dev libgtest-dev libbenchmark-dev libfftw3-dev fonts-dejavu-core
          libglfw3-dev libgl-dev libimgui-dev libgl1-mesa-dri xvfb xauth)
# Only the sanitizer presets and the fuzz verb need these: Debian's clang 14 with its libFuzzer
# and sanitizer runtimes (clang compiles a sanitized build about three times as fast as g++).
clang_packages=(clang libclang-rt-14-dev)

install_missing() {
  local missing=() p
  for p in "${packages[@]}" "$@"; do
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
  local out=out/figures
  if [ $# -gt 0 ]; then
    out=$1
    case "$out" in /*) ;; *) out="$caller/$out" ;; esac
  fi
  build release
  mkdir -p "$out"
  echo "fb76: rendering the paper's figures into $out"
  build/release/emu/fb76 figures --out "$out"
  echo "fb76: the figures are in $(cd "$out" && pwd)"
}

# Each verb's arguments are checked before anything is installed or built.
check_preset() {
  case "$1" in release|debug|asan|tsan) ;; *) echo "fb76: unknown preset '$1': expected release, debug, asan or tsan" >&2; exit 2 ;; esac
}

check_fuzz_arguments() {
  case "$1" in ''|*[!0-9]*|0) echo "fb76: fuzz SECONDS: expected a whole number of seconds above 0, not '$1'" >&2; exit 2 ;; esac
  case "$2" in ''|*[!0-9]*|0) echo "fb76: fuzz JOBS: expected a whole number of targets at a time above 0, not '$2'" >&2; exit 2 ;; esac
}

run_tests() {
  local preset=${1:-release}  # checked before anything was installed (below)
  if [ "$preset" = tsan ]; then
    # A data race can only show where threads run: ThreadSanitizer gets the tests labelled
    # `threads` (the viewer's window tests and the threaded units; tests/CMakeLists.txt).
    build tsan fb76 fb76_thread_tests fb76_viewer_tests
    ctest --preset tsan -j2 -L threads
  elif [ "$preset" = asan ]; then
    # The sanitizers look for memory errors and undefined behaviour in the code the tests reach.
    # Four long tests (13 to 32 s each under AddressSanitizer) reach nothing the rest do not: the
    # texture-aliasing measurement on two patterns (the filters, which the texture-filter tests
    # cover), fidelity's quick run (the clock and the plot, covered by their own tests) and the
    # address map swept over whole dumps (covered by the console's other tests). The release run
    # keeps them; leaving them out keeps CI within its time.
    build asan
    ctest --preset asan -j2 -E '^(Patterns/TextureAliasing\.|FidelityCli\.QuickRunWritesThePlotAndTheTables$|ConsoleCli\.MeaningsAgreeWithTheAddressMapInBothLayouts$)'
  else
    build "$preset"
    ctest --preset "$preset" -j2
  fi
}

fuzz_targets=(scene patches dump render)

fuzz() {
  local seconds=${1:-60} jobs=${2:-1} status=0 target pids=()  # checked before installing (below)
  build asan "${fuzz_targets[@]/#/fb76_fuzz_}"
  tests/fuzz/make_seeds.sh build/fuzz/seeds
  for target in "${fuzz_targets[@]}"; do
    fuzz_target "$target" "$seconds" &
    pids+=($!)
    if [ ${#pids[@]} -ge "$jobs" ]; then
      wait "${pids[0]}" || status=1
      pids=("${pids[@]:1}")
    fi
  done
  for target in "${pids[@]}"; do wait "$target" || status=1; done
  return $status
}

# One target for SECONDS; fails if it found a defect.
fuzz_target() {
  local target=$1 seconds=$2 log tmp status=0
  mkdir -p "build/fuzz/corpus/$target" "build/fuzz/findings/$target"
  log="build/fuzz/findings/$target/last-run.log"
  echo "fb76: fuzzing $target for $seconds s (log: $log)"
  # Niced: the machine is shared. -timeout: seconds per input; -runs: a million inputs are enough
  # for one run (docs/robustness.md), so a fast target ends early. The inputs' files go to a folder
  # of this run's on a tmpfs where there is one (several times faster than a disk), removed
  # afterwards (libFuzzer ends without running destructors).
  tmp=$(mktemp -d "$([ -d /dev/shm ] && [ -w /dev/shm ] && echo /dev/shm || echo "${TMPDIR:-/tmp}")/fb76-fuzz.XXXXXX")
  # intercept_tls_get_addr=0: as in the asan test preset (CMakePresets.json, docs/robustness.md),
  # LeakSanitizer's tracer must not read the image module's dynamic TLS as glibc 2.19's.
  if TMPDIR="$tmp" LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS }intercept_tls_get_addr=0" \
       nice -n 10 "build/asan/tests/fuzz/fb76_fuzz_$target" -max_total_time="$seconds" -runs=1000000 -timeout=25 \
       -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="build/fuzz/findings/$target/" \
       "build/fuzz/corpus/$target" "build/fuzz/seeds/$target" > "$log" 2>&1; then
    grep -E '^stat::number_of_executed_units' "$log" | sed "s/^/  $target: /" || true
  else
    status=1
    echo "fb76: fuzz target $target found a defect: see $log and build/fuzz/findings/$target" >&2
    grep -E '^==[0-9]+== ?ERROR|SUMMARY|Test unit written' "$log" | sed 's/^/  /' >&2 || true
  fi
  rm -rf "$tmp"
  return $status
}

case "${1:-}" in
  figures) install_missing; shift; figures "$@" ;;
  test) check_preset "${2:-release}"
        if [ "${2:-}" = asan ] || [ "${2:-}" = tsan ]; then install_missing "${clang_packages[@]}"; else install_missing; fi
        shift; run_tests "$@" ;;
  fuzz) check_fuzz_arguments "${2:-60}" "${3:-1}"; install_missing "${clang_packages[@]}"; shift; fuzz "$@" ;;
  *) echo "usage: ./fb76.sh figures [DIR] | ./fb76.sh test [release|debug|asan|tsan] | ./fb76.sh fuzz [SECONDS [JOBS]]" >&2; exit 2 ;;
esac
