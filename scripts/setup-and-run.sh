#!/usr/bin/env bash
# The README's first command: install the Debian packages simchair needs,
# build it, and run the whole chain on the bundled reference installation.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/simchair run data/reference/saloberkopf-like.toml --out results/reference
echo "Python: PYTHONPATH=$PWD/build/python python3 -c 'import simchair' (docs/python.md)"
