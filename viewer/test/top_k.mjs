// Browser test of `cager view --top-k K`: node test/top_k.mjs URL ARTIFACT_DIR
//
// Headless Chromium loads the page served with a top-K Φ and prints one JSON line: frame 0's
// mesh as JavaScript computes it, the drag update against a full recompute (incremental_vs_full_rel,
// relative to the diagonal), the vertex shader's image against JavaScript's (compareModes) and
// the Φ·C label. The caller checks the mesh against the library's top-K product. Exits non-zero
// on any failure.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { launch, openViewer } from './browser.mjs';

const [url, artifacts] = process.argv.slice(2);
if (!url || !artifacts) {
  console.error('usage: node test/top_k.mjs URL ARTIFACT_DIR');
  process.exit(2);
}
mkdirSync(artifacts, { recursive: true });
const browser = await launch();
try {
  const { page, errors, meta } = await openViewer(browser, url, { width: 1280, height: 800 });
  if (!meta.phi_top_k) throw new Error('the server did not send a top-K Φ');
  const out = await page.evaluate(() => {
    const t = window.cagerTest;
    t.setGpu(false);
    t.setFrame(0);
    return {
      recon: t.reconPositions(),
      incremental_vs_full_rel: t.deltaError(0, [0.01 * t.meta.diagonal, 0, 0]),
      modes: t.compareModes(),
      gpu_available: t.setGpu(true),
      label: document.getElementById('phi-mode').textContent,
    };
  });
  await page.screenshot({ path: join(artifacts, 'viewer-top-k.png') });
  if (errors.length) throw new Error(`errors on the page: ${errors.join('; ')}`);
  console.log(JSON.stringify(out));
} finally {
  await browser.close();
}
