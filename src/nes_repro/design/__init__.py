"""NES design for any unstable structure: theory path, simulated optimum, placement maps, writers."""

from nes_repro.design.optimise import design, design_structure

__all__ = ["design", "design_structure"]
