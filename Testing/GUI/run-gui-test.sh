#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# GUI smoke test: ParaView starts with the RidgeValley plugin under Xvfb, a startup script applies
# RidgeValleyLines to a mesh, and the whole screen is captured (gui.png; the window alone:
# gui-window.png) next to the view (view.png).
# Usage: run-gui-test.sh PLUGIN_DIR MESH OUT_DIR
set -euo pipefail
plugin_dir="$1"
mesh="$2"
out="$3"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$out"
mkdir -p "$out"
if [ -z "${RIDGEVALLEY_IN_XVFB:-}" ]; then
  RIDGEVALLEY_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" "$@"
fi
export RIDGEVALLEY_GUI_MESH="$mesh" RIDGEVALLEY_GUI_OUT="$out"
paraview --dr --plugin-search-paths="$plugin_dir" --plugins=RidgeValley \
  --script="$here/gui_script.py" > "$out/paraview.log" 2>&1 &
pid=$!
for _ in $(seq 1 180); do
  [ -s "$out/view.png" ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 1
done
sleep 3 # let the GUI repaint
import -window root "$out/gui.png" || true
# The window alone (the screen's black margin trimmed): Documentation/images/paraview-gui.png.
convert "$out/gui.png" -bordercolor black -border 1 -trim +repage "$out/gui-window.png" || true
kill "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
if [ ! -s "$out/view.png" ] || [ ! -s "$out/gui.png" ]; then
  echo "GUI test FAILED: no screenshot"; cat "$out/paraview.log"; exit 1
fi
lines=$(cat "$out/lines.txt")
if [ "$lines" -lt 1 ]; then
  echo "GUI test FAILED: RidgeValleyLines produced no lines"; exit 1
fi
display=$(cat "$out/display.txt")
expected="CELLS FeatureType 1 RidgeValleyLinesRepresentation 3 1 1,ridge,2,valley 1 FeatureType"
if [ "$display" != "$expected" ]; then
  echo "GUI test FAILED: the default display is not: coloured by FeatureType (categories 1 ridge, 2"
  echo "valley, legend shown) over the visible mesh, lines 3 wide: got '$display', expected '$expected'"
  exit 1
fi
if grep -q "ERROR" "$out/paraview.log"; then
  echo "GUI test FAILED: errors in the ParaView log"; cat "$out/paraview.log"; exit 1
fi
echo "GUI test OK: $lines polylines, screenshots in $out"
