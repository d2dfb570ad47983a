// The live view's judge: @foxglove/ws-protocol's FoxgloveClient (over the
// `ws` package) against `coopnav sim --foxglove`, and some clients that
// misbehave. Prints one JSON line of what it found; exit 0 unless usage.
//   node live_client.cjs judge PORT SECONDS DIR
//       connects (retrying for 20 s), lists the channels, subscribes to all,
//       validates every message (ajv) against its advertised schema and, for
//       foxglove.* schemas, @foxglove/schemas' JSON schema; keeps the last
//       image of each camera channel in DIR/<topic with _>.jpg (decoded by
//       the caller)
//   node live_client.cjs garbage PORT      a WebSocket client that sends text that is not JSON
//   node live_client.cjs huge PORT         one that sends a 100 MB binary frame
//   node live_client.cjs noread PORT SECONDS  a raw TCP client: the upgrade, a subscribe to
//       every channel, then no reading for SECONDS; then it reads and reports whether the
//       server had closed (or reset) the connection
"use strict";
const fs = require("fs");
const net = require("net");
const path = require("path");
const crypto = require("crypto");
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const Ajv = require("ajv");
const foxgloveSchemas = require("@foxglove/schemas/jsonschema");

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function open(url, protocols, timeoutMs = 20000) {
  const until = Date.now() + timeoutMs;
  for (;;) {
    try {
      return await new Promise((resolve, reject) => {
        const ws = new WebSocket(url, protocols);
        ws.once("open", () => resolve(ws));
        ws.once("error", reject);
      });
    } catch (e) {
      if (Date.now() > until) throw e;
      await sleep(200);
    }
  }
}

