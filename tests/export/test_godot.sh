#!/bin/bash
# `neatfx export godot` in the real engine: Godot 3 (Debian godot3, GLES3 on Mesa llvmpipe) runs
# the exported preview scene under Xvfb with --fixed-fps 60; a GDScript saves the window after
# FRAMES frames and quits. The picture must be near neatfx's own render of the same effect from
# the same camera at the same time (image_distance: 16x16 cell means), and a different effect's
# render (the negative control) must be far from it.
# Usage: test_godot.sh NEATFX IMAGE_DISTANCE EFFECT CONTROL_EFFECT WORK_DIR (bench/targets/burst.neatfx
# beside CONTROL_EFFECT is one of the extra effects run at the end)
set -u
NEATFX=$1
DISTANCE=$2
EFFECT=$3
CONTROL=$4
WORK=$5
FRAMES=90                        # 1.5 s at 60 fps
CAMERA=30,20,6                   # yaw, pitch (degrees), distance (units)
SIZE=128
LIMIT=10                         # image_distance below which two pictures show the same effect, 0..255
rm -rf "$WORK"
mkdir -p "$WORK/home" "$WORK/config" "$WORK/data" "$WORK/cache"
export HOME=$WORK/home XDG_CONFIG_HOME=$WORK/config XDG_DATA_HOME=$WORK/data XDG_CACHE_HOME=$WORK/cache
# Godot 3.2.3 makes user://logs before its parents on a first run and reports an ERROR; the
# project's user folder (config/name "neatfx effect") is made here as the editor would have.
mkdir -p "$XDG_DATA_HOME/godot/app_userdata/neatfx effect"

fail() {
  echo "FAIL: $*" >&2
  for log in "$WORK/godot.log" "$WORK/xvfb.log"; do
    if [ -s "$log" ]; then echo "--- last lines of $log:" >&2; tail -n 40 "$log" >&2; fi
  done
  exit 1
}
for tool in Xvfb godot3 timeout jq; do
  command -v "$tool" >/dev/null || fail "$tool is not installed (scripts/setup installs it)"
done

# A free display number: no lock file and no socket.
DISP=
for n in $(seq 161 230); do
  if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then DISP=$n; break; fi
done
[ -n "$DISP" ] || fail "no free X display number"
XVFB_PID=
cleanup() {
  if [ -n "$XVFB_PID" ]; then kill "$XVFB_PID" 2>/dev/null || true; wait "$XVFB_PID" 2>/dev/null || true; fi
}
trap cleanup EXIT
# -noreset: the server stays when Godot, its only client, goes.
Xvfb ":$DISP" -screen 0 640x480x24 -nolisten tcp -noreset >"$WORK/xvfb.log" 2>&1 &
XVFB_PID=$!
export DISPLAY=":$DISP"
for _ in $(seq 1 100); do
  [ -e "/tmp/.X11-unix/X$DISP" ] && break
  kill -0 "$XVFB_PID" 2>/dev/null || fail "Xvfb did not start"
  sleep 0.1
done
[ -e "/tmp/.X11-unix/X$DISP" ] || fail "Xvfb :$DISP did not open its socket"

# godot_picture EFFECT NAME [FRAMES]: exports EFFECT, runs its preview in Godot for FRAMES frames
# (default $FRAMES), leaves $WORK/NAME.png; fails on any error Godot reports (a shader that does
# not compile, a scene that does not load).
godot_picture() {
  local dir=$WORK/$2 frames=${3:-$FRAMES}
  "$NEATFX" export godot "$1" -o "$dir" --size ${SIZE}x$SIZE --camera $CAMERA >"$WORK/export.log" 2>&1 ||
    fail "neatfx export godot $1: $(cat "$WORK/export.log")"
  cat >"$dir/capture.gd" <<GD
# The test's main loop: the preview scene for $frames frames, then the window to a PNG.
extends SceneTree

var frames = 0

func _initialize():
	change_scene("res://preview.tscn")

func _idle(_delta):
	frames += 1
	if frames == $frames:
		var image = get_root().get_texture().get_data()
		image.flip_y()
		image.save_png("$WORK/$2.png")
		quit()
	return false
GD
  LANG=en_US.UTF-8 LC_ALL= timeout -k 5 120 godot3 --path "$dir" --video-driver GLES3 --audio-driver Dummy \
    --fixed-fps 60 --resolution ${SIZE}x$SIZE \
    --no-window -s capture.gd >"$WORK/godot.log" 2>&1
  local rc=$?
  [ $rc = 0 ] || fail "godot3 exited $rc"
  [ -s "$WORK/$2.png" ] || fail "godot3 saved no picture"
  grep -q "ERROR" "$WORK/godot.log" && fail "godot3 reported errors"
  return 0
}

