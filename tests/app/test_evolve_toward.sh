#!/usr/bin/env bash
# Evolve toward in the real editor under Xvfb, driven by real X input (xdotool), checked by the
# editor's state (--test-capture), its screenshots and the session file it autosaves.
#
#   test_evolve_toward.sh NEATFX IMAGE_REGIONS WORKDIR
#
# Steps: click candidate 3 and star it (F); the toolbar's Evolve toward...; the star as the
# target, 2 s; Start. While it runs the status bar shows its progress and the window keeps
# drawing; when it ends, nine new candidates (all lit) are generation 1, a search child of
# generation 0 with the closest selected; Ctrl+Z returns to generation 0 with candidate 3 picked.
# Then the selected candidate as the target with 60 s, cancelled with a click on Cancel while it
# runs: the session (and its file) stay as they were. Then a typed file that does not exist (its
# error, nothing starts) and bench/targets/campfire.neatfx typed (a third generation, "toward
# campfire"). Then reference clips typed: a .gif that is no GIF (its error) and campfire rendered to
# a GIF by neatfx render (a fourth generation, "toward campfire_clip"). Then a camera typed: a
# malformed pose and a camera with an effect target (their errors), and campfire rendered side-on
# by neatfx render --camera, typed with that camera: its search starts at another distance than
# the same search framed automatically (the editor restarted on the same session state).
set -euo pipefail

NEATFX=$1
REGIONS=$2
WORK=$3
CAP=$WORK/cap
# shellcheck source=tests/app/editor_harness.sh
source "$(dirname "$0")/editor_harness.sh"
SOURCE_DIR=$(cd "$(dirname "$0")/../.." && pwd)

note "editor on :$DISP, session $SESSION"
start_editor "$WORK/cap"
wait_for "the session file" session_is '.generations | length == 1'
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'

read -r X Y < <(cell_xy 2)
note "click candidate 3 at $X,$Y and star it (F)"
xdotool mousemove --window "$WID" "$X" "$Y" click 1
wait_for "candidate 3 selected" state_is '.selection == [2]'
xdotool key f
wait_for "candidate 3 starred" state_is '.favourites == [{"generation": 0, "slot": 2, "name": ""}]'

# open_toward: the toolbar's button, and the dialog open.
open_toward() {
  click_at .toolbar.evolve_toward
  wait_for "the Evolve toward dialog" state_is '.toward_dialog.kind != null'
}

note "Evolve toward...: the star, 2 s, Start"
open_toward
state_is '.toward_dialog.kind == "candidate"' >/dev/null \
  || fail "the dialog did not start on the selected candidate: $(jq -c .toward_dialog "$CAP/state.json")"
click_at .toward_dialog.star
wait_for "the star chosen" state_is '.toward_dialog.kind == "star"'
click_at .toward_dialog.budget_2
wait_for "2 s chosen" state_is '.toward_dialog.seconds == 2'
capture toward-dialog >/dev/null
click_at .toward_dialog.start
wait_for "the search to start or end" state_is '.toward != null or .last_toward.count == 1'
wait_for "progress in the status bar" state_is '(.toward.started == true and .toward.bar != null) or .last_toward.count == 1'
if state_is '.toward != null' >/dev/null 2>&1; then
  RUNNING=$(capture toward-running)
  jq -e '.toward.bar != null' "$RUNNING.json" >/dev/null && note "captured during the search ($WORK/toward-running.png)"
fi
wait_for "the search to end" state_is '.last_toward.count == 1 and .toward == null'
state_is '.last_toward.outcome == "entered"' >/dev/null || fail "the search: $(jq -c '{last_toward, status}' "$CAP/state.json")"
DRAWN=$(jq -r .last_toward.frames_during "$CAP/state.json")
TRIED=$(jq -r .last_toward.evaluations "$CAP/state.json")
note "the search tried $TRIED candidates; the window drew $DRAWN frames meanwhile"
[ "$DRAWN" -ge 3 ] || fail "the window drew only $DRAWN frames during a 2 s search: it blocked"
state_is '.last_toward.target == "the star, candidate 3 of Gen 0"' >/dev/null \
  || fail "the target's name: $(jq -r .last_toward.target "$CAP/state.json")"
state_is '.status | startswith("Nine toward the star, candidate 3 of Gen 0, the closest first")' >/dev/null \
  || fail "status after the search: $(jq -r .status "$CAP/state.json")"
wait_for "generation 1 on screen" state_is '.generations == 2 and .current == 1 and .selection == [0]'
wait_for "generation 1 saved" session_is '.current == 1 and (.generations | length) == 2'
session_is '.generations[1].origin == "search" and .generations[1].parent == 0 and .generations[1].source == "toward the star, candidate 3 of Gen 0" and .undo == [0]' >/dev/null \
  || fail "generation 1: $(jq -c '{undo, g1: (.generations[1] | {origin, parent, source, selection})}' "$SESSION")"
