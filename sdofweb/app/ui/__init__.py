"""The app's Streamlit pieces, the only part of sdofweb that imports Streamlit.

Each job has a module of its own, private to the ui (a leading ``_``), and this package
re-exports the few functions a page calls; the shell (``shell.run``) uses the private modules:

- ``_sidebar``: the shared sidebar, its binding to the URL, the configuration it shows;
- ``_chrome``: what a page shows around its chart (header, equations, derived quantities,
  learning aids);
- ``_figures``: drawing a chart;
- ``_memo``: keeping what is computed, shared between sessions or per session;
- ``_downloads``: the names of a page's files, its CSV;
- ``_process``: what a server process does for all its sessions (memory, imports);
- ``apparatus``: the animation's handles (the mass dragged, a stopwatch, a reference line);
- ``shell``: the page list, the navigation, how a page starts;
- ``share``, ``exercise``, ``lab``, ``models``: the share dialog and the pieces of some pages;
- ``classroom``: the Class page (joining, the student's question, the teacher's dashboard) and
  what a class session adds to every page (Follow me, the student's watch).

See ``docs/architecture.md`` for how a slider move flows from the widget to the chart.
"""

from sdofweb.app.ui._chrome import (
    derived_table,
    display_equation,
    equations_markdown,
    forcing_summary,
    page_header,
    regime_badges,
)
from sdofweb.app.ui._downloads import csv_download
from sdofweb.app.ui._figures import chart
from sdofweb.app.ui._memo import memo
from sdofweb.app.ui._sidebar import current_config, send_to_sidebar
from sdofweb.app.ui.apparatus import clicked_start

__all__ = [
    "chart",
    "clicked_start",
    "csv_download",
    "current_config",
    "derived_table",
    "display_equation",
    "equations_markdown",
    "forcing_summary",
    "memo",
    "page_header",
    "regime_badges",
    "send_to_sidebar",
]
