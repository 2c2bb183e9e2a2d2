"""Pipeline products: the datasets the workflow writes, netCDF I/O and config glue."""
