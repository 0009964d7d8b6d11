#!/usr/bin/env bash
# Developer helper: builds the C++ library, tests and the Python extension in build/<name> and
# stages an importable package (symlinks to python/chairnav + the fresh _core) in
# build/<name>/stage, so several people can work on one checkout without fighting over .venv.
# Usage: scripts/dev_stage.sh NAME   then   PYTHONPATH=build/NAME/stage .venv/bin/python -m pytest ...
set -euo pipefail
cd "$(dirname "$0")/.."
name=${1:?usage: scripts/dev_stage.sh NAME}
dir=build/$name
export PATH="$PWD/.venv/bin:$PATH"
if [ ! -f "$dir/build.ninja" ]; then
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHAIRNAV_BUILD_TESTS=ON \
    -DCHAIRNAV_BUILD_PYTHON=ON -DPython_EXECUTABLE="$PWD/.venv/bin/python" \
    -Dpybind11_DIR="$(.venv/bin/python -m pybind11 --cmakedir)" >/dev/null
fi
cmake --build "$dir" -j "${JOBS:-2}"
stage=$dir/stage/chairnav
mkdir -p "$stage"
find "$stage" -maxdepth 1 -type l -delete
for f in "$PWD"/python/chairnav/*; do
  case "$(basename "$f")" in _core*.so|__pycache__) continue ;; esac
  ln -sf "$f" "$stage/"
done
ln -sf "$PWD/$dir"/_core*.so "$stage/"
echo "PYTHONPATH=$dir/stage"
