"""The classroom app built on the core: what the pages show, drawn with Plotly and Streamlit.

Installed with the ``app`` extra (``pip install "sdofweb[app]"``). Its layers, from the bottom:

- :mod:`sdofweb.app.parameters`: the sidebar's quantities, their limits, the presets and the
  URL form of a configuration (numpy only);
- :mod:`sdofweb.app.regimes`: what the forced pages draw (beats, build-up, undamped resonance),
  decided with the core's resonance predicates (numpy only);
- :mod:`sdofweb.app.derived` and :mod:`sdofweb.app.content`: the derived-quantity table, the
  teaching text, captions, equations and exercises (numpy only);
- ``sdofweb.app._mechanism``: the geometry and timing of the animated mass, spring and damper
  (numpy only; private, its :func:`animate` is re-exported here for the Animation page);
- :mod:`sdofweb.app.charts`: Plotly figures, no Streamlit;
- :mod:`sdofweb.app.ui`: the only modules that import Streamlit.

The core (every ``sdofweb`` module outside this package) never imports from here; the
``[tool.importlinter]`` contracts in ``pyproject.toml`` hold the direction in the tests.
"""

import importlib.util

__all__ = ["animate"]  # the rest of the app is used through its modules (see above)

_MISSING = [name for name in ("streamlit", "plotly") if importlib.util.find_spec(name) is None]
if _MISSING:
    raise ImportError(
        f"sdofweb.app needs {' and '.join(_MISSING)}, which the core does not install: "
        'pip install "sdofweb[app]"'
    )

# after the check above: a core-only install gets its message, not a traceback from below
from sdofweb.app._mechanism import animate  # noqa: E402
