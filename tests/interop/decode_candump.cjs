#!/usr/bin/env node
// decode_candump.cjs DBC LOG — decode a can-utils `candump -L` log with candied.
//
// Prints one JSON document on stdout:
//   { "candied": "2.2.0", "errors": [{"line": n, "message": "..."}],
//     "messages": [{"id", "name", "dlc", "signals": [{"name", "startBit", "length", "signed",
//                   "endian", "factor", "offset", "min", "max", "unit"}]}],
//     "frames": [{"line", "id", "dlc", "name" | null, "signals": {"<name>": {"raw", "value", "label"}}}] }
// errors are candied's parse errors of the DBC (expected: none). A frame candied cannot
// decode (unknown id or wrong DLC) has "name": null. Exit status 0 when the files could
// be read, 2 otherwise.
'use strict';

const fs = require('fs');
const { Dbc, Can } = require('candied');
const candiedVersion = require('candied/package.json').version;

function main(argv) {
  if (argv.length !== 2) {
    process.stderr.write('usage: decode_candump.cjs DBC LOG\n');
    return 2;
  }
  const [dbcPath, logPath] = argv;
  let dbcText;
  let logText;
  try {
    dbcText = fs.readFileSync(dbcPath, 'utf8');
    logText = fs.readFileSync(logPath, 'utf8');
  } catch (e) {
    process.stderr.write(`decode_candump: ${e.message}\n`);
    return 2;
  }

  const dbc = new Dbc();
  const data = dbc.load(dbcText);
  const errors = [];
  for (const [line, errs] of dbc.errors) {
    errors.push({ line, message: errs.map(String).join('; ') });
  }

  const messages = [];
  for (const msg of data.messages.values()) {
    const signals = [];
    for (const sig of msg.signals.values()) {
      signals.push({
        name: sig.name, startBit: sig.startBit, length: sig.length, signed: sig.signed,
        endian: sig.endian, factor: sig.factor, offset: sig.offset, min: sig.min, max: sig.max,
        unit: sig.unit,
      });
    }
    messages.push({ id: msg.id, name: msg.name, dlc: msg.dlc, signals });
  }

  const can = new Can();
  can.database = data;
  // candump -L: "(seconds.micros) iface ID#HEXDATA"
  const lineRe = /^\((\d+\.\d+)\)\s+(\S+)\s+([0-9A-Fa-f]{3}|[0-9A-Fa-f]{8})#([0-9A-Fa-f]*)$/;
  const frames = [];
  logText.split('\n').forEach((text, index) => {
    if (text.trim() === '') return;
    const m = lineRe.exec(text.trim());
    if (!m) {
      errors.push({ line: index + 1, message: `log line is not candump -L format: ${text}` });
      return;
    }
    const id = parseInt(m[3], 16);
    const payload = [];
    for (let i = 0; i < m[4].length; i += 2) payload.push(parseInt(m[4].slice(i, i + 2), 16));
    const frame = can.createFrame(id, payload, m[3].length === 8);
    const bound = can.decode(frame);
    const out = { line: index + 1, id, dlc: payload.length, name: null, signals: {} };
    if (bound) {
      out.name = bound.name;
      for (const [name, sig] of bound.boundSignals) {
        out.signals[name] = { raw: sig.rawValue, value: sig.value, label: String(sig.physValue) };
      }
    }
    frames.push(out);
  });

  process.stdout.write(JSON.stringify({ candied: candiedVersion, errors, messages, frames }, null, 1) + '\n');
  return 0;
}

process.exitCode = main(process.argv.slice(2));
