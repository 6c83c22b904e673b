// Build the studio's front end into ../petriplan/studio/static/ (committed; users never need npm).
// app.js (esbuild bundle of src/main.ts, minified), index.html and app.css (copied from public/),
// build.json (sha256 over the sources, so a test can tell a stale bundle).
import { build } from "esbuild";
import { createHash } from "node:crypto";
import { copyFileSync, mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { dirname, join, relative, sep } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const out = join(here, "..", "petriplan", "studio", "static");

function walk(dir) {
  const files = [];
  for (const entry of readdirSync(dir)) {
    const path = join(dir, entry);
    if (statSync(path).isDirectory()) files.push(...walk(path));
    else files.push(path);
  }
  return files;
}

/** sha256 over web/src/**, web/public/**, package-lock.json (path and bytes, sorted by path). */
export function sourcesSha256() {
  const files = [...walk(join(here, "src")), ...walk(join(here, "public")), join(here, "package-lock.json")];
  const rel = files.map((f) => relative(here, f).split(sep).join("/")).sort();
  const hash = createHash("sha256");
  for (const name of rel) {
    hash.update(name + "\0");
    hash.update(readFileSync(join(here, name)));
    hash.update("\0");
  }
  return hash.digest("hex");
}

mkdirSync(out, { recursive: true });
await build({
  entryPoints: [join(here, "src", "main.ts")],
  bundle: true,
  minify: true,
  sourcemap: false,
  format: "esm",
  target: "es2022",
  outfile: join(out, "app.js"),
  legalComments: "none",
  logLevel: "warning",
});
for (const name of ["index.html", "app.css"]) copyFileSync(join(here, "public", name), join(out, name));
const info = { sources_sha256: sourcesSha256(), built: new Date().toISOString() };
writeFileSync(join(out, "build.json"), JSON.stringify(info, null, 2) + "\n");
console.log(`built ${relative(process.cwd(), out)} (${info.sources_sha256.slice(0, 12)})`);
