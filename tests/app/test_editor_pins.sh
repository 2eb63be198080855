#!/usr/bin/env bash
# Pins in the real editor under Xvfb, driven by real X input (xdotool) and checked by the session
# file it autosaves (issue 19: offspring put back a motion frame the designer had set).
#
#   test_editor_pins.sh NEATFX WORKDIR
#
# Steps: click a candidate whose motion frame is not cylinder, open its Motion frame list in the
# Effect tab and click "cylinder": the edit pins it (the session's generation holds the pin, the
# panel draws a pin beside the field). Then N, M and Shift+N from different candidates: every
# candidate of every new generation is a cylinder. A click on the pin unpins it (the generation
# after holds none) and Ctrl+Z pins it again; kill -9 and reopen: the pin is still there. R keeps
# it (nine new cylinders), "Clear pins" takes it off. Screenshots: pinned.png (the marker),
# unpinned.png.
set -euo pipefail

NEATFX=$1
WORK=$2
# shellcheck source=tests/app/editor_harness.sh
source "$(dirname "$0")/editor_harness.sh"

# gens: the number of generations in the autosaved session.
gens() { jq '.generations | length' "$SESSION"; }
# all_cylinder N: every candidate of generation N in the session file has the cylinder frame.
all_cylinder() {
  session_is "[.generations[$1].candidates[].settings.velocity_frame] | unique == [\"cylinder\"]" >/dev/null \
    || fail "generation $1 is not all cylinder: $(jq -c "[.generations[$1].candidates[].settings.velocity_frame]" "$SESSION")"
}
PIN='[{"key": "velocity_frame", "value": "cylinder"}]'

start_editor "$WORK/cap1"
wait_for "the session file" session_is '.generations | length == 1'
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'
SLOT=$(jq '[.generations[0].candidates[].settings.velocity_frame] | map(. != "cylinder") | index(true)' "$SESSION")
[ "$SLOT" != null ] || fail "every candidate of the first generation is a cylinder already"
note "click candidate $((SLOT + 1)) (motion frame $(jq -r ".generations[0].candidates[$SLOT].settings.velocity_frame" "$SESSION"))"
read -r X Y < <(cell_xy "$SLOT")
xdotool mousemove --window "$WID" "$X" "$Y" click 1
wait_for "candidate $((SLOT + 1)) selected" state_is ".selection == [$SLOT] and .tab == \"Effect\" and .fields.velocity_frame != null"
state_is '.pinned == [] and .pin_markers == null' >/dev/null || fail "pins before any edit: $(jq -c '{pinned, pin_markers}' "$CAP/state.json")"

note "Motion frame: open the list, click cylinder"
click_at .fields.velocity_frame
wait_for "the motion frame list open" state_is '.choices.velocity_frame.cylinder != null'
click_at .choices.velocity_frame.cylinder
wait_for "the edit saved with its pin" session_is "(.generations | length) == 2 and .current == 1 and .generations[1].pins == $PIN"
session_is ".generations[1].candidates[$SLOT].settings.velocity_frame == \"cylinder\"" >/dev/null \
  || fail "the edit: $(jq -c ".generations[1].candidates[$SLOT].settings" "$SESSION")"
wait_for "the pin beside the field" state_is '.pinned == ["velocity_frame"] and .pin_markers.velocity_frame != null and .pins == ["velocity_frame"]'
xdotool mousemove --window "$WID" 640 790
capture pinned >/dev/null

# N from the edited candidate, then N, M and Shift+N from other slots: all cylinders.
step=0
for key in n n m shift+n n; do
  slot=$(( step == 0 ? SLOT : (step * 4) % 9 ))
  before=$(gens)
  read -r X Y < <(cell_xy "$slot")
  xdotool mousemove --window "$WID" "$X" "$Y" click 1
  wait_for "candidate $((slot + 1)) selected" state_is ".selection == [$slot]"
  note "$key from candidate $((slot + 1))"
  xdotool key "$key"
  wait_for "generation $before saved" session_is "(.generations | length) == $((before + 1)) and .current == $before"
  all_cylinder "$before"
  session_is ".generations[$before].pins == $PIN" >/dev/null || fail "generation $before lost the pin"
  step=$((step + 1))
done
BRED=$(($(gens) - 1))
note "generations 2..$BRED: all 45 candidates cylinder"

note "click the pin: unpinned; Ctrl+Z pins it again"
wait_for "the pin beside the field" state_is '.pin_markers.velocity_frame != null'
click_at .pin_markers.velocity_frame
wait_for "the unpin saved" session_is "(.generations | length) == $((BRED + 2)) and .current == $((BRED + 1)) and .generations[$((BRED + 1))].pins == []"
wait_for "no pin drawn" state_is '.pinned == [] and .pin_markers == null'
xdotool mousemove --window "$WID" 640 790
capture unpinned >/dev/null
xdotool key ctrl+z
wait_for "the pin back after Ctrl+Z" session_is ".current == $BRED"
wait_for "the pin drawn again" state_is '.pins == ["velocity_frame"] and .pin_markers.velocity_frame != null'

note "kill -9, reopen: the pin is kept"
kill_editor
start_editor "$WORK/cap2"
state_is ".current == $BRED and .pins == [\"velocity_frame\"]" >/dev/null \
  || fail "reopened: $(jq -c '{current, pins}' "$CAP/state.json")"

note "R: nine new cylinders; Clear pins: none"
before=$(gens)
xdotool key r
wait_for "the reset saved" session_is "(.generations | length) == $((before + 1)) and .current == $before"
all_cylinder "$before"
session_is ".generations[$before].pins == $PIN" >/dev/null || fail "the reset dropped the pin"
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'
read -r X Y < <(cell_xy 0)
xdotool mousemove --window "$WID" "$X" "$Y" click 1
wait_for "the Clear pins button" state_is '.selection == [0] and .fields.clear_pins != null'
click_at .fields.clear_pins
wait_for "the pins cleared" session_is "(.generations | length) == $((before + 2)) and .generations[$((before + 1))].pins == []"
wait_for "no pin drawn" state_is '.pins == [] and .pin_markers == null'
kill_editor
note "ok: screenshots in $WORK (pinned.png, unpinned.png)"
