#!/usr/bin/env bash
# Regenerates python/chairnav/_core.pyi from the built extension (pybind11-stubgen). Run after
# changing the bindings; tests/python/test_stubs.py fails while the committed stub is stale.
set -euo pipefail
cd "$(dirname "$0")/.."
python=${PYTHON:-.venv/bin/python}
tmp=$(mktemp -d)
"$python" -m pybind11_stubgen chairnav._core --numpy-array-use-type-var \
  --enum-class-locations "Integration:chairnav._core" -o "$tmp" >/dev/null
cp "$tmp/chairnav/_core.pyi" python/chairnav/_core.pyi
rm -rf "$tmp"
echo "wrote python/chairnav/_core.pyi"
