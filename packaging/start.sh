#!/usr/bin/env bash
# Installs the dependencies, builds Exosuit Workbench and starts it on the default population
# (the WBDS data, found through the data search order described in the README).
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)" --target exosuit-workbench exosuit
exec ./build/app/gui/exosuit-workbench "$@"
