"""Model layer: primary structures, NES, the paper's wing, structure files (lowest layer)."""
