// The page's frame sources without a browser: a server recording's session.jsonl (start,
// frames, calibrations) plays in order, calibrations right after the frame before them.

import assert from "node:assert/strict";
import { test } from "node:test";

import { demoFrames } from "../src/demo.js";
import { ReplaySource } from "../page/sources.js";

test("a server recording replays its start, frames and calibrations in order", async () => {
  const frames = demoFrames(0.1, 90);
  const lines = [
    JSON.stringify({ start: { device_profile: "meta-quest-3", record: true } }),
    ...frames.slice(0, 4).map((frame) => JSON.stringify({ frame })),
    JSON.stringify({ calibrate: { standing: {} } }),
    ...frames.slice(4).map((frame) => JSON.stringify({ frame })),
  ];
  /** @type {() => void} */
  let finished = () => {};
  const ended = new Promise((resolve) => (finished = () => resolve(undefined)));
  const source = new ReplaySource(lines.join("\n"), () => finished());
  assert.equal(source.start.device_profile, "meta-quest-3");
  /** @type {string[]} */
  const order = [];
  const stop = source.run(
    (frame) => order.push(`frame ${frame.seq}`),
    (how) => order.push(`calibrate ${Object.keys(how)[0]}`),
  );
  await ended;
  stop();
  assert.deepEqual(order.slice(0, 6), ["frame 0", "frame 1", "frame 2", "frame 3", "calibrate standing", "frame 4"]);
  assert.equal(order.length, frames.length + 1);
  assert.throws(() => new ReplaySource('{"start": {}}\n'), /no frames/);
  assert.throws(() => new ReplaySource("not json"), /line 1 is not JSON/);
});
