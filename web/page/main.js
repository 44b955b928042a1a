// The avatar page `hmdposer serve` embeds at `/`: picks a frame source, opens a session on
// this server's /v1/track and draws every pose that comes back.

import { connect } from "../src/client.js";
import { Hud } from "./hud.js";
import { AvatarScene } from "./scene.js";
import { DemoSource, ReplaySource, XrSource, xrSupported } from "./sources.js";

/** @param {string} id */
const el = (id) => /** @type {any} */ (document.getElementById(id));

/** The server: this page's own origin, or `?server=https://host:port` for a page hosted
 * elsewhere (that server must list this page's origin in --cors-origins). */
const server = new URL(new URLSearchParams(location.search).get("server") ?? location.origin);
if (server.protocol !== "http:" && server.protocol !== "https:") throw new Error(`?server= must be an http(s) URL, not ${server}`);
const trackUrl = `${server.protocol === "https:" ? "wss" : "ws"}://${server.host}/v1/track`;
const scene = new AvatarScene(el("view"));
const hud = new Hud();

/** What the page has done, for people debugging it and for the browser test. */
const page = {
  state: "idle",
  poses: 0,
  /** @type {Record<string, number>} */
  posesBySource: {},
  /** @type {number[][] | undefined} */
  firstJoints: undefined,
  /** @type {number[][] | undefined} */
  lastJoints: undefined,
  /** @type {string[]} */
  errors: [],
};
/** @type {any} */ (window).hmdposerPage = page;

/** @type {{session: import("../src/client.js").Session, stop: () => void, source: string} | undefined} */
let current;
/** @type {any} */
let xrFrameSource;

/** @param {string} text */
function reportError(text) {
  page.errors.push(text);
  hud.error(text);
}

async function loadModel() {
  const token = el("token").value;
  const answer = await fetch(`${server.origin}/v1/model`, token ? { headers: { authorization: `Bearer ${token}` } } : {});
  if (!answer.ok) throw new Error(`/v1/model: ${answer.status} ${(await answer.text()).trim()}`);
  const model = await answer.json();
  hud.setModel(model);
  scene.setSkeleton(model.body.parents);
}

async function stop() {
  const running = current;
  current = undefined;
  xrFrameSource = undefined;
  el("stop").disabled = true;
  if (!running) return;
  running.stop();
  await running.session.end();
}

/** @param {DemoSource | ReplaySource | XrSource} source */
async function run(source) {
  await stop();
  hud.setSource(source.name);
  const start = { ...source.start, output: { joint_positions: true } };
  const session = await connect({ url: trackUrl, start, encoding: el("encoding").value, token: el("token").value || undefined });
  session.on("state", (state, detail) => {
    page.state = state;
    hud.setState(detail.reason ? `${state} (${detail.reason})` : state);
  });
  session.on("pose", (pose, { rttMs }) => {
    page.poses++;
    page.posesBySource[source.name] = (page.posesBySource[source.name] ?? 0) + 1;
    if (pose.joints) {
      page.firstJoints ??= pose.joints;
      page.lastJoints = pose.joints;
      scene.setJoints(pose.joints);
    }
    hud.pose(pose, rttMs);
  });
  session.on("error", (error) => reportError(`${error.code}: ${error.message}`));
  session.on("close", ({ error }) => {
    if (error) reportError(error.message);
    if (current?.session === session) current = undefined;
    hud.setState(error ? "closed with an error" : "closed");
  });
  page.state = "open";
  hud.setState(`open: ${session.accepted?.session_id}`);
  const stopSource = source.run(
    (frame) => {
      session.sendFrame(frame);
      scene.setDevices(frame);
    },
    (how) => session.calibrate(how),
  );
  current = { session, stop: stopSource, source: source.name };
  if (source instanceof XrSource) xrFrameSource = source;
  el("stop").disabled = false;
}

/** @param {() => Promise<void>} action */
function guarded(action) {
  return () => action().catch((error) => reportError(String(error?.message ?? error)));
}

/** @param {File} file */
async function replay(file) {
  const source = new ReplaySource(await file.text(), () => current?.session.end());
  await run(source);
}

el("demo").addEventListener("click", guarded(() => run(new DemoSource())));
el("stop").addEventListener("click", guarded(stop));
el("replay-file").addEventListener("change", guarded(async () => {
  const file = el("replay-file").files?.[0];
  if (file) await replay(file);
}));
document.addEventListener("dragover", (event) => {
  event.preventDefault();
  document.body.classList.add("dragging");
});
document.addEventListener("dragleave", () => document.body.classList.remove("dragging"));
document.addEventListener("drop", (event) => {
  event.preventDefault();
  document.body.classList.remove("dragging");
  const file = event.dataTransfer?.files?.[0];
  if (file) guarded(() => replay(file))();
});
el("xr").addEventListener("click", guarded(async () => {
  const xr = /** @type {any} */ (navigator).xr;
  const xrSession = await xr.requestSession("immersive-vr", { requiredFeatures: ["local-floor"] });
  await scene.renderer.xr.setSession(xrSession);
  xrSession.addEventListener("end", () => {
    if (current?.source === "xr") guarded(stop)();
  });
  await run(new XrSource(scene, xrSession));
}));

scene.start((time, frame) => {
  if (frame && xrFrameSource) xrFrameSource.sample(time, frame);
});
setInterval(() => hud.render(current?.session.stats), 250);
xrSupported().then((yes) => (el("xr").hidden = !yes));
guarded(loadModel)();
el("token").addEventListener("change", guarded(loadModel));
