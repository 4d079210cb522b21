// Bundles the viewer: src/main.ts → dist/viewer.js, src/worker.ts → dist/worker.js.
// Deterministic (no sourcemaps, no timestamps, fixed options), minified, ES2020, IIFE.
//   node build.mjs            build into dist/
//   node build.mjs --check    build into a temporary folder and fail if it differs from dist/
//                             (CI: the committed bundles must be the build of the committed sources)
import * as esbuild from "esbuild";
import { existsSync, mkdtempSync, readFileSync, rmSync, mkdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";

const root = dirname(fileURLToPath(import.meta.url));
const check = process.argv.includes("--check");
const entries = [
  { src: "src/main.ts", out: "viewer.js" },
  { src: "src/worker.ts", out: "worker.js" },
];

const outDir = check ? mkdtempSync(join(tmpdir(), "shlight-viewer-")) : join(root, "dist");
mkdirSync(outDir, { recursive: true });
let failed = false;
try {
  for (const e of entries) {
    const src = join(root, e.src);
    if (!existsSync(src)) {
      console.warn(`warning: ${e.src} does not exist; skipping ${e.out}`);
      continue;
    }
    await esbuild.build({
      entryPoints: [src],
      outfile: join(outDir, e.out),
      bundle: true,
      format: "iife",
      target: "es2020",
      minify: true,
      sourcemap: false,
      legalComments: "none",
      charset: "utf8",
      logLevel: "warning",
      absWorkingDir: root,
    });
    if (check) {
      const committed = join(root, "dist", e.out);
      const fresh = readFileSync(join(outDir, e.out));
      if (!existsSync(committed)) {
        console.error(`check-bundle: dist/${e.out} is missing; run \`npm run build\` and commit viewer/dist/`);
        failed = true;
      } else if (!fresh.equals(readFileSync(committed))) {
        console.error(`check-bundle: dist/${e.out} differs from a fresh build of ${e.src}; run \`npm run build\` and commit viewer/dist/`);
        failed = true;
      } else {
        console.log(`check-bundle: dist/${e.out} is up to date`);
      }
    } else {
      console.log(`built dist/${e.out} (${readFileSync(join(outDir, e.out)).length} bytes)`);
    }
  }
} finally {
  if (check) rmSync(outDir, { recursive: true, force: true });
}
if (failed) process.exit(1);
