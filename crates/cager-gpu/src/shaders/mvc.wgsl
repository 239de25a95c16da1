// Mean value coordinates (Ju, Schaefer, Warren 2005) of a tile of points against a closed
// triangle cage, in f32: one invocation per point, a loop over the cage's faces.
//
// Per face, with a_i = CV_i − x: the mean vector of the face's spherical triangle is
// m = Σ_e θ_e n_e over its directed edges (θ_e = atan2(|a_s × a_e|, a_s · a_e), n_e the unit
// normal of c_e = a_s × a_e), and the face's weights are μ_i = (c_jk · m) / det(a_i, a_j, a_k),
// as in coords/mvc.rs: c_e from the cage's edge vector, det = a_s · N_f with a_s the nearest
// vertex. Φ is the normalised sum over faces.
// Limit cases as in cager's coords/mvc.rs: a point within the tolerance of a vertex gets the
// unit vector, of an edge the linear interpolation, of a face its barycentric coordinates; a
// face whose plane contains the point (to rounding) contributes nothing.

struct Params {
    n: u32,      // points in this tile
    m: u32,      // cage vertices
    nf: u32,     // cage faces
    _pad: u32,
    tol2: f32,   // squared distance tolerance of the limit cases
    _p1: f32,
    _p2: f32,
    _p3: f32,
}

@group(0) @binding(0) var<uniform> P: Params;
@group(0) @binding(1) var<storage, read> cv: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> faces: array<vec4<u32>>;
@group(0) @binding(3) var<storage, read> pts: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read_write> phi: array<f32>;

// Below this sine of the angle between the face's plane and the direction to its nearest
// vertex, the point lies in the face's plane to f32 rounding.
const FLAT: f32 = 1e-6;

// Below this sine, a face beside the point (its projection outside the triangle) is dropped:
// the f32 error of its weights, ~ε/sine, would exceed their size, ~sine².
const EDGE_ON: f32 = 1e-3;

// Whether x (the origin of the a's) projects into the triangle along the normal nf.
fn projects_inside(a0: vec3<f32>, a1: vec3<f32>, a2: vec3<f32>, nf: vec3<f32>) -> bool {
    let b0 = dot(cross(a1, a2), nf);
    let b1 = dot(cross(a2, a0), nf);
    let b2 = dot(cross(a0, a1), nf);
    return (b0 >= 0.0 && b1 >= 0.0 && b2 >= 0.0) || (b0 <= 0.0 && b1 <= 0.0 && b2 <= 0.0);
}

// atan(x) for x in [0, 1] (Cephes' atanf: relative error below 2e-7). The built-in atan2 may
// not be used: Vulkan allows it 4096 ulp, and a CPU driver measured here was off by 1e-4.
fn atan01(x: f32) -> f32 {
    var y = 0.0;
    var t = x;
    if (x > 0.41421356) {
        y = 0.78539816;
        t = (x - 1.0) / (x + 1.0);
    }
    let z = t * t;
    return y + ((((8.05374449538e-2 * z - 1.38776856032e-1) * z + 1.99777106478e-1) * z
        - 3.33329491539e-1) * z * t + t);
}

// The angle atan2(s, c) in [0, π] for s >= 0.
fn angle(s: f32, c: f32) -> f32 {
    let ac = abs(c);
    var r = 0.0;
    if (s > ac) {
        r = 1.5707963 - atan01(ac / s);
    } else if (ac > 0.0) {
        r = atan01(s / ac);
    }
    if (c < 0.0) {
        r = 3.1415927 - r;
    }
    return r;
}

// θ_e c_e / |c_e| of the cage edge between vertices s and e (directed s → e), computed from
// its lower-index end as a_lo × (CV_hi − CV_lo) (the edge vector is cage data, so c_e keeps
// its digits for small angles) and negated for the other direction: the two faces of an edge
// get the same term with opposite signs, so Σ_faces m_f = 0 up to the sums' rounding, which
// is what partition of unity and linear precision rest on.
fn edge_term(is: u32, ie: u32, a_s: vec3<f32>, a_e: vec3<f32>) -> vec3<f32> {
    var lo = a_s;
    var hi = a_e;
    var d = cv[ie].xyz - cv[is].xyz;
    var sign = 1.0;
    if (ie < is) {
        lo = a_e;
        hi = a_s;
        d = cv[is].xyz - cv[ie].xyz;
        sign = -1.0;
    }
    let c = cross(lo, d);
    let s = length(c);
    if (s <= 0.0) {
        return vec3<f32>(0.0);
    }
    return (sign * angle(s, dot(lo, hi)) / s) * c;
}

