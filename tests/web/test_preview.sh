#!/bin/bash
# The live WebGL 2 preview in headless Chromium (check_preview.mjs: Debian's chromium-headless-shell,
# software WebGL 2 through SwiftShader, puppeteer-core from tests/export/godot4/node_modules).
# 1. Pages of `neatfx export webgl`, served from 127.0.0.1, for several effects (the generator's
#    golden effect, random networks, alpha blending, repeating bursts, input T, a trail): the preview runs
#    with no WebGL, shader or page error, its canvas has lit pixels that change between two frames.
# 2. The effect page of the gallery (web::effect_page, written by web_page_fixture with its assets at
#    /assets/): the same, and its lineage and children links are there.
# 3. The match: the page's still frame at 3 s against `neatfx render --warmup 3` (same size, same
#    camera, same time) in the mean colour of the lit pixels and the box they fill, within what
#    other seeds of the same render differ by (check_preview.mjs, compare); a different effect's
#    render must fail the same comparison.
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

# 1. The standalone pages run.
for f in "$golden" "$WORK/random7.neatfx" "$WORK/gaussian11.neatfx" "$WORK/alpha.neatfx" "$WORK/burst.neatfx" "$loop" \
         "$WORK/trail4.neatfx"; do
  b=$(basename "$f" .neatfx)
  "$NEATFX" export webgl "$f" -o "$WORK/$b" >"$WORK/export.log" 2>&1 || fail "neatfx export webgl $f: $(cat "$WORK/export.log")"
  for a in index.html preview.js style.css glow.png; do [ -s "$WORK/$b/$a" ] || fail "export webgl $b did not write $a"; done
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
for f in "$golden" "$WORK/random7.neatfx" "$WORK/alpha.neatfx" "$loop" "$WORK/trail4.neatfx"; do
  b=$(basename "$f" .neatfx)
  echo "match: $b"
  still "$b" "$WORK/$b" "$f" || fail "the page of $b does not match neatfx render"
  grep '^{' "$WORK/check.log" | jq '.page.lit' >"$WORK/${b}_lit.json"
done
echo "negative control: the golden effect's page against the renders of random7"
mkdir -p "$WORK/control"
cp "$WORK/evolved/"{index.html,preview.js,style.css,glow.png} "$WORK/control/"
still control "$WORK/control" "$WORK/random7.neatfx" && fail "another effect's render matched the page"
grep -q '^FAIL: mean' "$WORK/check.log" || fail "the control did not fail on colour"

# The trail effect's page drew trail points: more lit pixels than the same page without them.
jq '.settings.trail_size = 0' "$WORK/trail4.neatfx" >"$WORK/no_trail.neatfx" || fail "jq"
"$NEATFX" export webgl "$WORK/no_trail.neatfx" -o "$WORK/no_trail" >/dev/null || fail "neatfx export webgl"
cp "$WORK/trail4/render_1.png" "$WORK/no_trail/" || fail "cp"
check --serve "$WORK/no_trail" --still 3 --reference /render_1.png / >/dev/null || fail "the page without trail points"
with=$(head -n 1 "$WORK/trail4_lit.json" 2>/dev/null)
without=$(grep '^{' "$WORK/check.log" | jq '.page.lit')
[ -n "$with" ] && [ "$without" -lt "$with" ] || fail "the trail points added no light ($without lit pixels without them, ${with:-?} with)"

# What WebGL 2 cannot show is refused by name, and nothing is written.
"$NEATFX" random --class beam --seed 4 -o "$WORK/beam.neatfx" >/dev/null || fail "neatfx random"
"$NEATFX" export webgl "$WORK/beam.neatfx" -o "$WORK/beam" >"$WORK/export.log" 2>&1 && fail "a beam was exported"
grep -q "webgl: the beam class" "$WORK/export.log" || fail "the beam refusal does not name it: $(cat "$WORK/export.log")"
[ -e "$WORK/beam" ] && fail "a refused export made its folder"
echo "ok: previews run, the effect page links its lineage, and the stills match neatfx render"
