#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Out of memory is an error, never a crash: the command line, and pvpython with the plugin, run on a
# 1e5-vertex mesh under address-space limits (ulimit -v) from where little fits to where all does.
# Every run either succeeds with its lines written, or ends with the "Out of memory" error, exit 3
# (the command line: in a filter, or "cannot write ...: out of memory" while writing, no temporary
# file left) or an empty output in a pvpython that carries on, and no output file; a signal
# (an abort on an uncaught std::bad_alloc) or any other outcome fails. At least one run of each
# program must hit the error and at least one must succeed, or the limits missed the point.
# With MPIEXEC and PVBATCH, also 2 pvbatch ranks under each limit: a rank out of memory ends the
# run with the error and exit status 3 (vtkRidgeValleyGuard), so no rank waits for it (a run still
# going after 120 s fails).
#   usage: run-memory-limit-test.sh RIDGEVALLEY BENCHMARK PVPYTHON PLUGIN WORK_DIR [MPIEXEC PVBATCH]
set -u
tool="$1" benchmark="$2" pvpython="$3" plugin="$4" work="$5" mpiexec="${6:-}" pvbatch="${7:-}"
mkdir -p "$work"
mesh="$work/mesh.vtp"
"$benchmark" --sizes 1e5 --write-mesh "$mesh" > /dev/null || { echo "test FAILED: no mesh"; exit 1; }
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

# The command line (its own start-up needs about 100 MB of address space).
oom=0 ok=0 threads=1
for kb in 120000 140000 160000 180000 200000 220000 240000 260000 280000 300000 320000 4000000; do
  out="$work/lines-$kb.vtp" err="$work/cli-$kb.txt"
  rm -f "$out"
  threads=$((3 - threads)) # 2, 1, 2, ...: the main thread's allocations and the workers'
  (ulimit -v "$kb" && exec "$tool" "$mesh" -o "$out" -q --threads "$threads") 2> "$err"
  rc=$?
  if [ "$rc" -eq 0 ] && [ -s "$out" ]; then
    ok=$((ok + 1))
  elif [ "$rc" -eq 3 ] && [ ! -e "$out" ] && grep -q "error: Out of memory\|error: cannot write $out: out of memory" "$err"; then
    oom=$((oom + 1))
  else
    fail "ridgevalley under ulimit -v $kb: exit $rc, $(head -c 300 "$err")"
  fi
  leftover=$(find "$work" -name ".lines-*.partial-*")
  [ -z "$leftover" ] || fail "ridgevalley under ulimit -v $kb left $leftover"
  rm -f $leftover
  echo "ridgevalley, ulimit -v $kb, $threads thread(s): exit $rc"
done
[ "$oom" -ge 1 ] && [ "$ok" -ge 1 ] || fail "ridgevalley: $oom out-of-memory and $ok complete runs"

# pvpython (its own start-up needs about 1 GB): an interpreter that cannot even start is no finding.
script="$work/lines.py"
cat > "$script" << 'EOF'
import sys
from paraview.simple import LoadPlugin, SaveData
from paraview import servermanager
LoadPlugin(sys.argv[1], remote=False, ns=globals())
print("plugin loaded", flush=True)
lines = RidgeValleyLines(Input=RidgeValleyMeshReader(FileName=sys.argv[2]))  # noqa: F821
lines.UpdatePipeline()
n = servermanager.Fetch(lines).GetNumberOfCells()
if n > 0:
    SaveData(sys.argv[3], proxy=lines)
print("pvpython still running: %d lines" % n, flush=True)
EOF
oom=0 ok=0
for kb in 900000 1000000 1050000 1100000 1150000 1200000 1300000 4000000; do
  out="$work/pv-lines-$kb.vtp" log="$work/pvpython-$kb.txt"
  rm -f "$out"
  (ulimit -v "$kb" && exec "$pvpython" "$script" "$plugin" "$mesh" "$out") > "$log" 2>&1
  rc=$?
  if [ "$rc" -ge 128 ]; then
    fail "pvpython under ulimit -v $kb: signal $((rc - 128)), $(tail -c 300 "$log")"
  elif ! grep -q "plugin loaded" "$log"; then
    : # the interpreter or ParaView itself did not fit
  elif [ "$rc" -eq 0 ] && grep -q "still running: [1-9]" "$log" && [ -s "$out" ]; then
    ok=$((ok + 1))
  elif [ "$rc" -eq 0 ] && grep -q "still running: 0 lines" "$log" && grep -q "Out of memory" "$log" &&
    [ ! -e "$out" ]; then
    oom=$((oom + 1))
  elif grep -q "MemoryError" "$log" && ! grep -q "Out of memory" "$log"; then
    : # Python's own allocations failed first (outside the filters)
  else
    fail "pvpython under ulimit -v $kb: exit $rc, $(tail -c 300 "$log")"
  fi
  echo "pvpython, ulimit -v $kb: exit $rc"
done
[ "$oom" -ge 1 ] && [ "$ok" -ge 1 ] || fail "pvpython: $oom out-of-memory and $ok complete runs"

# Two pvbatch ranks, the mesh redistributed.
if [ -n "$mpiexec" ] && [ -n "$pvbatch" ]; then
  cat > "$work/distributed.py" << 'PY'
import sys
from paraview.simple import LoadPlugin, RedistributeDataSet
LoadPlugin(sys.argv[1], remote=False, ns=globals())
print("plugin loaded", flush=True)
mesh = RedistributeDataSet(Input=RidgeValleyMeshReader(FileName=sys.argv[2]))  # noqa: F821
lines = RidgeValleyLines(Input=mesh)  # noqa: F821
lines.UpdatePipeline()
print("distributed run done: %d lines" % lines.GetDataInformation().GetNumberOfCells(), flush=True)
PY
  oom=0 ok=0
  for kb in 950000 1000000 1050000 1100000 1200000 4000000; do
    log="$work/mpi-$kb.txt"
    (ulimit -v "$kb" && exec timeout 120 "$mpiexec" --oversubscribe -np 2 "$pvbatch" \
      "$work/distributed.py" "$plugin" "$mesh") > "$log" 2>&1
    rc=$?
    if [ "$rc" -eq 124 ]; then
      fail "2 ranks under ulimit -v $kb: still running after 120 s, $(tail -c 300 "$log")"
    elif ! grep -q "plugin loaded" "$log"; then
      : # MPI, the interpreter or ParaView did not fit
    elif [ "$rc" -ge 128 ] && ! grep -q "libRidgeValley" "$log"; then
      : # a ParaView filter (RedistributeDataSet) aborted, none of ours on its stack
    elif [ "$rc" -eq 0 ] && grep -q "distributed run done: [1-9]" "$log"; then
      ok=$((ok + 1))
    elif [ "$rc" -eq 3 ] && grep -q "Out of memory.*ends the distributed run" "$log"; then
      oom=$((oom + 1))
    elif grep -q "MemoryError" "$log" && ! grep -q "Out of memory" "$log"; then
      : # Python's own allocations failed first
    else
      fail "2 ranks under ulimit -v $kb: exit $rc, $(tail -c 300 "$log")"
    fi
    echo "2 pvbatch ranks, ulimit -v $kb: exit $rc"
  done
  [ "$oom" -ge 1 ] && [ "$ok" -ge 1 ] || fail "2 ranks: $oom out-of-memory and $ok complete runs"
fi

if [ "$failures" -eq 0 ]; then
  echo "memory limit test OK"
else
  echo "memory limit test FAILED ($failures)"
  exit 1
fi
