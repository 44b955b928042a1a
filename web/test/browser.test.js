// The page in a real browser (Debian's chromium, driven by playwright-core; no browser is
// downloaded) against a real server: the demo streams and draws, and a WebXR session (a mock
// device, test/xr-mock.js) sends its headset and controllers and gets poses back.

import assert from "node:assert/strict";
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { createServer } from "node:http";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { after, before, test } from "node:test";
import { chromium } from "playwright-core";
import pngjs from "pngjs";

import { freePort, startServer } from "./server.js";
import { installMockXr } from "./xr-mock.js";

/** The system Chromium: $CHROMIUM, else Debian's or another distribution's path. */
function chromiumPath() {
  const found = [process.env.CHROMIUM, "/usr/bin/chromium", "/usr/bin/chromium-browser"].find((p) => p && existsSync(p));
  if (!found) throw new Error("no chromium: apt-get install chromium (or set CHROMIUM)");
  return found;
}

/** Where screenshots are kept: $HMDPOSER_WEB_ARTIFACTS, else a fresh temporary folder. */
const artifacts = process.env.HMDPOSER_WEB_ARTIFACTS ?? mkdtempSync(join(tmpdir(), "hmdposer-browser-"));

/** @type {import("./server.js").RunningServer} */
let server;
/** @type {import("playwright-core").Browser} */
let browser;

