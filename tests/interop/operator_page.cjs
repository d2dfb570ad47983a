// The operator page's judge: Debian's headless Chromium opens
// http://127.0.0.1:PORT/ during a run, driven over the DevTools protocol
// (its WebSocket, with the `ws` package). It waits until both camera images,
// the top view and the state have updated (the page's window.coopnav
// counters), keeps a screenshot, clicks STOP and waits for /state to say the
// mission was stopped by the operator. One JSON line; exit 0 unless usage.
//   node operator_page.cjs CHROMIUM PORT SCREENSHOT.png
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const { spawn } = require("child_process");
const WebSocket = require("ws");

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function main() {
  const [chromium, port, screenshot] = process.argv.slice(2);
  if (!chromium || !port || !screenshot) {
    console.error("usage: node operator_page.cjs CHROMIUM PORT SCREENSHOT.png");
    process.exit(2);
  }
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "coopnav-chromium-"));
  const browser = spawn(chromium, ["--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                   "--no-default-browser-check", "--remote-debugging-port=0",
                                   `--user-data-dir=${profile}`, "--window-size=1400,900", "about:blank"],
                        { stdio: ["ignore", "ignore", "pipe"] });
  browser.stderr.on("data", () => {});
  const out = { ready: false, screenshot: null, state_before: null, stopped: false, state_after: null, page: null };
  try {
    // DevToolsActivePort: the port, then the browser's WebSocket path.
    const portFile = path.join(profile, "DevToolsActivePort");
    for (let i = 0; i < 200 && !fs.existsSync(portFile); ++i) await sleep(100);
    const [devPort, devPath] = fs.readFileSync(portFile, "utf8").split("\n");
    const ws = new WebSocket(`ws://127.0.0.1:${devPort}${devPath}`);
    await new Promise((resolve, reject) => { ws.once("open", resolve); ws.once("error", reject); });
    let nextId = 1;
    const pending = new Map();
    ws.on("message", (d) => {
      const m = JSON.parse(d.toString());
      if (m.id && pending.has(m.id)) {
        pending.get(m.id)(m);
        pending.delete(m.id);
      }
    });
    const send = (method, params = {}, sessionId = undefined) =>
      new Promise((resolve) => {
        const id = nextId++;
        pending.set(id, resolve);
        ws.send(JSON.stringify({ id, method, params, sessionId }));
      });
    const { result: { targetId } } = await send("Target.createTarget", { url: `http://127.0.0.1:${port}/` });
    const { result: { sessionId } } = await send("Target.attachToTarget", { targetId, flatten: true });
    const evaluate = async (expression) => {
      const r = await send("Runtime.evaluate", { expression, returnByValue: true }, sessionId);
      return r.result && r.result.result ? r.result.result.value : undefined;
    };
    const pageState = () => evaluate("window.coopnav ? JSON.parse(JSON.stringify(window.coopnav)) : null");
    // Images and top view updating: at least 3 of each, and the state.
    for (let i = 0; i < 120; ++i) {
      const s = await pageState();
      out.page = s;
      if (s && s.images.floor >= 3 && s.images.marker >= 3 && s.topViewDraws >= 3 && s.state) {
        out.ready = true;
        break;
      }
      await sleep(250);
    }
    out.state_before = out.page && out.page.state;
    const shot = await send("Page.captureScreenshot", { format: "png" }, sessionId);
    if (shot.result && shot.result.data) {
      fs.writeFileSync(screenshot, Buffer.from(shot.result.data, "base64"));
      out.screenshot = screenshot;
    }
    if (out.ready) {
      await evaluate("document.getElementById('stop').click()");
      for (let i = 0; i < 80; ++i) {
        const s = await pageState();
        out.page = s;
        if (s && s.state && s.state.outcome !== "running") {
          out.stopped = true;
          break;
        }
        await sleep(250);
      }
      // A few more cycles: the stop cycles command zero wheels.
      await sleep(400);
      out.page = await pageState();
      out.state_after = out.page && out.page.state;
    }
    ws.close();
  } catch (e) {
    out.error = String(e.message || e);
  }
  browser.kill("SIGTERM");
  await sleep(300);
  fs.rmSync(profile, { recursive: true, force: true });
  console.log(JSON.stringify(out));
  process.exit(0);
}

main();
