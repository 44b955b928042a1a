// The library against a real server: both encodings, errors, back-pressure, refusals, and a
// session that follows its server's drain onto another replica without losing a tick.

import assert from "node:assert/strict";
import { mkdtempSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { after, before, describe, test } from "node:test";
import { WebSocket } from "ws";

import { connect, demoFrames, HmdposerError, Session } from "../src/index.js";
import { startServer } from "./server.js";

/** @typedef {import("../src/types.js").PoseUpdate} PoseUpdate */

const START = { output: { joint_positions: true }, expected_input_rate_hz: 60 };

/**
 * Runs `frames` through one session and returns its poses.
 * @param {string | (() => string)} url
 * @param {import("../src/types.js").Frame[]} frames
 * @param {object} [options]
 */
async function track(url, frames, options = {}) {
  const session = await connect({ url, start: START, WebSocket, ...options });
  /** @type {PoseUpdate[]} */
  const poses = [];
  session.on("pose", (pose) => poses.push(pose));
  await sendPaced(session, frames, poses);
  const { error } = await session.end();
  assert.equal(error, undefined);
  return { poses, session };
}

/**
 * Sends as a device would: never more than half a second ahead of the poses (the server holds
 * at most --max-session-backlog ticks of a session and drops frames beyond).
 * @param {import("../src/client.js").Session} session
 * @param {import("../src/types.js").Frame[]} frames
 * @param {PoseUpdate[]} poses the session's poses so far (growing)
 * @param {number} [already] frames sent before `frames[0]`
 */
async function sendPaced(session, frames, poses, already = 0) {
  for (const [i, frame] of frames.entries()) {
    while (already + i - poses.length > 30) await new Promise((r) => setTimeout(r, 2));
    assert.ok(session.sendFrame(frame));
  }
}

/** @param {PoseUpdate[]} poses */
function assertConsecutive(poses) {
  poses.forEach((pose, i) => assert.equal(pose.tick_index, i, "ticks in order, none lost or repeated"));
}

describe("against hmdposer serve", () => {
  /** @type {import("./server.js").RunningServer} */
  let server;
  before(async () => {
    server = await startServer();
  });
  after(async () => {
    await server?.stop();
  });

  test("a JSON session: accepted with the model, a pose per 60 Hz tick, moving joints", async () => {
    const { poses, session } = await track(server.ws, demoFrames(2, 60));
    const accepted = session.accepted;
    assert.ok(accepted);
    assert.equal(accepted.model.body.joint_count, 22);
    assert.equal(accepted.model.frame_rate_hz, 60);
    assert.ok(poses.length >= 118, `${poses.length} poses for 2 s`);
    assertConsecutive(poses);
    for (const pose of poses) {
      assert.equal(pose.local_quats.length, 22);
      assert.equal(pose.joints?.length, 22);
      assert.ok(pose.local_quats.flat().every(Number.isFinite));
    }
    const first = /** @type {number[][]} */ (poses[0].joints);
    const last = /** @type {number[][]} */ (poses.at(-1)?.joints);
    const moved = Math.max(...first.map((j, i) => Math.hypot(...j.map((v, k) => v - last[i][k]))));
    assert.ok(moved > 0.01, `joints moved ${moved} m`);
    assert.equal(session.stats.duplicates, 0);
  });

  test("binary protobuf poses equal the JSON ones (float32 for float32)", async () => {
    const frames = demoFrames(1, 60);
    const json = (await track(server.ws, frames)).poses;
    const binary = (await track(server.ws, frames, { encoding: "protobuf" })).poses;
    assert.equal(binary.length, json.length);
    binary.forEach((pose, i) => {
      assert.equal(pose.tick_index, json[i].tick_index);
      assert.equal(pose.input_seq, json[i].input_seq);
      assert.deepEqual(pose.local_quats, json[i].local_quats.map((q) => q.map(Math.fround)));
      assert.deepEqual(pose.joints, json[i].joints?.map((q) => q.map(Math.fround)));
    });
  });

  test("an invalid frame is an in-band error and the session goes on", async () => {
    const session = await connect({ url: server.ws, start: START, WebSocket, encoding: "protobuf" });
    /** @type {import("../src/types.js").ServerError[]} */
    const errors = [];
    session.on("error", (e) => errors.push(e));
    let poses = 0;
    session.on("pose", () => poses++);
    const frames = demoFrames(1, 60);
    frames.forEach((frame, i) => {
      if (i === 30) session.sendFrame({ ...frame, head: { ...frame.head, orientation: [0, 0, 0, 0] } });
      else session.sendFrame(frame);
    });
    assert.equal((await session.end()).error, undefined);
    assert.equal(errors.length, 1);
    assert.equal(errors[0].code, "invalid_frame");
    assert.equal(errors[0].field, "head.orientation");
    assert.ok(poses >= 58, `${poses} poses after the bad frame`);
  });

  test("a refused start rejects connect with the server's code and does not retry", async () => {
    let attempts = 0;
    const url = () => (attempts++, server.ws);
    await assert.rejects(
      connect({ url, start: { fixed_betas: [1, 2, 3] }, WebSocket }),
      (/** @type {HmdposerError} */ error) => error instanceof HmdposerError && error.code === "invalid_start",
    );
    assert.equal(attempts, 1);
  });

  test("the async iterator yields every pose in order and ends with the session", async () => {
    const session = await connect({ url: server.ws, start: START, WebSocket });
    const reading = (async () => {
      const ticks = [];
      for await (const pose of session.poses()) ticks.push(pose.tick_index);
      return ticks;
    })();
    for (const frame of demoFrames(0.5, 60)) session.sendFrame(frame);
    await session.end();
    const ticks = await reading;
    assert.ok(ticks.length >= 28);
    assert.deepEqual(ticks, ticks.map((_, i) => i));
  });
});

test("a slow socket drops frames instead of queueing them, and the resend buffer is bounded", async () => {
  /** A socket that never drains: what a stalled network looks like to the client. */
  class StalledSocket {
    /** @param {string} url */
    constructor(url) {
      this.url = url;
      this.readyState = 1;
      this.bufferedAmount = 0;
      /** @type {any[]} */
      this.sentMessages = [];
      /** @type {((e: any) => void) | null} */
      this.onmessage = null;
      /** @type {(() => void) | null} */
      this.onopen = null;
      setTimeout(() => this.onopen?.());
    }
    /** @param {any} data */
    send(data) {
      this.sentMessages.push(data);
      if (this.sentMessages.length === 1) {
        const accepted = { session_id: "s1", client_session_id: "", scenario: "hmd", model: {} };
        setTimeout(() => this.onmessage?.({ data: JSON.stringify({ accepted }) }));
      } else this.bufferedAmount += data.length;
    }
    close() {}
  }
  const session = new Session({ url: "ws://stalled", WebSocket: StalledSocket, maxBufferedBytes: 4096, resendFrames: 50 });
  await session.opened;
  const results = demoFrames(4, 60).map((frame) => session.sendFrame(frame));
  const socket = /** @type {StalledSocket} */ (session.socket);
  const sent = results.filter(Boolean).length;
  assert.ok(sent > 0 && sent < 20, `${sent} frames sent into a stalled socket`);
  assert.equal(session.stats.framesDropped, results.length - sent);
  assert.equal(socket.sentMessages.length, 1 + sent, "nothing queued beyond the socket");
  assert.ok(socket.bufferedAmount <= 4096 + 1024);
  assert.ok(session.sent.length <= 50);
});

test("a session follows its server's drain to another replica: no tick lost or repeated", async () => {
  const dir = mkdtempSync(join(tmpdir(), "hmdposer-web-"));
  const keys = join(dir, "session-keys");
  writeFileSync(keys, "c2Vzc2lvbi1rZXktZm9yLXRoZS13ZWItY2xpZW50LXRlc3RzLTMyYnl0ZXM=\n");
  const flags = ["--session-key-file", keys];
  const [a, b] = [await startServer(flags), await startServer(flags)];
  try {
    const frames = demoFrames(3, 60);
    // The balancer's part: the first connection reaches A, every later one B.
    let connections = 0;
    const url = () => (connections++ === 0 ? a.ws : b.ws);
    const session = await connect({ url, start: START, WebSocket });
    /** @type {PoseUpdate[]} */
    const poses = [];
    session.on("pose", (pose) => poses.push(pose));
    /** @type {string[]} */
    const notices = [];
    session.on("notice", (n) => notices.push(n.kind));
    await sendPaced(session, frames.slice(0, 90), poses);
    while (poses.length < 80) await new Promise((r) => setTimeout(r, 20));
    await a.stop("SIGTERM");
    while (session.stats.resumes === 0 && session.state !== "closed") await new Promise((r) => setTimeout(r, 20));
    assert.equal(session.stats.resumes, 1, `resumed on the other replica (notices: ${notices})`);
    await sendPaced(session, frames.slice(90), poses, 90);
    assert.equal((await session.end()).error, undefined);
    assert.ok(notices.includes("migrate"), `notices: ${notices}`);
    assertConsecutive(poses);
    // Bit for bit the poses of one uninterrupted session on B.
    const reference = (await track(b.ws, frames)).poses;
    assert.equal(poses.length, reference.length);
    poses.forEach((pose, i) => assert.deepEqual(pose.local_quats, reference[i].local_quats, `tick ${i}`));
  } finally {
    await a.stop("SIGKILL");
    await b.stop();
  }
});
