#!/usr/bin/env bash
# Publish and Browse in the real editor under Xvfb, driven by real X input (xdotool), against a
# gallery server of its own (neatfx serve on a free loopback port, SQLite in WORK), checked by the
# editor's state (--test-capture), its preferences file and the server's API.
#
#   test_editor_gallery.sh NEATFX WORKDIR
#
# Steps: a user, one effect and then 24 more published with `neatfx publish`; in the editor the
# Gallery tab, the server's address typed (Enter lists it): the newest 24 with their thumbnails
# and a next page; Top rated lists 24 too; Newest, Next: the first effect alone on page 2; a click
# opens it as a seed (a new generation); candidate 3 selected; Publish... (Branch of: the first
# effect's id), title, a server with a port past 65535 (a message under the field, Publish does nothing), then the right
# server and a wrong token typed: the server's 401 shows and the dialog keeps its fields; the right token: "Published: SERVER/effects/ID", and the API lists the new effect
# with the first as its parent. The preferences file holds the token with mode 0600. A server
# that cannot be reached gives a message in the tab. The session file keeps both gallery links:
# after a restart on it, Publish on the published candidate fills Branch of with its own id.
set -euo pipefail

NEATFX=$1
WORK=$2
CAP=$WORK/cap
# shellcheck source=tests/app/editor_harness.sh
source "$(dirname "$0")/editor_harness.sh"
command -v curl >/dev/null || fail "curl is not installed (scripts/setup installs it)"

SERVE_PID=
stop_server() {
  if [ -n "$SERVE_PID" ]; then kill -TERM "$SERVE_PID" 2>/dev/null || true; wait "$SERVE_PID" 2>/dev/null || true; SERVE_PID=; fi
}
trap 'stop_server; cleanup' EXIT

DB="sqlite:$WORK/g.db"
"$NEATFX" serve --add-user ada --db "$DB" >"$WORK/add.out" || fail "serve --add-user: $(cat "$WORK/add.out")"
TOKEN=$(tail -n 1 "$WORK/add.out")
"$NEATFX" serve --db "$DB" --port 0 --data "$WORK/served" >"$WORK/serve.log" 2>&1 &
SERVE_PID=$!
for _ in $(seq 1 100); do
  grep -q "listening on http://127.0.0.1:" "$WORK/serve.log" && break
  kill -0 "$SERVE_PID" 2>/dev/null || fail "the server exited: $(cat "$WORK/serve.log")"
  sleep 0.1
done
URL=$(grep -o 'http://127.0.0.1:[0-9]*' "$WORK/serve.log" | head -1)
[ -n "$URL" ] || fail "the server did not start: $(cat "$WORK/serve.log")"
"$NEATFX" random --class generic --seed 5 -o "$WORK/first.neatfx" >/dev/null
echo "$TOKEN" >"$WORK/token"
"$NEATFX" publish "$WORK/first.neatfx" --server "$URL" --title "First light" --token-file "$WORK/token" >"$WORK/pub.out" \
  || fail "neatfx publish: $(cat "$WORK/pub.out")"
FIRST=$(sed -n 's/.* as \([0-9a-f]\{16\}\): .*/\1/p' "$WORK/pub.out")
[ -n "$FIRST" ] || fail "no id in: $(cat "$WORK/pub.out")"
for s in 1 2 3 4; do "$NEATFX" random --class generic --seed "$((s + 10))" -o "$WORK/more$s.neatfx" >/dev/null; done
for i in $(seq 1 24); do
  "$NEATFX" publish "$WORK/more$(( (i - 1) % 4 + 1 )).neatfx" --server "$URL" --title "More $i" --token-file "$WORK/token" \
    >"$WORK/pub.out" || fail "neatfx publish: $(cat "$WORK/pub.out")"
done
note "server $URL, first effect $FIRST and 24 more; editor on :$DISP"

start_editor "$CAP"
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'

note "the Gallery tab: a port past 65535 said under the field as it is typed, Enter asks for nothing"
click_tab_at .tabs.Gallery
wait_for "the Gallery tab" state_is '.tab == "Gallery"'
click_at .gallery.server
xdotool type --delay 20 "${URL}99999999999"
wait_for "the message under the field" state_is '.gallery.server_problem | contains("port that is not a number from 1 to 65535")'
xdotool key Return
sleep 1
state_is '.gallery.loading == false and .gallery.entries == null and .gallery.error == null' >/dev/null \
  || fail "a malformed address was asked for: $(jq -c '.gallery | del(.rows)' "$CAP/state.json")"
