"""netCDF intermediates: an unreadable one is a one-line error naming the file and the fix."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.io import read_dataset, write_dataset


def test_truncated_intermediate_names_file_and_command(tmp_path):
    path = tmp_path / "wing_reduction.nc"
    write_dataset(xr.Dataset({"x": ("i", np.arange(1000.0), {"units": "1", "long_name": "x"})}), path)
    assert float(read_dataset(path).x.sum()) == pytest.approx(499500.0)
    path.write_bytes(path.read_bytes()[:2000])
    with pytest.raises(ParameterError) as info:
        read_dataset(path)
    msg = str(info.value)
    assert "\n" not in msg and str(path) in msg and f"snakemake --cores 2 --force {path}" in msg


def test_not_netcdf(tmp_path):
    path = tmp_path / "x.nc"
    path.write_text("hello")
    with pytest.raises(ParameterError, match="cannot read"):
        read_dataset(path)
