#!/bin/sh
# neatfx render / flipbook / grid / sheet as a user runs them (headless EGL, no display): outputs exist
# and have the promised shape and the usual mode (0666 less the umask), same file + seed give the
# same bytes, and every failure is a message with exit code 1 (2 for usage errors), never a crash,
# that leaves an old output as it was. Usage: test_render_cli.sh NEATFX DIR
set -u
neatfx=$1
dir=$2
. "$(dirname "$0")/../expect.sh"   # fail, expect CODE CMD..., contains TEXT
# size_of FILE: a PNG's WxH (bytes 16..23 of the IHDR).
size_of() { od -An -tu1 -j16 -N8 "$1" | awk '{print $3*256+$4 "x" $7*256+$8}'; }
# is_png FILE W H: FILE is a PNG of W x H pixels.
is_png() {
    head -c 8 "$1" | od -An -tx1 | tr -d ' \n' | grep -q '^89504e470d0a1a0a$' || { fail "$1 is not a PNG"; return; }
    size=$(size_of "$1")
    [ "$size" = "$2x$3" ] || fail "$1 is $size, expected $2x$3"
}

# mode_is MODE FILE...: each FILE has permission bits MODE (e.g. 644).
mode_is() {
    want=$1; shift
    for f in "$@"; do
        got=$(stat -c %a "$f" 2>/dev/null)
        [ "$got" = "$want" ] || fail "$f has mode ${got:-(missing)}, expected $want"
    done
}
umask 022

expect 0 "$neatfx" random --class generic --seed 7 -o "$dir/fx.neatfx"
expect 0 "$neatfx" render "$dir/fx.neatfx" -o "$dir/a.png" --size 96x64 --warmup 1 --seed 3
contains "wrote $dir/a.png"
is_png "$dir/a.png" 96 64
expect 0 "$neatfx" render "$dir/fx.neatfx" -o "$dir/b.png" --size 96x64 --warmup 1 --seed 3
cmp -s "$dir/a.png" "$dir/b.png" || fail "render is not deterministic for the same file and seed"
expect 0 "$neatfx" render "$dir/fx.neatfx" -o "$dir/c.png" --size 64x64 --camera 45,30,6 \
    --background '#203040' --ground-grid --blend alpha
is_png "$dir/c.png" 64 64

expect 0 "$neatfx" render "$dir/fx.neatfx" -o "$dir/anim.gif" --frames 5 --fps 25 --size 48x48
contains "5 frames at 25 fps"
head -c 6 "$dir/anim.gif" | grep -q GIF89a || fail "anim.gif is not a GIF89a"

expect 0 "$neatfx" flipbook "$dir/fx.neatfx" -o "$dir/sheet.png" --grid 4x2 --cell 32 --fps 12 --loop
is_png "$dir/sheet.png" 128 64
[ -f "$dir/sheet.json" ] || fail "flipbook wrote no sheet.json"
grep -q '"frames": 8' "$dir/sheet.json" || fail "sheet.json lacks the frame count"
grep -q '"columns": 4' "$dir/sheet.json" || fail "sheet.json lacks the grid"
contains "and $dir/sheet.json"
mode_is 644 "$dir/a.png" "$dir/anim.gif" "$dir/sheet.png" "$dir/sheet.json"
# Under umask 077 every file is the owner's alone (GIFs too, which giflib used to make 0600 always).
mkdir "$dir/private"
(umask 077 && "$neatfx" render "$dir/fx.neatfx" -o "$dir/private/a.gif" --frames 2 --size 16x16 >/dev/null 2>&1 &&
    "$neatfx" flipbook "$dir/fx.neatfx" -o "$dir/private/s.png" --grid 2x1 --cell 16 >/dev/null 2>&1) ||
    fail "the umask 077 exports failed"
mode_is 600 "$dir/private/a.gif" "$dir/private/s.png" "$dir/private/s.json"
# Writes are atomic: no temporary file is left beside the outputs.
leftovers=$(find "$dir" -name '*.tmp-*')
[ -z "$leftovers" ] || fail "temporary files left: $leftovers"

