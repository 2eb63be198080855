#!/bin/bash
# The live WebGL 2 preview in headless Chromium (check_preview.mjs: Debian's chromium-headless-shell,
# software WebGL 2 through SwiftShader, puppeteer-core from tests/export/godot4/node_modules).
# 1. Pages of `neatfx export webgl`, served from 127.0.0.1, for several effects (the generator's
#    golden effect, random networks, alpha blending, repeating bursts, input T, a trail, beams in
#    other velocity frames and with pinned ends, planes with the Vy output and alpha-blended): the
#    preview runs with no WebGL, shader or page error, its canvas has lit pixels that change between
#    two frames.
# 2. The effect page of the gallery (web::effect_page, written by web_page_fixture with its assets at
#    /assets/): the same, and its lineage and children links are there.
# 3. The match: the page's still frame at 3 s against `neatfx render --warmup 3` (same size, same
#    camera, same time) in the mean colour of the lit pixels and the box they fill, within what
#    other seeds of the same render differ by (check_preview.mjs, compare), for generic effects, a
#    trail, beams and planes; a different effect's render must fail the same comparison (a
#    generic page against another generic effect, a beam page against a plane, a plane page
#    against a beam), and pages that draw no beams or no quads must fail it.
# Usage: test_preview.sh NEATFX WEB_PAGE_FIXTURE SOURCE_DIR WORK_DIR
set -u
NEATFX=$1
FIXTURE=$2
SRC=$3
WORK=$4
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$WORK"
mkdir -p "$WORK"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
for tool in node jq timeout; do
  command -v "$tool" >/dev/null || fail "$tool is not installed (scripts/setup installs it)"
done
check() {  # check ARGS...: check_preview.mjs, bounded in time; its output goes to $WORK/check.log
  timeout -k 5 120 node "$here/check_preview.mjs" "$@" >"$WORK/check.log" 2>&1
  local rc=$?
  cat "$WORK/check.log"
  return $rc
}

golden="$SRC/tests/shader/effects/evolved.neatfx"
"$NEATFX" random --class generic --seed 7 -o "$WORK/random7.neatfx" >/dev/null || fail "neatfx random"
"$NEATFX" random --class generic --seed 11 --activation gaussian -o "$WORK/gaussian11.neatfx" >/dev/null || fail "neatfx random"
jq '.settings.blend = "alpha"' "$golden" >"$WORK/alpha.neatfx" || fail "jq"
jq '.settings.emission_rate = 0 | .settings.burst_count = 40 | .settings.burst_interval = 0.5' "$golden" >"$WORK/burst.neatfx" || fail "jq"
loop="$SRC/tests/io/data/v3/generic_time_loop.neatfx"
# A trail effect whose particles reach max_particles: the page's slots and trail points.
"$NEATFX" random --class trail --seed 4 -o "$WORK/trail4.neatfx" >/dev/null || fail "neatfx random"
# Beams (sphere frame, spline through points jittered on a ring; cylinder frame about the beam's
# axis, polyline, pinned ends), 40 of them so that a still shows their distribution rather than
# three draws, and planes (cartesian, box; cylinder frame with the Vy output; alpha blending, sorted
# back to front).
"$NEATFX" random --class beam --seed 1 -o "$WORK/beam1_three.neatfx" >/dev/null || fail "neatfx random"
jq '.settings.beams_per_system = 40' "$WORK/beam1_three.neatfx" >"$WORK/beam1.neatfx" || fail "jq"
"$NEATFX" random --class beam --seed 3 -o "$WORK/beam3.neatfx" >/dev/null || fail "neatfx random"
jq '.settings.beam_pin_ends = true | .settings.beams_per_system = 40' "$WORK/beam3.neatfx" >"$WORK/beam3_pinned.neatfx" ||
  fail "jq"
"$NEATFX" random --class plane --seed 5 -o "$WORK/plane5.neatfx" >/dev/null || fail "neatfx random"
"$NEATFX" random --class plane --seed 4 -o "$WORK/plane4.neatfx" >/dev/null || fail "neatfx random"
jq '.settings.blend = "alpha"' "$WORK/plane5.neatfx" >"$WORK/plane5_alpha.neatfx" || fail "jq"

# 1. The standalone pages run.
for f in "$golden" "$WORK/random7.neatfx" "$WORK/gaussian11.neatfx" "$WORK/alpha.neatfx" "$WORK/burst.neatfx" "$loop" \
         "$WORK/trail4.neatfx" "$WORK/beam1.neatfx" "$WORK/beam3_pinned.neatfx" "$WORK/plane5.neatfx" "$WORK/plane4.neatfx" \
         "$WORK/plane5_alpha.neatfx"; do
  b=$(basename "$f" .neatfx)
  "$NEATFX" export webgl "$f" -o "$WORK/$b" >"$WORK/export.log" 2>&1 || fail "neatfx export webgl $f: $(cat "$WORK/export.log")"
  for a in index.html preview.js mesh.js style.css glow.png; do [ -s "$WORK/$b/$a" ] || fail "export webgl $b did not write $a"; done
  check --serve "$WORK/$b" / || fail "the preview of $b"
