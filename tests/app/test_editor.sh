#!/usr/bin/env bash
# The editor as a real window under Xvfb, driven by real X input events (xdotool), checked by the
# session file it autosaved and by its own screenshots (--test-capture, src/app/app.h).
#
#   test_editor.sh NEATFX IMAGE_REGIONS WORKDIR
#
# Steps: open a fresh session; click candidate 2; N; double-click candidate 5 (zoom); F12;
# Esc; Ctrl+Z. Check: the session file holds 2 generations, the current one is generation 0 with
# candidate 2 selected, generation 1 bred from it; the grid capture shows nine lit cells; the
# zoom capture shows the network (lit, several node colours). Then Ctrl+E, GIF, Export: the
# export runs in the background while the window keeps drawing frames, and the GIF appears with
# mode 0644 (the editor runs under umask 022); the same export again, cancelled with a click on
# Cancel, leaves that file as it was. Then kill -9 the editor, reopen the
# session (the same state, on screen too), press N there (a branch from generation 0), kill -9
# again and reopen once more: three generations, the new one a second child of generation 0.
# The first-run hint shows until N, and stays gone after a restart ($XDG_CONFIG_HOME). Then:
# click a number and type it (digits are shortcuts elsewhere; Enter commits, nothing zooms),
# Ctrl+Z gives back the framing, a star is named in the Stars tab, Ctrl+S with a name typed at
# once saves into the effects folder (mode 0644, the folder kept in the preferences), 1 and M steer,
# and a shortest lifetime typed above the longest is corrected with its reason next to the field;
# the class is chosen in the Effect tab and beside Reset, each a reset that one Ctrl+Z takes back.
# Every wait is on a condition (state.json, the session file, a capture appearing), with
# generous timeouts for a loaded machine.
set -euo pipefail

NEATFX=$1
REGIONS=$2
WORK=$3
CAP=$WORK/cap
# shellcheck source=tests/app/editor_harness.sh
source "$(dirname "$0")/editor_harness.sh"
export NEATFX_PRESETS_DIR=$WORK/presets   # the Library's presets: one is copied in below
mkdir -p "$NEATFX_PRESETS_DIR"

# --- 1. a fresh session: click, N, double-click (zoom), Esc, Ctrl+Z -----------------------------
note "editor on :$DISP, session $SESSION"
start_editor "$WORK/cap1"
wait_for "the session file" session_is '.generations | length == 1'
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'
wait_for "the first-run hint" state_is '.hint | startswith("Click the effect you like, then press N")'
check_nine_cells grid
state_is '[.captions[] | select(test("^(rising |falling )?[a-z -]+ (glow|jet|burst|swirl|fountain|ring|drift)$"))] | length == 9' >/dev/null \
  || fail "the captions do not say the look in words: $(jq -c .captions "$CAP/state.json")"
note "captions: $(jq -r '.captions | join("; ")' "$CAP/state.json")"

read -r X Y < <(cell_xy 1)
note "click candidate 2 at $X,$Y"
xdotool mousemove --window "$WID" "$X" "$Y" click 1
wait_for "candidate 2 selected" state_is '.selection == [1]'

note "N: new generation"
xdotool key n
wait_for "generation 1" state_is '.generations == 2 and .current == 1'
wait_for "the first-run hint gone" state_is '.hint == null'
wait_for "the hint's use kept in $PREFS" jq -e '.hint_done == true and .ground_grid == true' "$PREFS"
wait_for "generation 1 saved" session_is '.current == 1 and (.generations | length) == 2'
session_is '.generations[0].selection == [1] and .generations[1].parent == 0 and .generations[1].bred_from == [1]' \
  >/dev/null || fail "generation 1 is not bred from candidate 2: $(jq -c '.generations | map({parent, bred_from, selection})' "$SESSION")"

read -r X Y < <(cell_xy 4)
note "double-click candidate 5 at $X,$Y"
# One double click, no second try: the editor widens its allowance by a slow frame (input.cpp).
xdotool mousemove --window "$WID" "$X" "$Y" click --repeat 2 --delay 90 1
wait_for "zoom mode on candidate 5" state_is '.mode == "zoom" and .zoom_slot == 4'
sleep 0.5   # let the zoom view render a few frames at its size
# The zoom view frames the candidate as its cell does (its bounds over its life): the same point
# from the same side (yaw, pitch, target), only the distance follows the view's shape.
state_is '(.zoom_camera | del(.[2])) == (.cameras[4] | del(.[2]))' >/dev/null \
  || fail "zoom and grid frame candidate 5 differently: zoom $(jq -c .zoom_camera "$CAP/state.json"), cell $(jq -c '.cameras[4]' "$CAP/state.json")"
