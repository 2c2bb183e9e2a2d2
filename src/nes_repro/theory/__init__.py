"""Theory layer: modal reduction, zeroth-order slow flow, scaling law, one-point predictions."""
