"""Command line ``nes-repro``: one module per subcommand, :func:`main` in :mod:`.main`."""

from nes_repro.cli.main import main

__all__ = ["main"]
