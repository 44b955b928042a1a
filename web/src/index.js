// @hmdposer/client: the WebSocket client of the hmdposer pose service (docs/web.md).
//
//   const session = await connect({ url: "ws://localhost:8080/v1/track", start: { ... } });
//   session.on("pose", (pose) => ...);  session.sendFrame(frame);  await session.end();

export { connect, Session, HmdposerError, CLOSE, SUBPROTOCOL } from "./client.js";
export { encode, decode, encodeBinary, decodeBinary, ENCODINGS } from "./codec.js";
export { demoFrame, demoFrames } from "./demo.js";
