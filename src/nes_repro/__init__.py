"""nes-repro: replication of Bergeot (2021), JSV 503:116109, and an NES design tool.

Layers (imports only downward; ``tests/test_layers.py`` enforces it)::

    model -> theory -> simulate -> {pipeline, figures, claims, design} -> cli

The user-facing API is re-exported here and imported on first use, so that
``import nes_repro`` stays cheap (the engine's numba kernels load only when needed)::

    import nes_repro as nr
    wing, nes = nr.wing_primary(), nr.wing_nes(eps=0.005, zeta_h=0.25)
    nr.predict(wing, nes, sigma=0.95).rho_eps_U  # a Prediction: every quantity, or None and why
"""

import hashlib
import importlib
import os
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

try:
    __version__ = version("nes-repro")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0.0.0+unknown"


def _engine_cache_dir() -> str:
    # numba's on-disk cache is keyed on the file of the cached function only, so an edit of
    # the right-hand sides would silently reuse a stale compiled kernel that inlined them.
    # Keying the cache directory on a hash of every compiled source avoids that.
    here = Path(__file__).parent / "simulate"
    h = hashlib.sha256()
    for name in ("rhs.py", "rk4.py", "lanes.py"):
        try:
            h.update((here / name).read_bytes())
        except OSError:
            pass
    root = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(root, "nes-repro", "numba", h.hexdigest()[:16])


os.environ.setdefault("NUMBA_CACHE_DIR", _engine_cache_dir())

#: public name -> module that defines it (imported lazily by :func:`__getattr__`)
_API = {
    "ParameterError": "nes_repro.model.errors",
    "PrimaryStructure": "nes_repro.model.structure",
    "NES": "nes_repro.model.structure",
    "WingParameters": "nes_repro.model.wing",
    "wing_primary": "nes_repro.model.wing",
    "wing_nes": "nes_repro.model.wing",
    "StructureSpec": "nes_repro.model.structure_spec",
    "load_structure": "nes_repro.model.structure_file",
    "structure_from_arrays": "nes_repro.model.structure_arrays",
    "ModalReduction": "nes_repro.theory.reduction",
    "hopf_point": "nes_repro.theory.reduction",
    "reduce_system": "nes_repro.theory.reduction",
    "predict": "nes_repro.theory.predict",
    "LimitSettings": "nes_repro.simulate.limit_search",
    "mitigation_limit": "nes_repro.simulate.limits",
    "simulate": "nes_repro.simulate.integrate",
    "design": "nes_repro.design.optimise",
    "design_structure": "nes_repro.design.optimise",
    "Design": "nes_repro.design.result",
    "DesignOptions": "nes_repro.design.options",
}

__all__ = ["__version__", *_API]


def __getattr__(name: str):
    try:
        module = _API[name]
    except KeyError:
        raise AttributeError(f"module 'nes_repro' has no attribute {name!r}") from None
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)
