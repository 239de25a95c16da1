// Pure functions of the viewer (no three.js, no DOM): Φ·C, edit propagation, error colours.

/**
 * Φ·C: the mesh a cage gives.
 *   phi   Float32Array n*m, row-major (row i: the coordinates of vertex i), or a top-K Φ
 *         {k, cols: Uint32Array n*k, w: Float32Array n*k} (row i's k columns and weights)
 *   cage  Float32Array m*3 (x y z per cage vertex)
 *   out   Float32Array n*3, overwritten
 */
export function applyCage(phi, n, m, cage, out) {
  if (phi.k) return applySparse(phi, n, cage, out);
  for (let i = 0; i < n; i++) {
    const row = i * m;
    let x = 0, y = 0, z = 0;
    for (let j = 0; j < m; j++) {
      const w = phi[row + j];
      const c = 3 * j;
      x += w * cage[c];
      y += w * cage[c + 1];
      z += w * cage[c + 2];
    }
    out[3 * i] = x;
    out[3 * i + 1] = y;
    out[3 * i + 2] = z;
  }
  return out;
}

/**
 * Φ·C after moving a few cage vertices: out = base + Σ_c Φ[:, cols[c]] · delta[c], exact up to
 * rounding because Φ·C is linear in C. Costs n × cols.length instead of n × m (a drag moves few).
 *   base   Float32Array n*3, Φ·C before the move
 *   cols   cage vertex indices moved
 *   delta  Float32Array cols.length*3, their displacements
 *   out    Float32Array n*3, overwritten (may not alias base)
 */
export function applyCageDelta(phi, n, m, base, cols, delta, out) {
  if (phi.k) return applySparseDelta(phi, n, m, base, cols, delta, out);
  for (let i = 0; i < n; i++) {
    const row = i * m;
    let x = base[3 * i], y = base[3 * i + 1], z = base[3 * i + 2];
    for (let c = 0; c < cols.length; c++) {
      const w = phi[row + cols[c]];
      x += w * delta[3 * c];
      y += w * delta[3 * c + 1];
      z += w * delta[3 * c + 2];
    }
    out[3 * i] = x;
    out[3 * i + 1] = y;
    out[3 * i + 2] = z;
  }
  return out;
}

/** {@link applyCage} for a top-K Φ: n × k multiply-adds. */
function applySparse(phi, n, cage, out) {
  const { k, cols, w } = phi;
  for (let i = 0; i < n; i++) {
    let x = 0, y = 0, z = 0;
    for (let q = i * k; q < (i + 1) * k; q++) {
      const c = 3 * cols[q], wq = w[q];
      x += wq * cage[c];
      y += wq * cage[c + 1];
      z += wq * cage[c + 2];
    }
    out[3 * i] = x;
    out[3 * i + 1] = y;
    out[3 * i + 2] = z;
  }
  return out;
}

/** {@link applyCageDelta} for a top-K Φ: each row's k entries looked up among the moved columns. */
function applySparseDelta(phi, n, m, base, cols, delta, out) {
  const { k, cols: at, w } = phi;
  const slot = new Int32Array(m).fill(-1);
  cols.forEach((j, c) => { slot[j] = c; });
  for (let i = 0; i < n; i++) {
    let x = base[3 * i], y = base[3 * i + 1], z = base[3 * i + 2];
    for (let q = i * k; q < (i + 1) * k; q++) {
      const c = slot[at[q]];
      if (c < 0) continue;
      x += w[q] * delta[3 * c];
      y += w[q] * delta[3 * c + 1];
      z += w[q] * delta[3 * c + 2];
    }
    out[3 * i] = x;
    out[3 * i + 1] = y;
    out[3 * i + 2] = z;
  }
  return out;
}

/**
 * Weight of an edit made on frame k, at frame t, when propagated over frames a..b (a <= k <= b):
 * 1 at k, falling smoothly (smoothstep) to 0 just outside the range, 0 outside it.
 */
export function falloff(t, k, a, b) {
  if (t < a || t > b) return 0;
  if (t === k) return 1;
  const s = t < k ? (t - a + 1) / (k - a + 1) : (b + 1 - t) / (b + 1 - k);
  return s * s * (3 - 2 * s);
}

/**
 * Propagates the edit of frame k to frames a..b: every cage vertex that frame k moves (edited
 * differs from original) is set, in each frame t of the range, to original + falloff · (the
 * displacement at k). Other vertices, and frames outside the range, are left as they are.
 *   edited, original  Float32Array F*m*3; edited is changed in place
 * Returns the number of frames written.
 */
export function propagate(edited, original, m, k, a, b) {
  const base = k * m * 3;
  const moved = [];
  for (let j = 0; j < m; j++) {
    const c = base + 3 * j;
    if (edited[c] !== original[c] || edited[c + 1] !== original[c + 1] || edited[c + 2] !== original[c + 2]) {
      moved.push(j);
    }
  }
  let written = 0;
  for (let t = a; t <= b; t++) {
    if (t === k) continue;
    const w = falloff(t, k, a, b);
    const ft = t * m * 3;
    for (const j of moved) {
      for (let d = 0; d < 3; d++) {
        const delta = edited[base + 3 * j + d] - original[base + 3 * j + d];
        edited[ft + 3 * j + d] = original[ft + 3 * j + d] + w * delta;
      }
    }
    written++;
  }
  return written;
}

/** Per-vertex distance between two n*3 position arrays, in % of `diag`, into `out` (length n). */
export function errorPercent(a, b, n, diag, out) {
  const s = 100 / diag;
  for (let i = 0; i < n; i++) {
    const dx = a[3 * i] - b[3 * i], dy = a[3 * i + 1] - b[3 * i + 1], dz = a[3 * i + 2] - b[3 * i + 2];
    out[i] = Math.sqrt(dx * dx + dy * dy + dz * dz) * s;
  }
  return out;
}

// Viridis (perceptually uniform; the report's colour map too), 9 even samples, sRGB 0..1.
export const RAMP = [
  [68, 1, 84], [71, 44, 122], [59, 81, 139], [44, 113, 142], [33, 144, 141],
  [39, 173, 129], [92, 200, 99], [170, 220, 50], [253, 231, 37],
].map((c) => c.map((x) => x / 255));

/** Colour of value v on a scale 0..max, as [r, g, b] in 0..1 (clamped). */
export function rampColour(v, max) {
  const x = Math.min(Math.max(v / max, 0), 1) * (RAMP.length - 1);
  const i = Math.min(Math.floor(x), RAMP.length - 2);
  const f = x - i;
  const a = RAMP[i], b = RAMP[i + 1];
  return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])];
}

/** CSS linear-gradient of the ramp, for the colour bar. */
export function rampGradient() {
  const stops = RAMP.map((c, i) => {
    const [r, g, b] = c.map((x) => Math.round(255 * x));
    return `rgb(${r},${g},${b}) ${Math.round((100 * i) / (RAMP.length - 1))}%`;
  });
  return `linear-gradient(to right, ${stops.join(', ')})`;
}
