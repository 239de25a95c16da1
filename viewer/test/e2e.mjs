// Browser test of `cager view`: node test/e2e.mjs URL ARTIFACT_DIR
//
// Headless Chromium (/usr/bin/chromium, or $CHROMIUM) loads the page, plays frames, selects one
// cage vertex by clicking it and drags it with real mouse events, propagates the edit over a
// frame range, saves, and keeps screenshots (ARTIFACT_DIR/viewer.png, viewer-overlay.png). Prints one JSON line:
// what was edited (frame, vertex, range, positions before and after), the save answer, and the
// page's timings; the caller checks the saved file. Exits non-zero on any failure.
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';

const [url, artifacts] = process.argv.slice(2);
if (!url || !artifacts) {
  console.error('usage: node test/e2e.mjs URL ARTIFACT_DIR');
  process.exit(2);
}
mkdirSync(artifacts, { recursive: true });
const fail = (msg) => { throw new Error(msg); };

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  headless: true,
  // CI runs as root (no sandbox there); WebGL through the software renderer.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });

  const t0 = Date.now();
  await page.goto(url);
  await page.waitForFunction(() => window.cagerTest && (window.cagerTest.ready || window.cagerTest.error), null, { timeout: 180_000 });
  const loadWallMs = Date.now() - t0;
  const err = await page.evaluate(() => window.cagerTest.error);
  if (err) fail(`the page failed to load: ${err}`);
  const meta = await page.evaluate(() => window.cagerTest.meta);
  const F = meta.frames;

  // Plays: the timeline advances by itself, then pauses.
  await page.click('#play');
  await page.waitForFunction(() => window.cagerTest.frame() >= 3, null, { timeout: 60_000 });
  await page.click('#play');
  const played = await page.evaluate(() => ({ frame: window.cagerTest.frame(), playing: window.cagerTest.playing() }));
  if (played.playing) fail('still playing after pause');
  const slider = await page.$eval('#timeline', (e) => +e.value);
  if (slider !== played.frame) fail(`timeline shows ${slider}, the frame is ${played.frame}`);

  // The frame to edit, and a cage vertex that a click picks unambiguously: on screen, clear of
  // the panels, farther than 24 px from every other vertex; the one nearest the view's centre.
  const k = Math.min(6, F - 1);
  await page.evaluate((k) => window.cagerTest.setFrame(k), k);
  await page.waitForTimeout(300);
  const pos = await page.evaluate(() => window.cagerTest.screenPositions());
  const view = await page.$eval('#view', (e) => { const r = e.getBoundingClientRect(); return { w: r.width, h: r.height }; });
  let vertex = -1, best = Infinity;
  for (let j = 0; j < pos.length; j++) {
    const [x, y] = pos[j];
    if (x < 40 || x > view.w - 320 || y < 80 || y > view.h - 90) continue;
    let near = Infinity;
    for (let i = 0; i < pos.length; i++) if (i !== j) near = Math.min(near, Math.hypot(pos[i][0] - x, pos[i][1] - y));
    if (near < 24) continue;
    const d = Math.hypot(x - view.w / 2, y - view.h / 2);
    if (d < best) { best = d; vertex = j; }
  }
  if (vertex < 0) fail('no cage vertex can be picked unambiguously');
  const before = await page.evaluate(([k, j]) => window.cagerTest.cageVertex(k, j), [k, vertex]);
  const [x, y] = pos[vertex];

  // Drag it with real mouse events; the mesh follows (Φ·C in the page).
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 45, y - 35, { steps: 12 });
  await page.mouse.up();
  const selection = await page.evaluate(() => window.cagerTest.selection());
  if (selection.length !== 1 || selection[0] !== vertex) fail(`selection is ${JSON.stringify(selection)}, expected [${vertex}]`);
  const after = await page.evaluate(([k, j]) => window.cagerTest.cageVertex(k, j), [k, vertex]);
  if (after.every((c, d) => c === before[d])) fail('the drag did not move the vertex');

  // Propagate over a range around k, then save.
  const range = [Math.max(0, k - 3), Math.min(F - 1, k + 4)];
  await page.fill('#range-a', String(range[0]));
  await page.fill('#range-b', String(range[1]));
  await page.click('#propagate');
  if (pageErrors.length) fail(`errors on the page: ${pageErrors.join('; ')}`);
  // The server may stop after the save (--exit-after-save): later failed requests are expected.
  page.removeAllListeners('console');
  await page.click('#save');
  await page.waitForFunction(() => window.cagerTest.lastSave !== null, null, { timeout: 60_000 });
  const saved = await page.evaluate(() => window.cagerTest.lastSave);
  if (saved.error) fail(`save failed: ${saved.error}`);
  await page.waitForTimeout(200);
  await page.screenshot({ path: join(artifacts, 'viewer.png') });
  // The other display: overlaid, error colours off (no server needed: frames are cached).
  await page.click('#mode-overlay');
  await page.click('#error');
  await page.waitForTimeout(200);
  await page.screenshot({ path: join(artifacts, 'viewer-overlay.png') });

  // Timings (after the edit; nothing above depends on them).
  const timings = await page.evaluate(() => {
    const t = window.cagerTest.timings;
    const drags = t.drag_updates_ms;
    return {
      load_ms: t.load_ms,
      drag_update_ms: drags.reduce((a, b) => a + b, 0) / Math.max(1, drags.length),
      drag_updates: drags.length,
      phi_c_update_ms: window.cagerTest.benchPhiC(10),
      phi_c_bare_ms: window.cagerTest.benchBare(10),
      incremental_vs_full_rel: window.cagerTest.deltaError(0, [0.01 * window.cagerTest.meta.diagonal, 0, 0]),
    };
  });
  timings.load_wall_ms = loadWallMs;
  if (pageErrors.length) fail(`errors on the page: ${pageErrors.join('; ')}`);
  console.log(JSON.stringify({ frames: F, played: played.frame, frame: k, vertex, range, before, after, saved, timings }));
} finally {
  await browser.close();
}
