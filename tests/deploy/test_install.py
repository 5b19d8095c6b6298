"""``pip install .`` in a fresh virtual environment installs the core alone (numpy and scipy),
and the core works there: exact responses against hand-derived closed forms, every submodule."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

CORE_CHECK = textwrap.dedent(
    """
    import math, sys
    import numpy as np
    import sdofweb as sw

    t = np.linspace(0.0, 10.0, 201)
    osc = sw.Oscillator(m=2.0, c=0.0, k=8.0)                     # ωn = 2 rad/s, undamped
    free = sw.free_response(osc, x0=0.3, v0=0.5, t=t)
    hand = 0.3 * np.cos(2.0 * t) + 0.25 * np.sin(2.0 * t)        # x0 cos ωn t + v0/ωn sin ωn t
    assert np.max(np.abs(free.x - hand)) < 1e-14, "free response"
    # P0 sin ωt below resonance, undamped: steady part P0/(k − mω²) sin ωt
    forced = sw.forced_response(osc, P0=10.0, omega=1.0, t=t)
    assert np.max(np.abs(forced.steady.x - 10.0 / 6.0 * np.sin(t))) < 1e-14, "steady part"
    H = sw.frequency_response(sw.Oscillator(m=1.0, c=0.5, k=4.0), 2.0)
    assert abs(H - 1.0 / 1.0j) < 1e-15, "receptance at ωn is 1/(icωn)"
    for name in sw.SUBMODULES:
        getattr(sw, name)
    try:
        import sdofweb.app
    except ImportError as error:
        assert "sdofweb[app]" in str(error), error
    else:
        raise AssertionError("sdofweb.app imported without streamlit and plotly")
    print(sorted(name for name in sys.modules if name.split('.')[0] in ('streamlit', 'plotly')))
    """
)


def test_pip_install_brings_the_core_alone_and_it_works(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=120)
    python = str(venv / "bin" / "python")
    install = [python, "-m", "pip", "install", "-q", "--disable-pip-version-check", str(ROOT)]
    subprocess.run(install, check=True, timeout=900)
    listed = subprocess.run(
        [python, "-m", "pip", "list", "--format=json", "--disable-pip-version-check"],
        check=True,
        capture_output=True,
        text=True,
        timeout=120,
    )
    installed = {package["name"].lower() for package in json.loads(listed.stdout)}
    assert {"sdofweb", "numpy", "scipy"} <= installed
    assert not installed & {"streamlit", "plotly", "pandas", "pyarrow", "pydeck"}, installed
    run = subprocess.run(
        [python, "-c", CORE_CHECK],
        cwd=tmp_path,  # not the source tree: the installed package is what runs
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "[]"
