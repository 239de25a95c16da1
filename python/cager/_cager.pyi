"""Type stubs of the Rust extension. Shapes in libigl style: ``V  #V by 3 float64``."""

import os
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, "os.PathLike[str]"]
ArrayLike = npt.ArrayLike
F64 = npt.NDArray[np.float64]
I64 = npt.NDArray[np.int64]

class CagerError(Exception):
    """An error of the cager library; the message names the file, the element and what was
    expected."""

def harmonic_coordinates(
    cage_v: ArrayLike, cage_f: ArrayLike, points: ArrayLike, resolution: int = 64
) -> F64:
    """Harmonic coordinates Φ (Joshi et al. 2007), a Laplace solve on a grid of `resolution`
    cells along the cage's longest side.

    cage_v  #CV by 3 float64, cage_f  #CF by 3 integer triangles of a closed cage, points  #P by 3
    float64. Returns phi  #P by #CV float64 (rows sum to 1, phi >= 0; phi @ cage_v == points to
    the grid's accuracy).
    """

def mean_value_coordinates(cage_v: ArrayLike, cage_f: ArrayLike, points: ArrayLike) -> F64:
    """Mean value coordinates Φ (Ju et al. 2005).

    cage_v  #CV by 3 float64, cage_f  #CF by 3 integer triangles, points  #P by 3 float64.
    Returns phi  #P by #CV float64 (rows sum to 1, phi @ cage_v == points).
    """

def select_handles(phi: ArrayLike, k: Optional[int] = None, delta: Optional[float] = None) -> I64:
    """Maxvol rows of phi (#V by #CV): k (default #CV) distinct int64 vertex indices."""

class CageFit:
    """The per-frame solver, precomputed from phi (#V by #CV) and the rest cage.

    Options (as `cager fit`, defaults in default_options()): tau, laplacian, temporal, rows,
    maxvol_delta, rotation_iterations, prior_weight, hard_split.
    """

    def __init__(self, phi: ArrayLike, cage_v: ArrayLike, cage_f: ArrayLike, **options: Any) -> None: ...
    def solve(self, frame: ArrayLike, prev: Optional[ArrayLike] = None) -> F64:
        """frame #V by 3 (prev #CV by 3, default the rest cage) → cage #CV by 3."""
    def solve_block(self, frames: ArrayLike, prev: Optional[ArrayLike] = None) -> F64:
        """frames F by #V by 3 → cages F by #CV by 3 (consecutive frames, one product)."""
    @property
    def handles(self) -> I64: ...
    @property
    def rows(self) -> I64: ...
    @property
    def regularised(self) -> int: ...
    @property
    def spectrum(self) -> Dict[str, Any]: ...

class Fit:
    """A CageR result (from fit() or read())."""

    @property
    def cages(self) -> F64:
        """F by #CV by 3 float64."""
    @property
    def rest_vertices(self) -> F64:
        """#V by 3 float64."""
    @property
    def rest_faces(self) -> I64:
        """#F by 3 int64."""
    @property
    def cage_vertices(self) -> F64:
        """#CV by 3 float64 (the rest cage)."""
    @property
    def cage_faces(self) -> I64:
        """#CF by 3 int64."""
    @property
    def handles(self) -> I64:
        """#CV int64 mesh vertex indices."""
    @property
    def frame_names(self) -> List[str]: ...
    @property
    def params(self) -> Dict[str, Any]: ...
    @property
    def summary(self) -> Dict[str, Any]:
        """As `cager fit --json` prints it (error, per_frame, cond_phi, times, ...)."""
    @property
    def phi(self) -> F64:
        """#V by #CV float64 coordinates of the rest mesh."""
    def reconstruct(self, k: int) -> F64:
        """#V by 3 float64: phi @ cages[k]."""
    def deform(self, cage: ArrayLike) -> F64:
        """#V by 3 float64: phi @ cage, for any cage #CV by 3."""
    def top_k(self, k: int) -> Tuple[I64, F64, Dict[str, Any]]:
        """Φ kept to k coordinates per vertex, refitted to the cages: (cols #V by k, weights
        #V by k, report: bytes, measured gap and bound, % of the diagonal)."""
    def with_cages(self, cages: ArrayLike) -> "Fit":
        """A copy with other cages (F by #CV by 3)."""
    def save(self, path: PathLike) -> None:
        """Writes the .cager file atomically (cages as float32)."""
    def __len__(self) -> int: ...

Frames = Union[ArrayLike, PathLike, Sequence[PathLike]]

def fit(
    frames: Frames,
    cage: Union[PathLike, Tuple[ArrayLike, ArrayLike]],
    faces: Optional[ArrayLike] = None,
    progress: Optional[Callable[[int, int], Any]] = None,
    **options: Any,
) -> Fit:
    """`cager fit` in memory. frames F by #V by 3 float64 or a path (folder, .md2, .pc2/.mdd with
    mesh=, .glb/.gltf) or a list of mesh files; cage a path, (#CV by 3, #CF by 3) or "auto".
    Options: see default_options()."""

def read(path: PathLike) -> Union[Fit, Tuple[F64, I64]]:
    """A .cager file as a Fit; a .cgz file as (frames F by #V by 3 float64, faces #F by 3 int64)."""

def read_frames(
    path: Union[PathLike, Sequence[PathLike]],
    mesh: Optional[PathLike] = None,
    fps: Optional[float] = None,
    animation: Optional[int] = None,
    object: Optional[str] = None,
    prim: Optional[str] = None,
) -> Tuple[F64, I64]:
    """Every frame of an animation: (frames F by #V by 3 float64, faces #F by 3 int64)."""

def generate_cage(
    v: ArrayLike,
    f: ArrayLike,
    vertices: Optional[int] = None,
    offset: Optional[float] = None,
    frames: Optional[ArrayLike] = None,
    full_offset: bool = False,
    max_genus: Optional[int] = None,
    coords: str = "mvc",
    coords_resolution: Optional[int] = None,
) -> Tuple[F64, I64, Dict[str, Any]]:
    """A closed cage around (v #V by 3, f #F by 3): (cage_v #CV by 3, cage_f #CF by 3, quality).
    Candidates are judged with `coords` ('mvc' or 'harmonic'), as fit(coords=...) will use."""

def compress(fit: Union[Fit, PathLike], output: PathLike, frames: Optional[Frames] = None, **options: Any) -> Dict[str, Any]:
    """Writes a .cgz (options: default_compress_options()); returns the report."""

def decompress(path: PathLike, output: Optional[PathLike] = None, format: str = "obj") -> Tuple[F64, I64]:
    """Decodes a .cgz: (frames F by #V by 3 float64, faces #F by 3 int64); optionally writes them."""

def default_options() -> Dict[str, Any]:
    """Every option of fit() with its default (the library's, as `cager fit` has them)."""

def default_compress_options() -> Dict[str, Any]:
    """Every option of compress() with its default."""
