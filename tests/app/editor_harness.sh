# Shared by the editor's Xvfb tests (sourced): a private X server, the editor started and killed,
# waits on conditions, and clicks and captures at the rectangles the editor reports (state.json).
# The caller sets NEATFX and WORK (emptied and made here; the session is SESSION, WORK/session.json)
# and, for check_nine_cells, REGIONS (image_regions); EDITOR_SEED and EDITOR_CLASS pick a new
# session's seed (11) and class (generic).
TIMEOUT=${NEATFX_TEST_TIMEOUT:-90}
rm -rf "$WORK"
mkdir -p "$WORK"
SESSION=$WORK/session.json
umask 022                        # the exported file's mode is checked against it
export XDG_DATA_HOME=$WORK/data  # the dialogs' default folders: never the user's own
export XDG_CONFIG_HOME=$WORK/config  # the preferences file: never the user's own
PREFS=$XDG_CONFIG_HOME/neatfx/preferences.json

# On failure, the editor's last state and what it and Xvfb printed come with the message: CI
# shows only this output.
fail() {
  echo "FAIL: $*" >&2
  if [ -n "${CAP:-}" ] && [ -s "$CAP/state.json" ]; then  # the editor's last state, its rectangles left out
    echo "--- the editor's state:" >&2
    jq -c 'del(.. | select(type == "array" and length == 4 and all(type == "number")))' "$CAP/state.json" 2>&1 | head -c 4000 >&2
    echo >&2
  fi
  for log in "$WORK/editor.log" "$WORK/xvfb.log"; do
    if [ -s "$log" ]; then echo "--- last lines of $log:" >&2; tail -n 40 "$log" >&2; fi
  done
  exit 1
}
for tool in Xvfb xdotool jq; do
  command -v "$tool" >/dev/null || fail "$tool is not installed (scripts/setup installs it)"
done
note() { echo "-- $*"; }

XVFB_PID=
APP_PID=
cleanup() {
  if [ -n "$APP_PID" ]; then kill -9 "$APP_PID" 2>/dev/null || true; fi
  if [ -n "$XVFB_PID" ]; then kill "$XVFB_PID" 2>/dev/null || true; wait "$XVFB_PID" 2>/dev/null || true; fi
}
trap cleanup EXIT

# -displayfd: Xvfb takes a free display number itself and writes it to the file, so tests running
# side by side never race for one. -noreset: without it the server resets whenever its last client
# goes (after the xdotool probe below, after a killed editor), and an editor started during the
# reset cannot open the display.
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp -noreset 3>"$WORK/display" >"$WORK/xvfb.log" 2>&1 &
XVFB_PID=$!
for _ in $(seq 1 100); do
  [ -s "$WORK/display" ] && break
  kill -0 "$XVFB_PID" 2>/dev/null || fail "Xvfb did not start: $(cat "$WORK/xvfb.log")"
  sleep 0.1
done
DISP=$(tr -dc 0-9 <"$WORK/display")
[ -n "$DISP" ] || fail "Xvfb named no display"
export DISPLAY=":$DISP"
for _ in $(seq 1 100); do
  xdotool getmouselocation >/dev/null 2>&1 && break
  kill -0 "$XVFB_PID" 2>/dev/null || fail "Xvfb did not start: $(cat "$WORK/xvfb.log")"
  sleep 0.1
done
xdotool getmouselocation >/dev/null 2>&1 || fail "Xvfb :$DISP does not answer"

# wait_for DESCRIPTION COMMAND...: retries COMMAND until it succeeds or TIMEOUT seconds pass.
wait_for() {
  local what=$1; shift
  local end=$((SECONDS + TIMEOUT))
  until "$@" >/dev/null 2>&1; do
    [ "$SECONDS" -lt "$end" ] || fail "timed out waiting for: $what"
    if [ -n "$APP_PID" ] && ! kill -0 "$APP_PID" 2>/dev/null; then
      local rc=0; wait "$APP_PID" 2>/dev/null || rc=$?
      APP_PID=
      fail "the editor exited (status $rc) while waiting for: $what"
    fi
    sleep 0.2
  done
}
state_is() { jq -e "$1" "$CAP/state.json"; }   # a jq condition on the live state
session_is() { jq -e "$1" "$SESSION"; }        # a jq condition on the autosaved session