xdotool mousemove --window "$WID" 640 400  # no tooltip over the message in the picture
capture gallery-bad-address >/dev/null
note "the server typed over it, Enter"
click_at .gallery.server
xdotool type --delay 20 "$URL"
wait_for "its message gone" state_is '.gallery.server_problem == ""'
xdotool key Return
wait_for "the newest 24 listed" state_is '.gallery.entries | length == 24 and .[0].title == "More 24" and .[23].title == "More 1" and all(.opened)'
wait_for "their thumbnails" state_is '[.gallery.entries[].thumbnail] | all'
state_is '.gallery.more and .gallery.sort == "new" and .gallery.offset == 0' >/dev/null \
  || fail "page 1: $(jq -c '.gallery | del(.entries)' "$CAP/state.json")"
xdotool mousemove --window "$WID" 640 400  # no tooltip over the tab in the picture
capture gallery-tab >/dev/null
click_at .gallery.top
wait_for "Top rated" state_is '.gallery.sort == "top" and .gallery.loading == false and (.gallery.entries | length) == 24'
click_at .gallery.newest
wait_for "Newest again" state_is '.gallery.sort == "new" and .gallery.loading == false and .gallery.entries[0].title == "More 24"'
click_at .gallery.next
wait_for "page 2: the first effect" state_is ".gallery.offset == 24 and .gallery.loading == false and (.gallery.entries | length) == 1 and .gallery.entries[0].id == \"$FIRST\" and .gallery.entries[0].opened and (.gallery.more | not)"
state_is '.gallery.entries[0] | .title == "First light" and .author == "ada" and .class == "generic"' >/dev/null \
  || fail "the listed effect: $(jq -c .gallery.entries "$CAP/state.json")"

note "a click opens it as a seed"
click_at '.gallery.rows[0]'
wait_for "a new generation seeded by it" state_is '.generations == 2 and .current == 1'
state_is '.status | startswith("Opened \"First light\" from the gallery")' >/dev/null || fail "status: $(jq -r .status "$CAP/state.json")"
SEED=$(jq -r '.candidate_ids[0]' "$CAP/state.json")
[ "$SEED" = "$(jq -r .lineage.id "$WORK/first.neatfx")" ] || fail "slot 1 is not the gallery's effect: $SEED"
state_is ".gallery_ids == {\"$SEED\": \"$FIRST\"}" >/dev/null || fail "gallery ids: $(jq -c .gallery_ids "$CAP/state.json")"
wait_for "nine live candidates" state_is '[.particles[] | select(. > 0)] | length == 9'

read -r X Y < <(cell_xy 2)
note "candidate 3 selected, Publish..."
xdotool mousemove --window "$WID" "$X" "$Y" click 1
wait_for "candidate 3 selected" state_is '.selection == [2]'
CHILD=$(jq -r '.candidate_ids[2]' "$CAP/state.json")
click_at .toolbar.publish
wait_for "the Publish dialog" state_is '.publish_dialog.slot == 2'
state_is ".publish_dialog.branch_of_text == \"$FIRST\"" >/dev/null \
  || fail "Branch of is not the gallery effect: $(jq -c .publish_dialog "$CAP/state.json")"
# type_into FIELD TEXT: a click in the dialog's field (which selects its text), TEXT typed over it.
type_into() {
  click_at ".publish_dialog.$1"
  xdotool type --delay 20 "$2"
}
type_into title "Branch of first light"
note "a port past 65535: said under the field as it is typed, and Publish does nothing"
type_into server "${URL}99999999999"
wait_for "the address typed" state_is ".publish_dialog.server_text == \"${URL}99999999999\""
type_into token "0000000000000000000000000000000000000000000000000000000000000000"
wait_for "the fields typed" state_is '.publish_dialog.title_text == "Branch of first light" and .publish_dialog.token_set'
state_is '(.publish_dialog.server_problem | contains("port that is not a number from 1 to 65535")) and .publish_dialog.can_publish == false' >/dev/null \
  || fail "an absurd port: $(jq -c .publish_dialog "$CAP/state.json")"
capture publish-bad-address >/dev/null
click_at .publish_dialog.publish
sleep 1
state_is '.last_publish.count == 0 and .publish_dialog.waiting == false' >/dev/null \
  || fail "Publish started with a malformed address: $(jq -c '{last_publish, publish_dialog}' "$CAP/state.json")"
type_into server "$URL"
wait_for "the server typed, its message gone" state_is ".publish_dialog.server_text == \"$URL\" and .publish_dialog.server_problem == \"\" and .publish_dialog.can_publish"
capture publish-dialog >/dev/null
click_at .publish_dialog.publish
wait_for "the refusal" state_is '.last_publish.count == 1'
state_is '.last_publish.outcome == "failed" and (.last_publish.error | startswith("HTTP 401")) and (.status | contains("401"))' >/dev/null \
  || fail "a wrong token: $(jq -c '{last_publish, status}' "$CAP/state.json")"
