#!/usr/bin/env bash
# DDS Security from the command line: `security init` makes a deployment's
# files; two groups started with --security (or the graph's security:) give a
# one-process run's results; a process without the files never joins; bad input
# is refused with a message naming the file or value.
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd)
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cd "$T"
command -v openssl > /dev/null || { echo "openssl is not installed; skipped"; exit 77; }
G="$ROOT/graphs/examples/camera_split.yaml"
checksums() { grep -o '"episode":[0-9]*\|"consumer.checksum":[0-9]*' "$1" | paste - - | sort -t: -k2 -n; }
fails() {  # EXPECTED_STATUS TEXT COMMAND...: the command exits so and says TEXT
  local want=$1 text=$2; shift 2
  set +e; "$@" > out.txt 2>&1; local rc=$?; set -e
  [ "$rc" -eq "$want" ] || { echo "expected exit $want, got $rc: $*"; cat out.txt; exit 1; }
  grep -q -- "$text" out.txt || { echo "expected '$text' from: $*"; cat out.txt; exit 1; }
}

"$F" security init sec --graph "$G" --observer watcher > init.txt
for f in ca.pem governance.p7s camera.pem camera.key camera.permissions.p7s consumer.permissions.p7s watcher.pem; do
  [ -s "sec/$f" ] || { echo "security init did not write $f"; cat init.txt; exit 1; }
done
[ "$(stat -c %a sec/camera.key)" = 600 ] || { echo "keys must be readable by their owner only"; exit 1; }
grep -q "<topic>fn_\*_p\*_camera_frame_to_consumer_frame</topic>" sec/camera.permissions.xml
openssl verify -CAfile sec/ca.pem sec/consumer.pem > /dev/null

"$F" run "$G" --run-id "solo$$" --episodes 8 --out solo.jsonl --quiet > /dev/null 2>&1
"$F" run "$G" --group camera --run-id "sec$$" --episodes 8 --security sec --out a.jsonl --quiet > /dev/null 2> a.err & pa=$!
"$F" run "$G" --group consumer --run-id "sec$$" --episodes 8 --security sec --out b.jsonl --quiet > /dev/null 2> b.err
wait $pa || { cat a.err; exit 1; }
[ "$(checksums b.jsonl)" = "$(checksums solo.jsonl)" ] || { echo "a secure run's results differ from one process's"; exit 1; }

# The graph can name the directory itself (relative to the graph file).
sed 's/^name: camera_split$/name: camera_split\nsecurity: sec/' "$G" > secure.yaml
"$F" run secure.yaml --group camera --run-id "g$$" --episodes 4 --out c.jsonl --quiet > /dev/null 2> c.err & pc=$!
"$F" run secure.yaml --group consumer --run-id "g$$" --episodes 4 --out d.jsonl --quiet > /dev/null 2> d.err
wait $pc || { cat c.err; exit 1; }
[ "$(wc -l < d.jsonl)" -eq 4 ]

# A process without the deployment's files cannot join a secure one.
"$F" run "$G" --group camera --run-id "mix$$" --episodes 4 --security sec --peer-timeout 4 --out e.jsonl --quiet > /dev/null 2>&1 & pe=$!
fails 1 "no process for deploy group(s) camera" "$F" run "$G" --group consumer --run-id "mix$$" --episodes 4 --peer-timeout 4 --out f.jsonl --quiet
wait $pe || true

# An observer taps a secure run; a tap without a certificate gets nothing.
"$F" run "$G" --group camera --run-id "tap$$" --episodes 60 --security sec --tap --out h.jsonl --quiet > /dev/null 2>&1 & ph=$!
"$F" run "$G" --group consumer --run-id "tap$$" --episodes 60 --security sec --tap --out i.jsonl --quiet > /dev/null 2>&1 & pi=$!
"$F" tap "$G" camera.frame --run-id "tap$$" --security sec --as watcher --count 3 --duration 20 > tap.txt 2> /dev/null
"$F" tap "$G" camera.frame --run-id "tap$$" --duration 2 > plain_tap.txt 2> /dev/null || true  # exits 1: nothing came
wait $ph; wait $pi
[ "$(grep -c '^episode ' tap.txt)" -eq 3 ] || { echo "the observer's tap got no frames"; cat tap.txt; exit 1; }
[ "$(grep -c '^episode ' plain_tap.txt || true)" -eq 0 ] || { echo "a tap without a certificate read frames"; exit 1; }
fails 2 "go together" "$F" tap "$G" camera.frame --security sec --duration 1