# A sanitizer's report in the editor's log: named in the failure message.
sanitizer_report() {
  grep -E -m1 'ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY: (Address|Undefined)' "$WORK/editor.log"
}
start_editor() {  # start_editor CAPTURE_DIR
  CAP=$1
  echo "--- start" >>"$WORK/editor.log"
  "$NEATFX" --session "$SESSION" --seed "${EDITOR_SEED:-11}" --class "${EDITOR_CLASS:-generic}" \
    --test-capture "$CAP" >>"$WORK/editor.log" 2>&1 &
  APP_PID=$!
  local end=$((SECONDS + TIMEOUT))
  until xdotool search --name '^neatfx' >/dev/null 2>&1; do
    [ "$SECONDS" -lt "$end" ] || fail "timed out waiting for: the editor's window"
    if ! kill -0 "$APP_PID" 2>/dev/null; then
      local rc=0; wait "$APP_PID" 2>/dev/null || rc=$?
      APP_PID=
      local report; report=$(sanitizer_report || true)
      fail "the editor exited (status $rc) before its window opened${report:+: $report}"
    fi
    sleep 0.2
  done
  WID=$(xdotool search --name '^neatfx' | head -1)
  wait_for "the first frames" state_is '.frame >= 3'
  xdotool mousemove --window "$WID" 640 400
  xdotool windowfocus "$WID" 2>/dev/null || true   # no window manager: focus it ourselves
}
kill_editor() {
  kill -9 "$APP_PID"
  wait "$APP_PID" 2>/dev/null || true
  APP_PID=
}
# The centre of candidate SLOT's picture, from the layout the editor reports.
cell_xy() { jq -r ".cell_images[$1] | \"\(.[0] + .[2] / 2 | floor) \(.[1] + .[3] / 2 | floor)\"" "$CAP/state.json"; }
# capture NAME: press F12 and wait for the next capture-NNN.png; prints its path without .png.
capture() {
  local n; n=$(find "$CAP" -name 'capture-*.png' | wc -l)
  local next; next=$(printf '%s/capture-%03d' "$CAP" $((n + 1)))
  xdotool key F12
  wait_for "capture $next.png" test -s "$next.png"
  cp "$next.png" "$WORK/$1.png"
  cp "$next.json" "$WORK/$1.json"
  echo "$next"
}
rect_args() {  # rect_args JSON JQ_PATH_TO_LIST_OF_RECTS
  jq -r "$2 | map(\"\(.[0]|floor),\(.[1]|floor),\(.[2]|floor),\(.[3]|floor)\") | join(\" \")" "$1"
}
# settled_centre JQ_PATH: sets X and Y to the centre of the rectangle the state names, once the
# states of two frames agree on it. One state can pair a rectangle drawn before an action with the
# session after it (a new generation clears the selection and moves the panel's fields down), so
# one read can be a frame out of date in the sanitizer build's slow frames.
settled_centre() {
  local query="[.frame, ($1 | \"\(.[0] + .[2] / 2 | floor) \(.[1] + .[3] / 2 | floor)\")] | @tsv"
  local end=$((SECONDS + TIMEOUT)) frame at last_frame last_at
  IFS=$'\t' read -r last_frame last_at < <(jq -r "$query" "$CAP/state.json")
  while :; do
    sleep 0.05
    IFS=$'\t' read -r frame at < <(jq -r "$query" "$CAP/state.json") || continue
    if [ "$frame" != "$last_frame" ] && [ "$at" = "$last_at" ]; then read -r X Y <<<"$at"; return; fi
    [ "$frame" = "$last_frame" ] || { last_frame=$frame; last_at=$at; }
    [ "$SECONDS" -lt "$end" ] || fail "timed out waiting for $1 to stay in place"
  done
}
# click_at JQ_PATH: a click at the centre of the rectangle the state names.
click_at() {
  settled_centre "$1"
  xdotool mousemove --window "$WID" "$X" "$Y" click 1
}
# click_tab_at JQ_PATH: the same for a side-panel tab, with the pointer resting on it first, as a
# person's does: a pointer that jumps from one tab straight onto another and clicks at once (a
# tooltip open) lost the click in ImGui's tab bar.
click_tab_at() {
  settled_centre "$1"
  xdotool mousemove --window "$WID" "$X" "$Y" sleep 0.25 click 1
}

# check_nine_cells NAME: every candidate shows an effect. A cell counts once it is lit (over 0.2%
# of its pixels) in one of up to 8 captures about half a second apart: an effect that emits in
# bursts can be dark between two of them, but none of the nine may stay dark throughout.
check_nine_cells() {
  local seen=(0 0 0 0 0 0 0 0 0) shot out lit i k
  for shot in 1 2 3 4 5 6 7 8; do
    k=$(capture "$1-$shot")
    # shellcheck disable=SC2046
    out=$("$REGIONS" "$k.png" $(rect_args "$k.json" '.cell_images'))
    echo "$out" | sed "s/^/   $1 $shot, cell: /"
    i=0
    while read -r _ frac _; do
      awk -v f="$frac" 'BEGIN { exit !(f > 0.002) }' && seen[i]=1
      i=$((i + 1))
    done <<< "$out"
    lit=0
    for i in 0 1 2 3 4 5 6 7 8; do lit=$((lit + seen[i])); done
    [ "$lit" -eq 9 ] && return 0
    sleep 0.5
  done
  fail "$1: only $lit of 9 cells showed an effect in 8 captures"
}
