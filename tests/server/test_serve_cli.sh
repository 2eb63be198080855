#!/bin/sh
# `neatfx serve --add-user`, `neatfx serve` and `neatfx publish` as a user runs them: the token
# alone on the last line, the listening address, a publish that is acknowledged with its id, a
# publish refused (an invalid file, a wrong token, an unknown parent, an absurd port), a server
# address with a trailing '/', a clean stop on SIGTERM.
# Usage: test_serve_cli.sh NEATFX WORKDIR
set -u
bin=$1
work=$2
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; [ -n "${pid:-}" ] && kill "$pid" 2>/dev/null; exit 1; }

db="sqlite:$work/gallery.sqlite"
"$bin" serve --add-user ada --db "$db" > "$work/add.out" || fail "--add-user exited $?"
tail -n 1 "$work/add.out" > "$work/token"
grep -Eqx '[0-9a-f]{64}' "$work/token" || fail "the last line is not a token: $(cat "$work/add.out")"
"$bin" serve --add-user "bad name" --db "$db" > /dev/null 2>&1 && fail "a user name with a space was accepted"

"$bin" serve --db "$db" --port 0 --data "$work/data" > "$work/serve.log" 2>&1 &
pid=$!
i=0
until grep -q "listening on http://127.0.0.1:" "$work/serve.log"; do
    i=$((i + 1)); [ $i -gt 100 ] && fail "the server did not start: $(cat "$work/serve.log")"
    sleep 0.1
done
url=$(grep -o 'http://127.0.0.1:[0-9]*' "$work/serve.log")

"$bin" random --class beam --seed 3 -o "$work/beam.neatfx" > /dev/null || fail "random"
"$bin" publish "$work/beam.neatfx" --server "$url" --title "Beam" --token-file "$work/token" > "$work/pub.out" ||
    fail "publish exited $?: $(cat "$work/pub.out")"
id=$(sed -n 's/.* as \([0-9a-f]\{16\}\): .*/\1/p' "$work/pub.out")
[ -n "$id" ] || fail "no id in: $(cat "$work/pub.out")"
"$bin" publish "$work/beam.neatfx" --server "$url" --title "Child" --parent "$id" --token-file "$work/token" > /dev/null ||
    fail "publishing a child exited $?"

echo '{"format": 1}' > "$work/bad.neatfx"
"$bin" publish "$work/bad.neatfx" --server "$url" --title "Bad" --token-file "$work/token" 2> "$work/bad.err" &&
    fail "an invalid file was published"
grep -q "bad.neatfx" "$work/bad.err" || fail "the refusal does not name the file: $(cat "$work/bad.err")"
echo "0000000000000000000000000000000000000000000000000000000000000000" > "$work/wrong"
"$bin" publish "$work/beam.neatfx" --server "$url" --title "Beam" --token-file "$work/wrong" 2> "$work/wrong.err" &&
    fail "a wrong token was accepted"
grep -q "HTTP 401" "$work/wrong.err" || fail "a wrong token: $(cat "$work/wrong.err")"
"$bin" publish "$work/beam.neatfx" --server "$url" --title "Beam" --parent 00000000deadbeef --token-file "$work/token" \
    2> "$work/parent.err" && fail "an unknown parent was accepted"
grep -q "HTTP 404" "$work/parent.err" || fail "an unknown parent: $(cat "$work/parent.err")"
"$bin" publish "$work/beam.neatfx" --server "${url}99999999999" --title "Beam" --token-file "$work/token" \
    2> "$work/port.err" && fail "a server address with an absurd port was published to"
grep -q "port that is not a number from 1 to 65535" "$work/port.err" || fail "an absurd port: $(cat "$work/port.err")"
"$bin" publish "$work/beam.neatfx" --server "$url/" --title "Slash" --token-file "$work/token" > /dev/null ||
    fail "a server address with a trailing / (as a browser shows it) was refused"

kill -TERM "$pid"
wait "$pid"
rc=$?
pid=
[ $rc -eq 0 ] || fail "serve exited $rc on SIGTERM"
grep -q "neatfx serve: stopped" "$work/serve.log" || fail "no clean stop: $(cat "$work/serve.log")"
echo "ok: published $id and a child; refusals named; clean stop"
