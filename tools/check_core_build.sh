#!/usr/bin/env bash
# The core alone: configures common/ and core/ with every other layer off and every other package
# hidden from CMake, builds them and their tests, runs the tests, and checks (from ninja's record of
# each object's headers) that nothing outside the project, Eigen, fmt, GoogleTest and the C/C++
# standard library was read.
#   tools/check_core_build.sh [--sanitize] [BUILD_DIR]   (default: a fresh temporary folder, removed
#                                                          after)
# --sanitize builds with AddressSanitizer and UndefinedBehaviorSanitizer and runs the tests under
# them (a finding fails).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sanitize=()
if [[ "${1:-}" == --sanitize ]]; then
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  # GCC 12 warns falsely inside std::regex with the sanitizers on: that one warning stays a warning.
  sanitize=(-DCMAKE_CXX_FLAGS="$flags -Wno-error=maybe-uninitialized" -DCMAKE_EXE_LINKER_FLAGS="$flags")
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$root/tests/ubsan.supp"
  shift
fi
build=${1:-}
if [[ -z "$build" ]]; then
  build=$(mktemp -d /tmp/duloc-core-build.XXXXXX)
  trap 'rm -rf "$build"' EXIT
fi
hidden=()
for package in fastcdr fastrtps yaml-cpp CLI11 nlohmann_json SQLite3 embree PCL CGAL OpenSSL PkgConfig \
               benchmark nanoflann; do
  hidden+=("-DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON")
done
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
echo "check_core_build: configuring in $build" >&2
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDULOC_BUILD_BENCHMARKS=OFF \
  -DDULOC_BUILD_SIM=OFF -DDULOC_BUILD_AGENT=OFF -DDULOC_BUILD_SERVER=OFF -DDULOC_BUILD_TOOLS=OFF \
  "${hidden[@]}" "${launcher[@]}" "${sanitize[@]}" >"$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "${DULOC_JOBS:-$(nproc)}"
(cd "$build" && ctest --output-on-failure -j "${DULOC_JOBS:-$(nproc)}" -LE lint)

# Every header any object read, outside the project and the build folder, that is neither the C
# library's (the files of Debian's libc6-dev and linux-libc-dev) nor Eigen's, fmt's, GoogleTest's
# or the compiler's.
allowed='^(/usr/include/eigen3/|/usr/include/fmt/|/usr/include/gtest/|/usr/include/gmock/|/usr/include/c\+\+/|/usr/include/x86_64-linux-gnu/c\+\+/|/usr/lib/gcc/)'
libc=$(mktemp)
dpkg -L libc6-dev linux-libc-dev 2>/dev/null | grep '^/usr/include/' >"$libc" || true
foreign=$(cd "$build" && ninja -t deps | awk '/^ +\//{print $1}' | sort -u |
          grep -v "^$root/" | grep -v "^$build/" | grep -Ev "$allowed" | grep -vxF -f "$libc" || true)
rm -f "$libc"
if [[ -n "$foreign" ]]; then
  echo "check_core_build: the core read headers of other packages:" >&2
  echo "$foreign" >&2
  exit 1
fi
targets=$(cd "$build" && ninja -t targets all | grep -c '\.o:' || true)
echo "check_core_build: ${targets} objects, headers only from the project, Eigen, fmt, GoogleTest and the standard library${sanitize:+; tests clean under ASan and UBSan}"
