"""What a download carries of the system it came from: the CSV's header block, the files' names.

A file found next week says what it is: the time series' CSV opens with ``#`` lines giving m, k,
c, x0, v0, P0 and ω with their units and the page's link (pandas reads it with
``comment="#"``, numpy with the ``skiprows`` the file itself states), and a chart's PNG and the
CSV are named after the page and the system, e.g. ``time-response_m=2_k=8_c=1.png``. No Streamlit
here.

>>> from sdofweb.app.parameters import Config
>>> file_stem("time_response", "time_chart", Config(), frozenset({"m", "k", "damping"}))
'time-response_m=2_k=8_c=1'
>>> file_stem("forced_vibration", "lag_chart", Config(P0=0.1, omega=0.9), FORCED)
'forced-vibration_lag_m=2_k=8_c=1_P0=0.1_omega=0.9'
>>> file_stem("identify", "decay_chart", Config(), frozenset())
'identify_decay'
"""

from __future__ import annotations

from collections.abc import Set

import numpy as np

from sdofweb.app.parameters import QUANTITIES, Config, control_of, format_number
from sdofweb.response import Response

__all__ = [
    "FORCED",
    "HEADER_LINES_READ",
    "SYSTEM",
    "SYSTEM_QUANTITIES",
    "figure_title",
    "file_stem",
    "header_lines",
    "header_values",
    "time_series_csv",
]

#: The sidebar controls (see :data:`sdofweb.app.parameters.CONTROLS`) a page must use for its
#: files to be named after the system m, k, c ...
SYSTEM = frozenset({"m", "k", "damping"})
#: ... and, while a force acts (P0 > 0), after the force P0, ω too.
FORCED = SYSTEM | {"P0", "omega"}
#: The quantities the CSV's header block records, by their URL names.
SYSTEM_QUANTITIES = ("m", "k", "c", "x0", "v0", "P0", "omega")
_COLUMNS = "t (s),x (m),v (m/s),a (m/s^2)"
_SIGNIFICANT_DIGITS = 4  # of each value in a file name


def _value(config: Config, name: str) -> float:
    """A quantity of the configuration; c that of its oscillator (given as ζ, c is derived)."""
    return config.oscillator.c if name == "c" else float(getattr(config, name))


def _ascii_unit(name: str) -> str:
    """A quantity's unit in ASCII (a spreadsheet may read the file as Latin-1): N s/m for N·s/m."""
    return QUANTITIES[name].unit.replace("·", " ")


def file_stem(page: str, chart: str | None, config: Config, uses: Set[str]) -> str:
    """The name of a download without its extension: the page, the chart, the system.

    Parameters
    ----------
    page : str
        The page's URL path, e.g. ``"time_response"``.
    chart : str or None
        The chart's key, e.g. ``"lag_chart"``; left out when it is a word of the page's name
        (``time_chart`` on ``time_response``), so the page's main chart has the shortest name.
    config : Config
        The sidebar's configuration.
    uses : set of str
        The sidebar controls the page uses: the system m, k, c is named only if it uses
        :data:`SYSTEM` (on other pages the sidebar's system is not what the charts show), then
        x0 and v0 if it uses them, and P0, ω only if it uses :data:`FORCED` and a force acts.

    Returns
    -------
    str
        Words joined by ``_``, each ``name=value`` with 4 significant digits; no character a
        file system refuses.
    """
    parts = [page.replace("_", "-")]
    name = (chart or "").removesuffix("_chart")
    if name and name not in page.split("_"):
        parts.append(name.replace("_", "-"))
    parts += [
        f"{q}={format_number(_value(config, q), _SIGNIFICANT_DIGITS)}" for q in _named(config, uses)
    ]
    return "_".join(parts)


def _named(config: Config, uses: Set[str]) -> tuple[str, ...]:
    """The quantities a page's files and figures are named after (see :func:`file_stem`)."""
    if not SYSTEM <= uses:
        return ()
    named: tuple[str, ...] = ("m", "k", "c")
    named += tuple(q for q in ("x0", "v0") if q in uses)  # where the start is drawn
    return named + (("P0", "omega") if FORCED <= uses and config.forced else ())


#: How a figure's title writes each quantity's symbol.
_SYMBOLS = {"m": "m", "k": "k", "c": "c", "x0": "x₀", "v0": "v₀", "P0": "P₀", "omega": "ω"}


