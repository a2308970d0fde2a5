"""Export: signals with units and metadata (CSV, Parquet, HDF5, MAT) and figures (matplotlib)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from gaitscope._lazy import lazy_exports

if TYPE_CHECKING:
    from gaitscope.exports._decimate import minmax_decimate
    from gaitscope.exports._figure_formats import FIGURE_FORMATS, figure_format
    from gaitscope.exports._figures import (
        MAX_FIGURES,
        MAX_PIXELS,
        check_figure_size,
        draw_figure,
        render_layout,
        warm_up_figures,
    )
    from gaitscope.exports._plot import (
        PALETTE,
        CellAxes,
        cell_axes,
        plot_values,
        series_color,
        value_at,
        visible_slice,
    )
    from gaitscope.exports._raw import raw_signal_id, raw_table, recording_metadata
    from gaitscope.exports._table import Column, SignalTable
    from gaitscope.exports._writers import (
        CSV_HEADERS,
        CSV_METADATA,
        DATA_FORMATS,
        DEFAULT_PRECISION,
        PRECISIONS,
        WriteOptions,
        csv_columns,
        csv_sidecar,
        data_format,
        mat_variables,
        matlab_name,
        refuse_existing,
        storage_precision,
        write_table,
    )

#: Where each public name lives. The modules load on first use (PEP 562): a data export
#: needs the table and the writers, not the figures' layout and plotting modules.
_EXPORTS = {
    "minmax_decimate": "_decimate",
    "FIGURE_FORMATS": "_figure_formats",
    "MAX_FIGURES": "_figures",
    "MAX_PIXELS": "_figures",
    "check_figure_size": "_figures",
    "draw_figure": "_figures",
    "figure_format": "_figure_formats",
    "render_layout": "_figures",
    "warm_up_figures": "_figures",
    "PALETTE": "_plot",
    "CellAxes": "_plot",
    "cell_axes": "_plot",
    "plot_values": "_plot",
    "series_color": "_plot",
    "value_at": "_plot",
    "visible_slice": "_plot",
    "raw_signal_id": "_raw",
    "raw_table": "_raw",
    "recording_metadata": "_raw",
    "Column": "_table",
    "SignalTable": "_table",
    "CSV_HEADERS": "_writers",
    "CSV_METADATA": "_writers",
    "DATA_FORMATS": "_writers",
    "DEFAULT_PRECISION": "_writers",
    "PRECISIONS": "_writers",
    "WriteOptions": "_writers",
    "csv_columns": "_writers",
    "csv_sidecar": "_writers",
    "data_format": "_writers",
    "mat_variables": "_writers",
    "matlab_name": "_writers",
    "refuse_existing": "_writers",
    "storage_precision": "_writers",
    "write_table": "_writers",
}

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, relative=True)

__all__ = [
    "CSV_HEADERS",
    "CSV_METADATA",
    "DATA_FORMATS",
    "DEFAULT_PRECISION",
    "FIGURE_FORMATS",
    "MAX_FIGURES",
    "MAX_PIXELS",
    "PALETTE",
    "PRECISIONS",
    "CellAxes",
    "Column",
    "SignalTable",
    "WriteOptions",
    "cell_axes",
    "check_figure_size",
    "csv_columns",
    "csv_sidecar",
    "data_format",
    "draw_figure",
    "figure_format",
    "mat_variables",
    "matlab_name",
    "minmax_decimate",
    "plot_values",
    "raw_signal_id",
    "raw_table",
    "recording_metadata",
    "refuse_existing",
    "render_layout",
    "series_color",
    "storage_precision",
    "value_at",
    "visible_slice",
    "warm_up_figures",
    "write_table",
]
