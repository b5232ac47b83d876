#!/usr/bin/env bash
# Every command of `feudalnav` behaves alike on its command line (CLI11,
# tools/cli.hpp): --help exits 0 and lists its options; an unknown option or a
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
# Shared options parse alike everywhere (declared once in tools/cli.cpp).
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
if echo "$COMMANDS" | grep -qx bench; then
  expect "feudalnav bench: --threads: expects an integer, got '2x'" bench c.yaml --threads 2x
  expect "feudalnav gen-episodes: --seed: expects an integer, got 'abc'" gen-episodes --seed abc
  expect "feudalnav render: --position expects x,y,z (got '1,2,3,4')" render gen:test/0 --position 1,2,3,4
fi
expect "feudalnav run: GRAPH is required" run
expect "feudalnav run: --set: 1 required" run g.yaml --set
expect "feudalnav validate: The following argument was not expected: b.yaml" validate a.yaml b.yaml
echo "cli usage: ok"
