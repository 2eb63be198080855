#!/usr/bin/env bash
# The designer's richer choices in the editor under Xvfb ("Not this", a ranking, the slider), with
# real X input (xdotool), checked by the state the editor reports (--test-capture) and the session
# file it autosaves (which keeps the rejections).
#
#   test_editor_choices.sh NEATFX WORKDIR
#
# Steps: L with nothing picked is refused with why (the slider cannot aim yet). X over candidate 3 rejects it; a click on candidate 7's Not this button rejects it; a
# click on candidate 5 and a ctrl-click on candidate 1 select them in that order (5 the
# favourite); N. Check: the new nine hold neither rejected effect, slot 1 is candidate 5 kept, and
# generation 1 was bred from [4, 0] in that order; Ctrl+Z shows generation 0 again with its two
# rejections and its selection. A second X over a rejected candidate takes the rejection back.
# The toolbar's Slider with 5 and 1 selected: nine steps from 5 to 1, the ends those two exactly;
# then L with candidate 4 selected: from candidate 1 to 4; then L with 1, 3 and 7 selected: the
# 3x3 plane with those three at its corners.
set -euo pipefail

NEATFX=$1
WORK=$2
CAP=$WORK/cap
# shellcheck source=tests/app/editor_harness.sh
source "$(dirname "$0")/editor_harness.sh"

start_editor "$WORK/cap1"
wait_for "the session file" session_is '.generations | length == 1'
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'
IDS=$(jq -c .candidate_ids "$CAP/state.json")

note "L with nothing picked yet: the slider cannot aim (no picks to learn from), says so, adds nothing"
xdotool key l
wait_for "the status says why" state_is '.status | test("cannot aim yet")'
session_is '.generations | length == 1' >/dev/null || fail "a refused aimed slider added a generation"

read -r X Y < <(cell_xy 2)
note "X over candidate 3 at $X,$Y"
xdotool mousemove --window "$WID" "$X" "$Y"
wait_for "the pointer over candidate 3" state_is '.hovered == 2'
xdotool key x
wait_for "candidate 3 rejected" state_is '.rejected == [2]'

note "Not this on candidate 7"
click_at '.reject_buttons[6]'
wait_for "candidate 7 rejected" state_is '.rejected == [2, 6]'
capture rejected >/dev/null

note "click candidate 5, ctrl-click candidate 1: a ranking, 5 first"
read -r X Y < <(cell_xy 4)
xdotool mousemove --window "$WID" "$X" "$Y" click 1
wait_for "candidate 5 selected" state_is '.selection == [4]'
read -r X Y < <(cell_xy 0)
xdotool mousemove --window "$WID" "$X" "$Y" keydown ctrl click 1 keyup ctrl
wait_for "candidates 5 and 1 selected" state_is '.selection == [4, 0]'

note "N"
xdotool key n
wait_for "generation 1" state_is '.generations == 2 and .current == 1'
for slot in 2 6; do
  gone=$(echo "$IDS" | jq -r ".[$slot]")
  jq -e --arg id "$gone" '.candidate_ids | index($id) == null' "$CAP/state.json" >/dev/null \
    || fail "rejected candidate $((slot + 1)) ($gone) is among the new nine: $(jq -c .candidate_ids "$CAP/state.json")"
done
kept=$(echo "$IDS" | jq -r '.[4]')
state_is ".candidate_ids[0] == \"$kept\"" >/dev/null || fail "slot 1 is not the favourite, candidate 5, kept"
state_is '.rejected == [] and .selection == []' >/dev/null || fail "the new generation starts with marks: $(jq -c '[.rejected, .selection]' "$CAP/state.json")"
wait_for "generation 1 saved, bred from [4, 0] in order" session_is '.generations[1].bred_from == [4, 0]'
session_is '.generations[0].rejected == [2, 6]' >/dev/null \
  || fail "the session file does not keep the rejections: $(jq -c '.generations[0].rejected' "$SESSION")"

note "Ctrl+Z: generation 0 with its rejections and selection"
xdotool key ctrl+z
wait_for "generation 0 again" state_is '.current == 0 and .rejected == [2, 6] and .selection == [4, 0]'

note "X again over candidate 3: the rejection taken back"
read -r X Y < <(cell_xy 2)
xdotool mousemove --window "$WID" "$X" "$Y"
wait_for "the pointer over candidate 3" state_is '.hovered == 2'
xdotool key x
wait_for "candidate 3 no longer rejected" state_is '.rejected == [6]'

# ends_are FROM_ID TO_ID: the nine on screen run from the one to the other, all of them live.
ends_are() {
  state_is ".candidate_ids[0] == \"$1\" and .candidate_ids[8] == \"$2\" and ([.particles[] | select(. > 0)] | length == 9)"
}
note "Slider with 5 and 1 selected (the toolbar button)"
click_at .toolbar.slider
wait_for "the slider's nine from 5 to 1, all live" ends_are "$(echo "$IDS" | jq -r '.[4]')" "$(echo "$IDS" | jq -r '.[0]')"
wait_for "the slider saved as a child of generation 0, bred from [4, 0]" \
  session_is '(.generations | length) == 3 and .current == 2 and .generations[2].parent == 0 and .generations[2].bred_from == [4, 0]'
capture slider >/dev/null
SLID=$(jq -c .candidate_ids "$CAP/state.json")

note "click candidate 4, L: a slider from candidate 1 to 4"
read -r X Y < <(cell_xy 3)
xdotool mousemove --window "$WID" "$X" "$Y" click 1
wait_for "candidate 4 selected" state_is '.selection == [3]'
xdotool key l
wait_for "the nine from 1 to 4" ends_are "$(echo "$SLID" | jq -r '.[0]')" "$(echo "$SLID" | jq -r '.[3]')"
PREV=$(jq -c .candidate_ids "$CAP/state.json")

note "click candidate 1, ctrl-click 3 and 7, L: the 3x3 plane of the three"
read -r X Y < <(cell_xy 0)
xdotool mousemove --window "$WID" "$X" "$Y" click 1
wait_for "candidate 1 selected" state_is '.selection == [0]'
for slot in 2 6; do
  read -r X Y < <(cell_xy $slot)
  xdotool mousemove --window "$WID" "$X" "$Y" keydown ctrl click 1 keyup ctrl
  wait_for "candidate $((slot + 1)) selected too" state_is ".selection | index($slot) != null"
done
xdotool key l
corners_are() {
  state_is ".candidate_ids[0] == \"$1\" and .candidate_ids[2] == \"$2\" and .candidate_ids[6] == \"$3\" and ([.particles[] | select(. > 0)] | length == 9)"
}
wait_for "the plane: 1, 3 and 7 at its corners, all nine live" corners_are \
  "$(echo "$PREV" | jq -r '.[0]')" "$(echo "$PREV" | jq -r '.[2]')" "$(echo "$PREV" | jq -r '.[6]')"
wait_for "the plane saved, bred from [0, 2, 6]" session_is '.generations[.current].bred_from == [0, 2, 6]'
capture plane >/dev/null

note "ok: screenshots in $WORK (rejected.png, slider.png, plane.png)"