async function judge(port, seconds, dir) {
  // Wait for the server with a probe, then hand FoxgloveClient a socket that
  // is still connecting (so it sees serverInfo and advertise, the first frames).
  (await open(`ws://127.0.0.1:${port}/`, [])).close();
  const ws = new WebSocket(`ws://127.0.0.1:${port}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const out = { protocol: null, serverInfo: null, channels: [], counts: {}, checked: {}, invalid: [],
                statuses: [], errors: [], closed: false, images: {} };
  // FoxgloveClient takes a browser-like WebSocket: `ws` is one (onopen, onmessage,
  // binaryType). Every handler is set before the socket opens.
  const client = new FoxgloveClient({ ws });
  client.on("open", () => { out.protocol = ws.protocol; });
  const ajv = new Ajv({ strict: false, allErrors: false });
  const bySub = new Map();
  const decoder = new TextDecoder();
  client.on("serverInfo", (info) => { out.serverInfo = info; });
  client.on("status", (s) => out.statuses.push(s));
  client.on("error", (e) => out.errors.push(String(e.message || e)));
  client.on("close", () => { out.closed = true; });
  client.on("advertise", (channels) => {
    for (const c of channels) {
      out.channels.push({ id: c.id, topic: c.topic, encoding: c.encoding, schemaName: c.schemaName,
                          schemaEncoding: c.schemaEncoding });
      const own = ajv.compile(JSON.parse(c.schema));
      const name = c.schemaName.startsWith("foxglove.") ? c.schemaName.slice("foxglove.".length) : null;
      if (name !== null && !foxgloveSchemas[name]) out.errors.push(`@foxglove/schemas has no ${c.schemaName}`);
      const theirs = name !== null && foxgloveSchemas[name] ? ajv.compile(foxgloveSchemas[name]) : null;
      const sub = client.subscribe(c.id);
      bySub.set(sub, { topic: c.topic, own, theirs });
    }
  });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const s = bySub.get(subscriptionId);
    if (!s) { out.errors.push(`a message on unknown subscription ${subscriptionId}`); return; }
    out.counts[s.topic] = (out.counts[s.topic] || 0) + 1;
    let m;
    try {
      m = JSON.parse(decoder.decode(data));
    } catch (e) {
      if (out.invalid.length < 5) out.invalid.push({ topic: s.topic, error: "not JSON" });
      return;
    }
    for (const [which, v] of [["own", s.own], ["foxglove", s.theirs]]) {
      if (v === null) continue;
      if (v(m)) out.checked[`${which}:${s.topic}`] = (out.checked[`${which}:${s.topic}`] || 0) + 1;
      else if (out.invalid.length < 5) out.invalid.push({ topic: s.topic, schema: which, errors: v.errors });
    }
    if (typeof timestamp !== "bigint") out.errors.push("timestamp is not a uint64");
    if (m.format === "jpeg" && typeof m.data === "string") {
      const file = path.join(dir, s.topic.replace(/^\//, "").replace(/\//g, "_") + ".jpg");
      fs.writeFileSync(file, Buffer.from(m.data, "base64"));
      out.images[s.topic] = file;
    }
  });
  await sleep(seconds * 1000);
  client.close();
  return out;
}

async function garbage(port) {
  const ws = await open(`ws://127.0.0.1:${port}/`, ["foxglove.websocket.v1"]);
  const statuses = [];
  const closed = new Promise((resolve) => ws.once("close", (code) => resolve(code)));
  ws.on("message", (d, binary) => {
    if (!binary) {
      const m = JSON.parse(d.toString());
      if (m.op === "status") statuses.push(m);
    }
  });
  await sleep(300);
  ws.send("this is {not json");
  const code = await Promise.race([closed, sleep(10000).then(() => "timeout")]);
  return { statuses, closed: code !== "timeout", code };
}

async function huge(port) {
  const ws = await open(`ws://127.0.0.1:${port}/`, ["foxglove.websocket.v1"]);
  const statuses = [];
  const closed = new Promise((resolve) => ws.once("close", (code) => resolve(code)));
  ws.on("error", () => {});
  ws.on("message", (d, binary) => {
    if (!binary) {
      const m = JSON.parse(d.toString());
      if (m.op === "status") statuses.push(m);
    }
  });
  await sleep(300);
  const big = Buffer.alloc(100 * 1024 * 1024, 0x42);
  big[0] = 0x01;
  ws.send(big, { binary: true }, () => {});
  const code = await Promise.race([closed, sleep(20000).then(() => "timeout")]);
  return { statuses, closed: code !== "timeout", code };
}

async function noread(port, seconds) {
  // The upgrade by hand, then a subscribe to channels 1..20 as one masked text frame, then silence.
  const until = Date.now() + 20000;
  let sock;
  for (;;) {
    try {
      sock = await new Promise((resolve, reject) => {
        const s = net.connect(port, "127.0.0.1", () => resolve(s));
        s.once("error", reject);
      });
      break;
    } catch (e) {
      if (Date.now() > until) throw e;
      await sleep(200);
    }
  }
  let closedByServer = false;
  sock.on("close", () => { closedByServer = true; });
  sock.on("error", () => { closedByServer = true; });
  const key = crypto.randomBytes(16).toString("base64");
  sock.write(`GET / HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n` +
             `Sec-WebSocket-Key: ${key}\r\nSec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n`);
  const subs = [];
  for (let i = 1; i <= 20; ++i) subs.push({ id: i, channelId: i });
  const payload = Buffer.from(JSON.stringify({ op: "subscribe", subscriptions: subs }));
  const mask = crypto.randomBytes(4);
  const header = payload.length < 126 ? Buffer.from([0x81, 0x80 | payload.length])
                                      : Buffer.from([0x81, 0x80 | 126, payload.length >> 8, payload.length & 255]);
  const masked = Buffer.from(payload.map((b, i) => b ^ mask[i % 4]));
  await sleep(300);
  sock.write(Buffer.concat([header, mask, masked]));
  sock.pause();  // no reading for SECONDS: the kernel's buffers fill, then the server's queue
  const start = Date.now();
  await sleep(seconds * 1000);
  // Then read what is there: a server that dropped the client has closed (or reset) the connection.
  let received = 0;
  sock.on("data", (d) => { received += d.length; });
  sock.on("end", () => { closedByServer = true; });
  sock.resume();
  const until2 = Date.now() + 5000;
  while (!closedByServer && Date.now() < until2) await sleep(100);
  const out = { closed_by_server: closedByServer, seconds: (Date.now() - start) / 1000, bytes_received: received };
  sock.destroy();
  return out;
}

async function main() {
  const [mode, port, a, b] = process.argv.slice(2);
  let out;
  try {
    if (mode === "judge") out = await judge(Number(port), Number(a), b);
    else if (mode === "garbage") out = await garbage(Number(port));
    else if (mode === "huge") out = await huge(Number(port));
    else if (mode === "noread") out = await noread(Number(port), Number(a));
    else {
      console.error("usage: node live_client.cjs judge PORT SECONDS DIR | garbage PORT | huge PORT | noread PORT SECONDS");
      process.exit(2);
    }
  } catch (e) {
    out = { error: String(e.message || e) };
  }
  console.log(JSON.stringify(out, (k, v) => (typeof v === "bigint" ? Number(v) : v)));
  process.exit(0);
}

main();
