#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# TestBadPiece.py on RANKS ranks within 120 s: rank 1 names its bad cell, every other rank reports
# the other pieces' bad cells, and the run ends with no lines.
# Usage: run-bad-piece-test.sh MPIEXEC PVBATCH RANKS SCRIPT PLUGIN MESH
set -uo pipefail
mpiexec="$1" pvbatch="$2" ranks="$3" script="$4" plugin="$5" mesh="$6"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
timeout 120 "$mpiexec" --oversubscribe -np "$ranks" "$pvbatch" "$script" "$plugin" "$mesh" > "$log" 2>&1
status=$?
cat "$log"
if [ "$status" -eq 124 ]; then
  echo "bad piece test FAILED: the run hung"; exit 1
fi
own=$(grep -c "pvbatch\.1 .*cells with point ids outside" "$log")
others=$(grep -c "pieces of other ranks have 1 cells with point ids out of range" "$log")
if [ "$own" -ne 1 ] || [ "$others" -ne $((ranks - 1)) ] || ! grep -q "bad piece run ended: 0 lines" "$log"; then
  echo "bad piece test FAILED: $own own and $others other-rank errors (expected 1 and $((ranks - 1)))"
  exit 1
fi
echo "bad piece test OK: every one of $ranks ranks ended with the error"
