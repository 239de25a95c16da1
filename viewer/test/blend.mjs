// Browser test of blending key frames in `cager view`: node test/blend.mjs URL ARTIFACT_DIR [KEYS]
//
// Headless Chromium (/usr/bin/chromium, or $CHROMIUM) loads the page, types 2 key frames (KEYS,
// default "F/16, 11F/16"), turns the blend on and moves the weight slider with real mouse and
// key events: an in-between (shells), a drag of the slider through many weights (the pose
// update times: request sent to the pose drawn), an extrapolation (End: weights −0.5, 1.5), the
// rigid and linear methods, then 3 keys with the second slider moved; stores the last pose in a
// frame and saves. Prints one JSON line: every pose the page showed (method, keys, weights, the
// cage the server sent), the shown mesh of the first (Φ·C in JavaScript), the stored frame, the
// save answer and the timings; the caller checks the poses against the library. Exits non-zero
// on any failure.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { launch, openViewer } from './browser.mjs';

const [url, artifacts, keysArg] = process.argv.slice(2);
if (!url || !artifacts) {
  console.error('usage: node test/blend.mjs URL ARTIFACT_DIR [KEYS]');
  process.exit(2);
}
mkdirSync(artifacts, { recursive: true });
const fail = (msg) => { throw new Error(msg); };

