#!/usr/bin/env bash
# Damaged and hostile files a user could hand the command line, each refused
# with an error that names the file and the fault (and never a crash):
#   - model files whose weights do not match their declared spec, whose tensor
#     data is cut short (also with the total kept right), whose tensor starts
#     past its data, or that are a directory;
#   - episode files that are a directory, name nothing, carry binary bytes, or
#     end their lines with CRLF (accepted);
#   - LAVN demonstrations with a cut-short JPEG (bytes after a JPEG's end are
#     fine), a nesting bomb, an overflowing click, a click outside the image, a
#     clusters.json naming a frame that does not exist; `cluster` exits with an
#     error, not an abort;
#   - a training record with a missing field, for `manifest`.
set -euo pipefail
F=$1; ROOT=$2; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; [ -f "$T/err" ] && cat "$T/err"; exit 1; }
# expect_error WHAT TEXT CMD...: CMD must exit 1 (not crash) and print TEXT on stderr.
expect_error() {
  local what=$1 text=$2; shift 2
  local rc=0
  "$@" > "$T/out" 2> "$T/err" || rc=$?
  [ "$rc" -eq 1 ] || fail "$what: exit code $rc, not 1"
  # A run reports a failed episode in its results file too.
  grep -qF -- "$text" "$T/err" || { [ -f "$T/r.jsonl" ] && grep -qF -- "$text" "$T/r.jsonl"; } ||
    fail "$what: no '$text' in the error"
}

# --- model files -------------------------------------------------------------
"$F" gen-episodes --scene gen:test/0 --per-category 1 --out "$T/eps" > /dev/null
"$F" init-model --variant rgb --width 4 --input-width 32 --input-height 24 --out "$T/w.pt" > /dev/null
sed 's/max_ticks: *[0-9]*/max_ticks: 4/' "$ROOT/graphs/ablations/waynet_rgb.yaml" > "$T/g.yaml"
run=("$F" run "$T/g.yaml" --episodes 1 --threads 1 --out "$T/r.jsonl" --set sim.episodes="$T/eps" --quiet)
"${run[@]}" --set mlm.model="$T/w.pt" > /dev/null 2>&1 || fail "an intact model did not run"
# Rewrite one entry of a model's zip archive: a spec integer in data.pkl, or a tensor's data cut to N bytes.
python3 - "$T" <<'PY'
import sys, zipfile
t = sys.argv[1]
def rewrite(src, dst, change):
    zi = zipfile.ZipFile(src)
    with zipfile.ZipFile(dst, "w", zipfile.ZIP_STORED) as zo:
        for info in zi.infolist():
            zo.writestr(info.filename, change(info.filename, zi.read(info.filename)))
def width_8(name, data):  # the pickled spec says width 8; the weights are width 4's
    if not name.endswith("/data.pkl"): return data
    d = bytearray(data)
    key = b"feudalnav.width"
    i = d.find(b"X" + len(key).to_bytes(4, "little") + key) + 5 + len(key)
    i += {ord("q"): 2, ord("r"): 5}.get(d[i], 0)  # a memo opcode may follow the key
    assert d[i] == ord("K") and d[i + 1] == 4, d[i:i + 2]
    d[i + 1] = 8
    return bytes(d)
def short_data(name, data):
    return data[:4] if name.endswith("/data/0") else data
zi = zipfile.ZipFile(t + "/w.pt")
first = next(zi.read(n) for n in zi.namelist() if n.endswith("/data/0"))
def balanced(name, data):  # data/0 cut short and data/1 padded by as much: the total stays right
    if name.endswith("/data/0"): return data[:4]
    return data + first[4:] if name.endswith("/data/1") else data
def offset_64(name, data):  # the first tensor starts 64 elements into its storage
    if not name.endswith("/data.pkl"): return data
    d = bytearray(data)
    i = d.find(b"Q", d.find(b"FloatStorage")) + 1  # BINPERSID ends the first storage's id
    i += {ord("q"): 2, ord("r"): 5}.get(d[i], 0)
    assert d[i:i + 2] == b"K\x00", d[i:i + 2]  # the storage offset, BININT1 0
    d[i + 1] = 64
    return bytes(d)
rewrite(t + "/w.pt", t + "/wrong_spec.pt", width_8)
rewrite(t + "/w.pt", t + "/short.pt", short_data)
rewrite(t + "/w.pt", t + "/balanced.pt", balanced)
rewrite(t + "/w.pt", t + "/offset.pt", offset_64)
PY
expect_error "weights of another width" "model file $T/wrong_spec.pt: tensor '" \
  "${run[@]}" --set mlm.model="$T/wrong_spec.pt"
grep -qF "its spec needs Float [" "$T/err" || fail "the shape mismatch is not spelled out"
expect_error "tensor data cut short" "model file $T/short.pt: its tensor data data/0 is 4 bytes" \
  "${run[@]}" --set mlm.model="$T/short.pt"
expect_error "one entry short, another long" "model file $T/balanced.pt: its tensor data data/0 is 4 bytes" \
  "${run[@]}" --set mlm.model="$T/balanced.pt"
