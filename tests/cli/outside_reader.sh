#!/usr/bin/env bash
# An outside program in C against the public IDL (framework/examples/outside_reader.c)
# finds a deployed run's topics from DDS discovery and reads its announcements,
# lockstep records and frames, as docs/FRAMEWORK.md ("Topics") says; the run's
# results are those of a run in one process.
set -euo pipefail
F=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); ROOT=$(cd "$2" && pwd)
READER=$(cd "$(dirname "$3")" && pwd)/$(basename "$3")
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cd "$T"
G="$ROOT/graphs/examples/camera_split.yaml"
id="outside$$"
checksums() { grep -o '"episode":[0-9]*\|"consumer.checksum":[0-9]*' "$1" | paste - - | sort -t: -k2 -n; }
"$F" run "$G" --run-id "solo$$" --episodes 30 --out solo.jsonl --quiet > /dev/null 2>&1
"$READER" "$id" 6 > reader.out 2> reader.err & pr=$!
sleep 0.5
"$F" run "$G" --group camera --run-id "$id" --episodes 30 --out a.jsonl --quiet > /dev/null 2> a.err & pa=$!
"$F" run "$G" --group consumer --run-id "$id" --episodes 30 --out b.jsonl --quiet > /dev/null 2> b.err
wait $pa
wait $pr
expect() { grep -q "$1" reader.out || { echo "the outside reader did not print: $1"; cat reader.out reader.err; exit 1; }; }
expect "^topic fn_${id}_announce type fn::RunAnnounce$"
expect "^topic fn_${id}_p0_control type fn::ActorDone$"
expect "^topic fn_${id}_p1_camera_frame_to_consumer_frame type fn::Image$"
expect "^topic fn_${id}_p0_counter_count_to_sum_value type fn::Scalar$"
expect "^announce fn_${id}_announce group camera nonce "
expect "^announce fn_${id}_announce group consumer nonce "
expect "^done fn_${id}_p[01]_control actor camera episode [0-9]* tick [0-9]* outputs 1"
expect "^image fn_${id}_p[01]_camera_frame_to_consumer_frame episode [0-9]* tick [0-9]* 640x480x4$"
[ "$(checksums b.jsonl)" = "$(checksums solo.jsonl)" ] || { echo "the watched run's results differ from one process's"; exit 1; }
echo "outside reader: $(grep -c '^image' reader.out) frames, $(grep -c '^done' reader.out) lockstep records, $(grep -c '^topic' reader.out) topics"
