// Browser test of `cager view`: node test/e2e.mjs URL ARTIFACT_DIR [--no-frames]
//
// With --no-frames (a server without input frames): checks that the controls needing them are
// disabled and say why, then exits.
//
// Headless Chromium (/usr/bin/chromium, or $CHROMIUM) loads the page, plays frames, selects one
// cage vertex by clicking it and drags it with real mouse events, propagates the edit over a
// frame range, saves, and keeps screenshots (ARTIFACT_DIR/viewer.png, viewer-overlay.png). Prints one JSON line:
// what was edited (frame, vertex, range, positions before and after), the save answer, and the
// page's timings; the caller checks the saved file. Exits non-zero on any failure.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { launch } from './browser.mjs';

const [url, artifacts, mode] = process.argv.slice(2);
if (!url || !artifacts) {
  console.error('usage: node test/e2e.mjs URL ARTIFACT_DIR');
  process.exit(2);
}
mkdirSync(artifacts, { recursive: true });
const fail = (msg) => { throw new Error(msg); };

const browser = await launch();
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
  if (mode === '--no-frames') {
    if (meta.has_frames) fail('the server has input frames');
    const state = await page.evaluate(() => ['error', 'mode-side', 'mode-overlay'].map((id) => {
      const e = document.getElementById(id);
      return { id, disabled: e.disabled, title: e.title };
    }));
    for (const c of state) {
      if (!c.disabled || !c.title.includes('input frames')) fail(`#${c.id} is not disabled with a reason: ${JSON.stringify(c)}`);
    }
    const note = await page.$eval('#no-frames', (e) => ({ text: e.textContent, shown: e.offsetParent !== null }));
    if (!note.shown || !note.text.includes(meta.frames_note)) fail(`no explanation shown: ${JSON.stringify(note)}`);
    const strip = await page.$eval('#strip', (e) => e.offsetParent !== null);
    if (strip) fail('the error strip shows without input frames');
    await page.screenshot({ path: join(artifacts, 'viewer-no-frames.png') });
    if (pageErrors.length) fail(`errors on the page: ${pageErrors.join('; ')}`);
    console.log(JSON.stringify({ no_frames: state, note: note.text }));
    process.exit(0);
  }
  const checks = {};
  const bright = ([r, g, b]) => Math.max(r, g, b);

  // Plays: the timeline advances by itself, then pauses.
  await page.click('#play');
  await page.waitForFunction(() => window.cagerTest.frame() >= 3, null, { timeout: 60_000 });
  await page.click('#play');
  const played = await page.evaluate(() => ({ frame: window.cagerTest.frame(), playing: window.cagerTest.playing() }));
  if (played.playing) fail('still playing after pause');
  const slider = await page.$eval('#timeline', (e) => +e.value);
  if (slider !== played.frame) fail(`timeline shows ${slider}, the frame is ${played.frame}`);

  // The error strip: the worst frames marked are the largest RMS; a click on one jumps there.
  const rms = await page.evaluate(() => window.cagerTest.frameRms());
  if (rms.length !== F) fail(`strip has ${rms.length} frames, not ${F}`);
  const worst = await page.$eval('#strip', (e) => e.dataset.worst.split(',').map(Number));
  const argmax = rms.indexOf(Math.max(...rms));
  if (worst[0] !== argmax) fail(`strip marks ${worst} as worst, the largest RMS is frame ${argmax}`);
  const sb = await page.$eval('#strip', (e) => { const r = e.getBoundingClientRect(); return { x: r.left, y: r.top, w: r.width, h: r.height }; });
  await page.mouse.click(sb.x + ((worst[0] + 0.5) / F) * sb.w, sb.y + sb.h / 2);
  const jumped = await page.evaluate(() => window.cagerTest.frame());
  if (jumped !== worst[0]) fail(`clicking the strip at frame ${worst[0]} went to ${jumped}`);
  checks.strip = { worst, rms_worst: rms[worst[0]], jumped };
  // An arrow key on the focused slider steps once (the slider's own step, not also the page's).
  await page.focus('#timeline');
  await page.keyboard.press('ArrowRight');
  const stepped = await page.evaluate(() => window.cagerTest.frame());
  if (stepped !== jumped + 1) fail(`ArrowRight on the slider went from ${jumped} to ${stepped}`);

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

  // Hidden cage vertices: some are behind the mesh; those are drawn dim, a click on one picks
  // nothing and the cursor does not change; the vertex to drag is visible, bright, and shows the
  // pointer cursor.
  const hidden = await page.evaluate((m) => Array.from({ length: m }, (_, j) => window.cagerTest.hidden(j)), pos.length);
  const isolated = (j) => {
    const [x, y] = pos[j];
    if (x < 40 || x > view.w - 320 || y < 80 || y > view.h - 90) return false;
    return pos.every((p, i) => i === j || Math.hypot(p[0] - x, p[1] - y) >= 24);
  };
  const hiddenOne = hidden.findIndex((h, j) => h && isolated(j));
  if (hidden[vertex]) fail(`vertex ${vertex} chosen for the drag is hidden`);
  if (hiddenOne < 0) fail(`no isolated hidden cage vertex (${hidden.filter(Boolean).length} hidden of ${hidden.length})`);
  const pixelAt = (j) => page.evaluate(([x, y]) => window.cagerTest.pixel(x, y), pos[j]);
  const visiblePx = await pixelAt(vertex), hiddenPx = await pixelAt(hiddenOne);
  if (!(bright(visiblePx) > 200 && visiblePx[0] > visiblePx[2] + 80)) fail(`visible vertex ${vertex} is not bright orange: ${visiblePx}`);
  if (bright(hiddenPx) > 170) fail(`hidden vertex ${hiddenOne} is drawn bright: ${hiddenPx}`);
  const cursorAt = async ([x, y]) => { await page.mouse.move(x, y); return page.$eval('#view canvas', (c) => c.style.cursor); };
  const cursors = { visible: await cursorAt(pos[vertex]), hidden: await cursorAt(pos[hiddenOne]) };
  if (cursors.visible !== 'pointer' || cursors.hidden === 'pointer') fail(`cursor ${JSON.stringify(cursors)}`);
  await page.mouse.click(pos[hiddenOne][0], pos[hiddenOne][1]);
  const picked = await page.evaluate(() => window.cagerTest.selection());
  if (picked.length) fail(`a click on hidden vertex ${hiddenOne} selected ${picked}`);
  checks.hidden = { count: hidden.filter(Boolean).length, of: hidden.length, hidden_vertex: hiddenOne, hidden_px: hiddenPx, visible_px: visiblePx, cursors };

  // A point of the view with no cage vertex within 40 px (orbits and deselects start there).
  let spot = null;
  for (let y = view.h - 100; y > 80 && !spot; y -= 20) {
    for (let x = 60; x < view.w - 340 && !spot; x += 20) {
      if (pos.every((p) => Math.hypot(p[0] - x, p[1] - y) > 40)) spot = [x, y];
    }
  }
  if (!spot) fail('no empty spot in the view');

  // C toggles the cage; F resets the view after an orbit.
  const cam0 = await page.evaluate(() => window.cagerTest.cameraPosition());
  await page.keyboard.press('c');
  const off = await page.evaluate(() => window.cagerTest.cageShown());
  await page.keyboard.press('c');
  const on = await page.evaluate(() => window.cagerTest.cageShown());
  if (off || !on) fail(`the C key does not toggle the cage (${off}, ${on})`);
  await page.mouse.move(spot[0], spot[1]);
  await page.mouse.down();
  await page.mouse.move(spot[0] + 100, spot[1] - 20, { steps: 5 });
  await page.mouse.up();
  const cam1 = await page.evaluate(() => window.cagerTest.cameraPosition());
  await page.keyboard.press('f');
  const cam2 = await page.evaluate(() => window.cagerTest.cameraPosition());
  const dist = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));
  if (dist(cam0, cam1) < 1e-3 * meta.diagonal) fail('the orbit did not move the camera');
  if (dist(cam0, cam2) > 1e-6 * meta.diagonal) fail(`F does not reset the view: ${cam2} vs ${cam0}`);
  await page.waitForTimeout(100);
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

  // Edited colour: cyan, unlike the orange of the others (deselect first: selected is white).
  await page.mouse.click(spot[0], spot[1]);
  const edited = await page.evaluate((j) => window.cagerTest.pointColour(j), vertex);
  const plain = await page.evaluate((j) => window.cagerTest.pointColour(j), hiddenOne);
  if (!(edited[2] > 0.8 && edited[0] < 0.3 && plain[0] > 0.8 && plain[2] < 0.3)) fail(`edited ${edited} vs plain ${plain}`);
  const unloadBlocked = () => page.evaluate(() => {
    const e = new Event('beforeunload', { cancelable: true });
    window.dispatchEvent(e);
    return e.defaultPrevented;
  });
  if (!(await unloadBlocked()) || !(await page.evaluate(() => window.cagerTest.unsaved()))) fail('no warning before closing with an unsaved edit');
  // Undo, redo.
  await page.keyboard.press('Control+z');
  const undone = await page.evaluate(([k, j]) => window.cagerTest.cageVertex(k, j), [k, vertex]);
  if (undone.some((c, d) => c !== before[d])) fail(`undo gave ${undone}, not ${before}`);
  if (await unloadBlocked()) fail('the warning stays after undoing the only edit');
  await page.keyboard.press('Control+Shift+z');
  const redone = await page.evaluate(([k, j]) => window.cagerTest.cageVertex(k, j), [k, vertex]);
  if (redone.some((c, d) => c !== after[d])) fail(`redo gave ${redone}, not ${after}`);
  checks.edit = { edited_colour: edited, plain_colour: plain, undo: undone, redo: redone };

  // Propagate over a range around k, then save.
  const range = [Math.max(0, k - 3), Math.min(F - 1, k + 4)];
  await page.fill('#range-a', String(range[0]));
  await page.fill('#range-b', String(range[1]));
  await page.click('#propagate');
  if (pageErrors.length) fail(`errors on the page: ${pageErrors.join('; ')}`);
  // The strip re-measures the frames the propagation changed.
  await page.evaluate(() => window.cagerTest.settle());
  const rmsAfter = await page.evaluate(() => window.cagerTest.frameRms());
  for (let t = range[0]; t <= range[1]; t++) {
    if (Math.abs(rmsAfter[t] - rms[t]) < 1e-5) fail(`frame ${t}'s error was not re-measured after the propagation`);
  }
  for (let t = 0; t < F; t++) {
    if ((t < range[0] || t > range[1]) && Math.abs(rmsAfter[t] - rms[t]) > 1e-5) fail(`frame ${t} outside the range changed its error`);
  }
  // The server may stop after the save (--exit-after-save): later failed requests are expected.
  page.removeAllListeners('console');
  await page.click('#save');
  await page.waitForFunction(() => window.cagerTest.lastSave !== null, null, { timeout: 60_000 });
  const saved = await page.evaluate(() => window.cagerTest.lastSave);
  if (saved.error) fail(`save failed: ${saved.error}`);
  if (await unloadBlocked()) fail('the warning stays after saving');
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

  // Φ·C in the vertex shader draws the same mesh as in JavaScript: distance images, pixels
  // covered, and the mean colour with error colours on (flat shading moves it a little).
  await page.click('#error');
  const modes = await page.evaluate(() => window.cagerTest.compareModes());
  const sameDrawn = Math.abs(modes.gpuDrawn - modes.cpuDrawn) < 0.02 * modes.cpuDrawn;
  const sameColour = modes.cpuMean.every((c, i) => Math.abs(c - modes.gpuMean[i]) < 20);
  if (!(modes.cpuPixels > 2000 && modes.onlyOne < 0.01 * modes.cpuPixels && modes.p99 < 1e-4 && sameDrawn && sameColour)) {
    fail(`the GPU's Φ·C differs from JavaScript's: ${JSON.stringify(modes)}`);
  }
  checks.gpu_vs_js = modes;
  // A drag with Φ·C in the shader: the vertex moves, the frame's error is re-measured.
  if (!(await page.evaluate(() => window.cagerTest.setGpu(true)))) fail('Φ·C on the GPU is not available');
  await page.waitForTimeout(200);
  const gpos = await page.evaluate(() => window.cagerTest.screenPositions());
  const ghid = await page.evaluate((m) => Array.from({ length: m }, (_, j) => window.cagerTest.hidden(j)), gpos.length);
  const gv = gpos.findIndex(([x, y], j) => !ghid[j] && j !== vertex && x > 40 && x < view.w - 320 && y > 80 && y < view.h - 90
    && gpos.every((p, i) => i === j || Math.hypot(p[0] - x, p[1] - y) >= 24));
  if (gv < 0) fail('no cage vertex to drag with Φ·C on the GPU');
  const gk = await page.evaluate(() => window.cagerTest.frame());
  const gBefore = await page.evaluate(([k, j]) => window.cagerTest.cageVertex(k, j), [gk, gv]);
  const rmsBefore = (await page.evaluate(() => window.cagerTest.frameRms()))[gk];
  await page.mouse.move(gpos[gv][0], gpos[gv][1]);
  await page.mouse.down();
  await page.mouse.move(gpos[gv][0] + 40, gpos[gv][1] + 30, { steps: 6 });
  await page.mouse.up();
  await page.evaluate(() => window.cagerTest.settle());
  const gAfter = await page.evaluate(([k, j]) => window.cagerTest.cageVertex(k, j), [gk, gv]);
  const rmsGpu = (await page.evaluate(() => window.cagerTest.frameRms()))[gk];
  if (gAfter.every((c, d) => c === gBefore[d])) fail('the drag with Φ·C on the GPU did not move the vertex');
  if (Math.abs(rmsGpu - rmsBefore) < 1e-5) fail(`frame ${gk}'s error was not re-measured after a drag on the GPU`);
  checks.gpu_drag = { frame: gk, vertex: gv, rms_before: rmsBefore, rms_after: rmsGpu };
  // Timings of both at scale (synthetic Φ): CAGER_BENCH="n×m,n×m" (default 10002×252, 100000×500).
  const sizes = (process.env.CAGER_BENCH ?? '10002x252,100000x500').split(',').filter(Boolean).map((x) => x.split('x').map(Number));
  timings.scale = [];
  for (const [bn, bm] of sizes) timings.scale.push(await page.evaluate(([bn, bm]) => window.cagerTest.benchScale(bn, bm, 3), [bn, bm]));
  if (pageErrors.length) fail(`errors on the page: ${pageErrors.join('; ')}`);
  console.log(JSON.stringify({ frames: F, played: played.frame, frame: k, vertex, range, before, after, saved, checks, timings }));
} finally {
  await browser.close();
}