expect_error "a tensor offset past its data" "model file $T/offset.pt: a tensor reaches past the end of its data" \
  "${run[@]}" --set mlm.model="$T/offset.pt"
mkdir "$T/dir.pt"
expect_error "a directory for a model" "model file $T/dir.pt is not a file" "${run[@]}" --set mlm.model="$T/dir.pt"

# --- episode files -----------------------------------------------------------
good=(--set mlm.model="$T/w.pt")
expect_error "a directory of episodes" "episodes file $T/eps is a directory" "${run[@]}" "${good[@]}" --episodes-file "$T/eps"
printf '# only a comment\n\n' > "$T/none.txt"
expect_error "no episodes" "episodes file $T/none.txt names no episodes" "${run[@]}" "${good[@]}" --episodes-file "$T/none.txt"
"${run[@]}" "${good[@]}" --episodes-file <(printf '1\n') > /dev/null 2>&1 || fail "episodes from a pipe were refused"
printf '0\r\n1\r\n' > "$T/crlf.txt"
"${run[@]}" "${good[@]}" --episodes-file "$T/crlf.txt" > /dev/null 2>&1 || fail "a CRLF episodes file was refused"
[ "$(grep -c '"status":"ok"' "$T/r.jsonl")" -eq 2 ] || fail "a CRLF episodes file did not run both episodes"
printf '\x00\xff\x01\n' > "$T/binary.txt"
"${run[@]}" "${good[@]}" --episodes-file "$T/binary.txt" > /dev/null 2>&1 || true
grep -qF 'is not an index below' "$T/r.jsonl" || fail "a binary episode spec ran"
grep -qF "'\\\\x00\\\\xff\\\\x01'" "$T/r.jsonl" || fail "a binary episode spec is not shown as escapes: $(cat "$T/r.jsonl")"

# --- LAVN demonstrations -----------------------------------------------------
"$F" collect --trajectories 1 --max-actions 12 --width 160 --height 120 --threads 1 --out "$T/demos" > /dev/null 2>&1
traj=$(dirname "$(find "$T/demos" -name worker_graph.json | head -1)")
[ -n "$traj" ] || fail "collect wrote no trajectory"
# variant NAME PYTHON: a copy of the demonstrations with PYTHON run on its worker graph `j` (or its directory `t`).
variant() {
  rm -rf "$T/$1"; cp -r "$T/demos" "$T/$1"
  python3 - "$T/$1/${traj#"$T/demos/"}" "$2" <<'PY'
import json, sys
t, code = sys.argv[1], sys.argv[2]
p = t + "/worker_graph.json"
j = json.load(open(p))
exec(code)
open(p, "w").write(json.dumps(j) if isinstance(j, dict) else j)
PY
}
variant deep 'j = json.dumps(j).replace("\"actions\": [", "\"actions\": [" + "[" * 100000 + "]" * 100000 + ", ", 1)'
expect_error "a nesting bomb in actions" '"actions" holds an array of 1' "$F" cluster "$T/deep" --threads 1
variant overflow 'j["node2"]["click_point"] = [1e39, 5.0]'
expect_error "a click that overflows a float" '"node2".click_point is not a finite number' "$F" cluster "$T/overflow" --threads 1
variant outside 'j["node2"]["click_point"] = [-5000.0, 60.0]'
expect_error "a click outside the image" "node2's click (-5000.000000, 60.000000) is outside its 160x120 image" \
  "$F" train waynet --variant rgb --data "$T/outside" --val '' --steps 1 --batch 2 --width 4 --input-width 32 \
  --input-height 24 --out "$T/m.pt"
variant jpeg 'jpg = t + "/" + j["node2"]["img_path"]; d = open(jpg, "rb").read(); open(jpg, "wb").write(d[:len(d) // 2])'
expect_error "a JPEG cut in half" ".jpg: is a truncated JPEG" "$F" cluster "$T/jpeg" --threads 2
variant trailing 'jpg = t + "/" + j["node2"]["img_path"]; open(jpg, "ab").write(b"\xff\xda\x00\x00 appended after the end")'
"$F" cluster "$T/trailing" --threads 1 > /dev/null 2> "$T/err" || fail "a JPEG with bytes after its end marker was refused"
"$F" cluster "$T/demos" --threads 1 > /dev/null 2>&1 || fail "cluster failed on intact demonstrations"
rm -rf "$T/centre"; cp -r "$T/demos" "$T/centre"
python3 - "$T/centre/${traj#"$T/demos/"}/clusters.json" <<'PY'
import json, sys
p = sys.argv[1]; c = json.load(open(p)); c["centre_frame"][0] = 100000000; open(p, "w").write(json.dumps(c))
PY
expect_error "a cluster centre past the last frame" "centre frame 100000000 is not a frame of that cluster" \
  "$F" cluster "$T/centre" --threads 1

# --- training records ----------------------------------------------------------
mkdir "$T/models"
echo '{"kind": "waynet", "val": {"click_error_mean_px": 10}}' > "$T/models/a.pt.json"
expect_error "a record without its median" "$T/models/a.pt.json: a field has the wrong type or is missing" \
  "$F" manifest "$T/models"
echo "hostile files: ok"
