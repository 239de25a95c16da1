// Bundles src/main.js (with three.js) into one minified ES module: `node build.mjs [OUTFILE]`.
// The default OUTFILE is the bundle committed in crates/cager-view/assets/, which the binary
// embeds (so building cager needs no Node); check-bundle.sh checks it matches these sources.
import { build } from 'esbuild';

const outfile = process.argv[2] ?? '../crates/cager-view/assets/viewer.js';
await build({
  entryPoints: ['src/main.js'],
  bundle: true,
  minify: true,
  format: 'esm',
  target: 'es2020',
  legalComments: 'none',
  logLevel: 'warning',
  outfile,
});
