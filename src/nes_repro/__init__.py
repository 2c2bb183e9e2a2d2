"""nes-repro: replication of Bergeot (2021), JSV 503:116109, and an NES design tool."""

import hashlib
import os
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

try:
    __version__ = version("nes-repro")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0.0.0+unknown"


def _engine_cache_dir() -> str:
    # numba's on-disk cache is keyed on the file of the cached function only, so an edit of
    # the right-hand sides in systems.py would silently reuse a stale compiled kernel.
    # Keying the cache directory on a hash of every engine source avoids that.
    here = Path(__file__).parent
    h = hashlib.sha256()
    for name in ("systems.py", "integrate.py"):
        try:
            h.update((here / name).read_bytes())
        except OSError:
            pass
    root = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(root, "nes-repro", "numba", h.hexdigest()[:16])


os.environ.setdefault("NUMBA_CACHE_DIR", _engine_cache_dir())

__all__ = ["__version__"]
