#!/usr/bin/env bash
# Damaged and hostile files a user could hand the command line, each refused
# with an error that names the file and the fault (and never a crash):
#   - model files whose weights do not match their declared spec, cut short,
#     with sizes that do not add up, a header bomb (deep, huge, not JSON), an
#     unknown or repeated tensor, libtorch archives (code is never read), 3 GiB,
#     a directory or a FIFO; an old archive converts, acting as it did;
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
printf 'extends: %s\nmax_ticks: 4\n' "$ROOT/graphs/ablations/waynet_rgb.yaml" > "$T/g.yaml"
run=("$F" run "$T/g.yaml" --episodes 1 --threads 1 --out "$T/r.jsonl" --set sim.episodes="$T/eps" --quiet)
"${run[@]}" --set mlm.model="$T/w.pt" > /dev/null 2>&1 || fail "an intact model did not run"
# Hostile weight files (the FNWEIGHT layout of nets/src/weight_file.hpp), made from the intact one.
python3 - "$T" <<'PY'
import json, struct, sys, zipfile
t = sys.argv[1]
raw = open(t + "/w.pt", "rb").read()
assert raw[:8] == b"FNWEIGHT", raw[:8]
n = struct.unpack("<I", raw[12:16])[0]
header, data = json.loads(raw[16:16 + n]), raw[16 + n:]
def write(name, h, d=data, prefix=None):
    text = h if isinstance(h, bytes) else json.dumps(h).encode()
    open(t + "/" + name, "wb").write((prefix or b"FNWEIGHT" + struct.pack("<II", 1, len(text))) + text + d)
def changed(f):
    h = json.loads(json.dumps(header)); f(h); return h
