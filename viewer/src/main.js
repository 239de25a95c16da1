// cager view: plays a .cager fit (input and reconstruction Φ·C, the cage, error colours) and
// edits its cages (select and drag cage vertices, propagate over frames, save). The data comes
// from the local server (crates/cager-view); Φ·C is computed here, so the mesh follows a drag
// without a round trip.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { applyCage, applyCageDelta, errorPercent, propagate, RAMP, rampColour, rampGradient } from './cage.js';
import { deformStandard, deformUniforms, distanceMaterial, phiTexture, setCage } from './gpu.js';
import { BLEND_METHODS, blendBody, parseKeys, weightsOf } from './blend.js';

const $ = (id) => document.getElementById(id);
/** Pixels within which a click picks a cage vertex. */
const PICK_RADIUS = 10;
const COLOUR_RECON = [0.42, 0.6, 0.86];
const COLOUR_POINT = [1.0, 0.55, 0.1];
const COLOUR_SELECTED = [1.0, 1.0, 1.0];
// Cyan: far from the orange of an untouched vertex in hue and in lightness.
const COLOUR_EDITED = [0.1, 0.85, 1.0];
/** How far (fraction of the diagonal) the mesh must be in front of a cage vertex to hide it. */
const HIDE_TOLERANCE = 0.01;
/** Edits that Ctrl+Z can undo. */
const UNDO_LIMIT = 200;
/**
 * n·m from which Φ·C runs in the vertex shader rather than in JavaScript (crane, 10k × 252,
 * stays in JavaScript with smooth normals), unless WebGL is a software renderer, where the
 * shader's n × m texture reads were measured slower than JavaScript (BENCHMARKS.md);
 * `?phi=gpu` or `?phi=cpu` in the URL forces one.
 */
const GPU_MIN = 4e6;
/**
 * The error ramp as vertex colours, 256 steps. The sRGB values go in as they are (WebGL takes
 * them as linear, so the mesh shows them lighter than the colour bar): converted, viridis' dark
 * end under the lighting hides the shading.
 */
