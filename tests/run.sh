#!/usr/bin/env bash
# The test command: installs dependencies, checks the format, configures a Release build, builds,
# runs every test once (no reruns: a test that needs a second try is a defect), then runs clang-tidy
# on the core (tools/run_clang_tidy.sh) and builds and tests the core alone, with Eigen and fmt only,
# under AddressSanitizer and UndefinedBehaviorSanitizer (tools/check_core_build.sh --sanitize).
#   tests/run.sh              the above (what CI runs)
#   tests/run.sh --sanitize   the suites under ASan + UBSan and ThreadSanitizer instead
#                             (tools/run_sanitizers.sh all; build-asan/ and build-tsan/)
# Works from any current directory. Set DULOC_BUILD_DIR to build elsewhere (default: build/) and
# DULOC_JOBS for the parallelism (default: the number of cores).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${DULOC_BUILD_DIR:-$root/build}
jobs=${DULOC_JOBS:-$(nproc)}
case "${1:-}" in
  "" | --sanitize) ;;
  -h | --help) sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "tests/run.sh: unknown option '$1' (--sanitize or nothing)" >&2; exit 2 ;;
esac

"$root/deploy/install-deps.sh"

if [[ "${1:-}" == --sanitize ]]; then
  exec "$root/tools/run_sanitizers.sh" all
fi

"$root/tools/format.sh" --check
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build "$build" -j "$jobs"
cd "$build"
ctest --output-on-failure -j "$jobs" --timeout 900
cd "$root"
tools/run_clang_tidy.sh "$build"
tools/check_core_build.sh --sanitize
