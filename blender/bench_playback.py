"""Playback cost of the add-on per frame on crane (10002 vertices, 252-vertex cage, 175 frames):
fits (or reads) crane.cager, imports it headless and times scene.frame_set over every frame.

    python3 blender/bench_playback.py [crane.cager]
    python3 blender/bench_playback.py --subdivide 4 --frames 60 [crane160k.cager]

--subdivide S splits every triangle of every crane frame into S² (each edge into S), which keeps
the capture's motion and its cage (S = 3: 90002 vertices, S = 4: 160002) for the cost at scale.
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

import bpy
import numpy as np

import cager

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
sys.path.insert(0, str(ROOT / "blender"))
import cager_blender  # noqa: E402


def subdivision(faces, n, s):
    """Each edge of the triangles (faces #F by 3, n vertices) cut into s: (idx #N by 3 vertex
    indices, w #N by 3 barycentric weights, faces #F·s² by 3); new vertex i = Σ w[i, j] v[idx[i, j]]."""
    ids = {}
    idx, w = [], []

    def vertex(tri, a, b, c, i, j):
        k = s - i - j
        parts = sorted((v, t) for v, t in ((a, i), (b, j), (c, k)) if t > 0)
        key = tuple(parts) if len(parts) < 3 else (tri, i, j)
        if key not in ids:
            ids[key] = len(idx)
            vs = [v for v, _ in parts] + [parts[0][0]] * (3 - len(parts))
            ws = [t / s for _, t in parts] + [0.0] * (3 - len(parts))
            idx.append(vs)
            w.append(ws)
        return ids[key]

    for a in range(n):  # original vertices first, in order
        vertex(-1, a, a, a, s, 0)
    out = []
    for tri, (a, b, c) in enumerate(faces):
        grid = {(i, j): vertex(tri, a, b, c, i, j) for i in range(s + 1) for j in range(s + 1 - i)}
        for i in range(s):
            for j in range(s - i):
                out.append((grid[i, j], grid[i + 1, j], grid[i, j + 1]))
                if i + j < s - 1:
                    out.append((grid[i + 1, j], grid[i + 1, j + 1], grid[i, j + 1]))
    return np.array(idx), np.array(w), np.array(out)


def fit_subdivided(path, s, count):
    frames, faces = cager.read_frames(DATA / "sequences" / "crane")
    frames = frames[:count]
    idx, w, fine = subdivision(faces, frames.shape[1], s)
    fine_frames = np.einsum("fnjd,nj->fnd", frames[:, idx], w)
    cage_v, cage_f = cager.read_frames([DATA / "cages" / "crane_f0_nestedcage_500.obj"])
    cager.fit(fine_frames, (cage_v[0], cage_f), faces=fine).save(path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("path", nargs="?")
    ap.add_argument("--subdivide", type=int, default=1)
    ap.add_argument("--frames", type=int, default=175)
    args = ap.parse_args()
    default = "/tmp/crane_bench.cager" if args.subdivide == 1 else f"/tmp/crane_bench_s{args.subdivide}.cager"
    path = Path(args.path or default)
    if not path.exists():
        if args.subdivide == 1:
            cager.fit(DATA / "sequences" / "crane", DATA / "cages" / "crane_f0_nestedcage_500.obj").save(path)
        else:
            fit_subdivided(path, args.subdivide, args.frames)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    cager_blender.register()
    mesh, cage = cager_blender.import_cager(str(path))
    scene = bpy.context.scene
    frames = list(range(scene.frame_start, scene.frame_end + 1))
    for f in frames[:5]:  # warm-up
        scene.frame_set(f)
    cager_blender.TIMINGS.clear()
    times = []
    for f in frames:
        t0 = time.perf_counter()
        scene.frame_set(f)
        times.append(time.perf_counter() - t0)
    med = statistics.median(times)
    deform = statistics.median(cager_blender.TIMINGS)
    print(f"{len(mesh.data.vertices)} vertices, {len(cage.data.vertices)} cage vertices, {len(frames)} frames")
    print(f"frame_set median {1e3 * med:.2f} ms ({1 / med:.0f} fps), of which Φ·C + mesh update {1e3 * deform:.2f} ms")
    t0 = time.perf_counter()
    cage.data.vertices[0].co.x += 0.01
    bpy.context.view_layer.update()
    print(f"one cage vertex moved → mesh updated in {1e3 * (time.perf_counter() - t0):.2f} ms")


if __name__ == "__main__":
    main()