const RAMP_LUT = Array.from({ length: 256 }, (_, i) => rampColour(i / 255, 1));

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
  const [meta, rest, phiBytes, cagesOrig] = await Promise.all([
    getJson('/api/meta'), getJson('/api/rest'), fetchOk('/api/phi').then((r) => r.arrayBuffer()), getF32('/api/cages'),
  ]);
  const n = meta.mesh_vertices, m = meta.cage_vertices, F = meta.frames;
  // Dense Φ (n × m f32), or top-K: n × k u32 columns then n × k f32 weights.
  const topK = meta.phi_top_k?.k ?? 0;
  const phi = topK
    ? { k: topK, cols: new Uint32Array(phiBytes, 0, n * topK), w: new Float32Array(phiBytes, 4 * n * topK, n * topK) }
    : new Float32Array(phiBytes);
  if (phiBytes.byteLength !== 4 * n * (topK ? 2 * topK : m) || cagesOrig.length !== F * m * 3) throw new Error('server sent arrays of the wrong size');
  if (topK && phi.cols.some((j) => j >= m)) throw new Error('server sent a top-K Φ with a column past the cage');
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
  reconGeom.setAttribute('cagerInput', new THREE.BufferAttribute(new Float32Array(3 * n), 3));
  const reconMaterial = () => new THREE.MeshStandardMaterial({
    vertexColors: true, roughness: 0.65, metalness: 0.05, side: THREE.DoubleSide,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
  });
  // Φ·C in JavaScript (smooth normals, the CPU's positions) or in the vertex shader.
  const cpu = { material: reconMaterial(), distance: distanceMaterial(null) };
  const phiTex = phiTexture(phi, n, m, renderer.capabilities.maxTextureSize);
  const uniforms = phiTex && deformUniforms(phiTex);
  const gpu = phiTex && { material: deformStandard(reconMaterial(), uniforms, RAMP), distance: distanceMaterial(uniforms) };
  if (uniforms) uniforms.cagerPlain.value.setRGB(...COLOUR_RECON);
  const phiMode = new URLSearchParams(window.location.search).get('phi');
  const gl = renderer.getContext(), glRenderer = glName(gl);
  const softwareGl = /swiftshader|llvmpipe|softpipe|software/i.test(glRenderer);
  const reconMesh = new THREE.Mesh(reconGeom, cpu.material);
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
  // The cage twice: dim and drawn through the mesh (so its shape reads), then bright where no
  // mesh is in front (depth-tested), so a hidden vertex is told apart from one that can be picked.
  const lineMat = (opacity, depthTest) => new THREE.LineBasicMaterial({ color: 0xffa040, transparent: true, opacity, depthTest, depthWrite: false });
  const cageLines = new THREE.LineSegments(cageGeom, lineMat(0.5, true));
  const cageLinesDim = new THREE.LineSegments(cageGeom, lineMat(0.12, false));
  const pointGeom = new THREE.BufferGeometry();
  pointGeom.setAttribute('position', cageGeom.getAttribute('position'));
  pointGeom.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * m), 3));
  const disc = discTexture();
  const pointMat = (dim) => new THREE.PointsMaterial({
    size: dim ? 6 : 8, sizeAttenuation: false, vertexColors: true, map: disc, alphaTest: 0.5,
    color: dim ? 0x4a4a4a : 0xffffff, depthTest: !dim, depthWrite: false,
  });
  const cagePoints = new THREE.Points(pointGeom, pointMat(false));
  const cagePointsDim = new THREE.Points(pointGeom, pointMat(true));
  cageLinesDim.renderOrder = 1; cagePointsDim.renderOrder = 2; cageLines.renderOrder = 3; cagePoints.renderOrder = 4;
  const cageParts = [cageLinesDim, cagePointsDim, cageLines, cagePoints];
  recon.add(...cageParts);

  // --- state -------------------------------------------------------------------------------
  const state = {
    frame: 0, playing: false, fps: 25, clock: 0,
    side: meta.has_frames, error: meta.has_frames, errorMax: 1,
    selection: new Set(),
    // Characters stand: the taller of y and z is up (MD2 files are z-up, most captures y-up).
    up: size.z > size.y ? 'z' : 'y',
    errorScaleChosen: false,
    gpu: Boolean(gpu) && phiMode !== 'cpu' && (phiMode === 'gpu' || (n * (topK || m) >= GPU_MIN && !softwareGl)),
  };
  function setGpu(on) {
    state.gpu = Boolean(gpu) && on;
    reconMesh.material = state.gpu ? gpu.material : cpu.material;
    // The shader moves the vertices: the CPU's bounding sphere would cull wrongly.
    reconMesh.frustumCulled = !state.gpu;
    const sparse = topK ? `, top-${topK} Φ` : '';
    $('phi-mode').textContent = `${state.gpu ? 'Φ·C on the GPU' : 'Φ·C in JavaScript'}${sparse}`;
    const gap = topK ? `; top-${topK} Φ: ${meta.phi_top_k.gap_max_percent.toFixed(3)} % of the diagonal at most from the dense Φ·C on the file's cages (more where an edit leaves their motion)` : '';
    $('phi-mode').title = `WebGL: ${glRenderer}${softwareGl ? ' (software: Φ·C in JavaScript is faster here)' : ''}; ?phi=gpu or ?phi=cpu in the URL to choose${gap}`;
  }
  // The blend shown instead of the frame's cage (null: none), and its request's state.
  const blend = { on: false, cage: null, keys: [], sliders: [], inflight: false, again: false, drawn: null, last: null };
  const frameCache = new Map();
  const reconPos = reconGeom.getAttribute('position').array;
  const errors = new Float32Array(n);
  const timings = { load_ms: 0, drag_updates_ms: [], blend_updates: [] };
  // Per-frame error of the current cages (% of the diagonal): the server's measure of the
  // file's cages, re-measured here for every frame an edit changes.
  const frameRms = Float64Array.from(meta.frame_errors?.rms ?? []);
  const frameMax = Float64Array.from(meta.frame_errors?.max ?? []);
  let savedCages = cagesOrig.slice();
  const history = { undo: [], redo: [] };

  // --- what hides a cage vertex --------------------------------------------------------------
  // The reconstruction's distance to the camera per pixel, rendered on demand into a float
  // target (one render per camera or mesh change), read one pixel per cage vertex asked about.
  const depthTarget = new THREE.WebGLRenderTarget(1, 1, { type: THREE.FloatType, depthBuffer: true });
  let depthDirty = true;
  const depthPixel = new Float32Array(4);
  function renderDepth() {
    const size = renderer.getDrawingBufferSize(new THREE.Vector2());
    if (depthTarget.width !== size.x || depthTarget.height !== size.y) depthTarget.setSize(size.x, size.y);
    const shown = scene.children.map((c) => c.visible);
    const others = [input, ...cageParts];
    const was = others.map((o) => o.visible);
    others.forEach((o) => { o.visible = false; });
    const material = reconMesh.material, background = scene.background;
    reconMesh.material = state.gpu ? gpu.distance : cpu.distance; scene.background = null;
    const clear = renderer.getClearColor(new THREE.Color()), clearAlpha = renderer.getClearAlpha();
    renderer.setClearColor(0x000000, 0);
    renderer.setRenderTarget(depthTarget);
    renderer.clear();
    renderer.render(scene, camera);
    renderer.setRenderTarget(null);
    renderer.setClearColor(clear, clearAlpha);
    reconMesh.material = material; scene.background = background;
    others.forEach((o, i) => { o.visible = was[i]; });
    scene.children.forEach((c, i) => { c.visible = shown[i]; });
    depthDirty = false;
  }
  /** Whether the reconstruction covers cage vertex j (seen from the camera). */
  function hidden(j) {
    if (depthDirty) renderDepth();
    const v = recon.localToWorld(new THREE.Vector3().fromBufferAttribute(cageGeom.getAttribute('position'), j));
    const dist = -v.clone().applyMatrix4(camera.matrixWorldInverse).z;
    v.project(camera);
    if (v.x < -1 || v.x > 1 || v.y < -1 || v.y > 1) return false;
    const x = Math.min(depthTarget.width - 1, Math.floor((v.x + 1) * 0.5 * depthTarget.width));
    const y = Math.min(depthTarget.height - 1, Math.floor((v.y + 1) * 0.5 * depthTarget.height));
    renderer.readRenderTargetPixels(depthTarget, x, y, 1, 1, depthPixel);
    return depthPixel[3] > 0.5 && depthPixel[0] < dist - HIDE_TOLERANCE * meta.diagonal;
  }

  function layout() {
    const gap = state.side ? 0.6 * Math.max(size.x, 0.5 * size.z, 1e-9) : 0;
    recon.position.set(gap - centre.x, -centre.y, -centre.z);
    input.position.set(-gap - centre.x, -centre.y, -centre.z);
    input.visible = meta.has_frames && !blend.on;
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
    depthDirty = true;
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
    const shown = blend.cage ?? cageOf(state.frame);
    if (state.gpu) setCage(uniforms, shown);
    else {
      if (moved) applyCageDelta(phi, n, m, moved.base, moved.cols, moved.delta, reconPos);
      else applyCage(phi, n, m, shown, reconPos);
      reconGeom.getAttribute('position').needsUpdate = true;
      reconGeom.computeVertexNormals();
    }
    const cagePos = cageGeom.getAttribute('position');
    cagePos.array.set(shown);
    cagePos.needsUpdate = true;
    cageGeom.computeBoundingSphere();
    pointGeom.computeBoundingSphere();
    colourPoints();
    colourRecon();
    depthDirty = true;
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
    // A blend is no input frame: nothing to measure it against.
    const inputPos = blend.cage ? undefined : frameCache.get(state.frame);
    if (state.gpu) {
      // The shader colours; the numbers are the frame's measure (the server's, or the page's
      // after an edit).
      uniforms.cagerError.value = Boolean(state.error && inputPos);
      uniforms.cagerErrorScale.value = 100 / meta.diagonal / state.errorMax;
      const k = state.frame;
      $('frame-error').textContent = state.error && frameRms.length === F ? `RMS ${frameRms[k].toFixed(3)} % · max ${frameMax[k].toFixed(3)} %` : '';
      const ref = meta.fit_rms ?? (frameRms.length === F ? frameRms[k] : 0);
      if (!state.errorScaleChosen && ref > 1e-6) chooseScale(ref);
      return;
    }
    if (state.error && inputPos) {
      errorPercent(reconPos, inputPos, n, meta.diagonal, errors);
      let sum = 0, max = 0;
      for (let i = 0; i < n; i++) {
        col.array.set(RAMP_LUT[Math.min(255, Math.max(0, Math.round((255 * errors[i]) / state.errorMax)))], 3 * i);
        sum += errors[i] * errors[i];
        max = Math.max(max, errors[i]);
      }
      const rms = Math.sqrt(sum / n);
      if (frameRms.length === F) { frameRms[state.frame] = rms; frameMax[state.frame] = max; drawStrip(); }
      $('frame-error').textContent = `RMS ${rms.toFixed(3)} % · max ${max.toFixed(3)} %`;
      // Once: the smallest scale above 3 × the fit's RMS error (from the file's summary, else
      // from the first frame shown that is not fitted exactly, as the rest frame is).
      const ref = meta.fit_rms ?? (rms > 1e-6 ? rms : null);
      if (!state.errorScaleChosen && ref !== null && chooseScale(ref)) return;
    } else {
      for (let i = 0; i < n; i++) col.array.set(COLOUR_RECON, 3 * i);
      $('frame-error').textContent = meta.has_frames ? '' : 'no input frames';
    }
    col.needsUpdate = true;
  }

  /** Once: the smallest scale above 3 × ref; recolours and returns true when it changed. */
  function chooseScale(ref) {
    state.errorScaleChosen = true;
    const opts = [...$('error-max').options].map((o) => +o.value);
    const pick = opts.find((v) => v >= 3 * ref) ?? opts.at(-1);
    if (pick === state.errorMax) return false;
    state.errorMax = pick; $('error-max').value = String(pick); colourBar();
    colourRecon();
    return true;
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
    reconGeom.getAttribute('cagerInput').array.set(p);
    reconGeom.getAttribute('cagerInput').needsUpdate = true;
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
    $('blend-store').textContent = `Store pose in frame ${state.frame}`;
    updateRecon();
    drawStrip();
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

  // --- edits: undo, redo, unsaved ------------------------------------------------------------
  /** Records the change from `before` (a copy of the cages) to now as one undoable step. */
  function record(before) {
    const idx = [];
    for (let i = 0; i < cages.length; i++) if (cages[i] !== before[i]) idx.push(i);
    if (idx.length) {
      const at = Uint32Array.from(idx);
      history.undo.push({ at, old: Float32Array.from(at, (i) => before[i]), now: Float32Array.from(at, (i) => cages[i]) });
      if (history.undo.length > UNDO_LIMIT) history.undo.shift();
      history.redo.length = 0;
    }
    edited(idx);
  }
  /** After cage values `idx` (flat indices) changed: redraw, re-measure their frames. */
  function edited(idx) {
    updateRecon(); updateEditInfo();
    remeasure([...new Set(Array.from(idx, (i) => Math.floor(i / (3 * m))))]);
  }
  function undoRedo(from, to, key) {
    const step = from.pop();
    if (!step) return;
    step.at.forEach((i, c) => { cages[i] = step[key][c]; });
    to.push(step);
    edited(step.at);
    status(`${key === 'old' ? 'undone' : 'redone'}: ${step.at.length / 3} cage coordinates (${history.undo.length} to undo, ${history.redo.length} to redo)`, 'ok');
  }
  const undo = () => undoRedo(history.undo, history.redo, 'old');
  const redo = () => undoRedo(history.redo, history.undo, 'now');
  function unsaved() {
    for (let i = 0; i < cages.length; i++) if (cages[i] !== savedCages[i]) return true;
    return false;
  }
  window.addEventListener('beforeunload', (e) => {
    if (unsaved()) { e.preventDefault(); e.returnValue = ''; }
  });

  // Frames re-measured one after the other (input fetched as needed), latest request wins.
  let measureQueue = Promise.resolve();
  function remeasure(frames) {
    if (!meta.has_frames || frameRms.length !== F) return;
    const out = new Float32Array(3 * n), err = new Float32Array(n);
    measureQueue = measureQueue.then(async () => {
      for (const k of frames) {
        if (k === state.frame && !state.gpu) continue; // colourRecon measures the frame shown
        await loadInput(k);
        // Let the page draw between frames (n × m each: 0.4 s at 100k × 500 in JavaScript).
        await new Promise((r) => { setTimeout(r, 0); });
        applyCage(phi, n, m, cageOf(k), out);
        errorPercent(out, frameCache.get(k), n, meta.diagonal, err);
        let sum = 0, max = 0;
        for (let i = 0; i < n; i++) { sum += err[i] * err[i]; max = Math.max(max, err[i]); }
        frameRms[k] = Math.sqrt(sum / n); frameMax[k] = max;
      }
      drawStrip();
      if (state.gpu) colourRecon();
    }).catch((e) => status(String(e), 'err'));
  }

  // --- error strip: RMS per frame under the timeline, worst frames marked, click to jump -----
  const strip = $('strip');
  /** The frames with the largest RMS error, worst first (at most 3, none at 0). */
  function worstFrames() {
    return [...frameRms.keys()].filter((k) => frameRms[k] > 0)
      .sort((a, b) => frameRms[b] - frameRms[a] || a - b).slice(0, 3);
  }
  function drawStrip() {
    if (frameRms.length !== F) {
      strip.style.display = 'none';
      $('strip-info').textContent = meta.frame_errors_note ?? 'no error per frame: it needs the input frames';
      return;
    }
    const w = strip.clientWidth, h = strip.clientHeight, dpr = window.devicePixelRatio || 1;
    if (strip.width !== Math.round(w * dpr)) { strip.width = Math.round(w * dpr); strip.height = Math.round(h * dpr); }
    const g = strip.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    const top = Math.max(...frameRms, 1e-12), bw = w / F, worst = worstFrames();
    for (let k = 0; k < F; k++) {
      const bh = Math.max(1, (h - 4) * (frameRms[k] / top));
      const [r, gr, b] = rampColour(frameRms[k], state.errorMax);
      g.fillStyle = `rgb(${255 * r | 0},${255 * gr | 0},${255 * b | 0})`;
      g.fillRect(k * bw, h - bh, Math.max(1, bw - (bw > 3 ? 1 : 0)), bh);
    }
    g.fillStyle = '#ff4d4d';
    for (const k of worst) {
      const x = (k + 0.5) * bw;
      g.beginPath(); g.moveTo(x - 4, 0); g.lineTo(x + 4, 0); g.lineTo(x, 5); g.fill();
    }
    g.fillStyle = '#ffffff';
    g.fillRect((state.frame + 0.5) * bw - 0.5, 0, 1, h);
    strip.dataset.worst = worst.join(',');
    $('strip-info').textContent = worst.length
      ? `worst: ${worst.map((k) => `${k} (${frameRms[k].toFixed(3)} %)`).join(', ')} · RMS per frame, click to jump`
      : '';
  }
  const stripFrame = (e) => {
    const r = strip.getBoundingClientRect();
    return Math.max(0, Math.min(F - 1, Math.floor(((e.clientX - r.left) / r.width) * F)));
  };
  strip.addEventListener('click', (e) => { setPlaying(false); setFrame(stripFrame(e)); });
  strip.addEventListener('mousemove', (e) => {
    const k = stripFrame(e);
    strip.title = `frame ${k} ${meta.frame_names[k] ?? ''}: RMS ${frameRms[k]?.toFixed(3)} %, max ${frameMax[k]?.toFixed(3)} % of the diagonal`;
  });

  // --- picking and dragging ----------------------------------------------------------------
  const ndc = new THREE.Vector2(), raycaster = new THREE.Raycaster();
  function screenOf(j) {
    const v = new THREE.Vector3().fromBufferAttribute(cageGeom.getAttribute('position'), j);
    recon.localToWorld(v);
    v.project(camera);
    const r = renderer.domElement.getBoundingClientRect();
    return [r.left + (v.x + 1) * 0.5 * r.width, r.top + (1 - v.y) * 0.5 * r.height, v.z];
  }
  /** The nearest cage vertex within PICK_RADIUS px of (x, y) that the mesh does not hide, or -1. */
  function pick(x, y) {
    if (!cagePoints.visible || blend.cage) return -1;
    const near = [];
    for (let j = 0; j < m; j++) {
      const [sx, sy, sz] = screenOf(j);
      if (sz < -1 || sz > 1) continue;
      const d = (sx - x) ** 2 + (sy - y) ** 2;
      if (d < PICK_RADIUS * PICK_RADIUS) near.push([d, j]);
    }
    near.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
    return near.find(([, j]) => !hidden(j))?.[1] ?? -1;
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
    drag = { plane, start, from, base, recon: reconPos.slice(), cols: [...from.keys()], delta: new Float32Array(3 * from.size), before: cages.slice() };
    canvas.setPointerCapture(e.pointerId);
    canvas.style.cursor = 'grabbing';
  }, { capture: true });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) {
      // Not while playing: each frame would cost another render of the hidden-vertex test.
      if (e.buttons === 0) canvas.style.cursor = !state.playing && pick(e.clientX, e.clientY) >= 0 ? 'pointer' : '';
      return;
    }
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
    // On the GPU this is the page's share (the cage upload), the product runs in the draw.
    $('drag-time').textContent = `${state.gpu ? 'cage update' : 'Φ·C'} ${timings.drag_updates_ms.at(-1).toFixed(1)} ms`;
  });
  canvas.addEventListener('pointerup', (e) => {
    // The drag's end recomputes the full Φ·C, so rounding never accumulates over drags.
    if (drag) {
      const before = drag.before;
      drag = null; controls.enabled = true; canvas.style.cursor = 'pointer';
      updateRecon(); record(before);
      return;
    }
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
    // Number fields and menus keep their keys; a focused checkbox or slider keeps space and the
    // arrows (its own), the rest still works there.
    const field = e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement;
    if (field && !['checkbox', 'range'].includes(e.target.type)) return;
    const mod = e.ctrlKey || e.metaKey;
    if (mod && e.code === 'KeyZ') { e.preventDefault(); if (drag) return; if (e.shiftKey) redo(); else undo(); return; }
    if (mod && e.code === 'KeyY') { e.preventDefault(); if (!drag) redo(); return; }
    if (mod || e.altKey) return;
    if (!field && e.code === 'Space') { e.preventDefault(); setPlaying(!state.playing); }
    if (!field && e.code === 'ArrowRight') setFrame(state.frame + 1);
    if (!field && e.code === 'ArrowLeft') setFrame(state.frame - 1);
    if (e.code === 'KeyC') { $('show-cage').checked = !$('show-cage').checked; showCage(); }
    if (e.code === 'KeyF' || e.code === 'Home') frameView();
  });
  controls.addEventListener('change', () => { depthDirty = true; });
  $('reset-view').addEventListener('click', () => frameView());
  $('undo').addEventListener('click', () => undo());
  $('redo').addEventListener('click', () => redo());
  $('mode-side').addEventListener('click', () => { state.side = true; layout(); frameView(); depthDirty = true; });
  $('mode-overlay').addEventListener('click', () => { state.side = false; layout(); frameView(); depthDirty = true; });
  function showCage() {
    for (const o of cageParts) o.visible = $('show-cage').checked;
  }
  $('show-cage').addEventListener('change', showCage);
  $('up').textContent = `up: ${state.up}`;
  $('up').addEventListener('click', () => { state.up = state.up === 'y' ? 'z' : 'y'; $('up').textContent = `up: ${state.up}`; frameView(); });
  $('error').checked = state.error;
  // Without input frames: no input to show beside or over, no error to colour by; say why.
  if (!meta.has_frames) {
    const why = `needs the input frames: ${meta.frames_note ?? 'start with --frames'}`;
    for (const id of ['error', 'mode-side', 'mode-overlay']) { $(id).disabled = true; $(id).title = why; }
    $('error-label').title = why; $('error-label').classList.add('off');
    $('no-frames').textContent = `No input frames: ${meta.frames_note ?? 'start with --frames'}. Input display and error colours are off.`;
    $('no-frames').style.display = '';
  }
  $('error').addEventListener('change', () => { state.error = $('error').checked; colourBar(); colourRecon(); });
  $('error-max').addEventListener('change', () => { state.errorMax = +$('error-max').value; colourBar(); colourRecon(); drawStrip(); });
  function colourBar() {
    $('colour-bar').style.display = state.error ? '' : 'none';
    $('bar-gradient').style.background = rampGradient();
    $('bar-mid').textContent = `${(state.errorMax / 2).toPrecision(2)}`;
    $('bar-max').textContent = `${state.errorMax} % of diagonal`;
  }
  $('reset-frame').addEventListener('click', () => {
    const s = state.frame * m * 3, before = cages.slice();
    cages.set(cagesOrig.subarray(s, s + m * 3), s);
    record(before);
  });
  $('reset-all').addEventListener('click', () => { const before = cages.slice(); cages.set(cagesOrig); record(before); });
  $('range-a').max = $('range-b').max = String(F - 1);
  $('propagate').addEventListener('click', () => {
    const a = Math.round(+$('range-a').value), b = Math.round(+$('range-b').value), k = state.frame;
    if (!(0 <= a && a <= k && k <= b && b < F)) {
      status(`the range ${a}..${b} must hold the current frame ${k} and lie in 0..${F - 1}`, 'err');
      return;
    }
    const before = cages.slice();
    const written = propagate(cages, cagesOrig, m, k, a, b);
    record(before);
    status(`edit of frame ${k} propagated to ${written} frames (${a}..${b}, smoothstep falloff)`, 'ok');
  });
  $('save').addEventListener('click', async () => {
    status('saving…');
    const posted = cages.slice();
    try {
      const r = await fetchOk('/api/save', { method: 'POST', body: cages, headers: { 'Content-Type': 'application/octet-stream', 'X-Cager-Token': TOKEN } });
      const j = await r.json();
      savedCages = posted;
      window.cagerTest.lastSave = j;
      const v = j.changed_cage_vertices === 1 ? '1 cage vertex' : `${j.changed_cage_vertices} cage vertices`;
      status(`saved ${j.path} (${v} in ${j.changed_frames} frame${j.changed_frames === 1 ? '' : 's'})`, 'ok');
    } catch (e) {
      window.cagerTest.lastSave = { error: String(e) };
      status(String(e), 'err');
    }
  });

  // --- blending key frames --------------------------------------------------------------------
  /** Rebuilds one row per key: the first shows its derived weight, the others a slider each. */
  function blendRows() {
    const box = $('blend-sliders');
    box.textContent = '';
    blend.keys.forEach((key, i) => {
      const row = document.createElement('div');
      row.className = 'blend-row';
      const label = document.createElement('span');
      label.id = `blend-w${i}`;
      row.append(label);
      if (i > 0) {
        const s = document.createElement('input');
        Object.assign(s, { type: 'range', min: '-0.5', max: '1.5', step: '0.01', id: `blend-s${i}`, title: `weight of frame ${key} (negative, or past 1: extrapolation)` });
        s.value = String(blend.sliders[i - 1]);
        s.addEventListener('input', () => { blend.sliders[i - 1] = +s.value; blendLabels(); requestBlend(); });
        row.append(s);
      }
      box.append(row);
    });
    blendLabels();
  }
  function blendLabels() {
    weightsOf(blend.sliders).forEach((w, i) => { $(`blend-w${i}`).textContent = `frame ${blend.keys[i]}: ${w.toFixed(2)}`; });
  }
  /** Reads the keys field; on a change of keys, evenly weighted sliders. False (and says why) if invalid. */
  function readKeys() {
    let keys;
    try { keys = parseKeys($('blend-keys').value, F); } catch (e) { status(e.message, 'err'); return false; }
    if (keys.join() !== blend.keys.join()) {
      blend.keys = keys;
      blend.sliders = keys.slice(1).map(() => 1 / keys.length);
      blendRows();
    }
    return true;
  }
  /**
   * Asks the server for the pose of the current keys, weights and method (the key cages as
   * edited here). One request at a time: changes meanwhile send one more, with the latest values.
   */
  async function requestBlend() {
    if (!blend.on) return;
    if (blend.inflight) { blend.again = true; return; }
    blend.inflight = true; blend.again = false;
    const method = $('blend-method').value, weights = weightsOf(blend.sliders), keys = blend.keys.slice();
    const t0 = performance.now();
    try {
      const body = blendBody(BLEND_METHODS[method], weights, keys.map((k) => cageOf(k)));
      const r = await fetchOk('/api/blend', { method: 'POST', body, headers: { 'Content-Type': 'application/octet-stream', 'X-Cager-Token': TOKEN } });
      const j = await r.json();
      const t1 = performance.now();
      if (blend.on) {
        blend.cage = Float32Array.from(j.cage);
        blend.last = { method, keys, weights, cage: j.cage, iterations: j.iterations, energy: j.energy, solve_ms: j.solve_ms, setup_ms: j.setup_ms, cached: j.cached };
        updateRecon();
        // The loop below completes the timing once this pose is drawn.
        blend.drawn = { t0, reply_ms: t1 - t0, server_ms: j.solve_ms + j.setup_ms, info: blend.last };
        const e = j.energy ? `, E ${j.energy[1].toPrecision(3)}, ${j.iterations} iterations` : '';
        $('blend-info').textContent = `${method}${e}: server ${(j.solve_ms + j.setup_ms).toFixed(1)} ms${j.cached ? '' : ` (setup ${j.setup_ms.toFixed(1)} ms)`}, reply ${(t1 - t0).toFixed(1)} ms`;
      }
    } catch (e) {
      status(String(e), 'err');
    } finally {
      blend.inflight = false;
      if (blend.again) requestBlend();
    }
  }
  function setBlend(on) {
    if (on && !readKeys()) { $('blend-on').checked = false; return; }
    blend.on = on;
    $('blend-on').checked = on;
    if (on) { setPlaying(false); requestBlend(); } else { blend.cage = null; blend.last = null; updateRecon(); colourRecon(); $('blend-info').textContent = ''; }
    $('blend-store').disabled = !on;
    layout();
  }
  $('blend-keys').value = `0, ${Math.floor(F / 2)}`;
  readKeys();
  $('blend-store').disabled = true;
  $('blend-on').addEventListener('change', () => setBlend($('blend-on').checked));
  $('blend-keys').addEventListener('change', () => { if (readKeys()) requestBlend(); });
  $('blend-method').addEventListener('change', () => requestBlend());
  $('blend-store').addEventListener('click', () => {
    if (!blend.cage) return;
    const before = cages.slice(), k = state.frame;
    cages.set(blend.cage, k * m * 3);
    record(before);
    status(`blended pose (${blend.last.method}, frames ${blend.last.keys.join(', ')}, weights ${blend.last.weights.map((w) => w.toFixed(2)).join(', ')}) stored in frame ${k}: Save writes it`, 'ok');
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
    depthDirty = true;
    drawStrip();
  }
  window.addEventListener('resize', resize);

  // --- loop --------------------------------------------------------------------------------
  let last = performance.now();
  const blendPixel = new Uint8Array(4);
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
    if (blend.drawn) {
      // Request sent to this pose drawn (the draw is queued to the GPU; one pixel read waits for it).
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, blendPixel);
      const d = blend.drawn;
      timings.blend_updates.push({ method: d.info.method, cached: d.info.cached, server_ms: d.server_ms, reply_ms: d.reply_ms, drawn_ms: performance.now() - d.t0 });
      blend.drawn = null;
    }
    placeLabels();
  });

  $('range-a').value = '0';
  $('range-b').value = String(Math.min(F - 1, 10));
  setGpu(state.gpu);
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
    /** The blend: on, keys, slider weights, and the last pose the server sent (method, keys, weights, cage). */
    blend: () => ({ on: blend.on, keys: blend.keys, weights: weightsOf(blend.sliders), busy: blend.inflight || blend.again || Boolean(blend.drawn), last: blend.last }),
    /** The reconstruction's positions shown (Φ·C in JavaScript), n × 3 flat. */
    reconPositions: () => Array.from(reconPos),
    setFrame: (k) => { setPlaying(false); setFrame(k); },
    screenOf: (j) => screenOf(j),
    screenPositions: () => Array.from({ length: m }, (_, j) => screenOf(j)),
    cageVertex: (k, j) => Array.from(cages.subarray((k * m + j) * 3, (k * m + j) * 3 + 3)),
    selection: () => [...state.selection],
    hidden: (j) => hidden(j),
    gpu: () => state.gpu,
    /** Switches Φ·C between JavaScript (false) and the vertex shader (true); returns the mode. */
    setGpu: (on) => { setGpu(on); updateRecon(); return state.gpu; },
    /**
     * The reconstruction's distance image in JavaScript and on the GPU, compared: pixels each
     * covers, pixels only one covers, and the 99th percentile and max of |difference| over both
     * (fraction of the diagonal); the displayed mesh's pixels in each and their mean RGB. Leaves
     * the mode as it was.
     */
    compareModes: () => {
      const was = state.gpu, images = [], drawn = [], means = [];
      const gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
      const rgba = new Uint8Array(4 * w * h), bg = scene.background.clone().convertLinearToSRGB();
      for (const on of [false, true]) {
        setGpu(on); updateRecon();
        // Pixels of the displayed reconstruction (the rest hidden) that are not background.
        const others = [input, ...cageParts], vis = others.map((o) => o.visible);
        others.forEach((o) => { o.visible = false; });
        renderer.render(scene, camera);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, rgba);
        others.forEach((o, i) => { o.visible = vis[i]; });
        let count = 0;
        const mean = [0, 0, 0];
        for (let p = 0; p < rgba.length; p += 4) {
          if (Math.abs(rgba[p] - 255 * bg.r) + Math.abs(rgba[p + 1] - 255 * bg.g) + Math.abs(rgba[p + 2] - 255 * bg.b) > 12) {
            count++;
            for (let c = 0; c < 3; c++) mean[c] += rgba[p + c];
          }
        }
        drawn.push(count);
        means.push(mean.map((x) => x / Math.max(1, count)));
        renderDepth();
        const buf = new Float32Array(4 * depthTarget.width * depthTarget.height);
        renderer.readRenderTargetPixels(depthTarget, 0, 0, depthTarget.width, depthTarget.height, buf);
        images.push(buf);
      }
      setGpu(was); updateRecon();
      const [a, b] = images, diffs = [];
      let onlyOne = 0, cpuPixels = 0, gpuPixels = 0;
      for (let p = 0; p < a.length; p += 4) {
        const ca = a[p + 3] > 0.5, cb = b[p + 3] > 0.5;
        cpuPixels += ca; gpuPixels += cb;
        if (ca !== cb) onlyOne++;
        else if (ca) diffs.push(Math.abs(a[p] - b[p]) / meta.diagonal);
      }
      diffs.sort((x, y) => x - y);
      return { cpuPixels, gpuPixels, onlyOne, cpuDrawn: drawn[0], gpuDrawn: drawn[1], cpuMean: means[0], gpuMean: means[1], p99: diffs[Math.floor(0.99 * (diffs.length - 1))] ?? 0, max: diffs.at(-1) ?? 0 };
    },
    benchScale: (nb, mb, reps) => benchScale(renderer, nb, mb, reps),
    /** Resolves when the frames queued for re-measuring are done. */
    settle: () => measureQueue,
    unsaved: () => unsaved(),
    history: () => ({ undo: history.undo.length, redo: history.redo.length }),
    frameRms: () => Array.from(frameRms),
    pointColour: (j) => Array.from(pointGeom.getAttribute('color').array.subarray(3 * j, 3 * j + 3)),
    cageShown: () => cagePoints.visible,
    cameraPosition: () => camera.position.toArray(),
    /** RGBA of the page's WebGL canvas at CSS pixel (x, y) of the viewport. */
    pixel: (x, y) => {
      const r = canvas.getBoundingClientRect(), c = document.createElement('canvas');
      c.width = c.height = 1;
      const g = c.getContext('2d');
      const dpr = canvas.width / r.width;
      g.drawImage(canvas, Math.floor((x - r.left) * dpr), Math.floor((y - r.top) * dpr), 1, 1, 0, 0, 1, 1);
      return Array.from(g.getImageData(0, 0, 1, 1).data);
    },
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