expect 0 "$neatfx" grid --class plane --seed 4 -o "$dir/grid.png" --cell 64
contains "9 plane candidates, seed 4"
[ -s "$dir/grid.png" ] || fail "grid wrote nothing"

expect 0 "$neatfx" random --class trail --seed 5 -o "$dir/trail.neatfx"
expect 0 "$neatfx" sheet "$dir/fx.neatfx" "$dir/trail.neatfx" -o "$dir/two.png" --cell 64 --columns 2
contains "2 effects"
# Two 64-pixel cells and three 6-pixel gaps across in a row, one cell and two gaps in a column.
case $(size_of "$dir/two.png") in 146x*) ;; *) fail "sheet two.png is $(size_of "$dir/two.png"), not 146 wide" ;; esac
expect 0 "$neatfx" sheet "$dir/fx.neatfx" "$dir/trail.neatfx" -o "$dir/col.png" --cell 64 --columns 1
case $(size_of "$dir/col.png") in 76x*) ;; *) fail "sheet col.png is $(size_of "$dir/col.png"), not 76 wide" ;; esac
expect 1 "$neatfx" sheet "$dir/fx.neatfx" "$dir/missing.neatfx" -o "$dir/bad_sheet.png"
contains "missing.neatfx"
[ -e "$dir/bad_sheet.png" ] && fail "a failed sheet left bad_sheet.png behind"
expect 1 "$neatfx" sheet "$dir/fx.neatfx" -o "$dir/sheet.bmp"
expect 2 "$neatfx" sheet -o "$dir/empty.png"

# Failures: clear messages, non-zero exits, no crash.
expect 1 "$neatfx" render "$dir/missing.neatfx" -o "$dir/x.png"
contains "missing.neatfx"
echo '{ not json' >"$dir/bad.neatfx"
expect 1 "$neatfx" render "$dir/bad.neatfx" -o "$dir/x.png"
contains "bad.neatfx"
expect 1 "$neatfx" render "$dir/fx.neatfx" -o "$dir/x.png" --size 0x10
contains "--size"
expect 1 "$neatfx" render "$dir/fx.neatfx" -o "$dir/x.png" --size huge
expect 1 "$neatfx" render "$dir/fx.neatfx" -o "$dir/no/such/folder/x.png"
contains "does not exist"
expect 1 "$neatfx" render "$dir/fx.neatfx" -o "$dir/x.bmp"
expect 1 "$neatfx" render "$dir/fx.neatfx" -o "$dir/x.png" --frames 3
expect 1 "$neatfx" render "$dir/fx.neatfx" -o "$dir/x.gif" --fps 100
expect 1 "$neatfx" render "$dir/fx.neatfx" -o "$dir/x.png" --camera 1,2
expect 1 "$neatfx" render "$dir/fx.neatfx" -o "$dir/x.png" --background red
expect 1 "$neatfx" flipbook "$dir/fx.neatfx" -o "$dir/s.png" --grid 0x4
contains "grid"
expect 1 "$neatfx" flipbook "$dir/fx.neatfx" -o "$dir/s.png" --cell 100000
expect 2 "$neatfx" grid --class nonsense -o "$dir/g.png"
expect 1 "$neatfx" grid --class beam -o "$dir"
# No EGL vendor at all (glvnd pointed at nothing): a message, not a crash.
expect 1 env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$neatfx" render "$dir/fx.neatfx" -o "$dir/x.png"
contains "headless OpenGL"
[ -e "$dir/x.png" ] && fail "a failed render left x.png behind"
# A failed GIF or flipbook leaves the old files as they were.
cp "$dir/anim.gif" "$dir/old.gif"
expect 1 env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$neatfx" render "$dir/fx.neatfx" -o "$dir/anim.gif" --frames 3
cmp -s "$dir/anim.gif" "$dir/old.gif" || fail "a failed GIF render changed anim.gif"
cp "$dir/sheet.json" "$dir/old.json"
expect 1 env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$neatfx" flipbook "$dir/fx.neatfx" -o "$dir/sheet.png" --grid 2x2
cmp -s "$dir/sheet.json" "$dir/old.json" || fail "a failed flipbook changed sheet.json"

[ "$failures" = 0 ] && echo "cli_render: all passed"
[ "$failures" = 0 ]
