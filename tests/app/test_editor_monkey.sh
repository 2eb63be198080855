#!/usr/bin/env bash
# The editor survives random real input: for each class, a fresh session under Xvfb gets a fixed
# time of seeded random X events from xdotool (clicks with and without Ctrl/Shift, double clicks,
# drags, the wheel, every shortcut, the Save/Open/Export/Publish dialogs opened, typed into and closed or
# confirmed, typing anywhere). The editor must stay alive (under ASan + UBSan in the sanitizer
# pass, any report fails), and after kill -9 the session must reopen as it was autosaved.
# Before the beam run: the crash of issue 19, Surprise me with a strength of 30 kept in the
# session file, must give a new generation and a message. Before the trail run: a PNG opened as
# an effect must give a message, with its bytes written as \xNN. Before the generic run: the help
# and the Open dialog shown in the same frame.
#
#   test_editor_monkey.sh NEATFX WORKDIR     (NEATFX_MONKEY_SECONDS per class, 20 by default)
set -euo pipefail

NEATFX=$1
WORK=$2
SECONDS_PER_CLASS=${NEATFX_MONKEY_SECONDS:-20}
CAP=$WORK/cap
# shellcheck source=tests/app/editor_harness.sh
source "$(dirname "$0")/editor_harness.sh"
export HOME=$WORK/home   # typed paths never reach the user's files
mkdir -p "$HOME"

KEYS=(n shift+n m 1 2 3 t r f z Return Escape space period question F1 F12 ctrl+z ctrl+y ctrl+shift+z
      Tab BackSpace Delete Up Down Left Right Home End)
DIALOGS=(ctrl+s ctrl+o ctrl+e ctrl+p)
CHARS=abcdefghijklmnopqrstuvwxyz0123456789._   # no leading '-': xdotool would take it for an option
W=1280 H=800