/** The WebGL renderer's name (the unmasked one where the browser gives it). */
function glName(gl) {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
}

/**
 * Milliseconds per frame of Φ·C for a synthetic mesh (a grid of about nb vertices, a random Φ
 * with rows summing to 1, a random cage of mb vertices), drawn and waited for (one pixel read
 * back): the draw alone (nothing changed); in JavaScript, full product and a one-vertex drag
 * (incremental), with normals; in the vertex shader (the first frame, with Φ's upload and the
 * compile, apart). Also the WebGL renderer's name.
 */
function benchScale(renderer, nb, mb, reps) {
  const side = Math.ceil(Math.sqrt(nb)), n = side * side;
  const faces = [];
  for (let y = 0; y + 1 < side; y++) {
    for (let x = 0; x + 1 < side; x++) {
      const i = y * side + x;
      faces.push([i, i + 1, i + side], [i + 1, i + side + 1, i + side]);
    }
  }
  // A unit square of cage vertices on a grid, and rows of Φ that are dense but peak at the cage
  // vertices near each mesh vertex, so that Φ·C is a smooth sheet (one layer of fragments, like
  // a mesh seen from outside) and the product costs n × m like any Φ.
  const cs = Math.ceil(Math.sqrt(mb)), cage = new Float32Array(3 * mb), phi = new Float32Array(n * mb);
  for (let j = 0; j < mb; j++) { cage[3 * j] = (j % cs) / (cs - 1) - 0.5; cage[3 * j + 1] = Math.floor(j / cs) / (cs - 1) - 0.5; }
  const s2 = 1 / (cs - 1) ** 2;
  for (let i = 0; i < n; i++) {
    const x = (i % side) / (side - 1) - 0.5, y = Math.floor(i / side) / (side - 1) - 0.5;
    let sum = 0;
    for (let j = 0; j < mb; j++) {
      const w = Math.exp(-((x - cage[3 * j]) ** 2 + (y - cage[3 * j + 1]) ** 2) / s2) + 1e-6;
      phi[i * mb + j] = w; sum += w;
    }
    for (let j = 0; j < mb; j++) phi[i * mb + j] /= sum;
  }
  const geom = meshGeometry(n, faces);
  geom.setAttribute('cagerInput', new THREE.BufferAttribute(new Float32Array(3 * n), 3));
  const mat = () => new THREE.MeshStandardMaterial({ vertexColors: true, side: THREE.DoubleSide });
  const tex = phiTexture(phi, n, mb, renderer.capabilities.maxTextureSize);
  if (!tex) return { n, m: mb, error: 'Φ does not fit in a texture' };
  const uniforms = deformUniforms(tex);
  const mesh = new THREE.Mesh(geom, mat());
  mesh.frustumCulled = false;
  const scene = new THREE.Scene();
  scene.add(mesh, new THREE.HemisphereLight(0xffffff, 0x303040, 2));
  const camera = new THREE.PerspectiveCamera(35, 1.6, 0.01, 100);
  camera.position.set(0.2, -0.3, 1.8);
  camera.lookAt(0, 0, 0);
  const gl = renderer.getContext(), px = new Uint8Array(4);
  const draw = () => { renderer.render(scene, camera); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); };
  const time = (f) => { const t0 = performance.now(); for (let r = 0; r < reps; r++) f(r); return (performance.now() - t0) / reps; };
  const pos = geom.getAttribute('position');
  const full = () => { cage[0] += 1e-4; applyCage(phi, n, mb, cage, pos.array); pos.needsUpdate = true; geom.computeVertexNormals(); draw(); };
  full();
  const drawOnly = time(draw);
  const cpuFrame = time(full);
  const base = pos.array.slice(), delta = new Float32Array([1e-4, 0, 0]);
  const cpuDrag = time(() => { applyCageDelta(phi, n, mb, base, [7], delta, pos.array); pos.needsUpdate = true; geom.computeVertexNormals(); draw(); });
  mesh.material = deformStandard(mat(), uniforms, RAMP);
  let t0 = performance.now();
  setCage(uniforms, cage); draw();
  const gpuFirst = performance.now() - t0;
  const gpuFrame = time(() => { cage[0] += 1e-4; setCage(uniforms, cage); draw(); });
  t0 = performance.now();
  geom.dispose(); tex.texture.dispose(); uniforms.cagerCage.value.dispose(); mesh.material.dispose();
  return { n, m: mb, draw_ms: drawOnly, js_frame_ms: cpuFrame, js_drag_ms: cpuDrag, gpu_frame_ms: gpuFrame, gpu_first_ms: gpuFirst, phi_mb: (4 * n * mb) / 1e6, webgl: glName(gl) };
}

main().catch((e) => {
  console.error(e);
  const s = document.getElementById('status');
  if (s) { s.textContent = String(e); s.className = 'err'; }
  window.cagerTest = { ready: false, error: String(e) };
});
