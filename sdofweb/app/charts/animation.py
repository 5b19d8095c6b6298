"""The animated mass-spring-damper: the drawn mechanism, energy bars and x(t), played in a browser.

Plotly's own animation runs it with no server round trip. Each keyframe (an exact sample of the
motion, :mod:`sdofweb.app._mechanism`) changes only the moving traces, each by one or two numbers:
the spring's vertex spacing, the base of the bar that draws the mass and the dashpot cylinder riding
on it, the arrows' ends, the four energy bars, the clock and the playhead on x(t). Plotly blends
linearly from one keyframe to the next over the wall time between them (``transition`` with linear
easing), so the browser redraws the motion at its own frame rate while the JSON stays small.
Lengths in the drawing are in drawing units (:attr:`Drawing.scale` metres), sent with 4 decimals;
energies are sent in thousandths of the largest energy.
"""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go

from sdofweb.app import _mechanism as mech
from sdofweb.app.charts import _base as base
from sdofweb.app.charts._base import COLOURS, FONT_SIZE

__all__ = [
    "DIMENSION_ACROSS",
    "ENERGY_LABELS",
    "ENERGY_UNITS",
    "MAX_SLIDER_STEPS",
    "MOVING_TRACES",
    "NARROW_DOMAINS",
    "RULER_NAME",
    "animation_figure",
    "handles",
    "slider_times",
]

#: Names of the traces a keyframe changes, in the order of the figure's first traces (the force
#: arrow only when a force acts).
MOVING_TRACES = ("spring", "mass", "velocity arrow", "force arrow", "energy", "clock", "playhead")
#: Name of the ruler's trace, whose clicked tick sets x₀.
RULER_NAME = "ruler"
#: The energy bars' labels: kinetic, potential, dissipated by the damper, put in by the force.
ENERGY_LABELS = ("½mv²", "½kx²", "∫cv²dt", "∫Pv dt")
#: Energies are sent in thousandths of the largest.
ENERGY_UNITS = 1000
#: Most slider steps: each costs about 110 bytes of JSON.
MAX_SLIDER_STEPS = 40
#: Margins in px: the toolbar above the plots, then below them the time axis, buttons and slider.
MARGIN_TOP, MARGIN_BOTTOM = 24, 160
_BUTTONS_BELOW, _SLIDER_BELOW = 56, 98  # px from the plots' bottom to the buttons and the slider
#: Side margins in px: x(t)'s tick labels and title on the left, the energy axis's on the right,
#: both outside the plots (inside, they sat on the curve and under the E₀ line).
MARGIN_LEFT, MARGIN_RIGHT = 60, 66
#: A chart narrower than this (px, a phone) is drawn narrow (``animation_figure(narrow=True)``):
#: this tall, with these side margins, the mechanism in the top 44 % of the plot area and x(t) and
#: the energy bars in the bottom 44 %. The mechanism's height follows its width (a drawing unit
#: is as long across as along), so on a phone it is short; the shorter figure lets it fill the
#: width with little blank below, and the play buttons fit in 360 px. The side margins are
#: small so that the mechanism spans the chart's whole width (with the desktop's 56 px margins it
#: spanned 246 of 358 px): x(t)'s and the energy's tick labels and titles lie inside the plot
#: area instead, beside the domains :data:`NARROW_DOMAINS` leave them (56 px of a 320 px phone).
NARROW_BELOW, NARROW_HEIGHT, NARROW_MARGINS = 600, 460, (8, 8)
#: Narrow: the x domains of x(t) and of the energy bars, as fractions of the plot area's width.
NARROW_DOMAINS = {"xaxis2": [0.18, 0.58], "xaxis3": [0.65, 0.84]}
_DECIMALS = 4  # drawing units to 1e-4 of the scale: far below a pixel
_INK = COLOURS["family"]
DIMENSION_ACROSS = -2.1  # hung: the static deflection's dimension line, left of the ruler
_NO_FILL = "rgba(0,0,0,0)"
#: Size in px of the ruler's clickable points: Plotly's smallest hover radius (3 px) doubled.
_CLICK_SIZE = 6


def _rounded(values) -> list[float]:
    return [round(float(v), _DECIMALS) for v in np.atleast_1d(values)]