const browser = await launch();
try {
  const { page, errors: pageErrors, meta } = await openViewer(browser, url, { width: 1280, height: 900 });
  const F = meta.frames;
  const keys = keysArg ?? `${Math.floor(F / 16)}, ${Math.floor((F * 11) / 16)}`;

  /** Waits until the pose shown is the one of the current keys, weights and method. */
  const settle = () => page.waitForFunction(() => {
    const b = window.cagerTest.blend();
    return b.on && !b.busy && b.last && b.last.weights.join() === b.weights.join()
      && b.last.keys.join() === b.keys.join() && b.last.method === document.getElementById('blend-method').value;
  }, null, { timeout: 120_000 });
  const poses = [];
  const record = async (what) => {
    await settle();
    const b = await page.evaluate(() => window.cagerTest.blend());
    if (pageErrors.length) fail(`errors on the page after ${what}: ${pageErrors.join('; ')}`);
    if (b.last.cage.length !== 3 * meta.cage_vertices) fail(`${what}: a cage of ${b.last.cage.length / 3} vertices`);
    poses.push({ what, ...b.last });
    return b;
  };
  const sliderBox = (i) => page.$eval(`#blend-s${i}`, (e) => { const r = e.getBoundingClientRect(); return { x: r.left, y: r.top, w: r.width, h: r.height }; });

  await page.fill('#blend-keys', keys);
  await page.press('#blend-keys', 'Enter');
  await page.check('#blend-on');
  const first = await record('on');
  const expectKeys = keys.split(/[\s,]+/).filter(Boolean).map(Number);
  if (first.keys.join() !== expectKeys.join()) fail(`keys ${first.keys}, typed ${expectKeys}`);
  // Picking is off while the blend shows (it is no frame to edit).
  const pos = await page.evaluate(() => window.cagerTest.screenPositions());
  const j = pos.findIndex(([x, y]) => x > 40 && x < 900 && y > 80 && y < 700);
  if (j >= 0) {
    await page.mouse.click(pos[j][0], pos[j][1]);
    if ((await page.evaluate(() => window.cagerTest.selection())).length) fail('a cage vertex was picked while blending');
  }

  // An in-between: a click on the slider at 35 % of its width.
  let s = await sliderBox(1);
  await page.mouse.click(s.x + 0.35 * s.w, s.y + s.h / 2);
  const between = await record('in-between');
  if (!(between.weights[1] > 0 && between.weights[1] < 1)) fail(`the click gave weights ${between.weights}`);
  const mesh = await page.evaluate(() => (window.cagerTest.gpu() ? null : window.cagerTest.reconPositions()));
  await page.screenshot({ path: join(artifacts, 'blend.png') });

  // Live: drag the slider's thumb to 85 % of its width in 30 moves; each answered pose is drawn.
  const before = (await page.evaluate(() => window.cagerTest.timings.blend_updates.length));
  await page.mouse.move(s.x + 0.35 * s.w, s.y + s.h / 2);
  await page.mouse.down();
  for (let t = 1; t <= 30; t++) {
    await page.mouse.move(s.x + (0.35 + (0.5 * t) / 30) * s.w, s.y + s.h / 2);
    await page.waitForTimeout(15);
  }
  await page.mouse.up();
  await record('drag');
  const live = (await page.evaluate(() => window.cagerTest.timings.blend_updates)).slice(before);
  if (live.length < 2) fail(`the drag drew ${live.length} poses`);

  // Extrapolation: End puts the slider at its maximum, weights (−0.5, 1.5).
  await page.focus('#blend-s1');
  await page.keyboard.press('End');
  const extra = await record('extrapolation');
  if (extra.weights[1] !== 1.5 || extra.weights[0] !== -0.5) fail(`End gave weights ${extra.weights}`);
  // The other methods at the same weights.
  for (const method of ['rigid', 'linear']) {
    await page.selectOption('#blend-method', method);
    await record(method);
  }
  await page.selectOption('#blend-method', 'shells');
  // Three keys: the first two and one more; the new slider moved.
  const three = `${expectKeys[0]}, ${Math.floor(F / 4)}, ${Math.floor(F / 2)}`;
  await page.fill('#blend-keys', three);
  await page.press('#blend-keys', 'Enter');
  await record('3 keys, even');
  s = await sliderBox(2);
  await page.mouse.click(s.x + 0.6 * s.w, s.y + s.h / 2);
  const last = await record('3 keys');
  if (last.keys.length !== 3) fail(`3 keys typed, the blend has ${last.keys}`);

  // Store the pose in a frame, then save the edited file.
  const frame = Math.min(F - 1, 3);
  await page.evaluate((k) => window.cagerTest.setFrame(k), frame);
  await page.click('#blend-store');
  const stored = await page.evaluate(([k, m]) => Array.from({ length: m }, (_, v) => window.cagerTest.cageVertex(k, v)).flat(), [frame, meta.cage_vertices]);
  const f32 = Float32Array.from(poses.at(-1).cage);
  if (stored.some((c, i) => c !== f32[i])) fail('the stored frame is not the blended pose');
  page.removeAllListeners('console');
  await page.click('#save');
  await page.waitForFunction(() => window.cagerTest.lastSave !== null, null, { timeout: 60_000 });
  const saved = await page.evaluate(() => window.cagerTest.lastSave);
  if (saved.error) fail(`save failed: ${saved.error}`);
  if (pageErrors.length) fail(`errors on the page: ${pageErrors.join('; ')}`);

  const stats = (xs) => {
    const v = xs.slice().sort((a, b) => a - b);
    return { n: v.length, median: v[Math.floor(v.length / 2)], mean: v.reduce((a, b) => a + b, 0) / v.length, max: v.at(-1) };
  };
  const all = await page.evaluate(() => window.cagerTest.timings.blend_updates);
  const timings = {
    live_drawn_ms: stats(live.map((u) => u.drawn_ms)),
    live_reply_ms: stats(live.map((u) => u.reply_ms)),
    live_server_ms: stats(live.map((u) => u.server_ms)),
    by_method: Object.fromEntries(['shells', 'rigid', 'linear'].map((mt) => [mt, stats(all.filter((u) => u.method === mt).map((u) => u.drawn_ms))])),
    webgl: await page.$eval('#phi-mode', (e) => e.title),
  };
  console.log(JSON.stringify({ frames: F, cage_vertices: meta.cage_vertices, poses, mesh, frame, saved, timings }));
} finally {
  await browser.close();
}
