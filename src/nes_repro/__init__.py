"""nes-repro: replication of Bergeot (2021), JSV 503:116109, and an NES design tool."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("nes-repro")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