write("wrong_spec.pt", changed(lambda h: h["meta"].update(width=8)))      # the weights are width 4's
write("short.pt", header, data[:len(data) // 2])                           # cut short
write("bytes.pt", changed(lambda h: h["tensors"][0].update(bytes=h["tensors"][0]["bytes"] + 4)))
write("huge_dim.pt", changed(lambda h: h["tensors"][0].update(shape=[2 ** 62, 2 ** 62])))
write("extra.pt", changed(lambda h: h["tensors"].append(dict(h["tensors"][0], name="smuggled"))))
write("twice.pt", changed(lambda h: h["tensors"].append(dict(h["tensors"][0]))))
write("deep.pt", b'{"meta": {}, "tensors": ' + b"[" * 100000 + b"]" * 100000 + b"}")
write("big_header.pt", b"", prefix=b"FNWEIGHT" + struct.pack("<II", 1, 2 ** 31))
write("not_json.pt", b"{meta: nope")
# A libtorch archive whose code nests 10,000 parentheses: it crashed libtorch's parser. Never read now.
with zipfile.ZipFile(t + "/code.pt", "w") as z:
    z.writestr("code/code/__torch__.py", "x = " + "(" * 10000 + "1" + ")" * 10000 + "\n")
    z.writestr("code/data.pkl", b"\x80\x02}q\x00.")
PY
expect_error "weights of another width" "model file $T/wrong_spec.pt: tensor '" \
  "${run[@]}" --set mlm.model="$T/wrong_spec.pt"
grep -qF "its spec needs float32 [" "$T/err" || fail "the shape mismatch is not spelled out"
expect_error "tensor data cut short" "model file $T/short.pt: tensor '" "${run[@]}" --set mlm.model="$T/short.pt"
grep -qF "reaches past the end of the file (cut short?)" "$T/err" || fail "a cut-short model is not called so"
expect_error "bytes that do not match the shape" "model file $T/bytes.pt: tensor '" "${run[@]}" --set mlm.model="$T/bytes.pt"
expect_error "a shape of 2^124 elements" "a size in its shape is not a whole number within the file's data" \
  "${run[@]}" --set mlm.model="$T/huge_dim.pt"
expect_error "a tensor the net does not have" "holds tensor 'smuggled', which its network does not have" \
  "${run[@]}" --set mlm.model="$T/extra.pt"
expect_error "a tensor listed twice" "is listed twice" "${run[@]}" --set mlm.model="$T/twice.pt"
expect_error "a nesting bomb in the header" "model file $T/deep.pt: its header nests deeper than 8" \
  "${run[@]}" --set mlm.model="$T/deep.pt"
expect_error "a 2 GiB header" "declares a 2147483648-byte header" "${run[@]}" --set mlm.model="$T/big_header.pt"
expect_error "a header that is not JSON" "model file $T/not_json.pt: its header is not JSON" \
  "${run[@]}" --set mlm.model="$T/not_json.pt"
expect_error "a libtorch archive with hostile code" "model file $T/code.pt: is a libtorch archive" \
  "${run[@]}" --set mlm.model="$T/code.pt"
truncate -s 3G "$T/huge.pt"  # sparse: refused by its size, before any byte is read
expect_error "a 3 GiB model file" "model file $T/huge.pt: is 3072 MiB, more than a model file may be (512 MiB)" \
  "${run[@]}" --set mlm.model="$T/huge.pt"
mkdir "$T/dir.pt"
expect_error "a directory for a model" "model file $T/dir.pt: not a regular file" "${run[@]}" --set mlm.model="$T/dir.pt"
mkfifo "$T/fifo.pt"
expect_error "a FIFO for a model" "model file $T/fifo.pt: not a regular file" \
  timeout 60 "${run[@]}" --set mlm.model="$T/fifo.pt"
# An old libtorch archive (a width-4 RGB WayNet made by init-model before weight files) converts once,
# and the converted weights drive exactly the actions the archive did (digest taken with the old build).
cp "$ROOT/tests/data/legacy-waynet-rgb-w4.pt" "$T/legacy.pt"
LEGACY_WAYPOINTS=$(printf '"mlm.waypoint":"%s" ' 12aebcf4a741adc5 f1a32f4e7cca486f)
expect_error "an unconverted archive" "convert it once with \`feudalnav convert-model FILE\`" \
  "${run[@]}" --set mlm.model="$T/legacy.pt"
"$F" convert-model "$T/legacy.pt" > /dev/null || fail "convert-model failed on an old archive"
"$F" run "$T/g.yaml" --episodes 2 --threads 1 --out "$T/legacy.jsonl" --set sim.episodes="$T/eps" --quiet \
  --set mlm.model="$T/legacy.pt" --digest > /dev/null 2>&1 || fail "the converted model did not run"
waypoints=$(grep -o '"mlm.waypoint":"[0-9a-f]*"' "$T/legacy.jsonl" | sort | tr '\n' ' ')
[ "$waypoints" = "$LEGACY_WAYPOINTS" ] || fail "the converted model's waypoints differ from the archive's: $waypoints"
expect_error "convert-model on a file that is not an archive" "legacy model archive $T/not_json.pt" \
  "$F" convert-model "$T/not_json.pt"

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
variant edge 'j["node2"]["click_point"] = [160.0, 60.0]'
expect_error "a click on the pixel past the last column" "node2's click (160.000000, 60.000000) is outside its 160x120 image" \
  "$F" train waynet --variant rgb --data "$T/edge" --val '' --steps 1 --batch 2 --width 4 --input-width 32 \
  --input-height 24 --out "$T/m.pt"
variant jpeg 'jpg = t + "/" + j["node2"]["img_path"]; d = open(jpg, "rb").read(); open(jpg, "wb").write(d[:len(d) // 2])'
expect_error "a JPEG cut in half" ".jpg: is a truncated JPEG" "$F" cluster "$T/jpeg" --threads 2
variant bigpng 'import struct, zlib
ihdr = struct.pack(">IIBBBBB", 20000, 20000, 16, 0, 0, 0, 0)
png = b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + b"IHDR" + ihdr + struct.pack(">I", zlib.crc32(b"IHDR" + ihdr))
open(t + "/" + j["node2"]["depth_path"], "wb").write(png + b"\0" * 1000)'
expect_error "a 20000 x 20000 depth PNG" "declares a 20000 x 20000 image, larger than a frame may be" \
  "$F" cluster "$T/bigpng" --threads 1
rm -rf "$T/graphdir"; cp -r "$T/demos" "$T/graphdir"; g="$T/graphdir/${traj#"$T/demos/"}/worker_graph.json"
rm "$g"; mkdir "$g"
expect_error "worker_graph.json as a directory" "worker_graph.json: is not a regular file" "$F" cluster "$T/graphdir" --threads 1
rmdir "$g"; mkfifo "$g"
expect_error "worker_graph.json as a FIFO" "worker_graph.json: is not a regular file" \
  timeout 60 "$F" train waynet --variant rgb --data "$T/graphdir" --val '' --steps 1 --batch 2 --width 4 --input-width 32 \
  --input-height 24 --out "$T/m.pt"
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

# --- a ROS map's floor image --------------------------------------------------
cp "$ROOT/tests/sim/data/small_map.pgm" "$T/"
sed 's/^image: .*/image: small_map.pgm/' "$ROOT/tests/sim/data/small_map.yaml" > "$T/fifo_floor.yaml"
echo "floor_image: floor.png" >> "$T/fifo_floor.yaml"
mkfifo "$T/floor.png"
expect_error "a FIFO as a map's floor image" "floor.png: not a regular file (a floor image is read from a file" \
  timeout 60 "$F" topdown "$T/fifo_floor.yaml" --out "$T/floor_top.png"

# --- training records ----------------------------------------------------------
mkdir "$T/models"
echo '{"kind": "waynet", "val": {"click_error_mean_px": 10}}' > "$T/models/a.pt.json"
expect_error "a record without its median" "$T/models/a.pt.json: a field has the wrong type or is missing" \
  "$F" manifest "$T/models"
echo '{"kind": "waynet", "frames": "many", "val": {"click_error_mean_px": 10, "click_error_median_px": 5, "same_cell": 0.5}}' > "$T/models/a.pt.json"
expect_error "a field of the wrong type" "$T/models/a.pt.json: field 'frames' is string, not an integer" "$F" manifest "$T/models"
: > "$T/empty.mcap"
expect_error "an empty recording" "$T/empty.mcap: is empty" "$F" run "$T/g.yaml" --episodes 1 --replay "$T/empty.mcap" --replace mlm \
  --set sim.episodes="$T/eps" --set mlm.model="$T/w.pt" --quiet
echo "hostile files: ok"
