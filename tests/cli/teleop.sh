#!/usr/bin/env bash
# `feudalnav teleop` in a real window on a virtual display (Xvfb), driven by
# synthetic mouse clicks and keys (xdotool) as a person would: go forward, mark
# a landmark, turn-and-go, turn, undo, stop, quit. The recorded LAVN trajectory
# must hold exactly those frames, actions and the landmark. Without a display
# it refuses with a message instead of crashing.
set -euo pipefail
F=$1; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
# Without a display it says so (OpenCV's Qt backend would abort the process).
for d in "" ":4999"; do
  set +e; env -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM DISPLAY="$d" "$F" teleop gen:train/2 --out "$T/none" > /dev/null 2> "$T/err"; rc=$?; set -e
  [ $rc -eq 1 ] && grep -q "cannot open a window: .*DISPLAY" "$T/err" || { echo "teleop with DISPLAY='$d': exit $rc"; cat "$T/err"; exit 1; }
done
command -v Xvfb > /dev/null && command -v xdotool > /dev/null || { echo "SKIP: needs Xvfb and xdotool (tools/setup.sh installs them)"; exit 77; }
DISPLAY_NUM=$(( 100 + $$ % 400 ))
Xvfb ":$DISPLAY_NUM" -screen 0 1024x768x24 -nolisten tcp > "$T/xvfb.log" 2>&1 &
XPID=$!
trap 'kill $XPID 2> /dev/null || true; kill $TPID 2> /dev/null || true; rm -rf "$T"' EXIT
export DISPLAY=":$DISPLAY_NUM"
for _ in $(seq 50); do xdotool getdisplaygeometry > /dev/null 2>&1 && break; sleep 0.1; done
"$F" teleop gen:train/2 --width 320 --height 240 --seed 3 --out "$T/traj" --screenshot "$T/shot.png" > "$T/out" 2> "$T/err" &
TPID=$!
WID=$(timeout 60 xdotool search --sync --onlyvisible --name "feudalnav teleop gen:train/2" | head -1)
sleep 1
xdotool windowfocus --sync "$WID" 2> /dev/null || true
eval "$(xdotool getwindowgeometry --shell "$WID")"   # X, Y: where the window (its image) starts
# Real input events (XTEST), as a person's: toolkits ignore events sent to a window directly.
click() { xdotool mousemove $(( X + $1 )) $(( Y + $2 )) click "$3"; sleep 0.6; }
key() { xdotool key "$1"; sleep 0.6; }
click 160 100 1     # top middle: move_forward
click 200 120 3     # right click: a landmark on the next frame
click 40 100 1      # top left: turn_left, move_forward
click 300 220 1     # bottom right: turn_right
key u               # undo the turn
key s               # stop
key q               # save and quit
wait $TPID || { cat "$T/err"; exit 1; }
grep -q "teleop: 2 frames, 4 actions, 1 landmarks" "$T/out" || { cat "$T/out" "$T/err"; exit 1; }
python3 - "$T/traj/worker_graph.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["actions"] == ["move_forward", "turn_left", "move_forward", "stop"], j["actions"]
assert sorted(k for k in j if k.startswith("node")) == ["node1", "node2"]
assert j["landmarks"][0][1] == 2 and abs(j["landmarks"][0][0][0] - 200) < 2, j["landmarks"]
assert abs(j["node2"]["click_point"][0] - 40) < 2 and abs(j["node2"]["click_point"][1] - 100) < 2
PY
test -s "$T/shot.png"
echo "teleop: recorded as clicked"
