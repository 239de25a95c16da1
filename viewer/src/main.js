// cager view: plays a .cager fit (input and reconstruction Φ·C, the cage, error colours) and
// edits its cages (select and drag cage vertices, propagate over frames, save). The data comes
// from the local server (crates/cager-view); Φ·C is computed here, so the mesh follows a drag
// without a round trip.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { applyCage, applyCageDelta, errorPercent, propagate, rampColour, rampGradient } from './cage.js';

const $ = (id) => document.getElementById(id);
/** Pixels within which a click picks a cage vertex. */
const PICK_RADIUS = 10;
const COLOUR_RECON = [0.42, 0.6, 0.86];
const COLOUR_POINT = [1.0, 0.55, 0.1];
const COLOUR_SELECTED = [1.0, 1.0, 1.0];
const COLOUR_EDITED = [0.95, 0.25, 0.55];

async function fetchOk(url, init) {
  const r = await fetch(url, init);
  if (!r.ok) {
    let msg = `${r.status}`;
    try { msg = (await r.json()).error ?? msg; } catch { /* not JSON */ }
    throw new Error(`${url}: ${msg}`);
  }
  return r;
}
/** The per-run token the server put in the page: every write sends it (a page elsewhere has not got it). */
const TOKEN = document.querySelector('meta[name="cager-token"]')?.content ?? '';
const getJson = async (url) => (await fetchOk(url)).json();
const getF32 = async (url) => new Float32Array(await (await fetchOk(url)).arrayBuffer());

/** Unique undirected edges of triangles, as a flat index list (2 per edge). */
function edgesOf(faces) {
  const seen = new Set();
  const out = [];
  for (const [a, b, c] of faces) {
    for (const [u, v] of [[a, b], [b, c], [c, a]]) {
      const key = u < v ? `${u},${v}` : `${v},${u}`;
      if (!seen.has(key)) { seen.add(key); out.push(u, v); }
    }
  }
  return out;
}

/** A white disc on transparent, so that cage vertices draw as dots rather than squares. */
function discTexture() {
  const c = document.createElement('canvas');
  c.width = c.height = 64;
  const g = c.getContext('2d');
  g.fillStyle = '#fff';
  g.beginPath(); g.arc(32, 32, 28, 0, 2 * Math.PI); g.fill();
  return new THREE.CanvasTexture(c);
}

function meshGeometry(n, faces) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * n), 3));
  g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * n), 3));
  g.setIndex(new THREE.BufferAttribute(Uint32Array.from(faces.flat()), 1));
  return g;
}

