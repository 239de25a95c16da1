"""cager: cage-based reverse engineering of animated meshes (CageR), NumPy arrays in and out.

Shapes follow libigl: ``V  #V by 3 float64``, ``F  #F by 3 int64``, ``phi  #V by #CV``.

>>> import cager
>>> result = cager.fit("frames/", "cage.obj")          # or an (F, #V, 3) array
>>> result.cages.shape                                  # (F, #CV, 3)
>>> result.summary["error"]["rms"]                      # % of the bounding-box diagonal
>>> result.save("out.cager")
"""

from ._cager import (
    CageFit,
    CagerError,
    Fit,
    __version__,
    compress,
    decompress,
    default_compress_options,
    default_options,
    fit,
    generate_cage,
    harmonic_coordinates,
    mean_value_coordinates,
    read,
    read_frames,
    select_handles,
)

__all__ = [
    "CageFit",
    "CagerError",
    "Fit",
    "__version__",
    "compress",
    "decompress",
    "default_compress_options",
    "default_options",
    "fit",
    "generate_cage",
    "harmonic_coordinates",
    "mean_value_coordinates",
    "read",
    "read_frames",
    "select_handles",
]
