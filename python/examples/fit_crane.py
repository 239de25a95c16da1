"""Fits the crane capture (175 frames, 10002 vertices) with its 252-vertex nested cage and plots
the reconstruction error per frame.

    python3 python/examples/fit_crane.py [--out crane_error.png]

Data: ../shared/data beside the repository (sequences/crane, cages/crane_f0_nestedcage_500.obj).
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

import cager

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=DATA, help="the shared data folder")
    ap.add_argument("--out", type=Path, default=Path("crane_error.png"), help="the plot to write")
    args = ap.parse_args()
    frames = args.data / "sequences" / "crane"
    cage = args.data / "cages" / "crane_f0_nestedcage_500.obj"
    for p in (frames, cage):
        if not p.exists():
            sys.exit(f"{p} not found (see ../shared/data/README.md)")

    t0 = time.perf_counter()
    result = cager.fit(frames, cage, progress=lambda done, total: print(f"\r{done}/{total}", end=""))
    print(f"\rfitted {len(result)} frames in {time.perf_counter() - t0:.2f} s")
    s = result.summary
    print(f"RMS error {s['error']['rms']:.4f} % of the diagonal, max {s['error']['max']:.4f} %")
    rms = np.array([f["rms"] for f in s["per_frame"]])
    worst = int(rms.argmax())
    print(f"worst frame {worst} ({result.frame_names[worst]}): {rms[worst]:.4f} %")

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot (pip install matplotlib)")
        return
    fig, ax = plt.subplots(figsize=(8, 3))
    ax.plot(rms, label="RMS")
    ax.plot([f["max"] for f in s["per_frame"]], label="max", alpha=0.6)
    ax.set_xlabel("frame")
    ax.set_ylabel("% of the bounding-box diagonal")
    ax.set_title(f"crane, {result.cage_vertices.shape[0]}-vertex cage")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
