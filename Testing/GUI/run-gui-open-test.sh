#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# GUI test through ParaView's own widgets (QtTesting playback under Xvfb), as a user clicks: File >
# Open MESH, in the reader dialog the plugin's "RidgeValley Mesh Reader" (the second entry, after
# ParaView's own reader), Apply; Filters > Alphabetical > RidgeValleyLines, Apply. It passes when
# the playback ends, the log has no error (with the stock reader a strips PLY has no triangles and
# RidgeValleyLines says so) and the screen is captured (gui.png, the window alone gui-window.png).
# Usage: run-gui-open-test.sh PLUGIN_DIR MESH OUT_DIR
set -euo pipefail
plugin_dir="$1"
mesh="$2"
out="$3"
if [ -z "${RIDGEVALLEY_IN_XVFB:-}" ]; then
  rm -rf "$out"
  mkdir -p "$out"
  RIDGEVALLEY_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" "$@"
fi
cat > "$out/events.xml" <<XML
<?xml version="1.0" ?>
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$mesh" />
  <pqevent object="pqClientMainWindow/pqSelectReaderDialog/listWidget" command="setCurrent" arguments="1.0" />
  <pqevent object="pqClientMainWindow/pqSelectReaderDialog/okButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="RidgeValleyLines" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
</pqevents>
XML
paraview --dr --plugin-search-paths="$plugin_dir" --plugins=RidgeValley \
  --test-script="$out/events.xml" > "$out/paraview.log" 2>&1 &
pid=$!
for _ in $(seq 1 240); do
  grep -q "is finished" "$out/paraview.log" && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 1
done
sleep 5 # the filter's update and the repaint
import -window root "$out/gui.png" || true
convert "$out/gui.png" -bordercolor black -border 1 -trim +repage "$out/gui-window.png" || true
kill "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
if ! grep -q "is finished. Success =  true" "$out/paraview.log"; then
  echo "GUI open test FAILED: the playback did not finish"; cat "$out/paraview.log"; exit 1
fi
if grep -q "ERR|\|ERROR" "$out/paraview.log"; then
  echo "GUI open test FAILED: errors in the ParaView log"; cat "$out/paraview.log"; exit 1
fi
if [ ! -s "$out/gui.png" ]; then
  echo "GUI open test FAILED: no screenshot"; exit 1
fi
echo "GUI open test OK: $(basename "$mesh") through File > Open and RidgeValleyLines, screenshots in $out"
