"""NES design for any unstable structure: optimiser, full-order validation, report writers."""