# Nine new effects: none of generation 0's, no two the same.
session_is '.generations[0].candidates as $old | (.generations[1].candidates | unique | length) == 9 and ([.generations[1].candidates[] | IN($old[])] | any | not)' >/dev/null \
  || fail "the search's nine are not nine new effects"
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'
check_nine_cells toward

note "Ctrl+Z: back to generation 0, candidate 3 picked"
xdotool key ctrl+z
wait_for "back at generation 0" state_is '.current == 0 and .selection == [2]'
wait_for "undo saved" session_is '.current == 0 and .redo == [1]'

note "Evolve toward... the selected candidate for 60 s, and Cancel"
cp "$SESSION" "$WORK/before-cancel.json"
open_toward
click_at .toward_dialog.budget_60
wait_for "60 s chosen" state_is '.toward_dialog.seconds == 60 and .toward_dialog.kind == "candidate"'
click_at .toward_dialog.start
wait_for "progress in the status bar" state_is '.toward.started == true and .toward.cancel_button != null'
click_at .toward.cancel_button
wait_for "the search to end" state_is '.last_toward.count == 2 and .toward == null'
state_is '.last_toward.outcome == "cancelled" and .status == "Evolve toward cancelled: nothing changed"' >/dev/null \
  || fail "the cancel: $(jq -c '{last_toward, status}' "$CAP/state.json")"
note "cancelled after $(jq -r .last_toward.evaluations "$CAP/state.json") candidates; $(jq -r .last_toward.cancel_ms "$CAP/state.json") ms from Cancel to the frame that saw it end"
state_is '.generations == 2 and .current == 0 and .selection == [2]' >/dev/null \
  || fail "the session moved: $(jq -c '{generations, current, selection}' "$CAP/state.json")"
capture cancelled >/dev/null
cmp -s "$SESSION" "$WORK/before-cancel.json" || fail "a cancelled search changed the session file"

# file_target PATH [CAMERA]: the dialog open on a file, PATH typed over the path it proposes; the
# clip's camera CAMERA typed ("filmed from"), else "framed automatically" clicked.
file_target() {
  open_toward
  click_at .toward_dialog.file
  wait_for "a file chosen" state_is '.toward_dialog.kind == "file" and .toward_dialog.path != null'
  click_at .toward_dialog.path
  xdotool type --delay 20 "$1"
  if [ -n "${2:-}" ]; then
    click_at .toward_dialog.camera_typed
    wait_for "a typed camera chosen" state_is '.toward_dialog.camera != "framed"'
    click_at .toward_dialog.camera_text
    xdotool type --delay 20 "$2"
    wait_for "the camera $2 typed" state_is ".toward_dialog.camera == \"$2\""
  else
    click_at .toward_dialog.camera_auto
    wait_for "the camera framed automatically" state_is '.toward_dialog.camera == "framed"'
  fi
}

# refused PATH TEXT [CAMERA]: PATH (with CAMERA) typed as the target and Start: TEXT and PATH's
# name in the status bar, nothing started and the session as it was.
refused() {
  local before
  before=$(jq -c '{generations, current, count: .last_toward.count}' "$CAP/state.json")
  file_target "$1" "${3:-}"
  click_at .toward_dialog.start
  wait_for "the error for $(basename "$1")" state_is ".status | contains(\"$(basename "$1")\") and contains(\"$2\")"
  state_is '.toward == null' >/dev/null && [ "$(jq -c '{generations, current, count: .last_toward.count}' "$CAP/state.json")" = "$before" ] \
    || fail "$1 started something: $(jq -c '{toward, generations, last_toward}' "$CAP/state.json")"
}

# searched PATH NAME [CAMERA]: PATH (with CAMERA) typed as the target, 2 s, Start: a new search
# generation "toward NAME", a child of the one on screen, entered and saved.
searched() {
  local gens cur count
  gens=$(jq .generations "$CAP/state.json")
  cur=$(jq .current "$CAP/state.json")
  count=$(jq .last_toward.count "$CAP/state.json")
  file_target "$1" "${3:-}"
  click_at .toward_dialog.budget_2
  wait_for "2 s chosen" state_is '.toward_dialog.seconds == 2'
  click_at .toward_dialog.start
  wait_for "the search toward $2 to end" state_is ".last_toward.count == $((count + 1)) and .toward == null"
  state_is ".last_toward.outcome == \"entered\" and .last_toward.target == \"$2\" and .generations == $((gens + 1)) and .current == $gens" >/dev/null \
    || fail "the search toward $2: $(jq -c '{last_toward, generations, current, status}' "$CAP/state.json")"
  wait_for "generation $gens saved" session_is ".current == $gens and .generations[$gens].source == \"toward $2\" and .generations[$gens].origin == \"search\" and .generations[$gens].parent == $cur"
}

