#!/usr/bin/env bash
# The editor's GPU simulation under Xvfb, with real X input (issue 20, item 3): View > "Simulate on
# the graphics card" moves the generic candidates onto the GPU (Mesa llvmpipe here), which steps
# them and draws them from its buffer; all nine cells stay lit, the choice is kept in the
# preferences, and unticking it brings them back to the processor.
#
#   test_editor_gpu.sh NEATFX IMAGE_REGIONS WORKDIR
set -euo pipefail

NEATFX=$1
REGIONS=$2
WORK=$3
# shellcheck source=tests/app/editor_harness.sh
source "$(dirname "$0")/editor_harness.sh"

# toggle_gpu ON: open the View menu and click the checkbox, as a person does (the pointer rests on
# each before the click), until the preferences say ON; then close the menu.
toggle_gpu() {
  click_tab_at '.toolbar.view'
  wait_for "the View menu open" state_is '.view.gpu_simulation != null'
  click_tab_at '.view.gpu_simulation'
  wait_for "the choice saved" jq -e ".gpu_simulation == $1" "$PREFS"
  xdotool mousemove --window "$WID" 640 790 sleep 0.25 click 1  # on the status line: closes the menu
  wait_for "the View menu closed" state_is '.view == null'
}

start_editor "$WORK/cap"
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'
state_is '.gpu == [false,false,false,false,false,false,false,false,false]' >/dev/null \
  || fail "cells on the GPU before it was asked: $(jq -c .gpu "$CAP/state.json")"

note "View > Simulate on the graphics card"
toggle_gpu true
# A candidate the GPU cannot express (a recurrent network) stays on the processor and says so.
wait_for "the candidates on the GPU" state_is '[.gpu[] | select(.)] | length >= 7'
note "on the GPU: $(jq -c .gpu "$CAP/state.json")"
F0=$(jq .frame "$CAP/state.json")
check_nine_cells gpu
wait_for "frames drawn after the captures, still on the GPU" state_is ".frame > $F0 and ([.gpu[] | select(.)] | length >= 7)"

note "untick it: back to the processor"
toggle_gpu false
wait_for "the candidates on the processor" state_is '.gpu == [false,false,false,false,false,false,false,false,false]'
check_nine_cells cpu
kill_editor
echo "app_editor_gpu: passed"
