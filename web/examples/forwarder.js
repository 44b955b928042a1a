// A backend that forwards a few users to hmdposer, one session each (Node: the `ws` package
// supplies the WebSocket). Here every user is the demo motion, placed apart on the floor;
// a real backend would call session.sendFrame with each user's device sample as it arrives.
//
//   node examples/forwarder.js ws://127.0.0.1:8080/v1/track --users 4 --seconds 10 [--token KEY]

import { parseArgs } from "node:util";
import { WebSocket } from "ws";

import { connect, demoFrame } from "../src/index.js";

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: {
    users: { type: "string", default: "4" },
    seconds: { type: "string", default: "10" },
    token: { type: "string" },
    encoding: { type: "string", default: "protobuf" },
  },
});
const url = positionals[0] ?? "ws://127.0.0.1:8080/v1/track";
const users = Number(values.users);
const seconds = Number(values.seconds);
const encoding = values.encoding === "json" ? "json" : "protobuf";

const sessions = await Promise.all(
  Array.from({ length: users }, (_, user) =>
    connect({
      url,
      WebSocket,
      encoding,
      token: values.token,
      start: { client_session_id: `user-${user}`, expected_input_rate_hz: 90, output: { joint_positions: true } },
    }),
  ),
);
const counts = sessions.map(() => ({ poses: 0, rtt: /** @type {number[]} */ ([]) }));
sessions.forEach((session, user) => {
  session.on("pose", (_pose, { rttMs }) => {
    counts[user].poses++;
    if (rttMs !== undefined) counts[user].rtt.push(rttMs);
  });
  session.on("error", (error) => console.error(`user-${user}: ${error.code}: ${error.message}`));
});
console.log(`${users} sessions open on ${sessions[0].accepted?.model.provenance} (${encoding})`);

// One device tick for every user at 90 Hz, as a game server's loop would forward them.
const t0 = performance.now();
let seq = 0;
const tick = setInterval(() => {
  const t = (performance.now() - t0) / 1000;
  sessions.forEach((session, user) => session.sendFrame(demoFrame(t, seq, [user * 1.5, 0])));
  seq++;
}, 1000 / 90);
await new Promise((resolve) => setTimeout(resolve, seconds * 1000));
clearInterval(tick);
await Promise.all(sessions.map((session) => session.end()));

for (const [user, { poses, rtt }] of counts.entries()) {
  rtt.sort((a, b) => a - b);
  const p = (/** @type {number} */ q) => rtt[Math.min(rtt.length - 1, Math.floor(q * rtt.length))]?.toFixed(1);
  console.log(`user-${user}: ${poses} poses (${(poses / seconds).toFixed(1)} Hz), round trip p50 ${p(0.5)} ms, p99 ${p(0.99)} ms`);
}
