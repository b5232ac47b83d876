// An independent reader of FeudalNav's MCAP recordings: Foxglove's own
// @mcap/core (indexed and streaming readers) and @foxglove/omgidl-* (decoding
// each message with the IDL schema stored in the file). Prints one JSON line.
//
//   node mcap_check.mjs FILE            a closed file: seeks through its summary,
//                                       decodes every message, checks images
//   node mcap_check.mjs FILE --stream   a file cut short: streams it and counts
//                                       the messages recovered before the cut
import fs from "node:fs";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";
import omgidlParser from "@foxglove/omgidl-parser";
import omgidlSerialization from "@foxglove/omgidl-serialization";

const { parseIDL } = omgidlParser;
const { MessageReader } = omgidlSerialization;
const decompressHandlers = { zstd: (buf, size) => decompress(buf, new Uint8Array(Number(size))) };

const [file, mode] = process.argv.slice(2);
if (!file) {
  console.error("usage: node mcap_check.mjs FILE [--stream]");
  process.exit(2);
}

function fail(why) {
  console.error(`mcap_check: ${file}: ${why}`);
  process.exit(1);
}

const readers = new Map();  // schema id -> MessageReader
function decoderFor(schema) {
  if (!readers.has(schema.id)) {
    if (schema.encoding !== "omgidl") fail(`schema ${schema.name} has encoding ${schema.encoding}`);
    const defs = parseIDL(new TextDecoder().decode(schema.data));
    readers.set(schema.id, new MessageReader(schema.name, defs));
  }
  return readers.get(schema.id);
}

const topics = {};
function decode(channel, schema, message) {
  if (channel.messageEncoding !== "cdr") fail(`channel ${channel.topic} has encoding ${channel.messageEncoding}`);
  const m = decoderFor(schema).readMessage(message.data);
  if (!m.stamp || typeof m.stamp.tick !== "number") fail(`${channel.topic}: no stamp in a decoded message`);
  const t = (topics[channel.topic] ??= { schema: schema.name, count: 0, episodes: new Set(), first: null });
  t.count++;
  t.episodes.add(String(m.stamp.episode));
  if (schema.name === "fn::Image") {
    const bytes = m.width * m.height * m.channels * (m.encoding === 1 ? 4 : 1);
    if (m.data.length !== bytes) fail(`${channel.topic}: image of ${m.width}x${m.height}x${m.channels} holds ${m.data.length} bytes`);
    t.first ??= `${m.width}x${m.height}x${m.channels}`;
  } else {
    t.first ??= JSON.stringify(m, (k, v) => (typeof v === "bigint" ? Number(v) : v)).slice(0, 200);
  }
}

function report(extra) {
  for (const t of Object.values(topics)) t.episodes = t.episodes.size;
  console.log(JSON.stringify({ ...extra, topics }));
}

if (mode === "--stream") {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(new Uint8Array(fs.readFileSync(file)));
  const schemas = new Map(), channels = new Map();
  let messages = 0, error = null;
  try {
    for (let r; (r = reader.nextRecord()); ) {
      if (r.type === "Schema") schemas.set(r.id, r);
      else if (r.type === "Channel") channels.set(r.id, r);
      else if (r.type === "Message") {
        const ch = channels.get(r.channelId);
        decode(ch, schemas.get(ch.schemaId), r);
        messages++;
      }
    }
  } catch (e) {
    error = String(e.message ?? e);
  }
  report({ messages, done: reader.done(), error });
} else {
  const fh = await fs.promises.open(file, "r");
  const readable = {
    size: async () => BigInt((await fh.stat()).size),
    read: async (offset, size) => {
      const buf = new Uint8Array(Number(size));
      await fh.read(buf, 0, Number(size), Number(offset));
      return buf;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  let messages = 0;
  for await (const m of reader.readMessages()) {
    const ch = reader.channelsById.get(m.channelId);
    decode(ch, reader.schemasById.get(ch.schemaId), m);
    messages++;
  }
  const st = reader.statistics;
  if (!st) fail("no statistics in the summary");
  if (Number(st.messageCount) !== messages) fail(`statistics say ${st.messageCount} messages, read ${messages}`);
  report({
    messages,
    chunks: reader.chunkIndexes.length,
    compression: [...new Set(reader.chunkIndexes.map((c) => c.compression))],
    channels: reader.channelsById.size,
    library: reader.header.library,
  });
  await fh.close();
}
