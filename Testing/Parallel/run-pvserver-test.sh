#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# Client/server smoke test: pvserver on 2 MPI ranks, pvpython as the client running TestDistributed.py
# (the plugin loaded on the server, the mesh read and redistributed there, the lines fetched).
# Usage: run-pvserver-test.sh MPIEXEC PVSERVER PVPYTHON SCRIPT PLUGIN MESH REFERENCE WORKDIR
set -u
mpiexec=$1 pvserver=$2 pvpython=$3 script=$4 plugin=$5 mesh=$6 reference=$7 work=$8
mkdir -p "$work"
log="$work/pvserver.log"
port=$(( 20000 + RANDOM % 20000 ))
"$mpiexec" --oversubscribe -np 2 "$pvserver" --server-port=$port > "$log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null; wait $server 2>/dev/null' EXIT
for _ in $(seq 1 100); do
  grep -q "Accepting connection" "$log" && break
  kill -0 $server 2>/dev/null || { echo "pvserver exited:"; cat "$log"; exit 1; }
  sleep 0.2
done
grep -q "Accepting connection" "$log" || { echo "pvserver did not start:"; cat "$log"; exit 1; }
"$pvpython" "$script" "$plugin" "$mesh" --reference "$reference" --server "localhost:$port"
status=$?
wait $server
echo "pvserver exit status $?"
exit $status
