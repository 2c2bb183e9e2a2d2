"""Simulation layer: right-hand sides, compiled RK4 kernel, regimes, limit search, jumps."""
