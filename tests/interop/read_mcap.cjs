// The MCAP judge: reads a file with @mcap/core (zstd chunks through
// @foxglove/wasm-zstd) and prints one JSON line of what it found.
//   node read_mcap.cjs indexed FILE   McapIndexedReader: footer, summary CRC,
//                                     summary, chunk indexes, every message
//                                     through the indexes (chunk CRCs checked)
//   node read_mcap.cjs stream FILE    McapStreamReader: records from the start
//                                     until the data ends or a record is cut
//   node read_mcap.cjs validate FILE  the indexed reading, and every JSON message
//                                     validated (ajv) against its channel's schema
//                                     in the file and, for foxglove.* schemas,
//                                     against @foxglove/schemas' own JSON schema
// Exit 0 with the JSON (an "error" key when the reader refused the file).
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const zstd = require("@foxglove/wasm-zstd");
const Ajv = require("ajv");
const foxgloveSchemas = require("@foxglove/schemas/jsonschema");

function count(map, key) {
  map[key] = (map[key] || 0) + 1;
}

async function indexed(bytes, decompressHandlers, validate = false) {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const counts = {};
  let messages = 0;
  let ordered = true;
  let last = -1n;
  const ajv = new Ajv({ strict: false, allErrors: false });
  const validators = new Map();  // channel id -> [file schema's validator, foxglove's validator or null]
  const checked = {};
  const invalid = [];
  const decoder = new TextDecoder();
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const channel = reader.channelsById.get(m.channelId);
    count(counts, channel.topic);
    if (validate) {
      if (!validators.has(m.channelId)) {
        const schema = reader.schemasById.get(channel.schemaId);
        const own = ajv.compile(JSON.parse(decoder.decode(schema.data)));
        const name = schema.name.startsWith("foxglove.") ? schema.name.slice("foxglove.".length) : null;
        if (name !== null && !foxgloveSchemas[name]) throw new Error(`@foxglove/schemas has no ${schema.name}`);
        validators.set(m.channelId, [own, name === null ? null : ajv.compile(foxgloveSchemas[name])]);
      }
      const message = JSON.parse(decoder.decode(m.data));
      for (const [which, v] of [["file", validators.get(m.channelId)[0]], ["foxglove", validators.get(m.channelId)[1]]]) {
        if (v === null) continue;  // coopnav.State: its own schema only
        if (v(message)) count(checked, `${which}:${channel.topic}`);
        else if (invalid.length < 5) invalid.push({ topic: channel.topic, schema: which, errors: v.errors });
      }
    }
    if (m.logTime < last) ordered = false;
    last = m.logTime;
    ++messages;
  }
  const stats = reader.statistics;
  const statCounts = {};
  if (stats) {
    for (const [id, n] of stats.channelMessageCounts) statCounts[reader.channelsById.get(id).topic] = Number(n);
  }
  return {
    library: reader.header.library,
    messages,
    counts,
    ordered,
    chunks: reader.chunkIndexes.length,
    compression: [...new Set(reader.chunkIndexes.map((c) => c.compression))],
    schemas: [...reader.schemasById.values()].map((s) => ({ name: s.name, encoding: s.encoding })),
    channels: [...reader.channelsById.values()].map((c) => ({ topic: c.topic, encoding: c.messageEncoding })),
    statistics: stats ? { messages: Number(stats.messageCount), chunks: stats.chunkCount, counts: statCounts } : null,
    checked,
    invalid,
  };
}

function stream(bytes, decompressHandlers) {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const topics = new Map();
  const counts = {};
  let messages = 0;
  let error = null;
  try {
    for (let r; (r = reader.nextRecord()); ) {
      if (r.type === "Channel") topics.set(r.id, r.topic);
      if (r.type === "Message") {
        count(counts, topics.get(r.channelId));
        ++messages;
      }
    }
  } catch (e) {
    error = String(e.message || e);
  }
  return { messages, counts, done: reader.done(), bytes_remaining: reader.bytesRemaining(), error };
}

async function main() {
  const [mode, file] = process.argv.slice(2);
  if (!["indexed", "stream", "validate"].includes(mode) || !file) {
    console.error("usage: node read_mcap.cjs indexed|stream|validate FILE");
    process.exit(2);
  }
  await zstd.isLoaded;
  const decompressHandlers = { zstd: (buffer, size) => zstd.decompress(buffer, Number(size)) };
  const bytes = fs.readFileSync(file);
  let out;
  try {
    out = mode === "stream" ? stream(bytes, decompressHandlers) : await indexed(bytes, decompressHandlers, mode === "validate");
  } catch (e) {
    out = { error: String(e.message || e) };
  }
  console.log(JSON.stringify(out));
}

main();