random_text() {
  local n=$((1 + RANDOM % 8)) out= i
  for ((i = 0; i < n; i++)); do out+=${CHARS:RANDOM % ${#CHARS}:1}; done
  printf '%s' "$out"
}
alive() {
  kill -0 "$APP_PID" 2>/dev/null && return 0
  local rc=0; wait "$APP_PID" 2>/dev/null || rc=$?
  APP_PID=
  local report; report=$(sanitizer_report || true)
  fail "the editor died (status $rc) after: $1${report:+ — $report}"
}

# One random action; its description goes to the action log.
act() {
  local x=$((RANDOM % W)) y=$((RANDOM % H)) what
  case $((RANDOM % 10)) in
    0|1) local mod=${MODS[RANDOM % ${#MODS[@]}]}
         what="click $mod at $x,$y"
         if [ -n "$mod" ]; then xdotool mousemove --window "$WID" $x $y keydown "$mod" click 1 keyup "$mod"
         else xdotool mousemove --window "$WID" $x $y click 1; fi ;;
    2)   what="double click at $x,$y"
         xdotool mousemove --window "$WID" $x $y click --repeat 2 --delay 80 1 ;;
    3)   local x2=$((RANDOM % W)) y2=$((RANDOM % H))
         what="drag $x,$y to $x2,$y2"
         xdotool mousemove --window "$WID" $x $y mousedown 1 sleep 0.05 \
           mousemove --window "$WID" $(((x + x2) / 2)) $(((y + y2) / 2)) sleep 0.05 \
           mousemove --window "$WID" $x2 $y2 sleep 0.05 mouseup 1 ;;
    4)   local b=$((4 + RANDOM % 2)) n=$((1 + RANDOM % 5))
         what="wheel $b x$n at $x,$y"
         xdotool mousemove --window "$WID" $x $y click --repeat $n --delay 30 $b ;;
    5|6) local k=${KEYS[RANDOM % ${#KEYS[@]}]}
         what="key $k"
         xdotool key "$k" ;;
    7)   local d=${DIALOGS[RANDOM % ${#DIALOGS[@]}]} t; t=$(random_text)
         local close=$([ $((RANDOM % 3)) -eq 0 ] && echo Return || echo Escape)
         what="$d, type '$t', $close"
         xdotool key "$d" sleep 0.2 type --delay 20 "$t"
         xdotool key "$close" ;;
    8)   local t; t=$(random_text)
         what="type '$t'"
         xdotool type --delay 20 "$t" ;;
    9)   what="right click at $x,$y"
         xdotool mousemove --window "$WID" $x $y click 3 ;;
  esac
  echo "$what" >>"$ACTIONS"
  sleep 0.0$((RANDOM % 8))
  alive "$what"
}
MODS=("" "" ctrl shift)

# saved_matches_live: the autosaved file has caught up with the live state.
saved_matches_live() {
  [ "$(jq -c '[.generations, .current, .selection]' "$CAP/state.json")" = \
    "$(jq -c '[(.generations | length), .current, .generations[.current].selection]' "$SESSION")" ]
}

for i in 0 1 2 3; do
  cls=$(echo generic beam plane trail | cut -d' ' -f$((i + 1)))
  SESSION=$WORK/$cls.json
  ACTIONS=$WORK/$cls-actions.log
  export EDITOR_CLASS=$cls EDITOR_SEED=$((21 + i))
  note "$cls: a new session"
  start_editor "$WORK/cap-$cls-1"
  wait_for "a $cls session saved" session_is ".generations | length == 1"
  jq -e --arg c "$cls" '.class == $c' "$SESSION" >/dev/null || fail "the new session's class: $(jq -c .class "$SESSION")"

  if [ "$cls" = generic ]; then
    # Found by this test under ASan: the help shown in the frame a dialog opens (? and Ctrl+O in
    # one batch of keys) tripped ImGui 1.86's assertion on a window appearing behind a new modal.
    note "generic: ? and Ctrl+O at once"
    xdotool key --delay 0 question ctrl+o
    wait_for "the Open dialog over the help" state_is '.help and .open_dialog != null'
    alive "? and Ctrl+O at once"
    xdotool key Escape
    wait_for "the dialog closed" state_is '.open_dialog == null'
    xdotool key Escape
    wait_for "the help closed" state_is '.help == false'
    note "generic: F1 with the Open dialog up"
    xdotool key ctrl+o
    wait_for "the Open dialog" state_is '.open_dialog != null'
    xdotool key F1
    wait_for "the help behind the dialog" state_is '.help and .open_dialog != null'
    alive "F1 with the Open dialog up"
    xdotool key Escape
    wait_for "the dialog closed" state_is '.open_dialog == null'
    xdotool key F1
    wait_for "the help closed" state_is '.help == false'
  fi

  if [ "$cls" = beam ]; then
    note "beam: strength 30 in the session file, reopen, pick, Shift+N (Surprise me)"
    kill_editor
    jq '.evolution.strength = 30' "$SESSION" >"$SESSION.new" && mv "$SESSION.new" "$SESSION"
    start_editor "$WORK/cap-$cls-strength"
    read -r X Y < <(cell_xy 4)
    xdotool mousemove --window "$WID" "$X" "$Y" click 1
    wait_for "candidate 5 selected" state_is '.selection == [4]'
    xdotool key shift+n
    wait_for "a generation from Surprise me" state_is '.generations == 2 and .current == 1'
    alive "Shift+N with strength 30"
    state_is '.status | test("surprise me")' >/dev/null || fail "status after Shift+N: $(jq -r .status "$CAP/state.json")"
  fi

  if [ "$cls" = trail ]; then
    # Found by this test in CI: a PNG opened as an effect gave a message quoting its bytes,
    # and the state's JSON threw on the byte 0x89.
    note "trail: Ctrl+O on a PNG named like an effect"
    printf '\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR' >"$HOME/picture.neatfx"
    xdotool key ctrl+o sleep 0.3 type --delay 20 "$HOME/picture.neatfx"
    xdotool key Return
    wait_for "the Open error in the status bar" state_is '.status | test("not valid JSON")'
    alive "Ctrl+O on a PNG"
    state_is '.status | test("\\\\x89")' >/dev/null || fail "the byte is not written as \\x89: $(jq -r .status "$CAP/state.json")"
  fi

  note "$cls: $SECONDS_PER_CLASS s of random input (seed $((1000 + i)), actions in $ACTIONS)"
  RANDOM=$((1000 + i))
  : >"$ACTIONS"
  end=$((SECONDS + SECONDS_PER_CLASS))
  count=0
  while [ "$SECONDS" -lt "$end" ]; do act; count=$((count + 1)); done
  xdotool key Escape Escape   # close what the last actions left open, so the state settles
  alive "the last action"
  wait_for "the autosave to catch up with the window" saved_matches_live
  LIVE=$(jq -c '{generations, current, selection}' "$CAP/state.json")
  note "$cls: $count actions, alive; live state $LIVE"

  kill_editor
  start_editor "$WORK/cap-$cls-2"
  REOPENED=$(jq -c '{generations, current, selection}' "$CAP/state.json")
  [ "$REOPENED" = "$LIVE" ] || fail "$cls: reopened as $REOPENED, was $LIVE"
  wait_for "nine live candidates after reopening" state_is '[.particles[] | select(. > 0)] | length == 9'
  kill_editor
done
note "ok: the editor lived through random input in all four classes, and each session reopened"