def _time_decimals(step: float) -> int:
    """Decimals that show every keyframe time of a 1-2-5 step exactly."""
    return max(0, -math.floor(math.log10(step) + 1e-9))


def slider_times(playback: mech.Playback) -> tuple[np.ndarray, np.ndarray]:
    """The slider's steps: every n-th keyframe, at round times.

    Parameters
    ----------
    playback : Playback
        The keyframe times.

    Returns
    -------
    tuple of numpy.ndarray
        ``(times, indices)``: times in s and the keyframes' indices, every n-th keyframe for the
        smallest n of 1, 2, 5, 10, 20, 50 … that gives at most :data:`MAX_SLIDER_STEPS` steps
        after the first. The keyframe step is a 1-2-5 number, so each time is a round number and
        the slider's labels read 0, 1, 2 … rather than 1.57, 3.14 …
    """
    strides = (m * 10**e for e in range(6) for m in (1, 2, 5))
    stride = next(n for n in strides if (playback.count - 1) / n <= MAX_SLIDER_STEPS)
    indices = np.arange(0, playback.count, stride)
    return np.round(indices * playback.step, 12), indices


class _Posture:
    """Maps the drawing's (along, across) to the plot's (x, y): lying down or hung."""

    def __init__(self, drawing: mech.Drawing):
        self.hung = drawing.hung
        self.along_key, self.across_key = ("y", "x") if self.hung else ("x", "y")
        self.direction = -1.0 if self.hung else 1.0  # hung, along runs down the plot

    def points(self, along, across) -> dict:
        """Plot coordinates of points given along and across (units)."""
        return {
            self.along_key: self.direction * np.asarray(along, dtype=float),
            self.across_key: np.asarray(across, dtype=float),
        }

    def spring(self, spacing: float) -> dict:
        """The spring's evenly spaced vertices from SPRING_LEAD, by start and spacing."""
        key = self.along_key
        return {f"{key}0": self.direction * mech.SPRING_LEAD, f"d{key}": self.direction * spacing}


def _part(name: str, colour: str, width: float = 3.0, **extra) -> dict:
    return {
        "type": "scatter",
        "mode": "lines",
        "name": name,
        "line": {"color": colour, "width": width},
        "hoverinfo": "skip",
        "showlegend": False,
        **extra,
    }


def _support(drawing: mech.Drawing, posture: _Posture) -> dict:
    """The wall (lying down) or ceiling (hung) at along 0, hatched behind, as one polyline."""
    half = 0.75 * mech.BLOCK_WIDTH
    along, across = [0.0, 0.0, np.nan], [-half, half, np.nan]
    for offset in np.linspace(-half, half, 6)[1:]:
        along += [0.0, -0.15, np.nan]
        across += [offset, offset - 0.15, np.nan]
    return _part("support", _INK, **posture.points(along, across))


def _piston(drawing: mech.Drawing, posture: _Posture) -> dict:
    """The dashpot's piston, fixed to the support: a rod and a plate inside the riding cylinder."""
    plate, y, half = drawing.plate, mech.DAMPER_ACROSS, mech.PLATE_HALF_WIDTH
    along = [0.0, plate, np.nan, plate, plate]
    across = [y, y, np.nan, y + half, y - half]
    return _part("dashpot piston (fixed)", COLOURS["transient"], **posture.points(along, across))


