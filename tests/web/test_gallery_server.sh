#!/usr/bin/env bash
# The gallery end to end, as a visitor meets it (issue 21, item 4): `neatfx serve` on a fresh
# SQLite store, two effects published with `neatfx publish` (a parent, and a branch of it whose
# title holds markup), then in headless Chromium the branch's page /effects/ID: its live WebGL 2
# preview lit and moving, its lineage linking the parent (check_preview.mjs); the gallery page
# lists both with the title escaped; unknown ids and asset names are 404.
#
#   test_gallery_server.sh NEATFX SOURCE_DIR WORKDIR
set -u
NEATFX=$1
SRC=$2
WORK=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
pid=
fail() {
  echo "FAIL: $*" >&2
  [ -f "$WORK/serve.log" ] && { echo "--- serve.log:" >&2; tail -n 20 "$WORK/serve.log" >&2; }
  exit 1
}
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null; wait 2>/dev/null; }
trap cleanup EXIT
for tool in node curl timeout; do
  command -v "$tool" >/dev/null || fail "$tool is not installed (scripts/setup installs it)"
done

db="sqlite:$WORK/gallery.sqlite"
"$NEATFX" serve --add-user ada --db "$db" | tail -n 1 >"$WORK/token" || fail "serve --add-user"
"$NEATFX" serve --db "$db" --port 0 --data "$WORK/data" >"$WORK/serve.log" 2>&1 &
pid=$!
for _ in $(seq 1 100); do grep -q "listening on http://127.0.0.1:" "$WORK/serve.log" && break; sleep 0.1; done
url=$(grep -o 'http://127.0.0.1:[0-9]*' "$WORK/serve.log") || fail "the server did not start"

publish() {  # publish FILE TITLE [PARENT]: prints the new id
  "$NEATFX" publish "$1" --server "$url" --title "$2" ${3:+--parent "$3"} --token-file "$WORK/token" >"$WORK/pub.out" ||
    fail "publish $1: $(cat "$WORK/pub.out")"
  sed -n 's/.* as \([0-9a-f]\{16\}\): .*/\1/p' "$WORK/pub.out"
}
parent=$(publish "$SRC/presets/fire.neatfx" "Fire")
child=$(publish "$SRC/presets/campfire.neatfx" "Camp <script>alert(1)</script> & fire" "$parent")
[ -n "$parent" ] && [ -n "$child" ] || fail "no ids"

echo "-- the branch's page in Chromium: $url/effects/$child"
timeout -k 5 120 node "$here/check_preview.mjs" --link "/effects/$parent" "$url/effects/$child" >"$WORK/check.log" 2>&1
rc=$?
cat "$WORK/check.log"
[ $rc -eq 0 ] || fail "the effect page's live preview or its lineage link (check_preview.mjs exited $rc)"

curl -sf "$url/" >"$WORK/gallery.html" || fail "GET / failed"
grep -q "href=\"/effects/$parent\"" "$WORK/gallery.html" || fail "the gallery does not list the parent"
grep -q "href=\"/effects/$child\"" "$WORK/gallery.html" || fail "the gallery does not list the branch"
grep -q "Camp &lt;script&gt;alert(1)&lt;/script&gt; &amp; fire" "$WORK/gallery.html" || fail "the title is not escaped"
grep -q "<script>alert" "$WORK/gallery.html" && fail "the title's markup reached the page"
for path in /effects/0123456789abcdef /effects/..%2F..%2Fetc /assets/..%2Fsrc%2Fweb%2Fpages.cpp /assets/nothing.js; do
  code=$(curl -s -o /dev/null -w "%{http_code}" "$url$path")
  [ "$code" = 404 ] || fail "$path answered $code, not 404"
done
echo "ok: the branch's page shows a live preview and links its parent; the gallery lists both, escaped"
