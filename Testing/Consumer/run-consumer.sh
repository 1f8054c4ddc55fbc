#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the RidgeValley build in BUILD/consumer-install, then configures, builds and runs the
# consumer project against it. Usage: run-consumer.sh BUILD_DIR CONSUMER_SOURCE_DIR
set -euo pipefail
build="$1"
source="$2"
prefix="$build/consumer-install"
rm -rf "$prefix" "$build/consumer-build"
cmake --install "$build" --prefix "$prefix" > "$build/consumer-install.log"
cmake -S "$source" -B "$build/consumer-build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build/consumer-build"
"$build/consumer-build/consumer"