note "Evolve toward... a file that does not exist: its error, nothing changes"
refused "$WORK/missing.neatfx" "cannot open"

note "Evolve toward... bench/targets/campfire.neatfx, typed, 2 s"
searched "$SOURCE_DIR/bench/targets/campfire.neatfx" campfire
capture toward-campfire >/dev/null

note "Evolve toward... a .gif that is not a GIF: its error, nothing changes"
printf 'not a gif' >"$WORK/broken.gif"
refused "$WORK/broken.gif" "cannot read the GIF"

note "Evolve toward... a clip of campfire (neatfx render to a GIF), typed, 2 s"
"$NEATFX" render "$SOURCE_DIR/bench/targets/campfire.neatfx" -o "$WORK/campfire_clip.gif" --frames 20 --fps 15 \
  --size 96x96 >"$WORK/render.log" 2>&1 || fail "neatfx render: $(cat "$WORK/render.log")"
searched "$WORK/campfire_clip.gif" campfire_clip
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'
capture toward-clip >/dev/null

note "Evolve toward... the clip with a malformed camera, and an effect with a camera: their errors"
refused "$WORK/campfire_clip.gif" 'camera \"120,50\": expected yaw,pitch,dist (dist > 0)' 120,50
refused "$WORK/campfire_clip.gif" 'camera \"1,2,-3\": expected yaw,pitch,dist (dist > 0)' 1,2,-3
refused "$SOURCE_DIR/bench/targets/campfire.neatfx" "campfire.neatfx: camera is for a clip target" 120,50,30

# A clip of campfire filmed side-on and far off (neatfx render --camera, as test_evolve_to.sh makes
# one), searched from one session state three times: seen from its camera, then framed
# automatically twice, the editor restarted on a copy of the session file before each, so every
# search has the same seed and breeds from the same candidates. The two framed searches start at
# the same distance; the one with the camera at another, as the clip is seen from elsewhere.
note "Evolve toward... campfire filmed side-on, typed with its camera 120,50,30, 2 s"
"$NEATFX" render "$SOURCE_DIR/bench/targets/campfire.neatfx" -o "$WORK/side_clip.gif" --frames 20 --fps 15 \
  --size 96x96 --camera 120,50,30 >"$WORK/render.log" 2>&1 || fail "neatfx render --camera: $(cat "$WORK/render.log")"
cp "$SESSION" "$WORK/before-side.json"
# again CAPTURE_DIR: the editor restarted on the session file as it was before the first side-on
# search.
again() {
  kill_editor
  cp "$WORK/before-side.json" "$SESSION"
  start_editor "$1"
  wait_for "the session reopened" state_is "$(jq -c '.current' "$WORK/before-side.json") == .current"
}
again "$WORK/cap-camera"
file_target "$WORK/side_clip.gif" 120,50,30
capture toward-camera-dialog >/dev/null
xdotool key Escape
wait_for "the dialog closed" state_is '.toward_dialog.kind == null'
searched "$WORK/side_clip.gif" side_clip 120,50,30
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'
capture toward-side-camera >/dev/null
with_camera=$(jq .last_toward.start "$CAP/state.json")
state_is ".status | contains(\"from $(printf '%.3f' "$with_camera") at the start\")" >/dev/null \
  || fail "the status does not give the start distance $with_camera: $(jq -r .status "$CAP/state.json")"
note "Evolve toward... the same clip from the same session state, framed automatically, twice"
again "$WORK/cap-framed"
searched "$WORK/side_clip.gif" side_clip
framed=$(jq .last_toward.start "$CAP/state.json")
again "$WORK/cap-framed-again"
searched "$WORK/side_clip.gif" side_clip
framed_again=$(jq .last_toward.start "$CAP/state.json")
note "start distance toward side_clip: with its camera $with_camera, framed automatically $framed and $framed_again"
[ "$framed" = "$framed_again" ] || fail "the same session state and clip started at $framed and then $framed_again"
[ "$with_camera" != "$framed" ] || fail "the typed camera changed nothing: the start distance is $framed both ways"
kill_editor
note "ok: screenshots in $WORK (toward-dialog.png, toward-running.png, toward-1.png, cancelled.png, toward-campfire.png, toward-clip.png, toward-camera-dialog.png, toward-side-camera.png)"
