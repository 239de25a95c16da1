// maxvol's swap loop (Goreinov et al. 2010) on B = A A[I]⁻¹ (n × r, row-major f32), resident
// on the GPU: one iteration is three dispatches,
//   sweep         apply the pending rank-1 update B ← B − B[:,j] (B[i,:] − e_jᵀ) / B_ij (row i
//                 set to e_j exactly) and find each workgroup's max |B| with its position;
//   reduce_final  the global max; stop (converged, or the swap cap reached) or record the swap;
//   prep          copy column j and the scaled row i for the next sweep.
// Ties go to the lowest column, then the lowest row (key = column · n + row), as on the CPU.
// After a stop every kernel returns at once, so the host may queue iterations in batches.

struct Params {
    n: u32,
    r: u32,
    limit: f32,  // 1 + delta
    nparts: u32, // workgroups of the sweep
}

// state: [0] key of the max, [1] its |B| (f32 bits), [2] done (0 running, 1 converged,
// 2 swap cap reached), [3] swaps recorded, [4] swap cap, [5] an update is pending.
@group(0) @binding(0) var<uniform> P: Params;
@group(0) @binding(1) var<storage, read_write> B: array<f32>;
@group(0) @binding(2) var<storage, read_write> state: array<u32>;
@group(0) @binding(3) var<storage, read_write> col: array<f32>;
@group(0) @binding(4) var<storage, read_write> rowv: array<f32>;
@group(0) @binding(5) var<storage, read_write> partial: array<vec2<u32>>;
@group(0) @binding(6) var<storage, read_write> history: array<u32>;

const WG: u32 = 256u;

var<workgroup> sval: array<f32, WG>;
var<workgroup> skey: array<u32, WG>;
var<workgroup> wdone: u32;

// Whether (v, k) beats (bv, bk): larger value, then smaller key.
fn better(v: f32, k: u32, bv: f32, bk: u32) -> bool {
    return v > bv || (v == bv && k < bk);
}

fn tree(l: u32) {
    for (var s = WG / 2u; s > 0u; s = s / 2u) {
        if (l < s && better(sval[l + s], skey[l + s], sval[l], skey[l])) {
            sval[l] = sval[l + s];
            skey[l] = skey[l + s];
        }
        workgroupBarrier();
    }
}

@compute @workgroup_size(256)
fn reduce_partial(@builtin(workgroup_id) wg: vec3<u32>, @builtin(local_invocation_id) lid: vec3<u32>) {
    let l = lid.x;
    if (l == 0u) {
        wdone = state[2];
    }
    if (workgroupUniformLoad(&wdone) != 0u) {
        return;
    }
    let pending = state[5] == 1u;
    let key = state[0];
    let pi = key % P.n;
    let pj = key / P.n;
    let total = P.n * P.r;
    let stride = P.nparts * WG;
    var bv = -1.0;
    var bk = 0xffffffffu;
    for (var e = wg.x * WG + l; e < total; e += stride) {
        let q = e / P.r;
        let c = e % P.r;
        var v = B[e];
        if (pending) {
            if (q == pi) {
                v = select(0.0, 1.0, c == pj);
            } else {
                v = v - col[q] * rowv[c];
            }
            B[e] = v;
        }
        let k = c * P.n + q;
        if (better(abs(v), k, bv, bk)) {
            bv = abs(v);
            bk = k;
        }
    }
    sval[l] = bv;
    skey[l] = bk;
    workgroupBarrier();
    tree(l);
    if (l == 0u) {
        partial[wg.x] = vec2<u32>(bitcast<u32>(sval[0]), skey[0]);
    }
}

@compute @workgroup_size(256)
fn reduce_final(@builtin(local_invocation_id) lid: vec3<u32>) {
    let l = lid.x;
    if (l == 0u) {
        wdone = state[2];
    }
    if (workgroupUniformLoad(&wdone) != 0u) {
        return;
    }
    var bv = -1.0;
    var bk = 0xffffffffu;
    for (var g = l; g < P.nparts; g += WG) {
        let p = partial[g];
        let v = bitcast<f32>(p.x);
        if (better(v, p.y, bv, bk)) {
            bv = v;
            bk = p.y;
        }
    }
    sval[l] = bv;
    skey[l] = bk;
    workgroupBarrier();
    tree(l);
    if (l == 0u) {
        state[0] = skey[0];
        state[1] = bitcast<u32>(sval[0]);
        state[5] = 0u;
        if (sval[0] <= P.limit) {
            state[2] = 1u;
        } else if (state[3] >= state[4]) {
            state[2] = 2u;
        } else {
            history[state[3]] = skey[0];
            state[3] = state[3] + 1u;
            state[5] = 1u;
        }
    }
}

@compute @workgroup_size(256)
fn prep(@builtin(global_invocation_id) gid: vec3<u32>) {
    if (state[2] != 0u || state[5] != 1u) {
        return;
    }
    let key = state[0];
    let i = key % P.n;
    let j = key / P.n;
    let q = gid.x;
    if (q < P.n) {
        col[q] = B[q * P.r + j];
    }
    if (q < P.r) {
        let bij = B[i * P.r + j];
        rowv[q] = (B[i * P.r + q] - select(0.0, 1.0, q == j)) / bij;
    }
}