neatfx_picture() {  # EFFECT NAME: neatfx's render of EFFECT at FRAMES / 60 s from the camera
  "$NEATFX" render "$1" -o "$WORK/$2.png" --size ${SIZE}x$SIZE --camera $CAMERA \
    --warmup "$(awk -v f=$FRAMES 'BEGIN { print f / 60 }')" >"$WORK/render.log" 2>&1 || fail "neatfx render $1: $(cat "$WORK/render.log")"
}

distance() {  # A B: the cell distance, 0..255
  "$DISTANCE" "$1" "$2" >"$WORK/distance.log" 2>&1 || fail "image_distance: $(cat "$WORK/distance.log")"
  sed -n 's/^distance //p' "$WORK/distance.log"
}

godot_picture "$EFFECT" godot
neatfx_picture "$EFFECT" neatfx
neatfx_picture "$CONTROL" control
same=$(distance "$WORK/godot.png" "$WORK/neatfx.png")
other=$(distance "$WORK/godot.png" "$WORK/control.png")
echo "godot vs neatfx: $same; godot vs the control effect: $other (the same effect: < $LIMIT)"
awk -v d="$same" -v t="$LIMIT" 'BEGIN { exit !(d < t) }' || fail "Godot's picture is $same from neatfx's (want < $LIMIT)"
awk -v d="$other" -v t="$LIMIT" 'BEGIN { exit !(d >= t) }' || fail "the control effect passes as the same ($other < $LIMIT)"
# More networks and settings through Godot's shader compiler: activations, hidden nodes, input T
# (effect.gd, looping and since the start), bursts, alpha blending. Each must load and run without an error.
"$NEATFX" random --class generic --seed 3 --activation gaussian -o "$WORK/r.neatfx" >/dev/null || fail "neatfx random"
"$NEATFX" offspring "$WORK/r.neatfx" --count 9 --seed 5 --strength 4 -o "$WORK/off" >/dev/null || fail "neatfx offspring"
"$NEATFX" random --class generic --seed 4 --activation step -o "$WORK/step.neatfx" >/dev/null || fail "neatfx random"
jq '.settings.blend = "alpha"' "$EFFECT" >"$WORK/alpha.neatfx" || fail "jq"
# The time input T as a loop phase (format 3) and as the seconds since the start (a format-2 file).
data="$(dirname "$EFFECT")/../../io/data"
extra="$WORK/step.neatfx $WORK/alpha.neatfx $(dirname "$CONTROL")/burst.neatfx $data/v3/generic_time_loop.neatfx $data/v2/generic_time.neatfx"
for f in "$WORK"/off/*.neatfx; do
  "$NEATFX" export godot "$f" -o "$WORK/probe" >/dev/null 2>&1 && extra="$extra $f"   # Godot refuses some emissions
done
n=0
for f in $extra; do
  n=$((n + 1))
  godot_picture "$f" "extra_$n" 3
done
grep -q "explosiveness = 1.0" "$WORK"/extra_3/effect.tscn || fail "the burst effect is not one burst in Godot"
grep -q "blend_mix" "$WORK"/extra_2/nfx_draw.shader || fail "the alpha effect does not blend by alpha in Godot"
[ "$n" -ge 5 ] || fail "only $n extra effects could be exported to Godot"
grep -l "effect.gd" "$WORK"/extra_*/effect.tscn >/dev/null 2>&1 || fail "no extra effect reads input T (effect.gd untested)"
echo "ok: $n more effects ran in Godot"
