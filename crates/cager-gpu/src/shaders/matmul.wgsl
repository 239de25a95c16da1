// C = A B in f32, all row-major: A rows × inner, B inner × cols, C rows × cols.
// Workgroups of 16 × 16 threads compute 64 × 64 blocks of C, 4 × 4 per thread, through
// 64 × 16 and 16 × 64 tiles of A and B in workgroup memory.

struct Params {
    rows: u32,
    inner: u32,
    cols: u32,
    _pad: u32,
}

@group(0) @binding(0) var<uniform> P: Params;
@group(0) @binding(1) var<storage, read> A: array<f32>;
@group(0) @binding(2) var<storage, read> B: array<f32>;
@group(0) @binding(3) var<storage, read_write> C: array<f32>;

var<workgroup> As: array<array<f32, 64>, 16>;
var<workgroup> Bs: array<array<f32, 64>, 16>;

@compute @workgroup_size(16, 16)
fn main(@builtin(workgroup_id) wg: vec3<u32>, @builtin(local_invocation_id) lid: vec3<u32>) {
    let row0 = wg.y * 64u;
    let col0 = wg.x * 64u;
    let t = lid.y * 16u + lid.x;
    var acc: array<array<f32, 4>, 4>;
    for (var k0 = 0u; k0 < P.inner; k0 += 16u) {
        for (var l = 0u; l < 4u; l++) {
            let e = t + l * 256u;
            // A tile: 64 rows × 16 inner, read along rows.
            let r = e / 16u;
            let ka = e % 16u;
            var v = 0.0;
            if (row0 + r < P.rows && k0 + ka < P.inner) {
                v = A[(row0 + r) * P.inner + k0 + ka];
            }
            As[ka][r] = v;
            // B tile: 16 inner × 64 cols.
            let kb = e / 64u;
            let c = e % 64u;
            var w = 0.0;
            if (col0 + c < P.cols && k0 + kb < P.inner) {
                w = B[(k0 + kb) * P.cols + col0 + c];
            }
            Bs[kb][c] = w;
        }
        workgroupBarrier();
        for (var k = 0u; k < 16u; k++) {
            var a: array<f32, 4>;
            var b: array<f32, 4>;
            for (var i = 0u; i < 4u; i++) {
                a[i] = As[k][lid.y * 4u + i];
                b[i] = Bs[k][lid.x * 4u + i];
            }
            for (var i = 0u; i < 4u; i++) {
                for (var j = 0u; j < 4u; j++) {
                    acc[i][j] = fma(a[i], b[j], acc[i][j]);
                }
            }
        }
        workgroupBarrier();
    }
    for (var i = 0u; i < 4u; i++) {
        let r = row0 + lid.y * 4u + i;
        if (r >= P.rows) {
            continue;
        }
        for (var j = 0u; j < 4u; j++) {
            let c = col0 + lid.x * 4u + j;
            if (c < P.cols) {
                C[r * P.cols + c] = acc[i][j];
            }
        }
    }
}
