// Starts a real `hmdposer serve` (the debug or release binary cargo built, with its embedded
// default model) on free loopback ports, for the library and browser tests.

import { spawn } from "node:child_process";
import { existsSync } from "node:fs";
import { createServer } from "node:net";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const repo = join(dirname(fileURLToPath(import.meta.url)), "..", "..");

/** The server binary: $HMDPOSER_BIN, else target/debug or target/release. */
export function serverBinary() {
  const candidates = [
    process.env.HMDPOSER_BIN,
    join(repo, "target", "debug", "hmdposer"),
    join(repo, "target", "release", "hmdposer"),
  ].filter((p) => p !== undefined);
  const found = candidates.find((p) => existsSync(p));
  if (!found) throw new Error(`no hmdposer binary (tried ${candidates.join(", ")}): run cargo build first`);
  return found;
}

/** A loopback port nothing listens on now. */
export function freePort() {
  return new Promise((resolve, reject) => {
    const probe = createServer();
    probe.once("error", reject);
    probe.listen(0, "127.0.0.1", () => {
      const address = probe.address();
      probe.close(() => resolve(typeof address === "object" && address ? address.port : 0));
    });
  });
}

/**
 * @typedef {object} RunningServer
 * @property {string} http http://127.0.0.1:PORT
 * @property {string} ws ws://127.0.0.1:PORT/v1/track
 * @property {import("node:child_process").ChildProcess} child
 * @property {() => string} log everything it wrote
 * @property {(signal?: NodeJS.Signals) => Promise<number | null>} stop
 */

/**
 * Starts a server and waits until /readyz answers 200 (its model has made a real step).
 * @param {string[]} [args] extra `serve` flags
 * @returns {Promise<RunningServer>}
 */
export async function startServer(args = []) {
  const [grpc, http] = [await freePort(), await freePort()];
  const child = spawn(
    serverBinary(),
    ["serve", "--grpc-addr", `127.0.0.1:${grpc}`, "--http-addr", `127.0.0.1:${http}`, ...args],
    { stdio: ["ignore", "pipe", "pipe"], env: { ...process.env, RUST_LOG: process.env.RUST_LOG ?? "warn" } },
  );
  let output = "";
  child.stdout?.on("data", (d) => (output += d));
  child.stderr?.on("data", (d) => (output += d));
  const exited = new Promise((resolve) => child.once("exit", (code) => resolve(code)));
  const base = `http://127.0.0.1:${http}`;
  const deadline = Date.now() + 120_000;
  for (;;) {
    if (child.exitCode !== null) throw new Error(`hmdposer serve exited (${child.exitCode}):\n${output}`);
    try {
      const answer = await fetch(`${base}/readyz`);
      if (answer.status === 200) break;
    } catch {
      // not listening yet
    }
    if (Date.now() > deadline) {
      child.kill("SIGKILL");
      throw new Error(`hmdposer serve not ready within 120 s:\n${output}`);
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  return {
    http: base,
    ws: `ws://127.0.0.1:${http}/v1/track`,
    child,
    log: () => output,
    stop: async (signal = "SIGTERM") => {
      if (child.exitCode === null) child.kill(signal);
      const kill = setTimeout(() => child.kill("SIGKILL"), 20_000);
      const code = await exited;
      clearTimeout(kill);
      return /** @type {number | null} */ (code);
    },
  };
}
