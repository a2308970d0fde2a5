"""Data export: signals with units and metadata to CSV, Parquet, HDF5 and MAT."""

from gaitscope.exports._raw import raw_signal_id, raw_table, recording_metadata
from gaitscope.exports._table import Column, SignalTable
from gaitscope.exports._writers import DATA_FORMATS, data_format, matlab_name, write_table

__all__ = [
    "DATA_FORMATS",
    "Column",
    "SignalTable",
    "data_format",
    "matlab_name",
    "raw_signal_id",
    "raw_table",
    "recording_metadata",
    "write_table",
]
