"""The reproduction check: claims registry, measuring functions, report."""