ZOOM=$(capture zoom)
ZOOM_OUT=$("$REGIONS" "$ZOOM.png" $(rect_args "$ZOOM.json" '[.graph, .effect_view]'))
echo "$ZOOM_OUT" | sed 's/^/   zoom: /'
echo "$ZOOM_OUT" | sed -n 1p | awk '{ exit !($2 > 0.02 && $4 >= 5) }' \
  || fail "$ZOOM.png: the network drawing is missing (graph: $(echo "$ZOOM_OUT" | sed -n 1p))"
echo "$ZOOM_OUT" | sed -n 2p | awk '{ exit !($2 > 0.002) }' || fail "$ZOOM.png: the zoomed effect is empty"

note "hide weak links: a click near the right end of the slider; the network draws less"
read -r X Y W < <(jq -r '.fields.weak_links | "\(.[0] | floor) \(.[1] + .[3] / 2 | floor) \(.[2] | floor)"' "$CAP/state.json")
xdotool mousemove --window "$WID" $((X + W * 9 / 10)) "$Y" click 1
xdotool mousemove --window "$WID" 640 790   # off the network: no link highlighted
sleep 0.5
WEAK=$(capture zoom-weak)
WEAK_OUT=$("$REGIONS" "$WEAK.png" $(rect_args "$WEAK.json" '[.graph]'))
echo "$WEAK_OUT" | sed 's/^/   zoom, weak links hidden: /'
FULL_LIT=$(echo "$ZOOM_OUT" | sed -n 1p | awk '{ print $2 }')
WEAK_LIT=$(echo "$WEAK_OUT" | sed -n 1p | awk '{ print $2 }')
awk -v a="$WEAK_LIT" -v b="$FULL_LIT" 'BEGIN { exit !(a < 0.8 * b && a > 0) }' \
  || fail "hiding weak links: the network's lit share went from $FULL_LIT to $WEAK_LIT"

note "Esc: back to the grid"
xdotool key Escape
wait_for "grid mode" state_is '.mode == "grid"'

note "Ctrl+Z: undo the new generation"
xdotool key ctrl+z
wait_for "back at generation 0" state_is '.current == 0 and .selection == [1]'
wait_for "undo saved" session_is '.current == 0'
session_is '(.generations | length) == 2 and .generations[0].selection == [1] and .redo == [1]' >/dev/null \
  || fail "session after undo: $(jq -c '{current, undo, redo, sel: [.generations[].selection]}' "$SESSION")"

# --- export in the background: the window keeps drawing, the file gets the usual mode -----------
# export_gif: Ctrl+E, a click on GIF, a click on Export, all by pointer (no typing); the file
# is the dialog's default for the candidate, in $XDG_DATA_HOME/neatfx/effects.
# With "replace": the file exists, so the first click on Export asks, and a second replaces it.
export_gif() {
  xdotool key ctrl+e
  wait_for "the export dialog" state_is '.export_dialog != null'
  click_at .export_dialog.gif
  wait_for "GIF chosen in the dialog" state_is '.export_dialog.path | endswith(".gif")'
  EXPORT=$(jq -r .export_dialog.path "$CAP/state.json")
  click_at .export_dialog.export
  if [ "${1:-}" = replace ]; then
    wait_for "Export asking to replace $EXPORT" state_is '.export_dialog.replace == true'
    click_at .export_dialog.export
  fi
}
# The dialog checks its request as it is typed (exports::check_request): with the path erased the
# reason shows under a disabled Export and a click on it starts nothing; Escape, and the next
# Ctrl+E proposes the default path again.
note "Ctrl+E, the path erased: Export refused with the reason, nothing starts"
xdotool key ctrl+e
wait_for "the export dialog" state_is '.export_dialog != null'
wait_for "the path field typing" state_is '.keyboard_taken == true'
xdotool key BackSpace   # the proposed path is selected: one key erases it
wait_for "the reason under Export" state_is '.export_dialog.path == "" and (.export_dialog.invalid | test("no output file"))'
click_at .export_dialog.export
sleep 0.5
state_is '.export == null and .last_export.count == 0 and .export_dialog != null' >/dev/null \
  || fail "Export with no path: $(jq -c '{export, last_export, export_dialog}' "$CAP/state.json")"
