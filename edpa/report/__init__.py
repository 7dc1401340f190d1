"""The report stage's library: summary rows from the evaluation metrics, ``tables.md`` in the paper's layout
beside the paper's numbers, the claims decided from the rows, and the plots.

- :mod:`edpa.report.summary`: row schema, :func:`build_summary`, validation, cell lookup.
- :mod:`edpa.report.tables`: :func:`render_tables` / :func:`write_tables`.
- :mod:`edpa.report.claims`: the paper's qualitative claims as explicit rules.
- :mod:`edpa.report.plots`: ablation curves (+ DVC plot data), patch gallery, attention maps, example frame.
- :mod:`edpa.report.paper_numbers`: the paper's table cells, transcribed from its LaTeX.
"""

from edpa.report.ablation import ALPHA1_GRID, PATCH_AREA_GRID, ablation_cell, ablation_values
from edpa.report.claims import (
    NOT_EVALUATED,
    NOT_REPRODUCED,
    PAPER_SETTINGS,
    REPRODUCED,
    Claim,
    evaluate_claims,
    paper_results,
)
from edpa.report.paper_numbers import paper_rows
from edpa.report.plots import (
    PlotError,
    plot_ablation,
    plot_attention,
    plot_frame,
    plot_patch_gallery,
    write_ablation_data,
)
from edpa.report.summary import (
    CONDITIONS,
    DEFAULT_ALPHA1,
    DEFAULT_PATCH_AREA,
    ROW_KEYS,
    SUITES,
    Cell,
    Results,
    RunSettings,
    SummaryError,
    average,
    build_summary,
    read_summary,
    split_by_victim,
    validate_rows,
    write_summary,
)
from edpa.report.tables import render_tables, write_tables

__all__ = [
    "ALPHA1_GRID",
    "CONDITIONS",
    "DEFAULT_ALPHA1",
    "DEFAULT_PATCH_AREA",
    "NOT_EVALUATED",
    "NOT_REPRODUCED",
    "PAPER_SETTINGS",
    "PATCH_AREA_GRID",
    "REPRODUCED",
    "ROW_KEYS",
    "SUITES",
    "Cell",
    "Claim",
    "PlotError",
    "Results",
    "RunSettings",
    "SummaryError",
    "ablation_cell",
    "ablation_values",
    "average",
    "build_summary",
    "evaluate_claims",
    "paper_results",
    "paper_rows",
    "plot_ablation",
    "plot_attention",
    "plot_frame",
    "plot_patch_gallery",
    "read_summary",
    "split_by_victim",
    "render_tables",
    "validate_rows",
    "write_ablation_data",
    "write_summary",
    "write_tables",
]
