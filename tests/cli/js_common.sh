# Shared by the tests that check our output with independent clients under
# node (tests/js): sourced after F and ROOT are set.
#   require_js PACKAGE   skips the test (exit 77, saying why) without node or that npm package
#   field EXPR           evaluates EXPR on the JSON object read from stdin (d)
JS="$ROOT/tests/js"
T=$(mktemp -d); trap 'kill $(jobs -p) 2> /dev/null || true; rm -rf "$T"' EXIT
require_js() {
  command -v node > /dev/null || { echo "node is not installed (tools/setup.sh installs it); skipped"; exit 77; }
  [ -d "$JS/node_modules/$1" ] || { echo "no $JS/node_modules/$1 (run: npm ci --prefix tests/js); skipped"; exit 77; }
}
field() { python3 -c "import json,sys; d=json.load(sys.stdin); print(eval(sys.argv[1]))" "$1"; }
