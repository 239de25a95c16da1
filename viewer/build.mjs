// Bundles src/main.js (with three.js) into one minified ES module: `node build.mjs OUTFILE`.
// Called by crates/cager-view/build.rs; `npm run build` writes dist/viewer.js.
import { build } from 'esbuild';

const outfile = process.argv[2] ?? 'dist/viewer.js';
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