xdotool key Escape
wait_for "the dialog closed" state_is '.export_dialog == null'
note "Ctrl+E, GIF, Export: candidate 2 as a GIF (48 frames, 512 px)"
export_gif
case "$EXPORT" in "$XDG_DATA_HOME"/neatfx/effects/*.gif) ;; *) fail "the dialog's default path: $EXPORT" ;; esac
wait_for "the export to start" state_is '.export != null or .last_export.count == 1'
EXPORTING=$(capture exporting)   # the status bar's progress and Cancel, over a live grid
jq -e '.export != null' "$EXPORTING.json" >/dev/null && note "captured during the export ($EXPORTING.png)"
wait_for "the export to finish" state_is '.last_export.count == 1 and .export == null'
state_is '.last_export.outcome == "written"' >/dev/null \
  || fail "the export: $(jq -c '{last_export, status}' "$CAP/state.json")"
state_is ".last_export.path == \"$EXPORT\"" >/dev/null || fail "exported to $(jq -r .last_export.path "$CAP/state.json")"
DRAWN=$(jq -r '.last_export.frames_during' "$CAP/state.json")
note "the window drew $DRAWN frames while the export ran; wrote $EXPORT"
[ "$DRAWN" -ge 3 ] || fail "the window drew only $DRAWN frames during the export: it blocked"
head -c 6 "$EXPORT" | grep -q GIF89a || fail "$EXPORT is not a GIF"
MODE=$(stat -c %a "$EXPORT")
[ "$MODE" = 644 ] || fail "$EXPORT has mode $MODE under umask 022, expected 644"
state_is '.status | startswith("Exported ")' >/dev/null || fail "status after the export: $(jq -r .status "$CAP/state.json")"

# Cancel: the same export again, and a click on the status bar's Cancel while it runs: the GIF
# from before stays as it was. An export that ends before the click arrives (a fast machine) is
# tried again; three in a row that never cancel fail.
cp "$EXPORT" "$WORK/first.gif"
done_exports=1
for attempt in 1 2 3; do
  note "export again (it asks before replacing) and click Cancel (attempt $attempt)"
  export_gif replace
  wait_for "the export to start or end" state_is ".export != null or .last_export.count == $((done_exports + 1))"
  if state_is '.export != null' >/dev/null 2>&1; then click_at .export.cancel_button; fi
  done_exports=$((done_exports + 1))
  wait_for "the export to end" state_is ".last_export.count == $done_exports and .export == null"
  state_is '.last_export.outcome == "cancelled"' >/dev/null 2>&1 && break
  cp "$WORK/first.gif" "$EXPORT"
done
state_is '.last_export.outcome == "cancelled"' >/dev/null || fail "Cancel never stopped an export: $(jq -c .last_export "$CAP/state.json")"
cmp -s "$EXPORT" "$WORK/first.gif" || fail "a cancelled export changed $EXPORT"
leftovers=$(find "$XDG_DATA_HOME" -name '*.tmp-*')
[ -z "$leftovers" ] || fail "temporary files left by the exports: $leftovers"
state_is '.status | startswith("Export cancelled")' >/dev/null || fail "status after Cancel: $(jq -r .status "$CAP/state.json")"
xdotool mousemove --window "$WID" 640 400
capture cancelled >/dev/null

# --- 2. kill -9 mid-session, reopen: the state is there ---------------------------------------
note "kill -9, reopen"
kill_editor
jq -e '.current == 0 and (.generations | length) == 2' "$SESSION" >/dev/null || fail "the session file after kill -9"
start_editor "$WORK/cap2"
state_is '.current == 0 and .generations == 2 and .selection == [1]' >/dev/null \
  || fail "reopened in another state: $(jq -c '{current, generations, selection}' "$CAP/state.json")"
wait_for "nine live candidates after reopening" state_is '[.particles[] | select(. > 0)] | length == 9'
check_nine_cells reopened

note "N from generation 0 (a branch), kill -9 at once after the autosave"
xdotool key n
wait_for "the branch saved" session_is '(.generations | length) == 3 and .current == 2'
kill_editor
session_is '.generations[2].parent == 0 and .generations[2].bred_from == [1] and .generations[1].parent == 0' >/dev/null \
  || fail "the branch: $(jq -c '.generations | map({parent, bred_from})' "$SESSION")"

start_editor "$WORK/cap3"
state_is '.current == 2 and .generations == 3' >/dev/null || fail "reopened after the branch: $(cat "$CAP/state.json")"
state_is '.hint == null' >/dev/null || fail "the first-run hint is back after a restart (preferences: $(cat "$PREFS"))"

# --- 3. a typed number, undo's framing, a named star, steering -------------------------------
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'
read -r X Y < <(cell_xy 2)
note "click candidate 3, then click its longest lifetime and type 13.5, Enter"
xdotool mousemove --window "$WID" "$X" "$Y" click 1
wait_for "candidate 3 selected" state_is '.selection == [2] and .tab == "Effect" and .fields.ttl_max != null'
state_is '.fields.loop_period != null and .fields.time_mode != null' >/dev/null \
  || fail "the Effect tab does not show the loop period and the time mode: $(jq -c '.fields | keys' "$CAP/state.json")"
CAMS=$(jq -c .cameras "$CAP/state.json")
TTL_BEFORE=$(jq -c '[.generations[2].candidates[].settings.ttl_max]' "$SESSION")
click_at .fields.ttl_max
wait_for "the field in text mode" state_is '.typing == true and .keyboard_taken == true'
xdotool type --delay 60 "13.5"   # 1 and 3 are shortcuts too (small, large change): they must not fire
xdotool key Return
wait_for "the typed value saved" session_is '(.generations | length) == 4 and .current == 3'
session_is '.generations[3].candidates[2].settings.ttl_max == 13.5' >/dev/null \
  || fail "typed 13.5, saved $(jq -c '.generations[3].candidates[2].settings.ttl_max' "$SESSION")"
session_is "[.generations[3].candidates[].settings.ttl_max] | del(.[2]) == ($TTL_BEFORE | del(.[2]))" >/dev/null \
  || fail "the edit changed other candidates: $(jq -c '[.generations[3].candidates[].settings.ttl_max]' "$SESSION")"
session_is '.evolution.strength == 1' >/dev/null || fail "a shortcut fired while typing: $(jq -c .evolution "$SESSION")"
wait_for "the field closed" state_is '.typing == false and .keyboard_taken == false'
state_is '.mode == "grid"' >/dev/null || fail "Enter in the field zoomed"
wait_for "candidate 3 reframed for its longer life" state_is ".cameras[2] != ($CAMS)[2]"
TYPED=$(capture typed)

note "Ctrl+Z: generation 2 again, framed as before"
xdotool key ctrl+z
wait_for "back at generation 2" state_is '.current == 2'
wait_for "generation 2's framing" state_is ".cameras == $CAMS"

note "star candidate 3 and name it in the Stars tab"
click_at '.star_buttons[2]'
wait_for "candidate 3 starred" session_is '.favourites == [{"generation": 2, "slot": 2, "name": ""}]'
click_at '.tabs.Stars'
wait_for "the Stars tab" state_is '.tab == "Stars" and .fields.favourite_2_2 != null'
click_at '.fields.favourite_2_2'
wait_for "the name field focused" state_is '.keyboard_taken == true'
xdotool type --delay 60 "campfire"   # f, m, r, c are shortcuts outside a field
xdotool key Return
wait_for "the name saved" session_is '.favourites == [{"generation": 2, "slot": 2, "name": "campfire"}]'
session_is '(.generations | length) == 4 and .current == 2' >/dev/null \
  || fail "a shortcut fired while naming: $(jq -c '{current, n: (.generations | length)}' "$SESSION")"
STARS=$(capture stars)

wait_for "the name field closed" state_is '.keyboard_taken == false'

note "Ctrl+S and a name typed at once: saved as campfire.neatfx in the effects folder, mode 0644, the folder kept"
EFFECTS=$XDG_DATA_HOME/neatfx/effects
SAVED=$EFFECTS/campfire.neatfx
xdotool key ctrl+s
xdotool type --delay 40 "campfire"   # while the dialog opens: nothing lost, no shortcut; .neatfx added
xdotool key Return
wait_for "$SAVED" test -s "$SAVED"
MODE=$(stat -c %a "$SAVED")
[ "$MODE" = 644 ] || fail "$SAVED has mode $MODE under umask 022, expected 644"
"$NEATFX" validate "$SAVED" >/dev/null || fail "$SAVED is not a valid effect: $("$NEATFX" validate "$SAVED" 2>&1)"
wait_for "the save's folder in $PREFS" jq -e --arg d "$EFFECTS" '.last_folder == $d and .recent_folders[0] == $d' "$PREFS"
session_is '(.generations | length) == 4 and .current == 2' >/dev/null \
  || fail "a shortcut fired while typing the file name: $(jq -c '{current, n: (.generations | length)}' "$SESSION")"
wait_for "the dialog closed" state_is '.keyboard_taken == false'

note "1: small change; M: more like this from candidate 3"
xdotool key 1
wait_for "small change saved" session_is '.evolution.strength == 0.5'
xdotool key m
wait_for "a generation more like candidate 3" session_is '(.generations | length) == 5 and .current == 4'
session_is '.generations[4].parent == 2 and .generations[4].bred_from == [2]' >/dev/null \
  || fail "more like this: $(jq -c '.generations[4] | {parent, bred_from}' "$SESSION")"

note "an impossible value: shortest lifetime 99 s, above the longest; corrected and explained"
wait_for "the new nine live" state_is '.current == 4 and ([.particles[] | select(. > 0)] | length) == 9'
read -r X Y < <(cell_xy 1)
xdotool mousemove --window "$WID" "$X" "$Y" click 1
click_at '.tabs.Effect'
wait_for "candidate 2 selected, its fields shown" state_is '.selection == [1] and .tab == "Effect" and .fields.ttl_min != null'
click_at .fields.ttl_min
wait_for "the field in text mode" state_is '.typing == true and .keyboard_taken == true'
xdotool type --delay 60 "99"
xdotool key Return
wait_for "the corrected edit saved" session_is '(.generations | length) == 6 and .current == 5'
session_is '.generations[5].candidates[1].settings | .ttl_min == 99 and .ttl_max == 99' >/dev/null \
  || fail "99 s shortest: $(jq -c '.generations[5].candidates[1].settings | {ttl_min, ttl_max}' "$SESSION")"
state_is '.settings_note | test("is now 99.*must be at least")' >/dev/null \
  || fail "no explanation next to the field: $(jq -c .settings_note "$CAP/state.json")"

# --- 4. the class: chosen in the Effect tab and by the arrow beside Reset; one undo each ------
note "Effect tab: class beam (a reset in it), then the Reset arrow: trail; Ctrl+Z twice"
click_at '.tabs.Effect'
wait_for "the class field" state_is '.tab == "Effect" and .fields.class != null'
click_at .fields.class
wait_for "the class list open" state_is '.fields.class_beam != null'
click_at .fields.class_beam
wait_for "nine beams saved" session_is '(.generations | length) == 7 and .current == 6 and .class == "beam"'
session_is '[.generations[6].candidates[].class] | unique == ["beam"]' >/dev/null \
  || fail "the reset in beam: $(jq -c '[.generations[6].candidates[].class]' "$SESSION")"
wait_for "nine live beams" state_is '[.particles[] | select(. > 0)] | length == 9'
BEAMS=$(capture beams)
click_at .fields.reset_class
wait_for "the Reset arrow's list open" state_is '.fields.class_trail != null'
click_at .fields.class_trail
wait_for "nine trails saved" session_is '(.generations | length) == 8 and .current == 7 and .class == "trail"'
xdotool key ctrl+z
wait_for "back at the beams" session_is '.current == 6 and .class == "beam"'
xdotool key ctrl+z
wait_for "back at generation 5, generic" session_is '.current == 5 and .class == "generic"'
xdotool key r
wait_for "a reset in the class on screen" session_is '(.generations | length) == 9 and .current == 8 and .class == "generic"'
session_is '[.generations[8].candidates[].class] | unique == ["generic"]' >/dev/null \
  || fail "R after undoing the class: $(jq -c '[.generations[8].candidates[].class]' "$SESSION")"

# --- 5. the history tree, the library, the file browser -----------------------------------------
note "History tab: a node per bred generation with its edits folded in, each with its thumbnail"
BRED=$(jq '[.generations[] | select(.origin != "edit")] | length' "$SESSION")
EDITS=$(jq '[.generations[] | select(.origin == "edit")] | length' "$SESSION")
[ "$EDITS" -ge 1 ] || fail "the session holds no edit to fold"
click_tab_at '.tabs.History'
wait_for "a tree of $BRED nodes ($EDITS edits folded in)" state_is ".tab == \"History\" and .history.nodes == $BRED"
wait_for "every thumbnail drawn" state_is '.thumbnails_waiting == 0'
TREE=$(capture history)
# Each thumbnail but the current one (its frame is lit): an effect drawn is some lit pixels (an
# empty square has none). Effects framed over a long life are small, so a few pixels count.
CURRENT_ROW=$(jq '[.history.targets[]] | index('"$(jq .current "$SESSION")"') // -1' "$TREE.json")
# shellcheck disable=SC2046
PICTURES=$("$REGIONS" "$TREE.png" $(jq -r --argjson c "$CURRENT_ROW" '.history.rows | to_entries | map(select(.key != $c) | .value | "\(.[0]|floor),\(.[1]|floor),40,40") | join(" ")' "$TREE.json"))
SHOWN=$(echo "$PICTURES" | wc -l)
LIT=$(echo "$PICTURES" | awk '$2 > 0.003' | wc -l)
note "thumbnails lit: $LIT of $SHOWN (the current node's aside)"
[ "$LIT" -ge $(((SHOWN + 1) / 2)) ] || fail "only $LIT of $SHOWN thumbnails show an effect: $PICTURES"
TARGET=$(jq '.history.targets[0]' "$TREE.json")
click_at '.history.rows[0]'
wait_for "back at the first node (generation $TARGET)" session_is ".current == $TARGET"
session_is "$TARGET == 0 or .generations[$TARGET].origin == \"edit\"" >/dev/null \
  || fail "the first node went to generation $TARGET, which is not generation 0 or one of its edits"

note "Library tab: a preset, the star campfire and campfire.neatfx among the recent files"
cp "$SAVED" "$NEATFX_PRESETS_DIR/fire preset.neatfx"
click_tab_at '.tabs.Library'
wait_for "the library's three lists" state_is '.tab == "Library" and .library.preset_count == 1 and .library.star_count == 1 and .library.recent_count >= 1'
wait_for "every thumbnail drawn" state_is '.thumbnails_waiting == 0'
LIBRARY=$(capture library)
N0=$(jq '.generations | length' "$SESSION")
click_at '.library.stars[0]'
wait_for "a generation seeded by the star" session_is "(.generations | length) == $((N0 + 1)) and .generations[-1].origin == \"seed\" and .generations[-1].source == \"campfire\""
click_at '.library.presets[0]'
wait_for "a generation seeded by the preset" session_is "(.generations | length) == $((N0 + 2)) and .generations[-1].source == \"fire preset.neatfx\""

note "Ctrl+O: the browser lists the effects folder; a click on campfire.neatfx picks it, Open opens it"
xdotool key ctrl+o
wait_for "the browser in $EFFECTS" state_is ".browser.folder == \"$EFFECTS\" and .browser.file_count >= 1"
BROWSER=$(capture browser)
click_at '.browser.files[0]'
click_at '.open_dialog.open'
wait_for "campfire.neatfx opened" session_is "(.generations | length) == $((N0 + 3)) and .generations[-1].source == \"campfire.neatfx\""
wait_for "the dialog closed" state_is '.keyboard_taken == false'
note "history $TREE.png, library $LIBRARY.png, browser $BROWSER.png"

note "A narrow window: the side panel keeps the six tabs' names whole and the stage narrows"
TABS_WIDE=$(jq -c '.tabs | map_values(.[2])' "$CAP/state.json")
CELL_WIDE=$(jq '.cell_images[0][2]' "$CAP/state.json")
xdotool windowsize "$WID" 900 700
wait_for "the window at 900 x 700" state_is '.window == [900, 700]'
wait_for "the stage laid out again" state_is ".cell_images[0][2] < $CELL_WIDE"
NARROW=$(capture narrow)
TABS_NARROW=$(jq -c '.tabs | map_values(.[2])' "$NARROW.json")
[ "$TABS_NARROW" = "$TABS_WIDE" ] || fail "the tabs shrank in a 900 px window (their names cut): $TABS_WIDE at first, $TABS_NARROW now"
jq -e '([.tabs[] | .[0] + .[2]] | max) <= .window[0]' "$NARROW.json" >/dev/null \
  || fail "a tab reaches past the window's right edge: $(jq -c .tabs "$NARROW.json")"
kill_editor
note "ok: screenshots in $WORK (grid-1.png, zoom.png, exporting.png, cancelled.png, reopened-1.png, typed.png, stars.png, history.png, library.png, browser.png, narrow.png, ...)"
