// Blending key frames in shape space (no three.js, no DOM): the `/api/blend` request body and
// the weights the sliders give. The server solves the pose on the cage; the page maps it by Φ·C.

/** Method codes of the `/api/blend` body, by name (the page's menu values). */
export const BLEND_METHODS = { linear: 0, rigid: 1, shells: 2 };
/** Key frames a blend may have (the server's MAX_BLEND_KEYS is the upper bound). */
export const BLEND_KEYS = [2, 4];

/**
 * The `/api/blend` body: u32 method, u32 K, K f64 weights, then the K key cages (m × 3 f32
 * each), all little-endian.
 *   method   0 linear, 1 rigid, 2 shells
 *   weights  K numbers summing to 1
 *   keyCages K Float32Array of m*3
 */
export function blendBody(method, weights, keyCages) {
  const K = weights.length, m3 = keyCages[0].length;
  const buf = new ArrayBuffer(8 + 8 * K + 4 * K * m3);
  const view = new DataView(buf);
  view.setUint32(0, method, true);
  view.setUint32(4, K, true);
  weights.forEach((w, k) => view.setFloat64(8 + 8 * k, w, true));
  keyCages.forEach((c, k) => {
    const at = 8 + 8 * K + 4 * k * m3;
    for (let i = 0; i < m3; i++) view.setFloat32(at + 4 * i, c[i], true);
  });
  return buf;
}

/**
 * Weights of K keys from the K − 1 sliders of keys 2..K: the first key takes what is left,
 * w_1 = 1 − Σ_k≥2 w_k, so the weights always sum to 1 (negative ones extrapolate).
 */
export function weightsOf(sliders) {
  return [1 - sliders.reduce((a, b) => a + b, 0), ...sliders];
}

/**
 * Key frames from the text of the keys field ("10, 120"): 2 to 4 distinct frame indices below
 * F, in the order given; throws an Error saying what is wrong.
 */
export function parseKeys(text, F) {
  const parts = text.split(/[\s,;]+/).filter(Boolean);
  const keys = parts.map((p) => {
    if (!/^\d+$/.test(p)) throw new Error(`key frame "${p}" is not a frame number`);
    const k = Number(p);
    if (k >= F) throw new Error(`key frame ${k} does not exist: frames are 0 to ${F - 1}`);
    return k;
  });
  if (keys.length < BLEND_KEYS[0] || keys.length > BLEND_KEYS[1]) {
    throw new Error(`${keys.length} key frames: give ${BLEND_KEYS[0]} to ${BLEND_KEYS[1]}`);
  }
  if (new Set(keys).size !== keys.length) throw new Error(`key frames ${keys.join(', ')} repeat a frame`);
  return keys;
}
