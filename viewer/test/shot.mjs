// One screenshot of `cager view` for the docs: node test/shot.mjs URL OUT.png FRAME [PAGE_DIR]
//
// Loads the page (headless Chromium, software WebGL, 1280 × 800), shows FRAME and saves the
// screenshot. PAGE_DIR (index.html and viewer.js of another version, e.g. from `git show`)
// replaces the served page, to picture an older viewer against the same server.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { launch } from './browser.mjs';

const [url, out, frame, pageDir] = process.argv.slice(2);
if (!url || !out || frame === undefined) {
  console.error('usage: node test/shot.mjs URL OUT.png FRAME [PAGE_DIR]');
  process.exit(2);
}
const browser = await launch();
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  if (pageDir) {
    const served = await (await fetch(url)).text();
    const token = served.match(/name="cager-token" content="([^"]*)"/)?.[1] ?? '';
    const html = readFileSync(join(pageDir, 'index.html'), 'utf8').replace('%CAGER_TOKEN%', token);
    await page.route(`${url}`, (r) => r.fulfill({ contentType: 'text/html', body: html }));
    await page.route(`${url}viewer.js`, (r) => r.fulfill({ contentType: 'text/javascript', body: readFileSync(join(pageDir, 'viewer.js')) }));
  }
  await page.goto(url);
  await page.waitForFunction(() => window.cagerTest && (window.cagerTest.ready || window.cagerTest.error), null, { timeout: 180_000 });
  const err = await page.evaluate(() => window.cagerTest.error);
  if (err) throw new Error(`the page failed to load: ${err}`);
  await page.evaluate((k) => window.cagerTest.setFrame(k), +frame);
  await page.waitForTimeout(1000);
  await page.screenshot({ path: out });
} finally {
  await browser.close();
}