state_is ".publish_dialog.slot == 2 and .publish_dialog.title_text == \"Branch of first light\" and .publish_dialog.branch_of_text == \"$FIRST\" and (.publish_dialog.failed | startswith(\"HTTP 401\"))" >/dev/null \
  || fail "the dialog lost its fields: $(jq -c .publish_dialog "$CAP/state.json")"
capture publish-refused >/dev/null

note "the right token: published"
type_into token "$TOKEN"
click_at .publish_dialog.publish
wait_for "the answer" state_is '.last_publish.count == 2'
state_is '.last_publish.outcome == "published"' >/dev/null || fail "publish: $(jq -c '{last_publish, status}' "$CAP/state.json")"
NEW=$(jq -r .last_publish.id "$CAP/state.json")
state_is ".status == \"Published: $URL/effects/$NEW\"" >/dev/null || fail "status: $(jq -r .status "$CAP/state.json")"
wait_for "the dialog closed" state_is '.publish_dialog == null'
state_is ".gallery_ids[\"$CHILD\"] == \"$NEW\"" >/dev/null || fail "the published candidate is not remembered: $(jq -c .gallery_ids "$CAP/state.json")"
note "published $NEW; the window drew $(jq -r .last_publish.frames_during "$CAP/state.json") frames while it ran"

note "the API: the new effect, branched from the first"
curl -sf --max-time 10 "$URL/api/effects?sort=new&limit=10&offset=0" >"$WORK/list.json" || fail "GET /api/effects failed"
jq -e ".[] | select(.id == \"$NEW\") | .parents == [\"$FIRST\"] and .title == \"Branch of first light\" and .author == \"ada\"" \
  "$WORK/list.json" >/dev/null || fail "the list: $(cat "$WORK/list.json")"
curl -sf --max-time 10 "$URL/api/effects/$NEW/lineage" >"$WORK/lineage.json" || fail "GET lineage failed"
jq -e "map(.id) | index(\"$FIRST\") != null" "$WORK/lineage.json" >/dev/null || fail "the lineage: $(cat "$WORK/lineage.json")"
curl -sf --max-time 10 "$URL/api/effects/$NEW" >"$WORK/new.neatfx" || fail "GET the file failed"
jq -e ".lineage.id == \"$CHILD\" and .lineage.parents == [\"$SEED\"]" "$WORK/new.neatfx" >/dev/null \
  || fail "the published file is not candidate 3: $(jq -c .lineage "$WORK/new.neatfx")"

note "the preferences: server and token, mode 0600"
wait_for "the preferences saved" jq -e ".gallery_token == \"$TOKEN\" and .gallery_server == \"$URL\"" "$PREFS"
[ "$(stat -c %a "$PREFS")" = 600 ] || fail "the preferences file's mode is $(stat -c %a "$PREFS"), not 600"

note "a server that cannot be reached: a message in the tab"
stop_server
click_at .gallery.refresh
wait_for "the message" state_is '.gallery.error | test("cannot reach")'
capture gallery-unreachable >/dev/null
wait_for "the session file keeps both gallery links" \
  session_is ".gallery_ids == {\"$SEED\": \"$FIRST\", \"$CHILD\": \"$NEW\"}"
kill_editor

note "the editor again on the same session: the links are back, and Publish on candidate 3 branches from it"
start_editor "$WORK/cap2"
state_is ".gallery_ids == {\"$SEED\": \"$FIRST\", \"$CHILD\": \"$NEW\"}" >/dev/null \
  || fail "the gallery links after a restart: $(jq -c .gallery_ids "$CAP/state.json")"
read -r X Y < <(cell_xy 2)
xdotool mousemove --window "$WID" "$X" "$Y" click 1
wait_for "candidate 3 selected" state_is ".selection == [2] and .candidate_ids[2] == \"$CHILD\""
click_at .toolbar.publish
wait_for "the Publish dialog, Branch of the published candidate" \
  state_is ".publish_dialog.slot == 2 and .publish_dialog.branch_of_text == \"$NEW\""
xdotool key Escape
wait_for "the dialog closed" state_is '.publish_dialog == null'
note "the first look at the Gallery tab asks the preferences' server (stopped: its message)"
click_tab_at .tabs.Gallery
wait_for "the message" state_is '.tab == "Gallery" and (.gallery.error | test("cannot reach"))'
kill_editor
note "ok: screenshots in $WORK (gallery-bad-address.png, gallery-tab.png, publish-bad-address.png, publish-dialog.png, publish-refused.png, gallery-unreachable.png)"