def figure_title(page_title: str, config: Config, uses: Set[str]) -> str:
    """The title of an exported figure: the page and, where it shows it, the system.

    Parameters
    ----------
    page_title : str
        The page's title, e.g. ``"Time response"``.
    config : Config
        The sidebar's configuration.
    uses : set of str
        The sidebar controls the page uses (the system is named by :func:`file_stem`'s rule).

    Returns
    -------
    str
        E.g. ``"Time response: m = 2 kg, k = 8 N/m, c = 1 N·s/m, x₀ = 0.3 m, v₀ = 0.5 m/s"``;
        the page's title alone where the charts do not show the sidebar's system.

    Examples
    --------
    >>> figure_title("Energy", Config(), SYSTEM)
    'Energy: m = 2 kg, k = 8 N/m, c = 1 N·s/m'
    >>> figure_title("Beams", Config(), frozenset())
    'Beams'
    """
    named = [
        f"{_SYMBOLS[q]} = {format_number(_value(config, q), _SIGNIFICANT_DIGITS)} "
        f"{QUANTITIES[q].unit}"
        for q in _named(config, uses)
    ]
    return f"{page_title}: {', '.join(named)}" if named else page_title


def header_lines(
    what: str, config: Config | None, link: str, uses: Set[str] | None = None
) -> list[str]:
    """The ``#`` block that opens every CSV the app writes.

    Parameters
    ----------
    what : str
        What the file holds, e.g. ``"time response of ..."``.
    config : Config or None
        The system the data is of: m, k, c, x0, v0, P0 and ω are written with their units
        (exact values, read back by :func:`header_values`); None where the page's data is not
        of the sidebar's system.
    link : str
        The page's link with this configuration in its query.
    uses : set of str, optional
        The sidebar controls the data depends on (a page's): only their quantities are written;
        all of them when None.

    Returns
    -------
    list of str
        The lines, without line ends, each starting with ``#``.

    Examples
    --------
    >>> header_lines("frequency response", Config(), "/frequency_response?m=2", {"m"})
    ['# sdofweb frequency response', '# m = 2.0 kg', '# link: /frequency_response?m=2']
    """
    lines = [f"# sdofweb {what}"]
    if config is not None:
        lines += [
            f"# {q} = {_value(config, q)!r} {_ascii_unit(q)}"
            for q in SYSTEM_QUANTITIES
            if uses is None or control_of(q) in uses
        ]
    return [*lines, f"# link: {link}"]


#: Most leading lines :func:`header_values` reads: the header block is about a dozen.
HEADER_LINES_READ = 40


def header_values(data: bytes | str) -> dict[str, float]:
    """The system's values in the header block of a CSV that :func:`time_series_csv` wrote.

    So that a file the app saved and a class then loads on the Identify page gives k and c with
    the mass it was made with (``# m = 2.0 kg``), not a default of 1 kg.

    Parameters
    ----------
    data : bytes or str
        The file's contents (any file: a line that is not ``# <name> = <number> <unit>`` for a
        name of :data:`SYSTEM_QUANTITIES`, with that quantity's own unit, is passed over).

    Returns
    -------
    dict of str to float
        Each quantity found among the first :data:`HEADER_LINES_READ` lines, in SI units (kg,
        N/m, N·s/m, m, m/s, N, rad/s) by its URL name; empty for a file without the block.
        Only finite values are kept.

    Examples
    --------
    >>> header_values(b"# m = 2.0 kg\\n# k = 8.0 N/m\\n# c = 1 furlong\\nt (s),x (m)\\n0,1\\n")
    {'m': 2.0, 'k': 8.0}
    """
    text = data.decode("utf-8", "replace") if isinstance(data, bytes) else data
    found: dict[str, float] = {}
    for line in text.splitlines()[:HEADER_LINES_READ]:
        if not line.startswith("#"):
            break
        name, equals, rest = line.lstrip("# ").partition(" = ")
        number, _, unit = rest.partition(" ")
        if not equals or name not in SYSTEM_QUANTITIES or unit != _ascii_unit(name):
            continue
        try:
            value = float(number)
        except ValueError:
            continue
        if np.isfinite(value):
            found[name] = value
    return found


def time_series_csv(response: Response, config: Config, link: str) -> bytes:
    """t (s), x (m), v (m/s), a (m/s²) as CSV, every float round-trip exact, after a header block.

    The block's lines start with ``#``: what the file is, m, k, c, x0, v0, P0 and ω with their
    units (exact values), the link that opens the page with this system, and how to read the
    file. Then comes the row of column names and the data.

    Parameters
    ----------
    response : Response
        The motion: t in s, x in m, v in m/s, a in m/s².
    config : Config
        The configuration it is the motion of.
    link : str
        The page's link with this configuration in its query.

    Returns
    -------
    bytes
        The file, UTF-8 (ASCII but for the link).
    """
    what = "time response of m x'' + c x' + k x = P0 sin(omega t), from x(0) = x0, x'(0) = v0"
    lines = header_lines(what, config, link)
    skipped = len(lines) + 2  # this block, the reading line and the column names
    lines.append(
        f'# read: pandas.read_csv(path, comment="#"), '
        f'or numpy.loadtxt(path, delimiter=",", skiprows={skipped})'
    )
    lines.append(_COLUMNS)
    table = np.column_stack([response.t, response.x, response.v, response.a])
    lines += (",".join(repr(float(value)) for value in row) for row in table)
    return "\n".join(lines).encode()