before(async () => {
  server = await startServer();
  browser = await chromium.launch({
    executablePath: chromiumPath(),
    // WebGL without a GPU: SwiftShader, which Chromium now enables only on request.
    args: ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"],
  });
  console.log(`screenshots in ${artifacts}`);
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

/** A page that records every console error and uncaught exception. */
async function openPage(/** @type {{xr?: boolean, url?: string}} */ { xr = false, url = `${server.http}/` } = {}) {
  const context = await browser.newContext({ viewport: { width: 1024, height: 640 } });
  if (xr) await context.addInitScript(installMockXr);
  const page = await context.newPage();
  /** @type {string[]} */
  const errors = [];
  page.on("console", (message) => {
    if (message.type() === "error") errors.push(message.text());
  });
  page.on("pageerror", (error) => errors.push(String(error)));
  await page.goto(url);
  return { page, errors, context };
}

/** @param {import("playwright-core").Page} page */
const pageState = (page) => page.evaluate(() => /** @type {any} */ (window).hmdposerPage);

/** Standard deviation of the pixels' luminance and the count of distinct colours. @param {Buffer} png */
function pixelSpread(png) {
  const image = pngjs.PNG.sync.read(png);
  const colours = new Set();
  let sum = 0;
  let squares = 0;
  const n = image.width * image.height;
  for (let i = 0; i < image.data.length; i += 4) {
    const [r, g, b] = [image.data[i], image.data[i + 1], image.data[i + 2]];
    const y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    sum += y;
    squares += y * y;
    colours.add((r << 16) | (g << 8) | b);
  }
  return { stddev: Math.sqrt(squares / n - (sum / n) ** 2), colours: colours.size };
}

test("the demo streams for 5 s: poses arrive, joints move, the canvas draws, no console errors", async () => {
  const { page, errors, context } = await openPage();
  await page.waitForFunction(() => document.getElementById("model")?.textContent !== "…");
  await page.click("#demo");
  await page.waitForTimeout(5000);
  const state = await pageState(page);
  const png = await page.screenshot();
  writeFileSync(join(artifacts, "demo.png"), png);
  await context.close();

  assert.ok(state.poses >= 280, `${state.poses} poses in 5 s`);
  assert.deepEqual(state.errors, []);
  assert.deepEqual(errors, [], "console errors");
  const moved = Math.max(
    ...state.firstJoints.map((/** @type {number[]} */ j, /** @type {number} */ i) =>
      Math.hypot(...j.map((v, k) => v - state.lastJoints[i][k]))),
  );
  assert.ok(moved > 0.01, `joints moved ${moved} m`);
  const spread = pixelSpread(png);
  assert.ok(spread.stddev > 5 && spread.colours > 50, `a drawn canvas, not a blank one: ${JSON.stringify(spread)}`);
});

test("WebXR: the headset's and controllers' frames reach the server and poses come back", async () => {
  const { page, errors, context } = await openPage({ xr: true });
  await page.waitForSelector("#xr:not([hidden])");
  await page.click("#xr");
  await page.waitForTimeout(3000);
  const state = await pageState(page);
  const xrFrames = await page.evaluate(() => /** @type {any} */ (window).mockXrFrames.count);
  writeFileSync(join(artifacts, "xr.png"), await page.screenshot());
  await context.close();

  assert.deepEqual(state.errors, []);
  assert.deepEqual(errors, [], "console errors");
  assert.ok(xrFrames >= 100, `${xrFrames} XR frames in 3 s`);
  assert.ok((state.posesBySource.xr ?? 0) >= 120, `${state.posesBySource.xr} poses from XR frames`);
  // The mock's head is at 1.68 m: the server's head joint (SMPL 15) follows it.
  const head = state.lastJoints[15];
  assert.ok(Math.abs(head[1] - 1.68) < 0.25, `head joint at ${head}`);
});

/** web/dist served by a plain static server: the page hosted on an origin of its own. */
async function staticSite() {
  const dist = join(dirname(fileURLToPath(import.meta.url)), "..", "dist");
  /** @type {Record<string, string>} */
  const types = { html: "text/html", js: "text/javascript", css: "text/css" };
  const site = createServer((request, response) => {
    const path = request.url === "/" || request.url?.startsWith("/?") ? "/index.html" : (request.url ?? "");
    if (!/^\/(index\.html|assets\/[\w.-]+)$/.test(path)) return void response.writeHead(404).end();
    response.writeHead(200, { "content-type": types[path.split(".").pop() ?? ""] ?? "application/octet-stream" });
    response.end(readFileSync(join(dist, path)));
  });
  const port = await freePort();
  await new Promise((resolve) => site.listen(port, "127.0.0.1", () => resolve(undefined)));
  return { origin: `http://127.0.0.1:${port}`, close: () => site.close() };
}

test("from another origin the page works only where --cors-origins lists that origin", async () => {
  const site = await staticSite();
  const allowing = await startServer(["--cors-origins", site.origin]);
  try {
    // Refused: the default server admits only its own origin (the fetch fails CORS, the
    // WebSocket upgrade is answered 403).
    const refused = await openPage({ url: `${site.origin}/?server=${server.http}` });
    await refused.page.click("#demo");
    await refused.page.waitForTimeout(1500);
    const refusedState = await pageState(refused.page);
    await refused.context.close();
    assert.equal(refusedState.poses, 0);
    assert.ok(refused.errors.some((e) => /CORS|403/.test(e)), `errors: ${refused.errors}`);

    const allowed = await openPage({ url: `${site.origin}/?server=${allowing.http}` });
    await allowed.page.waitForFunction(() => document.getElementById("model")?.textContent !== "…");
    await allowed.page.click("#demo");
    await allowed.page.waitForTimeout(2000);
    const allowedState = await pageState(allowed.page);
    await allowed.context.close();
    assert.deepEqual(allowed.errors, [], "console errors");
    assert.ok(allowedState.poses >= 90, `${allowedState.poses} poses in 2 s`);
  } finally {
    site.close();
    await allowing.stop();
  }
});

test("a dropped .jsonl recording plays in real time and its session ends with it", async () => {
  const recording = join(dirname(fileURLToPath(import.meta.url)), "..", "..", "tests", "fixtures", "features", "frames_openxr.jsonl");
  const frames = readFileSync(recording, "utf8").trim().split("\n").length;
  const { page, errors, context } = await openPage();
  await page.waitForFunction(() => document.getElementById("model")?.textContent !== "…");
  await page.setInputFiles("#replay-file", recording);
  await page.waitForFunction(() => /** @type {any} */ (window).hmdposerPage.state === "closed", undefined, { timeout: 10_000 });
  const state = await pageState(page);
  await context.close();
  assert.deepEqual(errors, [], "console errors");
  assert.deepEqual(state.errors, []);
  // 96 frames at 60 Hz over 1.58 s: one pose per tick they complete.
  assert.ok(state.posesBySource.replay >= frames - 2 && state.posesBySource.replay <= frames, `${state.posesBySource.replay} poses for ${frames} frames`);
});
