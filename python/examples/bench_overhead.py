"""Python overhead of cager.fit against the Rust API on the same fit (crane, 175 frames, the
252-vertex nested cage): `cager fit --json` reports the library's own time (pipeline::fit_to_file,
reading the frames included), cager.fit is timed around the call. Runs alternate, medians.

    python3 python/examples/bench_overhead.py [path/to/cager] [runs]
"""

import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cager

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT.parent / "shared" / "data"
FRAMES = DATA / "sequences" / "crane"
CAGE = DATA / "cages" / "crane_f0_nestedcage_500.obj"


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "target" / "debug" / "cager")
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    rust, rust_wall, py, py_inner = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "crane.cager"
        for _ in range(runs):
            t0 = time.perf_counter()
            res = subprocess.run([binary, "fit", "--frames", str(FRAMES), "--cage", str(CAGE), "-o", str(out), "--json"],
                                 check=True, capture_output=True, text=True)
            rust_wall.append(time.perf_counter() - t0)
            rust.append(json.loads(res.stdout)["times"]["total"])
            t0 = time.perf_counter()
            fit = cager.fit(FRAMES, CAGE)
            cages = fit.cages  # the result as a NumPy array is part of the call's cost
            py.append(time.perf_counter() - t0)
            py_inner.append(fit.summary["times"]["total"])
        same = (cager.read(out).cages == cages.astype("float32")).all()
    r, p = statistics.median(rust), statistics.median(py)
    print(f"| Rust API (fit_to_file, CLI --json times.total) | {r:.3f} s |")
    print(f"| CLI process wall | {statistics.median(rust_wall):.3f} s |")
    print(f"| cager.fit + .cages wall (Python) | {p:.3f} s |")
    print(f"| library time inside cager.fit | {statistics.median(py_inner):.3f} s |")
    print(f"| overhead | {100 * (p - r) / r:+.1f} % |")
    print(f"cages equal to the CLI's: {bool(same)}")


if __name__ == "__main__":
    main()