async function main() {
  const status = (msg, cls = '') => { const s = $('status'); s.textContent = msg; s.className = cls; };
  status('loading…');
  const [meta, rest, phi, cagesOrig] = await Promise.all([
    getJson('/api/meta'), getJson('/api/rest'), getF32('/api/phi'), getF32('/api/cages'),
  ]);
  const n = meta.mesh_vertices, m = meta.cage_vertices, F = meta.frames;
  if (phi.length !== n * m || cagesOrig.length !== F * m * 3) throw new Error('server sent arrays of the wrong size');
  const cages = cagesOrig.slice();
  $('file').textContent = meta.file.split(/[\\/]/).pop();
  $('sizes').textContent = `${n} vertices · cage ${m} · ${F} frames`;
  $('save-to').textContent = meta.save_to;

  // --- scene -------------------------------------------------------------------------------
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  $('view').appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1d2026);
  const camera = new THREE.PerspectiveCamera(35, 1, 0.001, 1000);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;
  scene.add(new THREE.HemisphereLight(0xffffff, 0x303040, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  camera.add(sun);
  sun.position.set(1, 2, 3);
  scene.add(camera);

  const restPos = Float32Array.from(rest.mesh_vertices.flat());
  const box = new THREE.Box3().setFromBufferAttribute(new THREE.BufferAttribute(restPos, 3));
  const size = box.getSize(new THREE.Vector3());
  const centre = box.getCenter(new THREE.Vector3());
  const cageBox = new THREE.Box3().setFromArray(rest.cage_vertices.flat());

  const recon = new THREE.Group(), input = new THREE.Group();
  scene.add(recon, input);
  const reconGeom = meshGeometry(n, rest.mesh_faces);
  const reconMesh = new THREE.Mesh(reconGeom, new THREE.MeshStandardMaterial({
    vertexColors: true, roughness: 0.65, metalness: 0.05, side: THREE.DoubleSide,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
  }));
  recon.add(reconMesh);
  const inputGeom = meshGeometry(n, rest.mesh_faces);
  const inputSolid = new THREE.MeshStandardMaterial({ color: 0xb9b4aa, roughness: 0.7, side: THREE.DoubleSide });
  const inputWire = new THREE.MeshBasicMaterial({ color: 0xe8e2d0, wireframe: true, transparent: true, opacity: 0.25 });
  const inputMesh = new THREE.Mesh(inputGeom, inputSolid);
  input.add(inputMesh);

  const cageEdges = edgesOf(rest.cage_faces);
  const cageGeom = new THREE.BufferGeometry();
  cageGeom.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * m), 3));
  cageGeom.setIndex(cageEdges);
  const cageLines = new THREE.LineSegments(cageGeom, new THREE.LineBasicMaterial({ color: 0xffa040, transparent: true, opacity: 0.45 }));
  const pointGeom = new THREE.BufferGeometry();
  pointGeom.setAttribute('position', cageGeom.getAttribute('position'));
  pointGeom.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * m), 3));
  const cagePoints = new THREE.Points(pointGeom, new THREE.PointsMaterial({
    size: 8, sizeAttenuation: false, vertexColors: true, depthTest: false, map: discTexture(), alphaTest: 0.5,
  }));
  cagePoints.renderOrder = 2;
  recon.add(cageLines, cagePoints);

  // --- state -------------------------------------------------------------------------------
  const state = {
    frame: 0, playing: false, fps: 25, clock: 0,
    side: meta.has_frames, error: meta.has_frames, errorMax: 1,
    selection: new Set(),
    // Characters stand: the taller of y and z is up (MD2 files are z-up, most captures y-up).
    up: size.z > size.y ? 'z' : 'y',
    errorScaleChosen: false,
  };
  const frameCache = new Map();
  const reconPos = reconGeom.getAttribute('position').array;
  const errors = new Float32Array(n);
  const timings = { load_ms: 0, drag_updates_ms: [] };

  function layout() {
    const gap = state.side ? 0.6 * Math.max(size.x, 0.5 * size.z, 1e-9) : 0;
    recon.position.set(gap - centre.x, -centre.y, -centre.z);
    input.position.set(-gap - centre.x, -centre.y, -centre.z);
    input.visible = meta.has_frames;
    inputMesh.material = state.side ? inputSolid : inputWire;
    $('mode-side').classList.toggle('on', state.side);
    $('mode-overlay').classList.toggle('on', !state.side);
  }

  function frameView() {
    const r = 0.5 * size.length() * (state.side && meta.has_frames ? 1.35 : 1.1);
    const dist = r / Math.tan((camera.fov * Math.PI) / 360);
    camera.up.set(0, state.up === 'y' ? 1 : 0, state.up === 'z' ? 1 : 0);
    if (state.up === 'y') camera.position.set(0, 0.15 * dist, dist);
    else camera.position.set(0, -dist, 0.15 * dist);
    camera.near = dist / 100; camera.far = dist * 100;
    camera.updateProjectionMatrix();
    controls.target.set(0, 0, 0);
    controls.update();
  }

  function cageOf(k) { return cages.subarray(k * m * 3, (k + 1) * m * 3); }

  function isEdited(k, j) {
    const c = (k * m + j) * 3;
    return cages[c] !== cagesOrig[c] || cages[c + 1] !== cagesOrig[c + 1] || cages[c + 2] !== cagesOrig[c + 2];
  }

  /**
   * Recomputes the reconstruction of the current frame and its colours; returns ms spent.
   * `moved` (during a drag): {base, cols, delta} for the cheaper Φ·C of a few moved vertices.
   */
  function updateRecon(moved) {
    const t0 = performance.now();
    const k = state.frame;
    if (moved) applyCageDelta(phi, n, m, moved.base, moved.cols, moved.delta, reconPos);
    else applyCage(phi, n, m, cageOf(k), reconPos);
    reconGeom.getAttribute('position').needsUpdate = true;
    reconGeom.computeVertexNormals();
    const cagePos = cageGeom.getAttribute('position');
    cagePos.array.set(cageOf(k));
    cagePos.needsUpdate = true;
    cageGeom.computeBoundingSphere();
    pointGeom.computeBoundingSphere();
    colourPoints();
    colourRecon();
    return performance.now() - t0;
  }

  function colourPoints() {
    const col = pointGeom.getAttribute('color');
    for (let j = 0; j < m; j++) {
      const c = state.selection.has(j) ? COLOUR_SELECTED : isEdited(state.frame, j) ? COLOUR_EDITED : COLOUR_POINT;
      col.array.set(c, 3 * j);
    }
    col.needsUpdate = true;
  }

  function colourRecon() {
    const col = reconGeom.getAttribute('color');
    const inputPos = frameCache.get(state.frame);
    if (state.error && inputPos) {
      errorPercent(reconPos, inputPos, n, meta.diagonal, errors);
      let sum = 0, max = 0;
      for (let i = 0; i < n; i++) {
        col.array.set(rampColour(errors[i], state.errorMax), 3 * i);
        sum += errors[i] * errors[i];
        max = Math.max(max, errors[i]);
      }
      const rms = Math.sqrt(sum / n);
      $('frame-error').textContent = `RMS ${rms.toFixed(3)} % · max ${max.toFixed(3)} %`;
      // Once: the smallest scale above 3 × the fit's RMS error (from the file's summary, else
      // from the first frame shown that is not fitted exactly, as the rest frame is).
      const ref = meta.fit_rms ?? (rms > 1e-6 ? rms : null);
      if (!state.errorScaleChosen && ref !== null) {
        state.errorScaleChosen = true;
        const opts = [...$('error-max').options].map((o) => +o.value);
        const pick = opts.find((v) => v >= 3 * ref) ?? opts.at(-1);
        if (pick !== state.errorMax) {
          state.errorMax = pick; $('error-max').value = String(pick); colourBar();
          return colourRecon();
        }
      }
    } else {
      for (let i = 0; i < n; i++) col.array.set(COLOUR_RECON, 3 * i);
      $('frame-error').textContent = meta.has_frames ? '' : 'no input frames (start with --frames)';
    }
    col.needsUpdate = true;
  }

  async function loadInput(k) {
    if (!meta.has_frames || frameCache.has(k)) return;
    frameCache.set(k, await getF32(`/api/frame/${k}`));
  }

  function showInput() {
    const p = frameCache.get(state.frame);
    if (!p) return;
    inputGeom.getAttribute('position').array.set(p);
    inputGeom.getAttribute('position').needsUpdate = true;
    inputGeom.computeVertexNormals();
    inputGeom.computeBoundingSphere();
  }

  let pending = null;
  function setFrame(k) {
    state.frame = Math.max(0, Math.min(F - 1, k));
    $('timeline').value = String(state.frame);
    $('frame-label').textContent = `${state.frame} / ${F - 1}  ${meta.frame_names[state.frame] ?? ''}`;
    const a = +$('range-a').value, b = +$('range-b').value;
    if (!(a <= state.frame && state.frame <= b)) {
      $('range-a').value = String(Math.max(0, state.frame - 10));
      $('range-b').value = String(Math.min(F - 1, state.frame + 10));
    }
    updateRecon();
    if (meta.has_frames) {
      const want = state.frame;
      pending = loadInput(want).then(() => {
        if (state.frame === want) { showInput(); colourRecon(); }
      }).catch((e) => status(String(e), 'err'));
    }
  }

  function updateEditInfo() {
    let frames = 0; const verts = new Set();
    for (let k = 0; k < F; k++) {
      let any = false;
      for (let j = 0; j < m; j++) if (isEdited(k, j)) { any = true; verts.add(j); }
      if (any) frames++;
    }
    const v = verts.size === 1 ? '1 cage vertex' : `${verts.size} cage vertices`;
    $('edit-info').textContent = frames
      ? `${v} moved in ${frames} frame${frames === 1 ? '' : 's'}`
      : 'no edits yet';
    $('selection').textContent = state.selection.size
      ? `${state.selection.size} selected: ${[...state.selection].slice(0, 6).join(', ')}${state.selection.size > 6 ? '…' : ''}`
      : 'none selected';
  }

  // --- picking and dragging ----------------------------------------------------------------
  const ndc = new THREE.Vector2(), raycaster = new THREE.Raycaster();
  function screenOf(j) {
    const v = new THREE.Vector3().fromBufferAttribute(cageGeom.getAttribute('position'), j);
    recon.localToWorld(v);
    v.project(camera);
    const r = renderer.domElement.getBoundingClientRect();
    return [r.left + (v.x + 1) * 0.5 * r.width, r.top + (1 - v.y) * 0.5 * r.height, v.z];
  }
  function pick(x, y) {
    let best = -1, bestD = PICK_RADIUS * PICK_RADIUS;
    for (let j = 0; j < m; j++) {
      const [sx, sy, sz] = screenOf(j);
      if (sz < -1 || sz > 1) continue;
      const d = (sx - x) ** 2 + (sy - y) ** 2;
      if (d < bestD) { bestD = d; best = j; }
    }
    return best;
  }
  function planeHit(e, plane) {
    const r = renderer.domElement.getBoundingClientRect();
    ndc.set(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    return raycaster.ray.intersectPlane(plane, new THREE.Vector3());
  }

  let drag = null, click = null;
  const canvas = renderer.domElement;
  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    const j = pick(e.clientX, e.clientY);
    if (j < 0) { click = { x: e.clientX, y: e.clientY, shift: e.shiftKey }; return; }
    controls.enabled = false;
    e.stopImmediatePropagation();
    setPlaying(false);
    if (e.shiftKey) {
      if (state.selection.has(j)) state.selection.delete(j); else state.selection.add(j);
    } else if (!state.selection.has(j)) {
      state.selection = new Set([j]);
    }
    colourPoints(); updateEditInfo();
    if (!state.selection.has(j)) { controls.enabled = true; return; }
    const world = recon.localToWorld(new THREE.Vector3().fromBufferAttribute(cageGeom.getAttribute('position'), j));
    const normal = camera.getWorldDirection(new THREE.Vector3());
    const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(normal, world);
    const start = planeHit(e, plane);
    if (!start) { controls.enabled = true; return; }
    const base = state.frame * m * 3;
    const from = new Map([...state.selection].map((s) => [s, [cages[base + 3 * s], cages[base + 3 * s + 1], cages[base + 3 * s + 2]]]));
    drag = { plane, start, from, base, recon: reconPos.slice(), cols: [...from.keys()], delta: new Float32Array(3 * from.size) };
    canvas.setPointerCapture(e.pointerId);
  }, { capture: true });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const hit = planeHit(e, drag.plane);
    if (!hit) return;
    const d = hit.sub(drag.start);
    drag.cols.forEach((s, c) => {
      const p = drag.from.get(s);
      cages[drag.base + 3 * s] = p[0] + d.x;
      cages[drag.base + 3 * s + 1] = p[1] + d.y;
      cages[drag.base + 3 * s + 2] = p[2] + d.z;
      drag.delta[3 * c] = d.x; drag.delta[3 * c + 1] = d.y; drag.delta[3 * c + 2] = d.z;
    });
    timings.drag_updates_ms.push(updateRecon({ base: drag.recon, cols: drag.cols, delta: drag.delta }));
    $('drag-time').textContent = `Φ·C ${timings.drag_updates_ms.at(-1).toFixed(1)} ms`;
  });
  canvas.addEventListener('pointerup', (e) => {
    // The drag's end recomputes the full Φ·C, so rounding never accumulates over drags.
    if (drag) { drag = null; controls.enabled = true; updateRecon(); updateEditInfo(); return; }
    if (click && Math.hypot(e.clientX - click.x, e.clientY - click.y) < 3 && !click.shift) {
      state.selection.clear(); colourPoints(); updateEditInfo();
    }
    click = null;
  });

  // --- controls ----------------------------------------------------------------------------
  function setPlaying(p) {
    state.playing = p;
    $('play').textContent = p ? '❚❚' : '▶';
    $('play').title = p ? 'Pause (space)' : 'Play (space)';
  }
  $('timeline').max = String(F - 1);
  $('timeline').addEventListener('input', () => { setPlaying(false); setFrame(+$('timeline').value); });
  $('play').addEventListener('click', () => setPlaying(!state.playing));
  $('fps').addEventListener('change', () => { state.fps = +$('fps').value; });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement) return;
    if (e.code === 'Space') { e.preventDefault(); setPlaying(!state.playing); }
    if (e.code === 'ArrowRight') setFrame(state.frame + 1);
    if (e.code === 'ArrowLeft') setFrame(state.frame - 1);
  });
  $('mode-side').addEventListener('click', () => { state.side = true; layout(); frameView(); });
  $('mode-overlay').addEventListener('click', () => { state.side = false; layout(); frameView(); });
  $('show-cage').addEventListener('change', () => {
    cageLines.visible = cagePoints.visible = $('show-cage').checked;
  });
  $('up').textContent = `up: ${state.up}`;
  $('up').addEventListener('click', () => { state.up = state.up === 'y' ? 'z' : 'y'; $('up').textContent = `up: ${state.up}`; frameView(); });
  $('error').checked = state.error;
  $('error').disabled = !meta.has_frames;
  $('error').addEventListener('change', () => { state.error = $('error').checked; colourBar(); colourRecon(); });
  $('error-max').addEventListener('change', () => { state.errorMax = +$('error-max').value; colourBar(); colourRecon(); });
  function colourBar() {
    $('colour-bar').style.display = state.error ? '' : 'none';
    $('bar-gradient').style.background = rampGradient();
    $('bar-mid').textContent = `${(state.errorMax / 2).toPrecision(2)}`;
    $('bar-max').textContent = `${state.errorMax} % of diagonal`;
  }
  $('reset-frame').addEventListener('click', () => {
    const s = state.frame * m * 3;
    cages.set(cagesOrig.subarray(s, s + m * 3), s);
    updateRecon(); updateEditInfo();
  });
  $('reset-all').addEventListener('click', () => { cages.set(cagesOrig); updateRecon(); updateEditInfo(); });
  $('range-a').max = $('range-b').max = String(F - 1);
  $('propagate').addEventListener('click', () => {
    const a = Math.round(+$('range-a').value), b = Math.round(+$('range-b').value), k = state.frame;
    if (!(0 <= a && a <= k && k <= b && b < F)) {
      status(`the range ${a}..${b} must hold the current frame ${k} and lie in 0..${F - 1}`, 'err');
      return;
    }
    const written = propagate(cages, cagesOrig, m, k, a, b);
    status(`edit of frame ${k} propagated to ${written} frames (${a}..${b}, smoothstep falloff)`, 'ok');
    updateEditInfo();
  });
  $('save').addEventListener('click', async () => {
    status('saving…');
    try {
      const r = await fetchOk('/api/save', { method: 'POST', body: cages, headers: { 'Content-Type': 'application/octet-stream', 'X-Cager-Token': TOKEN } });
      const j = await r.json();
      window.cagerTest.lastSave = j;
      const v = j.changed_cage_vertices === 1 ? '1 cage vertex' : `${j.changed_cage_vertices} cage vertices`;
      status(`saved ${j.path} (${v} in ${j.changed_frames} frame${j.changed_frames === 1 ? '' : 's'})`, 'ok');
    } catch (e) {
      window.cagerTest.lastSave = { error: String(e) };
      status(String(e), 'err');
    }
  });

  /** Keeps the "input" / "reconstruction" captions above each mesh. */
  function placeLabels() {
    const r = renderer.domElement.getBoundingClientRect();
    const top = new THREE.Vector3();
    for (const [id, group, shown] of [['label-input', input, meta.has_frames && state.side], ['label-recon', recon, true]]) {
      const el = $(id);
      el.style.display = shown ? '' : 'none';
      if (!shown) continue;
      top.copy(centre);
      // Above the rest cage, which encloses the mesh.
      if (state.up === 'y') top.y = cageBox.max.y + 0.05 * size.y; else top.z = cageBox.max.z + 0.05 * size.z;
      group.localToWorld(top).project(camera);
      el.style.left = `${r.left + (top.x + 1) * 0.5 * r.width}px`;
      el.style.top = `${r.top + (1 - top.y) * 0.5 * r.height}px`;
    }
    $('label-recon').textContent = state.side || !meta.has_frames ? 'reconstruction Φ·C' : 'reconstruction Φ·C, input as wireframe';
  }

  function resize() {
    const el = $('view');
    renderer.setSize(el.clientWidth, el.clientHeight);
    camera.aspect = el.clientWidth / Math.max(1, el.clientHeight);
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);

  // --- loop --------------------------------------------------------------------------------
  let last = performance.now();
  renderer.setAnimationLoop((now) => {
    const dt = (now - last) / 1000; last = now;
    if (state.playing) {
      state.clock += dt * state.fps;
      if (state.clock >= 1) {
        const steps = Math.floor(state.clock); state.clock -= steps;
        setFrame((state.frame + steps) % F);
      }
    }
    controls.update();
    renderer.render(scene, camera);
    placeLabels();
  });

  $('range-a').value = '0';
  $('range-b').value = String(Math.min(F - 1, 10));
  layout(); resize(); frameView(); colourBar(); setFrame(0); updateEditInfo();
  if (meta.has_frames) await pending;
  timings.load_ms = performance.now();
  status(`ready in ${(timings.load_ms / 1000).toFixed(2)} s`, 'ok');

  // A small hook for the browser test and for measurements (not used by the page itself).
  window.cagerTest = {
    ready: true,
    meta, timings, lastSave: null,
    frame: () => state.frame,
    playing: () => state.playing,
    setFrame: (k) => { setPlaying(false); setFrame(k); },
    screenOf: (j) => screenOf(j),
    screenPositions: () => Array.from({ length: m }, (_, j) => screenOf(j)),
    cageVertex: (k, j) => Array.from(cages.subarray((k * m + j) * 3, (k * m + j) * 3 + 3)),
    selection: () => [...state.selection],
    /** Mean ms of `reps` full Φ·C products of the current frame (reconstruction + normals + colours). */
    benchPhiC: (reps) => {
      let t = 0;
      for (let r = 0; r < reps; r++) t += updateRecon();
      return t / reps;
    },
    /** Largest |full Φ·C − incremental Φ·C| over the mesh after moving cage vertex j by d (exactness check). */
    deltaError: (j, d) => {
      const c = cageOf(state.frame).slice(), before = new Float32Array(3 * n), full = new Float32Array(3 * n), inc = new Float32Array(3 * n);
      applyCage(phi, n, m, c, before);
      for (let e = 0; e < 3; e++) c[3 * j + e] += d[e];
      applyCage(phi, n, m, c, full);
      applyCageDelta(phi, n, m, before, [j], Float32Array.from(d), inc);
      let worst = 0;
      for (let i = 0; i < 3 * n; i++) worst = Math.max(worst, Math.abs(full[i] - inc[i]));
      return worst / meta.diagonal;
    },
    /** Mean ms of `reps` bare Φ·C products (n × m times m × 3). */
    benchBare: (reps) => {
      const out = new Float32Array(3 * n), t0 = performance.now();
      for (let r = 0; r < reps; r++) applyCage(phi, n, m, cageOf(state.frame), out);
      return (performance.now() - t0) / reps;
    },
  };
}

main().catch((e) => {
  console.error(e);
  const s = document.getElementById('status');
  if (s) { s.textContent = String(e); s.className = 'err'; }
  window.cagerTest = { ready: false, error: String(e) };
});
