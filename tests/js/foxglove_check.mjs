// An independent Foxglove client: @foxglove/ws-protocol's FoxgloveClient over
// the `ws` package. Connects to URL, subscribes to every advertised channel
// whose topic matches PATTERN (a regular expression), decodes each message
// with the channel's own schema (@foxglove/omgidl-serialization) and prints
// one JSON line: per topic, the schema, messages decoded and a summary.
//
//   node foxglove_check.mjs ws://127.0.0.1:PORT PATTERN [SECONDS] [MIN_PER_TOPIC]
import WebSocket from "ws";
import wsProtocol from "@foxglove/ws-protocol";
import omgidlParser from "@foxglove/omgidl-parser";
import omgidlSerialization from "@foxglove/omgidl-serialization";

const { parseIDL } = omgidlParser;
const { FoxgloveClient } = wsProtocol;
const { MessageReader } = omgidlSerialization;
const [url, pattern = ".", seconds = "20", minPerTopic = "3"] = process.argv.slice(2);
const re = new RegExp(pattern);
const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
const bySub = new Map();  // subscription -> {topic, reader, schema}
const topics = {};
let serverName = null, advertised = 0, firstAt = null, lastAt = null;
const errors = [];

function summary(schema, m) {
  if (schema === "foxglove::RawImage") {
    if (m.data.length !== m.step * m.height) errors.push(`RawImage ${m.width}x${m.height} step ${m.step} holds ${m.data.length}`);
    return `${m.width}x${m.height} ${m.encoding}`;
  }
  if (schema === "foxglove::CompressedImage") {
    const jpeg = m.data[0] === 0xff && m.data[1] === 0xd8;
    if (!jpeg) errors.push(`CompressedImage is not a JPEG`);
    return `${m.format} ${m.data.length} B`;
  }
  if (schema === "fn::Image") return `${m.width}x${m.height}x${m.channels}`;
  return `episode ${m.stamp.episode} tick ${m.stamp.tick}`;
}

function finish() {
  const seconds = firstAt === null ? 0 : (lastAt - firstAt) / 1000;
  console.log(JSON.stringify({ server: serverName, advertised, seconds, topics, errors }));
  ws.close();
  process.exit(0);
}

client.on("serverInfo", (info) => { serverName = info.name; });
client.on("status", (s) => { if (s.level === 2) errors.push("status: " + s.message); });
client.on("error", (e) => { errors.push(String(e)); });
client.on("advertise", (channels) => {
  advertised += channels.length;
  for (const ch of channels) {
    if (!re.test(ch.topic)) continue;
    if (ch.encoding !== "cdr" || ch.schemaEncoding !== "omgidl") {
      errors.push(`${ch.topic}: ${ch.encoding}/${ch.schemaEncoding}`);
      continue;
    }
    const reader = new MessageReader(ch.schemaName, parseIDL(ch.schema));
    const sub = client.subscribe(ch.id);
    bySub.set(sub, { topic: ch.topic, reader, schema: ch.schemaName });
    topics[ch.topic] = { schema: ch.schemaName, count: 0, first: null, last: null };
  }
});
client.on("message", ({ subscriptionId, data }) => {
  const s = bySub.get(subscriptionId);
  if (!s) return;
  lastAt = Date.now();
  firstAt ??= lastAt;
  const m = s.reader.readMessage(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
  const t = topics[s.topic];
  t.count++;
  t.last = summary(s.schema, m);
  t.first ??= t.last;
  const all = Object.values(topics);
  if (all.length && all.every((x) => x.count >= Number(minPerTopic))) finish();
});
ws.on("close", () => finish());
ws.on("error", (e) => { errors.push(String(e)); finish(); });
setTimeout(finish, Number(seconds) * 1000);
