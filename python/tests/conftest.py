"""Shared fixtures: the shared data folder, the `cager` binary, and a small crane fit.

Tests that need data or the binary print `skipping: <reason>` and skip; with CI set, a missing
binary (which `cargo build -p cager-cli` makes) fails instead.
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT.parent / "shared" / "data"
CRANE = DATA / "sequences" / "crane"
CRANE_CAGE = DATA / "cages" / "crane_f0_nestedcage_500.obj"
# Few frames keep the suite quick; two blocks of the pipeline's 16 would need 17.
FRAMES = 6


def skip(reason):
    print(f"skipping: {reason}", file=sys.stderr)
    pytest.skip(reason)


def need(path):
    if not path.exists():
        skip(f"{path} not found")
    return path


@pytest.fixture(scope="session")
def cager_bin():
    """The CLI built by cargo (CAGER_BIN overrides)."""
    env = os.environ.get("CAGER_BIN")
    candidates = [Path(env)] if env else [ROOT / "target" / "debug" / "cager", ROOT / "target" / "release" / "cager"]
    found = next((p for p in candidates if p.exists()), None)
    if found is None and shutil.which("cager"):
        found = Path(shutil.which("cager"))
    if found is None:
        msg = "the cager binary is missing (cargo build -p cager-cli)"
        if os.environ.get("CI"):
            pytest.fail(msg)
        skip(msg)
    return found


@pytest.fixture(scope="session")
def crane_files():
    """The first FRAMES crane frames, as a list of files."""
    need(CRANE)
    files = sorted(CRANE.glob("mesh_*.obj.gz"))[:FRAMES]
    if len(files) < FRAMES:
        skip(f"{CRANE} has fewer than {FRAMES} frames")
    return files


@pytest.fixture(scope="session")
def crane_cage():
    return need(CRANE_CAGE)


def run_cli(cager_bin, *args):
    out = subprocess.run([str(cager_bin), *map(str, args)], capture_output=True, text=True)
    assert out.returncode == 0, f"cager {' '.join(map(str, args))} failed:\n{out.stderr}"
    return out.stdout


@pytest.fixture(scope="session")
def cli_fit(cager_bin, crane_files, crane_cage, tmp_path_factory):
    """`cager fit --json` on the small crane input: (path of the .cager, the JSON summary)."""
    out = tmp_path_factory.mktemp("cli") / "crane.cager"
    stdout = run_cli(cager_bin, "fit", "--frames", *crane_files, "--cage", crane_cage, "-o", out, "--json")
    return out, json.loads(stdout)


@pytest.fixture(scope="session")
def py_fit(crane_files, crane_cage):
    import cager

    return cager.fit([str(f) for f in crane_files], str(crane_cage))