done

# 2. The gallery's effect page, with its lineage and children.
mkdir -p "$WORK/gallery"
"$FIXTURE" "$golden" "$WORK/gallery" >"$WORK/fixture.log" 2>&1 || fail "web_page_fixture: $(cat "$WORK/fixture.log")"
links=$(cat "$WORK/gallery/links.txt") || fail "the fixture wrote no links.txt"
args=()
for l in $links; do args+=(--link "$l"); done
[ "${#args[@]}" -ge 4 ] || fail "the fixture named too few links: $links"
check --serve "$WORK/gallery" "${args[@]}" /effect.html || fail "the effect page"
check --serve "$WORK/gallery" --link /effects/0000000000000000 /effect.html >/dev/null &&
  fail "a link that is not on the page was found"

# 3. The page against neatfx render.
still() {  # still NAME EFFECT_PAGE_DIR RENDERS_OF: the page of NAME against the renders of RENDERS_OF
  local refs=()
  for s in 1 2 3 4; do
    "$NEATFX" render "$3" -o "$2/render_$s.png" --warmup 3 --seed $s >/dev/null || fail "neatfx render $3"
    refs+=(--reference "/render_$s.png")
  done
  check --serve "$2" --still 3 "${refs[@]}" --save "$WORK/$1_page.png" /
}
for f in "$golden" "$WORK/random7.neatfx" "$WORK/alpha.neatfx" "$loop" "$WORK/trail4.neatfx" "$WORK/beam1.neatfx" \
         "$WORK/beam3_pinned.neatfx" "$WORK/plane5.neatfx" "$WORK/plane4.neatfx" "$WORK/plane5_alpha.neatfx"; do
  b=$(basename "$f" .neatfx)
  echo "match: $b"
  still "$b" "$WORK/$b" "$f" || fail "the page of $b does not match neatfx render"
  grep '^{' "$WORK/check.log" | jq '.page.lit' >"$WORK/${b}_lit.json"
done
echo "negative control: the golden effect's page against the renders of random7"
mkdir -p "$WORK/control"
cp "$WORK/evolved/"{index.html,preview.js,mesh.js,style.css,glow.png} "$WORK/control/"
still control "$WORK/control" "$WORK/random7.neatfx" && fail "another effect's render matched the page"
grep -q '^FAIL: mean' "$WORK/check.log" || fail "the control did not fail on colour"
control() {  # control NAME PAGE_OF RENDERS_OF: the page of PAGE_OF must not match the renders of RENDERS_OF
  echo "negative control: the page of $2 against the renders of $3"
  rm -rf "$WORK/$1"
  mkdir -p "$WORK/$1"
  cp "$WORK/$2/"{index.html,preview.js,mesh.js,style.css,glow.png} "$WORK/$1/" || fail "cp"
  still "$1" "$WORK/$1" "$WORK/$3.neatfx" && fail "the page of $2 matched the renders of $3"
  grep -q '^FAIL: ' "$WORK/check.log" || fail "the control $1 did not fail"
}
control beam_vs_plane beam1 plane5
control plane_vs_beam plane5 beam1
# A page that steps the beams and planes but draws none of them: no light, so no match.
for b in beam1 plane5; do
  echo "negative control: the page of $b drawing nothing"
  rm -rf "$WORK/${b}_dark"
  mkdir -p "$WORK/${b}_dark"
  cp "$WORK/$b/"{index.html,mesh.js,style.css,glow.png} "$WORK/${b}_dark/" || fail "cp"
  sed 's/if (vertices.length > 0) gl.drawArrays(gl.TRIANGLES/if (false) gl.drawArrays(gl.TRIANGLES/' "$WORK/$b/preview.js" \
    >"$WORK/${b}_dark/preview.js" || fail "sed"
  cmp -s "$WORK/$b/preview.js" "$WORK/${b}_dark/preview.js" && fail "the control did not change preview.js"
  still "${b}_dark" "$WORK/${b}_dark" "$WORK/$b.neatfx" && fail "a page drawing no $b matched its render"
  grep -q '^FAIL: no lit pixels' "$WORK/check.log" || fail "the dark $b page did not fail for its missing light"
done

# The trail effect's page drew trail points: more lit pixels than the same page without them.
jq '.settings.trail_size = 0' "$WORK/trail4.neatfx" >"$WORK/no_trail.neatfx" || fail "jq"
"$NEATFX" export webgl "$WORK/no_trail.neatfx" -o "$WORK/no_trail" >/dev/null || fail "neatfx export webgl"
cp "$WORK/trail4/render_1.png" "$WORK/no_trail/" || fail "cp"
check --serve "$WORK/no_trail" --still 3 --reference /render_1.png / >/dev/null || fail "the page without trail points"
with=$(head -n 1 "$WORK/trail4_lit.json" 2>/dev/null)
without=$(grep '^{' "$WORK/check.log" | jq '.page.lit')
[ -n "$with" ] && [ "$without" -lt "$with" ] || fail "the trail points added no light ($without lit pixels without them, ${with:-?} with)"

echo "ok: previews run for every class, the effect page links its lineage, and the stills match neatfx render"
