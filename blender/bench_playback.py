"""Playback cost of the add-on per frame on crane (10002 vertices, 252-vertex cage, 175 frames):
fits (or reads) crane.cager, imports it headless and times scene.frame_set over every frame.

    python3 blender/bench_playback.py [crane.cager]
"""

import statistics
import sys
import time
from pathlib import Path

import bpy

import cager

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
sys.path.insert(0, str(ROOT / "blender"))
import cager_blender  # noqa: E402


def main():
    path = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("/tmp/crane_bench.cager")
    if not path.exists():
        cager.fit(DATA / "sequences" / "crane", DATA / "cages" / "crane_f0_nestedcage_500.obj").save(path)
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
