// Bundles the view's page script (src/view.js with three.js and uPlot, pinned in
// package-lock.json) and its style into the two files crane_sim::view inlines into every
// page, with the libraries' licences at the top. `--check` fails when the committed files
// differ from a fresh build.
import { build } from "esbuild";
import { readFileSync, writeFileSync } from "node:fs";

const out = new URL("../crane-sim/src/view/assets/", import.meta.url);
const check = process.argv.includes("--check");

const licence = (name) => {
  const pkg = JSON.parse(readFileSync(new URL(`node_modules/${name}/package.json`, import.meta.url)));
  const text = readFileSync(new URL(`node_modules/${name}/LICENSE`, import.meta.url), "utf8").trim();
  return `${pkg.name} ${pkg.version} (${pkg.license}):\n\n${text}`;
};
const banner = `/*!\nThis script bundles, unmodified:\n\n${["three", "uplot"].map(licence).join("\n\n")}\n*/`;

const script = await build({
  entryPoints: [new URL("src/view.js", import.meta.url).pathname],
  bundle: true,
  format: "iife",
  minify: true,
  legalComments: "none",
  target: "es2020",
  write: false,
  banner: { js: banner },
});
const style =
  readFileSync(new URL("node_modules/uplot/dist/uPlot.min.css", import.meta.url), "utf8").trim() +
  "\n" +
  readFileSync(new URL("src/view.css", import.meta.url), "utf8");
const files = { "viewer.js": script.outputFiles[0].text, "viewer.css": style };

let stale = [];
for (const [name, text] of Object.entries(files)) {
  const path = new URL(name, out);
  if (check) {
    let committed = null;
    try {
      committed = readFileSync(path, "utf8");
    } catch {}
    if (committed !== text) stale.push(name);
  } else {
    writeFileSync(path, text);
  }
}
if (stale.length > 0) {
  console.error(`stale: ${stale.join(", ")} in crane-sim/src/view/assets; run npm run build in viewer/`);
  process.exit(1);
}
console.log(check ? "the view's bundle is fresh" : `wrote ${Object.keys(files).join(", ")}`);
