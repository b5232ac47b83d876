#!/usr/bin/env bash
# The framework installs and exports CMake targets: another project can
# find_package(feudalnav), link feudalnav::framework and register its own actor.
set -euo pipefail
BUILD=$1; ROOT=$2; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cmake --install "$BUILD" --prefix "$T/prefix" > /dev/null
cmake -S "$ROOT/tests/cli/consumer" -B "$T/build" -DCMAKE_PREFIX_PATH="$T/prefix" > "$T/log" 2>&1 || { cat "$T/log"; exit 1; }
cmake --build "$T/build" > "$T/log" 2>&1 || { cat "$T/log"; exit 1; }
"$T/build/consumer" | grep -q '"numbers":{"last":8}'
echo "find_package(feudalnav) from another project: ok"
