// `npm run build`: bundles the avatar page into dist/ (committed; `hmdposer serve` embeds it at
// compile time, so building the server never needs Node). Asset names carry a content hash,
// so the server can let browsers cache them for good; index.html is the only entry point.

import { build } from "esbuild";
import { mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { basename, dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const dist = join(root, "dist");
rmSync(dist, { recursive: true, force: true });
mkdirSync(join(dist, "assets"), { recursive: true });

const result = await build({
  absWorkingDir: root,
  entryPoints: { app: "page/main.js", style: "page/style.css" },
  bundle: true,
  minify: true,
  format: "esm",
  target: "es2022",
  outdir: "dist/assets",
  entryNames: "[name]-[hash]",
  legalComments: "eof",
  metafile: true,
  logLevel: "warning",
});

/** @param {string} entry */
const output = (entry) => {
  const found = Object.entries(result.metafile.outputs).find(([, o]) => o.entryPoint === entry);
  if (!found) throw new Error(`no output for ${entry}`);
  return `/assets/${basename(found[0])}`;
};
const html = readFileSync(join(root, "page", "index.html"), "utf8")
  .replace("%APP_JS%", output("page/main.js"))
  .replace("%APP_CSS%", output("page/style.css"));
writeFileSync(join(dist, "index.html"), html);
for (const [file, { bytes }] of Object.entries(result.metafile.outputs)) console.log(`${file}  ${(bytes / 1024).toFixed(1)} KB`);
