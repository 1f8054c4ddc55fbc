#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Coverage-guided fuzzing of the PLY and OFF parsers with libFuzzer (clang), under AddressSanitizer
# and UndefinedBehaviorSanitizer, from the seed files ridgevalley-fuzz writes.
# Usage: run-libfuzzer.sh SOURCE_DIR WORK_DIR RIDGEVALLEY_FUZZ SECONDS [SEED]
set -euo pipefail
src="$1"; work="$2"; driver="$3"; seconds="$4"; seed="${5:-1}"
mkdir -p "$work/corpus" "$work/seeds"
"$driver" --write-seeds "$work/seeds" > /dev/null
cp "$work/seeds/"*.ply "$work/seeds/"*.off "$work/corpus/"
clang++ -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I "$src/Filters/Core" "$src/Filters/Core/rvMeshFile.cxx" "$src/Testing/Fuzz/rvFuzzMeshFile.cxx" \
  -o "$work/rvFuzzMeshFile"
cd "$work"
./rvFuzzMeshFile -seed="$seed" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
  -print_final_stats=1 corpus 2>&1 | tail -n 20
