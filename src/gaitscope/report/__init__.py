"""Clinical gait reports (PDF and HTML) from the gait layer's results.

:func:`build` turns a :class:`~gaitscope.gait.GaitResult` (and the processed recording)
into a :class:`ReportModel` — every number, flag and sentence of the report — and
:func:`render_html` / :func:`render_pdf` / :func:`write_report` render it (one
self-contained HTML file with inline SVG plots; a vector PDF with embedded fonts, via
typst). It sits above the gait layer and below studies and the server.

>>> from gaitscope import process, read, report
>>> from gaitscope.gait import analyse
>>> processed = process(read("walk.mat"))                               # doctest: +SKIP
>>> model = report.build(analyse(processed), processed)                 # doctest: +SKIP
>>> report.write_report(model, "walk-report.pdf")                       # doctest: +SKIP
"""

from gaitscope.report._build import APP_MADE, CORE_PARAMETERS, Session, build, default_command
from gaitscope.report._model import ReportModel
from gaitscope.report._normative import (
    DEFAULT_NORMATIVE,
    Band,
    Change,
    NormativeError,
    NormativeSet,
    default_normative,
    load_normative,
    parse_normative,
)
from gaitscope.report._normative_build import Subject, build_normative, normative_yaml
from gaitscope.report._patient import PatientError, PatientInfo, load_patient
from gaitscope.report._render import (
    REPORT_FORMATS,
    render_html,
    render_pdf,
    report_format,
    write_report,
)

__all__ = [
    "APP_MADE",
    "CORE_PARAMETERS",
    "DEFAULT_NORMATIVE",
    "REPORT_FORMATS",
    "Band",
    "Change",
    "NormativeError",
    "NormativeSet",
    "PatientError",
    "PatientInfo",
    "ReportModel",
    "Session",
    "Subject",
    "build",
    "build_normative",
    "default_command",
    "default_normative",
    "load_normative",
    "load_patient",
    "normative_yaml",
    "parse_normative",
    "render_html",
    "render_pdf",
    "report_format",
    "write_report",
]
