#!/usr/bin/env bash
# Every command of `feudalnav` behaves alike on its command line (CLI11,
# tools/cli/cli.hpp): --help exits 0 and lists its options; an unknown option or a
# bad value exits 2 with one line naming the command and the problem.
set -euo pipefail
F=$1; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
COMMANDS=$("$F" --help | sed -n 's/^  \([a-z-]*\) .*/\1/p')
for c in validate graph run tap; do  # the simulator's commands join these when it is built
  echo "$COMMANDS" | grep -qx "$c" || { echo "feudalnav --help does not list $c: $COMMANDS"; exit 1; }
done
for c in $COMMANDS; do
  "$F" "$c" --help > "$T/help" || { echo "$c --help failed"; exit 1; }
  grep -q -- "--help" "$T/help" || { echo "$c --help lists no options"; exit 1; }
  set +e; "$F" "$c" a.yaml b.c --no-such-option > /dev/null 2> "$T/err"; rc=$?; set -e  # positionals given: only the option is wrong
  [ $rc -eq 2 ] || { echo "$c --no-such-option: exit $rc, not 2"; exit 1; }
  grep -q "^feudalnav $c: .*--no-such-option" "$T/err" || { echo "$c: unclear error:"; cat "$T/err"; exit 1; }
done
# Shared options parse alike everywhere (declared once in tools/cli/cli.cpp).
expect() {  # MESSAGE COMMAND...
  local msg=$1; shift
  set +e; "$F" "$@" > /dev/null 2> "$T/err"; local rc=$?; set -e
  [ $rc -eq 2 ] || { echo "$*: exit $rc, not 2"; exit 1; }
  grep -qF -- "$msg" "$T/err" || { echo "$*: expected '$msg', got:"; cat "$T/err"; exit 1; }
}
expect "feudalnav run: --threads: expects an integer, got '2x'" run g.yaml --threads 2x
expect "feudalnav run: --pipelines: expects an integer, got 'many'" run g.yaml --pipelines=many
expect "feudalnav tap: --domain: expects an integer, got 'x'" tap g.yaml a.b --domain x
expect "feudalnav run: --peer-timeout: expects a number, got '3s'" run g.yaml --peer-timeout 3s
# Values out of their range are refused, not quietly changed.
expect "feudalnav run: --episodes: expects an integer in [1, " run g.yaml --episodes 0
expect "feudalnav run: --threads: expects an integer in [0, 1024], got -1" run g.yaml --threads -1
expect "feudalnav run: --seed: expects a whole number >= 0, got '-1'" run g.yaml --seed -1
expect "feudalnav run: --seed: expects a number below 2^64" run g.yaml --seed 18446744073709551616
expect "feudalnav tap: --domain: expects an integer in [0, 230], got 231" tap g.yaml a.b --domain 231
# Options that do not apply to the graph, or name what it does not have.
EX=$(cd "$(dirname "$0")/../../graphs/examples" && pwd)
expect "--episodes is for lockstep graphs" run "$EX/free_camera.yaml" --episodes 3
expect "--tap is for lockstep graphs" run "$EX/free_camera.yaml" --tap
expect "--duration is for free-running graphs" run "$EX/counter_chain.yaml" --duration 3
"$F" run "$EX/counter_chain.yaml" --episodes 1 --seed 10451216379200822465 --out "$T/big_seed.jsonl" --quiet 2> /dev/null \
  || { echo "a full 64-bit seed was refused"; exit 1; }
expect "has no such deploy group (it has: camera, consumer)" run "$EX/camera_split.yaml" --group nosuch
expect "expects an IPv6 address in brackets, as in [::1]:PORT, got '::1:0'" run "$EX/camera_split.yaml" --foxglove ::1:0
expect "expects [IPV6]:PORT for an IPv6 address" run "$EX/camera_split.yaml" --monitor "[::1]8080"
expect "(Counter) has no parameter 'nosuch'" run "$EX/counter_chain.yaml" --set source.nosuch=3
if echo "$COMMANDS" | grep -qx bench; then
  expect "feudalnav bench: --threads: expects an integer, got '2x'" bench c.yaml --threads 2x
  expect "feudalnav gen-episodes: --seed: expects an integer, got 'abc'" gen-episodes --seed abc
  expect "feudalnav render: --position expects x,y,z (got '1,2,3,4')" render gen:test/0 --position 1,2,3,4
  expect "feudalnav render: --hfov: expects a number in (0, 180), got 500" render gen:test/0 --hfov 500
  expect "feudalnav topdown: --ppm: expects a number in (0, 1000], got 0" topdown gen:test/0 --ppm 0
  expect "feudalnav gen-scenes: --count must be at least 1" gen-scenes --count -1
  expect "feudalnav init-model: --kind bc: a behaviour-cloning network is made by" init-model --kind bc --out x.pt
fi
expect "feudalnav run: GRAPH is required" run
expect "feudalnav run: --set: 1 required" run g.yaml --set
expect "feudalnav validate: The following argument was not expected: b.yaml" validate a.yaml b.yaml
echo "cli usage: ok"
