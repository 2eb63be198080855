#!/bin/sh
# neatfx random (also in another motion frame, with an extra input) -> validate -> info -> mutate -> cross -> validate, and validate's exit codes
# (0 all valid, 1 any invalid, 2 usage error). Usage: test_effect_files.sh NEATFX SCRATCH_DIR
set -u
neatfx=$1
dir=$2
. "$(dirname "$0")/../expect.sh"   # fail, expect CODE CMD..., contains TEXT

for cls in generic beam plane trail; do
    expect 0 "$neatfx" random --class $cls --seed 7 -o "$dir/$cls.neatfx"
    contains "wrote $dir/$cls.neatfx"
    expect 0 "$neatfx" validate "$dir/$cls.neatfx"
    contains "$dir/$cls.neatfx: ok"
    expect 0 "$neatfx" info "$dir/$cls.neatfx"
    contains "class:       $cls"
    contains "generation 0"
done
expect 0 "$neatfx" random --class beam --seed 7 --activation sine -o "$dir/sine.neatfx"
expect 0 "$neatfx" info "$dir/sine.neatfx"
contains "activation:  hidden sine"

# Another motion frame and an extra input: the network has their ports.
expect 0 "$neatfx" random --class generic --seed 7 --frame cylinder --input age -o "$dir/cyl.neatfx"
expect 0 "$neatfx" info "$dir/cyl.neatfx"
contains "Dc Age"              # the reset may have drawn other inputs beside it
contains "-> Vr Va Vt R G B"
contains "Motion frame:              cylinder"
expect 0 "$neatfx" random --class plane --seed 7 --frame sphere -o "$dir/psph.neatfx"
expect 0 "$neatfx" info "$dir/psph.neatfx"
contains "Motion frame:              sphere"
expect 2 "$neatfx" random --class generic --frame polar -o "$dir/x.neatfx"
expect 2 "$neatfx" random --class generic --input colour -o "$dir/x.neatfx"

# Same seed, same file.
expect 0 "$neatfx" random --class beam --seed 7 -o "$dir/beam2.neatfx"
cmp -s "$dir/beam.neatfx" "$dir/beam2.neatfx" || fail "random --seed 7 is not deterministic"

expect 0 "$neatfx" mutate "$dir/generic.neatfx" --seed 3 --strength 5 -o "$dir/child.neatfx"
expect 0 "$neatfx" info "$dir/child.neatfx"
contains "generation 1"
expect 0 "$neatfx" mutate "$dir/child.neatfx" --seed 4 -o "$dir/grandchild.neatfx"
expect 0 "$neatfx" cross "$dir/child.neatfx" "$dir/grandchild.neatfx" --seed 5 -o "$dir/cross.neatfx"
expect 0 "$neatfx" info "$dir/cross.neatfx"
contains "generation 3"
expect 0 "$neatfx" validate "$dir/child.neatfx" "$dir/grandchild.neatfx" "$dir/cross.neatfx"
expect 1 "$neatfx" cross "$dir/beam.neatfx" "$dir/plane.neatfx" --seed 1 -o "$dir/bad.neatfx"
contains "cross: a is beam, b is plane"
[ -e "$dir/bad.neatfx" ] && fail "a refused cross wrote a file"

# validate: 1 when any file is invalid, each file reported.
printf '{"format": {"name": "neatfx.effect", "version": 99}}' >"$dir/newer.neatfx"
head -c 100 "$dir/generic.neatfx" >"$dir/truncated.neatfx"
expect 1 "$neatfx" validate "$dir/generic.neatfx" "$dir/newer.neatfx" "$dir/truncated.neatfx" "$dir/none.neatfx"
contains "$dir/generic.neatfx: ok"
contains "$dir/newer.neatfx: format.version: file is format version 99; this build reads up to 3"
contains "$dir/truncated.neatfx: file: not valid JSON"
contains "$dir/none.neatfx: cannot open"

# Usage errors: 2.
expect 2 "$neatfx" validate
expect 2 "$neatfx" validate --no-such-option "$dir/generic.neatfx"
expect 2 "$neatfx" random --class smoke -o "$dir/x.neatfx"
expect 2 "$neatfx" random --class beam
expect 2 "$neatfx" mutate "$dir/generic.neatfx" --strength -1 -o "$dir/x.neatfx"
expect 0 "$neatfx" validate --help

[ "$failures" = 0 ] && echo "all effect-file CLI checks passed"
[ "$failures" = 0 ]