// Squared distance from x (origin of the a's) to the segment between the ends a0 and a1.
fn seg_dist2(a0: vec3<f32>, a1: vec3<f32>) -> vec2<f32> {
    let e = a1 - a0;
    let ee = dot(e, e);
    var t = 0.0;
    if (ee > 0.0) {
        t = clamp(-dot(a0, e) / ee, 0.0, 1.0);
    }
    let d = a0 + t * e;
    return vec2<f32>(dot(d, d), t);
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let p = gid.x;
    if (p >= P.n) {
        return;
    }
    let x = pts[p].xyz;
    let base = p * P.m;

    // 1. On a vertex: the unit vector.
    var best = 3.4e38;
    var bj = 0u;
    for (var j = 0u; j < P.m; j++) {
        let a = cv[j].xyz - x;
        let d2 = dot(a, a);
        phi[base + j] = 0.0;
        if (d2 < best) {
            best = d2;
            bj = j;
        }
    }
    if (best <= P.tol2) {
        phi[base + bj] = 1.0;
        return;
    }

    var total = 0.0;
    for (var f = 0u; f < P.nf; f++) {
        let t = faces[f];
        let a0 = cv[t.x].xyz - x;
        let a1 = cv[t.y].xyz - x;
        let a2 = cv[t.z].xyz - x;
        let l0 = length(a0);
        let l1 = length(a1);
        let l2 = length(a2);
        // det(a0, a1, a2) = a_s · N_f with a_s the nearest vertex and N_f the face's normal.
        let nf = cross(cv[t.y].xyz - cv[t.x].xyz, cv[t.z].xyz - cv[t.x].xyz);
        var a_s = a0;
        var l_s = l0;
        if (l1 < l_s) {
            a_s = a1;
            l_s = l1;
        }
        if (l2 < l_s) {
            a_s = a2;
            l_s = l2;
        }
        let det = dot(a_s, nf);
        let sine = abs(det) / (l_s * length(nf));
        if (sine < EDGE_ON && !projects_inside(a0, a1, a2, nf)) {
            // Seen nearly edge-on from beside the face: its weights are a cancellation of O(1)
            // terms down to O(sine²) that f32 cannot resolve (error ~ε/sine); dropped.
            continue;
        }
        if (sine < FLAT) {
            // In the face's plane: on the face (or one of its edges) gives the limit case,
            // elsewhere the face contributes nothing.
            let n = cross(a1 - a0, a2 - a0);
            let nn = dot(n, n);
            let b0 = dot(cross(a1, a2), n);
            let b1 = dot(cross(a2, a0), n);
            let b2 = dot(cross(a0, a1), n);
            let plane2 = dot(a0, n) * dot(a0, n) / max(nn, 1e-30);
            if (nn > 0.0 && plane2 <= P.tol2 && b0 >= 0.0 && b1 >= 0.0 && b2 >= 0.0) {
                for (var j = 0u; j < P.m; j++) {
                    phi[base + j] = 0.0;
                }
                let s = b0 + b1 + b2;
                phi[base + t.x] = b0 / s;
                phi[base + t.y] = b1 / s;
                phi[base + t.z] = b2 / s;
                return;
            }
            continue;
        }
        // On an edge: the linear interpolation of its ends.
        let e01 = seg_dist2(a0, a1);
        let e12 = seg_dist2(a1, a2);
        let e20 = seg_dist2(a2, a0);
        var on = vec3<u32>(0u, 0u, 0u);
        var tt = -1.0;
        if (e01.x <= P.tol2) {
            on = vec3<u32>(t.x, t.y, 1u);
            tt = e01.y;
        } else if (e12.x <= P.tol2) {
            on = vec3<u32>(t.y, t.z, 1u);
            tt = e12.y;
        } else if (e20.x <= P.tol2) {
            on = vec3<u32>(t.z, t.x, 1u);
            tt = e20.y;
        }
        if (on.z == 1u) {
            for (var j = 0u; j < P.m; j++) {
                phi[base + j] = 0.0;
            }
            phi[base + on.x] = 1.0 - tt;
            phi[base + on.y] = tt;
            return;
        }
        let m01 = edge_term(t.x, t.y, a0, a1);
        let m12 = edge_term(t.y, t.z, a1, a2);
        let m20 = edge_term(t.z, t.x, a2, a0);
        let mv = m01 + m12 + m20;
        let w0 = dot(cross(a1, cv[t.z].xyz - cv[t.y].xyz), mv) / det;
        let w1 = dot(cross(a2, cv[t.x].xyz - cv[t.z].xyz), mv) / det;
        let w2 = dot(cross(a0, cv[t.y].xyz - cv[t.x].xyz), mv) / det;
        phi[base + t.x] += w0;
        phi[base + t.y] += w1;
        phi[base + t.z] += w2;
        total += w0 + w1 + w2;
    }
    let inv = 1.0 / total;
    for (var j = 0u; j < P.m; j++) {
        phi[base + j] *= inv;
    }
}