def _ruler(drawing: mech.Drawing, posture: _Posture, count: int) -> list[dict]:
    """The ruler beside the motion, ticks from −scale to +scale, and the points a click picks.

    The drawn ticks take no hover: Plotly picks the point nearest the pointer less its marker's
    radius, and inside a marker counts every point as ``1 − 3/radius`` px away, the later point
    winning a tie, so that on a ruler with ticks closer than about a radius (5.25 px apart at
    1600 px wide) a click on a 10 px tick picked the next one. The clickable points (named
    :data:`RULER_NAME`, carrying x in m as ``customdata``) sit on the ticks, invisible, with
    Plotly's smallest radius, :data:`_CLICK_SIZE` / 2, inside which every point counts as 0 px
    away: the tick under the pointer is picked while the next is farther than that radius.
    """
    x, along = drawing.ruler(count)
    major = np.arange(x.size) % (count // 2) == 0
    symbol = "line-ew" if posture.hung else "line-ns"
    points = posture.points(along, np.full(x.size, mech.RULER_ACROSS))
    ticks = {
        "type": "scatter",
        "mode": "markers",
        "name": "ruler ticks",
        **points,
        "marker": {
            "symbol": symbol,
            "size": np.where(major, 18, 10),
            "line": {"width": 2, "color": _INK},
            "color": _INK,
        },
        "hoverinfo": "skip",
        "showlegend": False,
    }
    invisible = {"marker": {"opacity": 0}}
    targets = {
        "type": "scatter",
        "mode": "markers",
        "name": RULER_NAME,
        **points,
        "customdata": x,
        "marker": {"symbol": symbol, "size": _CLICK_SIZE, "opacity": 0, "color": _INK},
        "selected": invisible,
        "unselected": invisible,
        "hovertemplate": "x₀ = %{customdata:.3g} m: click to start here<extra></extra>",
        "showlegend": False,
    }
    return [ticks, targets]


def _marks(drawing: mech.Drawing, posture: _Posture) -> dict:
    """The equilibrium on the ruler; hung, a dimension line from it up to the unstretched end."""
    if not posture.hung:
        return {
            "type": "scatter",
            "mode": "markers",
            "name": "equilibrium",
            **posture.points([drawing.equilibrium], [mech.RULER_ACROSS - 0.12]),
            "marker": {"symbol": "triangle-up", "size": 12, "color": COLOURS["v"]},
            "hoverinfo": "skip",
            "showlegend": False,
        }
    middle = 0.5 * (mech.REST_LENGTH + drawing.equilibrium)
    shortened = "" if drawing.deflection_to_scale else " (drawn shorter)"
    return {
        "type": "scatter",
        "mode": "lines+markers",
        "name": "static deflection",
        **posture.points([mech.REST_LENGTH, middle, drawing.equilibrium], [DIMENSION_ACROSS] * 3),
        "line": {"color": COLOURS["v"], "width": 2, "dash": "solid" if not shortened else "dash"},
        "marker": {
            "symbol": "line-ew",
            "size": [14, 0, 14],
            "line": {"width": 2, "color": COLOURS["v"]},
        },
        "hovertemplate": (
            f"from the unstretched end down to the equilibrium: Δ = mg/k = "
            f"{drawing.deflection:.3g} m{shortened}<extra></extra>"
        ),
        "showlegend": False,
    }


def _arrow(name: str, colour: str, across: float, posture: _Posture, along) -> dict:
    return {
        "type": "scatter",
        "mode": "lines+markers",
        "name": name,
        **posture.points(along, [across, across]),
        "line": {"color": colour, "width": 4},
        "marker": {"symbol": "arrow", "size": [0, 18], "angleref": "previous", "color": colour},
        "hoverinfo": "skip",
        "showlegend": False,
    }


def _label(posture: _Posture, along: float, across: float, text: str, colour: str, **place) -> dict:
    """A fixed text in the drawing, as an annotation: a blend redraws the moving traces' texts
    (from the wrong place, for a trace with empty texts), never the annotations."""
    x, y = (posture.points([along], [across])[key][0] for key in ("x", "y"))
    return {
        "text": text,
        "x": float(x),
        "y": float(y),
        "xref": "x",
        "yref": "y",
        "showarrow": False,
        "font": {"size": FONT_SIZE - 4, "color": colour},
        **place,
    }


def _labels(drawing: mech.Drawing, posture: _Posture, forced: bool, ticks: int) -> list[dict]:
    """The ruler's numbers, each arrow's name at the start of its lane, and hung, the Δ."""
    x, along = drawing.ruler(ticks)
    major = np.arange(x.size) % (ticks // 2) == 0
    if posture.hung:
        ruler_place = {"xanchor": "right", "yanchor": "middle"}
        ruler_across, lane_along = mech.RULER_ACROSS - 0.2, 0.3
        lane_place = {"xanchor": "center", "yanchor": "top"}
    else:
        ruler_place = {"xanchor": "center", "yanchor": "top"}
        ruler_across, lane_along = mech.RULER_ACROSS - 0.2, 0.15
        lane_place = {"xanchor": "left", "yanchor": "middle"}
    labels = [
        _label(posture, a, ruler_across, f"{value:.3g}", _INK, **ruler_place)
        for value, a in zip(x[major], along[major], strict=True)
    ]
    lanes = [("v", mech.VELOCITY_ACROSS, COLOURS["v"])]
    if forced:
        lanes.append(("P", mech.FORCE_ACROSS, COLOURS["forcing"]))
    labels += [_label(posture, lane_along, a, n, c, **lane_place) for n, a, c in lanes]
    if posture.hung:
        middle = 0.5 * (mech.REST_LENGTH + drawing.equilibrium)
        labels.append(
            _label(posture, middle, DIMENSION_ACROSS - 0.15, "Δ", COLOURS["v"], xanchor="right")
        )
    return labels


def _buttons(playback: mech.Playback) -> list[dict]:
    """Play at the playback's speed and at a quarter of it, pause, and back to t = 0."""
    speed = playback.speed

    def play(label: str, interval_ms: float) -> dict:
        options = {
            # the next keyframe is due at the first animation frame after interval − 8 ms
            "frame": {"duration": max(interval_ms - 8.0, 0.0), "redraw": False},
            "transition": {"duration": interval_ms, "easing": "linear"},
            "fromcurrent": True,
            "mode": "immediate",
        }
        return {"label": label, "method": "animate", "args": [None, options]}

    def jump(label: str, frames: list) -> dict:
        options = {
            "frame": {"duration": 0, "redraw": False},
            "mode": "immediate",
            "transition": {"duration": 0},
        }
        return {"label": label, "method": "animate", "args": [frames, options]}

    return [
        play(f"▶ play ({speed:g}×)", playback.interval_ms),
        play(f"▶ {speed / 4:g}×", 4.0 * playback.interval_ms),
        jump("❚❚ pause", [None]),
        jump("↺ 0 s", ["frame 0"]),
    ]


def _energy_axis(scale_J: float, lowest: float) -> dict:
    """The energy bars' axis in thousandths of the largest energy, its ticks labelled in J."""
    top = 1.08 * ENERGY_UNITS
    bottom = min(0.0, 1.1 * lowest) - 0.04 * ENERGY_UNITS
    if scale_J > 0.0:
        tick_J = mech.round_scale(scale_J / 4.0)
        values_J = np.arange(math.ceil(bottom * scale_J / ENERGY_UNITS / tick_J), 6) * tick_J
        values = values_J / scale_J * ENERGY_UNITS
        keep = values <= top
        ticks = {"tickvals": values[keep], "ticktext": [f"{v:.3g}" for v in values_J[keep]]}
    else:
        ticks = {"tickvals": [0.0], "ticktext": ["0"]}
    return {"range": [bottom, top], "fixedrange": True, "zeroline": True, **ticks}


def handles(animation: mech.Animation, forced: bool) -> dict:
    """What the page's script needs to let the mass be dragged and the clock be read.

    Every moving part is an affine function of the displacement x held (in plot coordinates
    along the motion): the mass's base, the spring's vertex spacing and the arrows' start (the
    mass's centre), each given as ``[value at x = 0, change per m]`` from :class:`Drawing`
    itself, so that the script adds no geometry of its own. Held still, the energy bars show
    ½kx² alone, ``held_energy`` thousandths of the largest energy per m².

    Parameters
    ----------
    animation : Animation
        From :func:`sdofweb.app.animate`.
    forced : bool
        Whether a force arrow is drawn (the fourth moving trace).

    Returns
    -------
    dict
        JSON numbers: the plot axis the motion runs along, the affine maps, the reach of the
        drag (± the drawing's scale, in m), the box of the lane the mass slides in, the moving
        traces' indices, the keyframe step and speed (the clock), and the start x₀ in m.
    """
    drawing, plan = animation.drawing, animation.playback
    posture = _Posture(drawing)
    d, scale = posture.direction, drawing.scale

    def affine(method) -> list[float]:
        at_zero, at_scale = (d * float(method(np.array([x]))[0]) for x in (0.0, scale))
        return [at_zero, (at_scale - at_zero) / scale]

    face = affine(drawing.face)
    far_face = d * float(drawing.face(np.array([drawing.sign * scale]))[0])
    near_face = d * float(drawing.face(np.array([-drawing.sign * scale]))[0])
    block = d * mech.BLOCK_LENGTH
    lane = sorted([near_face, far_face, near_face + block, far_face + block])
    names = [name for name in MOVING_TRACES if forced or name != "force arrow"]
    scale_J = animation.balance.scale
    return {
        "along": posture.along_key,
        "face": face,
        "block": block,
        "spacing": affine(drawing.spring_spacing),
        "centre": affine(drawing.centre),
        "reach": scale,
        "lane_along": [lane[0], lane[-1]],
        "lane_across": [-0.5 * mech.BLOCK_WIDTH, 0.5 * mech.BLOCK_WIDTH],
        "line_across": [mech.RULER_ACROSS - 0.2, 0.5 * mech.BLOCK_WIDTH + 0.2],
        "traces": {name: index for index, name in enumerate(names)},
        "held_energy": animation.held_energy / scale_J * ENERGY_UNITS if scale_J > 0 else 0.0,
        "step": plan.step,
        "speed": plan.speed,
        "count": plan.count,
        "decimals": _time_decimals(plan.step),
        "x0": float(animation.keyframes.x[0]),
        "narrow_below": NARROW_BELOW,
    }


def animation_figure(
    animation: mech.Animation, *, height: int = 480, narrow: bool = False
) -> go.Figure:
    """The mechanism moving with x(t), arrows for v and P on the mass, energy bars and x(t).

    Plotly frames run in the browser: play at the playback's speed or a quarter of it, pause, go
    back to t = 0 or drag the slider; clicking a tick of the ruler reports a point (customdata: x
    in m) for the page to set x₀ with.

    Parameters
    ----------
    animation : Animation
        From :func:`sdofweb.app.animate`.
    height : int
        Figure height in px.
    narrow : bool
        Drawn for a chart narrower than :data:`NARROW_BELOW` px (a phone): lying down, the
        figure is :data:`NARROW_HEIGHT` px tall instead, the mechanism filling the width.

    Returns
    -------
    plotly.graph_objects.Figure
        The first traces are :data:`MOVING_TRACES` (the force arrow only when a force acts), then
        the fixed parts, the ruler (named :data:`RULER_NAME`) and the x(t) curve. Frame i, named
        ``"frame i"``, is keyframe i; it sets only the moving traces.
    """
    plan, keys, drawing = animation.playback, animation.keyframes, animation.drawing
    posture = _Posture(drawing)
    forced = bool(np.any(animation.force))
    lying_narrow = narrow and not posture.hung
    ruler_ticks = mech.NARROW_RULER_TICKS if lying_narrow else mech.RULER_TICKS
    face = drawing.face(keys.x)
    spacing = drawing.spring_spacing(keys.x)
    centre = drawing.centre(keys.x)
    v_tip = centre + drawing.sign * mech.arrow_lengths(keys.v)
    p_tip = centre + drawing.sign * mech.arrow_lengths(animation.force)
    balance = animation.balance
    scale_J = balance.scale
    energies = np.stack(
        (balance.kinetic, balance.potential, balance.dissipated, balance.input_work)
    )
    energies = np.rint(energies / scale_J * ENERGY_UNITS) if scale_J > 0 else 0 * energies
    decimals = _time_decimals(plan.step)
    t = keys.t
    x_extent = float(np.max(np.abs(animation.curve.x), initial=0.0)) or drawing.scale
    d = posture.direction

    offsets = mech.SPRING_ACROSS + mech.spring_offsets()
    spring = _part("spring", COLOURS["x"], **posture.spring(float(spacing[0])))
    spring[posture.across_key] = offsets
    mass = {
        "type": "bar",
        "name": "mass",
        "orientation": "v" if posture.hung else "h",
        "base": d * float(face[0]),
        posture.along_key: d * np.array([mech.BLOCK_LENGTH, -mech.CYLINDER_LENGTH]),
        posture.across_key: np.array([0.0, mech.DAMPER_ACROSS]),
        "width": np.array([mech.BLOCK_WIDTH, 2.0 * mech.CYLINDER_HALF_WIDTH]),
        "marker": {
            "color": [COLOURS["a"], _NO_FILL],
            "line": {"color": [COLOURS["a"], COLOURS["transient"]], "width": [0, 3]},
        },
        "hoverinfo": "skip",
        "showlegend": False,
    }
    traces = [
        spring,
        mass,
        _arrow(
            "velocity arrow", COLOURS["v"], mech.VELOCITY_ACROSS, posture, [centre[0], v_tip[0]]
        ),
    ]
    if forced:
        traces.append(
            _arrow(
                "force arrow", COLOURS["forcing"], mech.FORCE_ACROSS, posture, [centre[0], p_tip[0]]
            )
        )
    eq = drawing.equilibrium
    # the farthest along any part reaches: the arrows' tips at |x| = scale, plus a margin
    far = eq + 1.0 + 0.5 * mech.BLOCK_LENGTH + mech.ARROW_LENGTH + 0.4
    clock_along, clock_across = (-0.45, -2.7) if posture.hung else (-0.6, 1.6)
    traces += [
        {
            "type": "bar",
            "name": "energy",
            "x": list(ENERGY_LABELS),
            "y": energies[:, 0],
            "xaxis": "x3",
            "yaxis": "y3",
            "marker": {
                "color": [COLOURS["v"], COLOURS["a"], COLOURS["transient"], COLOURS["forcing"]]
            },
            "hoverinfo": "skip",
            "showlegend": False,
        },
        {
            "type": "scatter",
            "mode": "text",
            "name": "clock",
            **posture.points([clock_along], [clock_across]),
            "text": f"t = {t[0]:.{decimals}f} s",
            "textposition": "middle right",
            "textfont": {"size": FONT_SIZE + 4},
            "cliponaxis": False,
            "hoverinfo": "skip",
            "showlegend": False,
        },
        _part(
            "playhead",
            COLOURS["v"],
            width=2,
            x=np.array([t[0], t[0]]),
            y=np.array([-1.1, 1.1]) * x_extent,
            xaxis="x2",
            yaxis="y2",
        ),
    ]
    traces += [
        _support(drawing, posture),
        _part(
            "spring lead",
            COLOURS["x"],
            **posture.points([0.0, mech.SPRING_LEAD], [mech.SPRING_ACROSS] * 2),
        ),
        _piston(drawing, posture),
        *_ruler(drawing, posture, ruler_ticks),
        _marks(drawing, posture),
        base.line(
            animation.curve.t,
            animation.curve.x.astype(np.float32),
            "displacement x(t)",
            COLOURS["x"],
            "t = %{x:.4g} s<br>x = %{y:.4g} m<extra></extra>",
            xaxis="x2",
            yaxis="y2",
            showlegend=False,
        ),
    ]
    traces[-1].update(base.time_axis(animation.curve.t))
    del traces[-1]["x"]

    along_key = posture.along_key
    frames = []
    for i in range(plan.count):
        data = [
            {f"d{along_key}": round(d * float(spacing[i]), _DECIMALS)},
            {"base": round(d * float(face[i]), _DECIMALS)},
            {along_key: _rounded(d * np.array([centre[i], v_tip[i]]))},
        ]
        if forced:
            data.append({along_key: _rounded(d * np.array([centre[i], p_tip[i]]))})
        data += [
            {"y": [int(e) for e in energies[:, i]]},
            {"text": f"t = {t[i]:.{decimals}f} s"},
            {"x": [round(float(t[i]), decimals)] * 2},
        ]
        frames.append({"data": data})

    slider_t, slider_index = slider_times(plan)
    slider = {
        "active": 0,
        "currentvalue": {"visible": False},
        "pad": {"t": _SLIDER_BELOW},
        "len": 0.92,
        "x": 0.04,
        "y": 0.0,
        "yanchor": "top",
        "font": {"size": FONT_SIZE - 4},
        "steps": [
            {
                "label": f"{value:g}",
                "method": "animate",
                "args": [
                    [f"frame {index}"],
                    {
                        "frame": {"duration": 0, "redraw": False},
                        "mode": "immediate",
                        "transition": {"duration": 0},
                    },
                ],
            }
            for value, index in zip(slider_t, slider_index, strict=True)
        ],
    }
    initial = balance.initial / scale_J * ENERGY_UNITS if scale_J > 0 else 0.0
    hidden = {
        "showticklabels": False,
        "showgrid": False,
        "zeroline": False,
        "fixedrange": True,
        "constrain": "domain",
        "automargin": False,  # nothing shown: no margin wanted (on a phone it took 45 px)
    }
    if posture.hung:
        mechanism_axes = {
            "xaxis": base.axis("", range=[-2.8, 2.1], domain=[0.0, 0.45], anchor="y", **hidden),
            "yaxis": base.axis(
                "",
                range=[-far, 0.5],
                domain=[0.0, 1.0],
                anchor="x",
                scaleanchor="x",
                scaleratio=1.0,
                **hidden,
            ),
        }
        energy_domain, curve_domain = ([0.56, 1.0], [0.64, 1.0]), ([0.56, 1.0], [0.0, 0.48])
    else:
        mechanism_axes = {
            "xaxis": base.axis("", range=[-0.7, far], domain=[0.0, 1.0], anchor="y", **hidden),
            "yaxis": base.axis(
                "",
                range=[-1.45, 1.6],
                domain=[0.46, 1.0],
                anchor="x",
                constraintoward="top",
                scaleanchor="x",
                scaleratio=1.0,
                **hidden,
            ),
        }
        energy_domain, curve_domain = ([0.8, 1.0], [0.0, 0.32]), ([0.0, 0.7], [0.0, 0.32])
    layout = base.layout(
        height,
        **mechanism_axes,
        xaxis3=base.axis(
            "",
            domain=energy_domain[0],
            anchor="y3",
            fixedrange=True,
            tickfont={"size": FONT_SIZE - 5},
            tickangle=-90,
            tickmode="array",
            tickvals=list(ENERGY_LABELS),
        ),
        yaxis3=base.axis(
            "energy (J)",
            domain=energy_domain[1],
            anchor="x3",
            side="right",
            automargin=False,
            **_energy_axis(scale_J, float(energies.min(initial=0.0))),
        ),
        xaxis2=base.axis(
            "time t (s)", domain=curve_domain[0], anchor="y2", range=[0.0, float(plan.end)]
        ),
        yaxis2=base.axis(
            "x (m)",
            domain=curve_domain[1],
            anchor="x2",
            zeroline=True,
            range=[-1.15 * x_extent, 1.15 * x_extent],
            exponentformat="power",
            automargin=False,
        ),
        shapes=[
            {
                "type": "line",
                "xref": "x3 domain",
                "yref": "y3",
                "x0": 0.0,
                "x1": 1.0,
                "y0": initial,
                "y1": initial,
                "line": {"color": _INK, "dash": "dot", "width": 2},
            }
        ],
        annotations=[
            *_labels(drawing, posture, forced, ruler_ticks),
            {
                "text": "E₀",
                "xref": "x3 domain",
                "yref": "y3",
                "x": 0.0,
                "y": initial,
                "xanchor": "right",
                "showarrow": False,
                "font": {"size": FONT_SIZE - 4, "color": _INK},
            },
        ],
        updatemenus=[
            {
                "type": "buttons",
                "direction": "left",
                "x": 0.0,
                "y": 0.0,
                "xanchor": "left",
                "yanchor": "top",
                "pad": {"t": _BUTTONS_BELOW},
                "showactive": False,
                "buttons": _buttons(plan),
                "font": {"size": FONT_SIZE - 5},
            }
        ],
        sliders=[slider],
        dragmode=False,
        modebar={"remove": ["zoom", "pan", "zoomin", "zoomout", "autoscale", "resetscale"]},
        barmode="overlay",
        bargap=0.15,
        meta={"apparatus": handles(animation, forced)},
    )
    layout["margin"].update(t=MARGIN_TOP, b=MARGIN_BOTTOM, l=MARGIN_LEFT, r=MARGIN_RIGHT)
    if narrow and posture.hung:  # x(t) lies right of the mechanism: the buttons start at the edge
        layout["margin"].update(l=NARROW_MARGINS[0])
    if lying_narrow:
        layout["height"] = NARROW_HEIGHT
        layout["margin"].update(l=NARROW_MARGINS[0], r=NARROW_MARGINS[1])
        layout["yaxis"]["domain"] = [0.56, 1.0]
        layout["xaxis2"]["domain"], layout["yaxis2"]["domain"] = NARROW_DOMAINS["xaxis2"], [0, 0.44]
        layout["xaxis3"]["domain"], layout["yaxis3"]["domain"] = NARROW_DOMAINS["xaxis3"], [0, 0.44]
        for name in NARROW_DOMAINS:  # their labels lie inside the plot area, beside the domains
            layout[name]["automargin"] = False
    return base.figure(traces, layout, frames)
