#!/usr/bin/env bash
# Sets everything up, then runs the main job: the paper's experiments on the shipped scenarios.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
MPLBACKEND=Agg .venv/bin/chairnav demo --out "${1:-out/demo}"
