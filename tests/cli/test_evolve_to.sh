#!/bin/sh
# neatfx evolve-to: a short run writes the nine and ends with its JSON line, toward an effect and
# toward a GIF rendered from it; every bad target (effect or clip) or budget gets its error and
# writes nothing. Usage: test_evolve_to.sh NEATFX TARGET SCRATCH_DIR
set -u
neatfx=$1
target=$2
dir=$3
. "$(dirname "$0")/../expect.sh"   # fail, expect CODE CMD..., contains TEXT

# run TARGET N OUT: a --json run of N evaluations, seed 3, into OUT: nine valid files, and the
# JSON line last in $last.
run() {
    expect 0 "$neatfx" evolve-to "$1" --evaluations "$2" --seed 3 --json -o "$3"
    last=$(tail -n 1 "$dir/out")
    for k in 1 2 3 4 5 6 7 8 9; do
        [ -s "$3/candidate_$k.neatfx" ] || fail "evolve-to $1: candidate_$k.neatfx was not written"
    done
    expect 0 "$neatfx" validate "$3"/candidate_*.neatfx
}

# A short run: nine files, candidate_1 the closest, the JSON line last.
run "$target" 120 "$dir/run"
for key in '"target":' '"floor":' '"start":' '"best":' '"closed":' '"evaluations":120' '"seconds":'; do
    case $last in *"$key"*) ;; *) fail "the last line lacks $key: $last" ;; esac
done
# The same seed and evaluations give the same files.
expect 0 "$neatfx" evolve-to "$target" --evaluations 120 --seed 3 --threads 1 -o "$dir/again"
cmp -s "$dir/run/candidate_1.neatfx" "$dir/again/candidate_1.neatfx" || fail "--seed 3 --evaluations 120 is not deterministic"

# Toward a clip: the target rendered to a GIF by `neatfx render`.
expect 0 "$neatfx" render "$target" -o "$dir/target.gif" --frames 20 --fps 15 --size 96x96
run "$dir/target.gif" 30 "$dir/run_clip"
case $last in *'"evaluations":30'*'"seconds":'*) ;; *) fail "toward a clip: the last line is $last" ;; esac
# A clip from a given camera, and the search told it: a run, and a distance other than framed.
expect 0 "$neatfx" render "$target" -o "$dir/side.gif" --frames 20 --fps 15 --size 96x96 --camera 120,50,30
run "$dir/side.gif" 30 "$dir/run_side"
framed_start=$(printf '%s' "$last" | jq .start)
expect 0 "$neatfx" evolve-to "$dir/side.gif" --camera 120,50,30 --evaluations 30 --seed 3 --json -o "$dir/run_side_camera"
camera_start=$(tail -n 1 "$dir/out" | jq .start)
[ "$camera_start" != "$framed_start" ] || fail "--camera changed nothing: start $camera_start both ways"

# Bad targets and budgets: exit 1 with the reason, nothing written.
printf 'not json' >"$dir/broken.neatfx"
printf '{"format": {"name": "neatfx.effect", "version": 1}}' >"$dir/invalid.neatfx"
printf 'GIF89a' >"$dir/clip.gif"
printf 'png' >"$dir/sheet.png"
mkdir -p "$dir/frames"
bad() {  # bad TEXT ARGS...: exit 1, TEXT in the output, no output folder
    text=$1; shift
    expect 1 "$neatfx" evolve-to "$@" -o "$dir/none"
    contains "$text"
    [ -e "$dir/none" ] && { fail "evolve-to $* wrote $dir/none"; rm -rf "$dir/none"; }
}
bad "$dir/missing.neatfx: cannot open" "$dir/missing.neatfx" --evaluations 20
bad "$dir/broken.neatfx: file: not valid JSON" "$dir/broken.neatfx" --evaluations 20
bad "$dir/invalid.neatfx: " "$dir/invalid.neatfx" --evaluations 20
bad "$dir/clip.gif: cannot read the GIF" "$dir/clip.gif" --evaluations 20
bad "$dir/sheet.png: a flipbook sheet needs its sidecar $dir/sheet.json" "$dir/sheet.png" --evaluations 20
printf '{"grid": {"columns": 2, "rows": 2}, "cell": {"width": 8, "height": 8}, "frames": 9}' >"$dir/sheet.json"
bad "$dir/sheet.json: frames: 9 do not fit a 2x2 grid" "$dir/sheet.png" --evaluations 20
bad "$dir/frames: no .png frames in the folder" "$dir/frames" --evaluations 20
bad "--camera is for a clip target" "$target" --camera 120,50,30 --evaluations 20
bad '--camera "120,50": expected yaw,pitch,dist (dist > 0)' "$dir/target.gif" --camera 120,50 --evaluations 20
bad '--camera "1,2,-3": expected yaw,pitch,dist (dist > 0)' "$dir/target.gif" --camera 1,2,-3 --evaluations 20
expect 2 "$neatfx" evolve-to "$dir/target.gif" --class nope --evaluations 20 -o "$dir/none"
bad "evaluations: must be 9..10000000, got 5" "$target" --evaluations 5
bad "evaluations: must be 9..10000000, got 99999999" "$target" --evaluations 99999999
bad "seconds: must be in [0.1, 3600], got 100000" "$target" --seconds 100000
bad "budget: give a number of evaluations or of seconds" "$target" --seconds 0
bad "seconds: must be in [0.1, 3600], got -1" "$target" --seconds -1
bad "seconds: must be in [0.1, 3600], got 0.01" "$target" --seconds 0.01
printf 'x' >"$dir/file"
expect 1 "$neatfx" evolve-to "$target" --evaluations 20 -o "$dir/file"
contains "$dir/file: exists and is not a folder"
# Usage errors: 2.
expect 2 "$neatfx" evolve-to "$target" --seconds 1 --evaluations 20 -o "$dir/none"
expect 2 "$neatfx" evolve-to "$target" --evaluations 20
[ -e "$dir/none" ] && fail "a usage error wrote $dir/none"

[ "$failures" = 0 ] && echo "all evolve-to CLI checks passed"
[ "$failures" = 0 ]
