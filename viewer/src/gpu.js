// Φ·C in the vertex shader: Φ (n × m, or its top-K column/weight pairs) lives in a float
// texture, the cage (m × 3) in another, and each vertex sums its row of Φ times the cage, so a frame or a drag uploads m texels, not n
// positions, and the page does no n × m work.
import * as THREE from 'three';

/**
 * Φ as an RGBA float texture: texel t = i·⌈m/4⌉ + q holds Φ[i, 4q..4q+3] (0 past m), the texels
 * in rows of `width`. Returns null when it does not fit in maxSize × maxSize.
 *   phi  Float32Array n*m, row-major
 */
export function phiTexture(phi, n, m, maxSize) {
  if (phi.k) return sparseTexture(phi, n, m, maxSize);
  const m4 = Math.ceil(m / 4), texels = n * m4;
  const width = Math.max(1, Math.min(maxSize, texels)), height = Math.ceil(texels / width);
  if (height > maxSize || 4 * m4 > maxSize) return null;
  const data = new Float32Array(width * height * 4);
  if (m === 4 * m4) data.set(phi);
  else for (let i = 0; i < n; i++) data.set(phi.subarray(i * m, (i + 1) * m), 4 * m4 * i);
  const texture = new THREE.DataTexture(data, width, height, THREE.RGBAFormat, THREE.FloatType);
  texture.needsUpdate = true;
  return { texture, width, m4, pairs: 0 };
}

/**
 * A top-K Φ ({k, cols, w}) as an RGBA float texture: texel t = i·⌈k/2⌉ + q holds (column,
 * weight, column, weight) of row i's entries 2q and 2q+1 (weight 0 past k). Null when it does
 * not fit in maxSize × maxSize.
 */
function sparseTexture(phi, n, m, maxSize) {
  const pairs = Math.ceil(phi.k / 2), texels = n * pairs, m4 = Math.ceil(m / 4);
  const width = Math.max(1, Math.min(maxSize, texels)), height = Math.ceil(texels / width);
  if (height > maxSize || 4 * m4 > maxSize) return null;
  const data = new Float32Array(width * height * 4);
  for (let i = 0; i < n; i++) {
    for (let e = 0; e < phi.k; e++) {
      const at = 4 * i * pairs + 2 * e;
      data[at] = phi.cols[i * phi.k + e];
      data[at + 1] = phi.w[i * phi.k + e];
    }
  }
  const texture = new THREE.DataTexture(data, width, height, THREE.RGBAFormat, THREE.FloatType);
  texture.needsUpdate = true;
  return { texture, width, m4, pairs };
}

/** The uniforms the shaders share: Φ, the cage (m texels, padded to 4·⌈m/4⌉) and the error display. */
export function deformUniforms(phiTex) {
  const cage = new THREE.DataTexture(new Float32Array(16 * phiTex.m4), 4 * phiTex.m4, 1, THREE.RGBAFormat, THREE.FloatType);
  cage.needsUpdate = true;
  return {
    cagerPhi: { value: phiTex.texture },
    cagerCage: { value: cage },
    cagerPhiWidth: { value: phiTex.width },
    cagerM4: { value: phiTex.m4 },
    cagerPairs: { value: phiTex.pairs },
    cagerError: { value: false },
    cagerErrorScale: { value: 1 },
    cagerPlain: { value: new THREE.Color() },
  };
}

/** Puts cage (Float32Array m*3) into the cage texture of `uniforms`. */
export function setCage(uniforms, cage) {
  const tex = uniforms.cagerCage.value, data = tex.image.data;
  for (let j = 0; 3 * j < cage.length; j++) {
    data[4 * j] = cage[3 * j]; data[4 * j + 1] = cage[3 * j + 1]; data[4 * j + 2] = cage[3 * j + 2];
  }
  tex.needsUpdate = true;
}

const DEFORM_GLSL = /* glsl */ `
uniform highp sampler2D cagerPhi;
uniform highp sampler2D cagerCage;
uniform int cagerPhiWidth;
uniform int cagerM4;
uniform int cagerPairs;
vec3 cagerPosition() {
  vec3 p = vec3(0.0);
  if (cagerPairs > 0) {
    int s = gl_VertexID * cagerPairs;
    for (int q = 0; q < cagerPairs; q++) {
      vec4 e = texelFetch(cagerPhi, ivec2((s + q) % cagerPhiWidth, (s + q) / cagerPhiWidth), 0);
      p += e.y * texelFetch(cagerCage, ivec2(int(e.x), 0), 0).xyz;
      p += e.w * texelFetch(cagerCage, ivec2(int(e.z), 0), 0).xyz;
    }
    return p;
  }
  int t = gl_VertexID * cagerM4;
  for (int q = 0; q < cagerM4; q++) {
    vec4 w = texelFetch(cagerPhi, ivec2((t + q) % cagerPhiWidth, (t + q) / cagerPhiWidth), 0);
    int j = 4 * q;
    p += w.x * texelFetch(cagerCage, ivec2(j, 0), 0).xyz;
    p += w.y * texelFetch(cagerCage, ivec2(j + 1, 0), 0).xyz;
    p += w.z * texelFetch(cagerCage, ivec2(j + 2, 0), 0).xyz;
    p += w.w * texelFetch(cagerCage, ivec2(j + 3, 0), 0).xyz;
  }
  return p;
}
`;

/**
 * Makes a MeshStandardMaterial place each vertex at Φ·C (flat shaded: normals come from the
 * screen-space derivatives, there being no per-vertex normal to update) and colour it by its
 * distance to attribute `cagerInput` when uniform cagerError is set. `rampStops`: [r, g, b],
 * at least 2, evenly spaced.
 */
export function deformStandard(material, uniforms, rampStops) {
  const stops = rampStops.map(([r, g, b]) => `vec3(${r}, ${g}, ${b})`);
  const last = stops.length - 1;
  material.flatShading = true;
  material.onBeforeCompile = (shader) => {
    Object.assign(shader.uniforms, uniforms);
    shader.vertexShader = `${DEFORM_GLSL}
uniform bool cagerError;
uniform float cagerErrorScale;
uniform vec3 cagerPlain;
attribute vec3 cagerInput;
vec3 cagerRamp(float x) {
  const vec3 stops[${stops.length}] = vec3[](${stops.join(', ')});
  x = clamp(x, 0.0, 1.0) * ${last}.0;
  int i = min(int(x), ${last - 1});
  return mix(stops[i], stops[i + 1], x - float(i));
}
${shader.vertexShader}`.replace('#include <begin_vertex>', `#include <begin_vertex>
  transformed = cagerPosition();
  vColor.rgb = cagerError ? cagerRamp(length(transformed - cagerInput) * cagerErrorScale) : cagerPlain;`);
  };
  material.customProgramCacheKey = () => 'cager-deform';
  return material;
}

/** The distance-to-camera shader of the hidden-vertex test, with positions Φ·C when `uniforms`. */
export function distanceMaterial(uniforms) {
  const place = uniforms ? 'vec3 p = cagerPosition();' : 'vec3 p = position;';
  return new THREE.ShaderMaterial({
    side: THREE.DoubleSide,
    uniforms: uniforms ?? {},
    vertexShader: `${uniforms ? DEFORM_GLSL : ''}
varying float vDist;
void main() { ${place} vec4 mv = modelViewMatrix * vec4(p, 1.0); vDist = -mv.z; gl_Position = projectionMatrix * mv; }`,
    fragmentShader: 'varying float vDist; void main() { gl_FragColor = vec4(vDist, 0.0, 0.0, 1.0); }',
  });
}
