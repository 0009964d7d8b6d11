#!/usr/bin/env bash
# Sets everything up, then runs every test: the C++ suite (ctest), the CMake consumer project
# against an installed chairnav, and the Python suite (pytest). With --sanitize, also the C++
# suite under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
export PATH="$PWD/.venv/bin:$PATH"
JOBS=${JOBS:-$(nproc)}

echo "== C++ tests (ctest)"
cmake -S . -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHAIRNAV_BUILD_TESTS=ON \
  -DCMAKE_INSTALL_PREFIX="$PWD/build/install" >/dev/null
cmake --build build/cpp -j "$JOBS"
ctest --test-dir build/cpp --output-on-failure -j "$JOBS"

echo "== CMake consumer (find_package(chairnav CONFIG))"
cmake --install build/cpp >/dev/null
cmake -S tests/cmake_consumer -B build/consumer -G Ninja -DCMAKE_PREFIX_PATH="$PWD/build/install" >/dev/null
cmake --build build/consumer
./build/consumer/consumer

if [ "${1:-}" = "--sanitize" ]; then
  echo "== C++ tests under ASan + UBSan"
  cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCHAIRNAV_BUILD_TESTS=ON \
    -DCHAIRNAV_BUILD_EXAMPLES=OFF -DCHAIRNAV_ENABLE_SANITIZERS=ON >/dev/null
  cmake --build build/asan -j "$JOBS"
  ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build/asan --output-on-failure -j "$JOBS"
fi

echo "== Python tests (pytest)"
MPLBACKEND=Agg .venv/bin/python -m pytest tests/python