fails 1 "already holds a deployment" "$F" security init sec --graph "$G"
fails 2 "encrypt, sign or none" "$F" security init other --graph "$G" --protection rot13
fails 2 "unknown action" "$F" security create other --graph "$G"
fails 1 "is named twice" "$F" security init other3 --graph "$G" --observer camera
fails 1 "'ca' is reserved for the deployment's own ca files" "$F" security init other3 --graph "$G" --observer ca
[ ! -e other3 ] || { echo "a refused security init made its directory"; exit 1; }
# An openssl step that fails half-way (here: signing the consumer's certificate)
# leaves the directory as it was, so the same command then succeeds.
mkdir -p bin other4
REAL_OPENSSL=$(command -v openssl)
printf '#!/bin/sh\ncase "$*" in *consumer.csr*-CA*) echo "simulated failure" >&2; exit 1;; esac\nexec %s "$@"\n' "$REAL_OPENSSL" > bin/openssl
chmod +x bin/openssl
fails 1 "consumer" env PATH="$PWD/bin:$PATH" "$F" security init other4 --graph "$G"
[ -z "$(ls -A other4)" ] || { echo "a failed security init left files behind:"; ls -A other4; exit 1; }
fails 1 "consumer" env PATH="$PWD/bin:$PATH" "$F" security init other7 --graph "$G"
[ ! -e other7 ] && [ -z "$(ls -A . | grep partial || true)" ] || { echo "a failed security init left a directory"; ls -A; exit 1; }
"$F" security init other4 --graph "$G" > /dev/null
[ -s other4/consumer.permissions.p7s ]
printf 'name: typo\nactors:\n  a: {type: Counter, clock: {every: 0}}\ndeploy:\n  l: [a]\n' > typo.yaml
fails 1 "typo.yaml:3:.*clock.every must be >= 1" "$F" security init other5 --graph typo.yaml
mkdir other6 && touch other6/notes.txt
fails 1 "is not an empty directory" "$F" security init other6 --graph "$G"
fails 1 "has no deploy groups" "$F" security init other2 --graph "$ROOT/graphs/examples/counter_chain.yaml"
# Hostile deploy-group names: no shell ever reads them, and no file is written
# outside DIR; they are refused (by validate too) at the group's line.
hostile() {  # FILE GROUP-NAME: a copy of the example with its camera group renamed
  python3 - "$G" "$1" "$2" <<'PY'
import sys
src, out, name = sys.argv[1:]
text = open(src).read().replace("\n  camera: [", "\n  " + name + ": [", 1)
open(out, "w").write(text)
PY
}
hostile inject.yaml "\"x'; touch INJECTED; echo '\""
fails 1 "inject.yaml:.*deploy group name .*only letters, digits" "$F" security init sec-i --graph inject.yaml
fails 1 "inject.yaml:.*deploy group name" "$F" validate inject.yaml
[ ! -e INJECTED ] || { echo "a deploy-group name ran a shell command"; exit 1; }
hostile escaped.yaml '"../escaped"'
fails 1 "escaped.yaml:.*deploy group name '../escaped'" "$F" security init sub/sec-e --graph escaped.yaml
hostile absolute.yaml "\"$T/abs\""
fails 1 "absolute.yaml:.*deploy group name" "$F" security init sub/sec-a --graph absolute.yaml
[ ! -e escaped.key ] && [ ! -e sub/escaped.key ] && [ ! -e abs.key ] && [ ! -e sub ] || { echo "security init wrote outside DIR"; ls -R; exit 1; }
hostile dot.yaml '".."'
fails 1 "deploy group name '..'" "$F" validate dot.yaml
fails 1 "observer name 'a/b'" "$F" security init sec-o --graph "$G" --observer a/b
fails 2 "DIR is empty" "$F" security init "" --graph "$G"
fails 2 "days must be from 1 to 36500" "$F" security init sec-d --graph "$G" --days 2147483647
# A trailing slash names the same directory.
"$F" security init slash/ --graph "$G" > /dev/null
[ -s slash/camera.pem ] && [ -z "$(ls -A | grep partial || true)" ] || { echo "security init DIR/ failed"; ls -A . slash; exit 1; }
chmod 644 sec/camera.key  # a key others can read is used, with a warning naming it
"$F" run "$G" --group camera --run-id "perm$$" --episodes 1 --security sec --peer-timeout 2 --out p.jsonl --quiet > /dev/null 2> perm.err || true
grep -q "warning: DDS Security: private key .*sec/camera.key has mode 644: other users can read it" perm.err || { cat perm.err; exit 1; }
chmod 600 sec/camera.key
rm sec/consumer.key
fails 1 "sec/consumer.key is missing" "$F" run "$G" --group consumer --run-id "x$$" --security sec --out g.jsonl --quiet
echo "security: init, a secure run equal to one process, security: in the graph, outsiders kept out, an observer taps, bad input refused"
