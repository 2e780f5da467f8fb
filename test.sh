#!/usr/bin/env bash
# Run every test through CTest (after bringing the build up to date) and print the summary.
#   ./test.sh                 all tests
#   ./test.sh -R parity       only the tests whose name matches a regular expression
#   ./test.sh -L unit         only the tests with a label (unit, image, parity, cli, ...)
set -euo pipefail
cd "$(dirname "$0")"
[ -d build ] || { echo "test: no build/ folder: run ./setup.sh first" >&2; exit 1; }
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" "$@"
