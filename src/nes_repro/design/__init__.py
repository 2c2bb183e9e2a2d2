"""NES design for any unstable structure: theory path, simulated optimum, placement maps, writers."""

from nes_repro.design.optimise import design, design_structure
from nes_repro.design.options import DesignOptions
from nes_repro.design.result import Design

__all__ = ["Design", "DesignOptions", "design", "design_structure"]
