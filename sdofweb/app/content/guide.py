"""The classroom guide: the paper's sequence as steps with links, what to notice on each page, and
the glossary of symbols.

Plain data, no Streamlit: the Guide page, the sidebar and the README read it, and the tests check
that every link opens an existing page with a query string the app accepts in full.

>>> STEPS[0].title
'Periodic motion'
>>> STEPS[0].links[0].url
'/time_response?m=2&k=8&c=0&x0=0.3&v0=0'
>>> GLOSSARY_BY_NAME["zeta"].unit
'dimensionless'
"""

from __future__ import annotations

from dataclasses import dataclass, field
from urllib.parse import urlencode

__all__ = [
    "GLOSSARY",
    "GLOSSARY_BY_NAME",
    "NOTICES",
    "STEPS",
    "Link",
    "Step",
    "Symbol",
    "glossary_markdown",
]


@dataclass(frozen=True)
class Link:
    """A link that opens a page of the app in a given state.

    Attributes
    ----------
    label : str
        What the link says, e.g. ``"Time response, undamped"``.
    page : str
        The page's file name in ``pages/`` without ``.py``; also its URL path.
    query : dict of str to str
        URL query parameters (``preset`` and sidebar values) that set the state; may be empty.
    """

    label: str
    page: str
    query: dict[str, str] = field(default_factory=dict)

    @property
    def path(self) -> str:
        """The page's script path relative to the repository, e.g. ``"pages/guide.py"``."""
        return f"pages/{self.page}.py"

    @property
    def url(self) -> str:
        """The relative URL, e.g. ``"/damping_regimes?preset=fig-5.2"``."""
        query = f"?{urlencode(self.query)}" if self.query else ""
        return f"/{self.page}{query}"


@dataclass(frozen=True)
class Step:
    """One step of the guide: a section of the paper and where to see it in the app.

    Attributes
    ----------
    title : str
        The step's name, e.g. ``"Free vibration with damping"``.
    section : str
        The paper's section it follows, e.g. ``"§5"``.
    text : str
        Two or three sentences in Markdown (inline ``$...$`` LaTeX allowed).
    equation : str
        The key equation in LaTeX (for ``st.latex``).
    links : tuple of Link
        The pages that show it, the first one being the main one.
    """

    title: str
    section: str
    text: str
    equation: str
    links: tuple[Link, ...]


#: The undamped system of the paper's Fig. 4.1.1 (its script's c = 1 N·s/m set to zero).
_UNDAMPED = {"m": "2", "k": "8", "c": "0", "x0": "0.3", "v0": "0"}

#: The guide, in the paper's order.
STEPS: tuple[Step, ...] = (
    Step(
        "Periodic motion",
        "§2",
        "A motion that repeats itself every τ seconds is periodic; the simplest is simple harmonic "
        "motion, a cosine of amplitude A. Its period τ and frequency f = 1/τ follow from the "
        "circular frequency ω in rad/s. Read τ off the chart as the time between two crests.",
        r"x = A\cos\omega t,\qquad \tau = \frac{2\pi}{\omega},\qquad f = \frac{1}{\tau}",
        (Link("Time response of an undamped system", "time_response", _UNDAMPED),),
    ),
    Step(
        "The elements: spring, mass, damper",
        "§1.2, §3.1",
        "The spring stores potential energy ½kx², the mass stores kinetic energy ½mv², and the "
        "damper turns energy into heat, at the rate cv² for a viscous one. Left to itself, with "
        "no force acting, an undamped system trades energy between the two stores for ever; "
        "with a damper the total falls cycle by cycle.",
        r"E = \tfrac12 m v^2 + \tfrac12 k x^2,\qquad \frac{dE}{dt} = -c\,v^2"
        r"\quad(\text{no force acting})",
        (
            Link(
                "Energy of the paper's Fig. 4.1.1 system", "energy_phase", {"preset": "fig-4.1.1"}
            ),
            Link("Stiffness of rods, beams and coil springs", "stiffness_elements"),
            Link("Dry-friction damping", "dry_friction"),
            Link("Hysteretic damping", "hysteretic_damping"),
        ),
    ),
    Step(
        "Free vibration without damping",
        "§3.2, §4",
        "Pulled aside and released, a mass on a spring oscillates at its natural frequency "
        "ωn = √(k/m), whatever the size of the start. A pull gives x₀ cos ωn t, a blow gives "
        "(v₀/ωn) sin ωn t, and any start is the sum of the two.",
        r"m\ddot x + kx = 0,\qquad \omega_n = \sqrt{k/m},\qquad "
        r"x = \frac{v_0}{\omega_n}\sin\omega_n t + x_0\cos\omega_n t",
        (
            Link("Animation of the undamped system", "animation", {**_UNDAMPED, "v0": "0.5"}),
            Link("Phase plane: a closed ellipse", "energy_phase", {**_UNDAMPED, "v0": "0.5"}),
        ),
    ),
    Step(
        "Free vibration with damping",
        "§5",
        "A viscous damper adds the force −cẋ. Below critical damping the displacement decays "
        "inside the envelope ±X e^(−σt), σ = c/2m, and still oscillates, a little slower, at "
        "ωd = ωn√(1 − ζ²); the paper's Fig. 4.1.1 is this case (its script has c = 1 N·s/m). "
        "The paper's §7 writes it X e^(−σt) sin(ωd t + φ′), with a phase angle φ′ = π/2 − φ "
        "other than the φ here.",
        r"m\ddot x + c\dot x + kx = 0,\qquad x = X e^{-\zeta\omega_n t}\cos(\omega_d t - \phi)",
        (
            Link("Time response, paper's Fig. 4.1.1", "time_response", {"preset": "fig-4.1.1"}),
            Link("Slow decay, paper's Fig. 6.1.2", "time_response", {"preset": "fig-6.1.2"}),
        ),
    ),
    Step(
        "The three damping regimes",
        "§5",
        "The roots of ms² + cs + k = 0 decide the motion. Below the critical damping "
        "c_c = 2√(km) the roots are complex and the mass oscillates (underdamped); at c = c_c, "
        "released from rest, it returns fastest without overshoot (pushed towards equilibrium "
        "hard enough it crosses zero once); above, it creeps back (overdamped).",
        r"s_{1,2} = -\frac{c}{2m} \pm \frac12\sqrt{\left(\frac{c}{m}\right)^2 - \frac{4k}{m}},"
        r"\qquad \zeta = \frac{c}{c_c} = \frac{c}{2\sqrt{km}}",
        (
            Link("Damping regimes, paper's Fig. 5.2", "damping_regimes", {"preset": "fig-5.2"}),
            Link("Critical damping", "time_response", {"preset": "critical-damping"}),
        ),
    ),
    Step(
        "Forced vibration without damping",
        "§6",
        "A force P₀ sin ωt adds a particular part at the forcing frequency to the free part at "
        "ωn; without damping neither dies out. With ω near ωn the two drift in and out of step "
        "and the amplitude beats; at resonance, ω = ωn exactly, the particular part itself "
        "grows in proportion to t, without bound: there is no steady state.",
        r"m\ddot x + kx = P_0\sin\omega t,\qquad "
        r"x = C_1\sin\omega_n t + C_2\cos\omega_n t"
        r" + \frac{P_0}{k}\,\frac{\sin\omega t}{1-\beta^2}",
        (
            Link("Forced vibration: beats", "forced_vibration", {"preset": "beats"}),
            Link("Undamped resonance", "forced_vibration", {"preset": "resonance"}),
        ),
    ),
    Step(
        "Forced vibration with damping and the frequency response",
        "§7",
        "With damping the free part dies out and the steady part remains: an oscillation at ω "
        "with the amplitude P₀|H| lagging the force by ψ. At resonance, β = ω/ωn = 1, the "
        "amplification k|H| is Q = 1/(2ζ) and the lag is 90°; the peak of the amplitude lies "
        "just below, at β = √(1 − 2ζ²) (for ζ < 1/√2), 1/(2ζ√(1 − ζ²)) high.",
        r"x_p = \frac{P_0}{k}\,"
        r"\frac{\sin(\omega t - \psi)}{\sqrt{(1-\beta^2)^2 + (2\zeta\beta)^2}},"
        r"\qquad \tan\psi = \frac{2\zeta\beta}{1-\beta^2}",
        (
            Link(
                "Frequency response, paper's Fig. 7.1", "frequency_response", {"preset": "fig-7.1"}
            ),
            Link(
                "Build-up at resonance, ζ = 0.05",
                "forced_vibration",
                {"preset": "light-damping-resonance"},
            ),
            Link("Other forces: steps, pulses, periodic and random", "any_excitation"),
        ),
    ),
    Step(
        "The lab: measure k, ωn and ζ",
        "Conclusion",
        "In the lab the stiffness comes from a static deflection, ωn from the period (the damped "
        "one: ωn = ωd/√(1 − ζ²)), and the damping from the decay of the peaks: the logarithmic "
        "decrement δ over n cycles gives ζ. "
        "Read the peaks off a free decay, then check your numbers in the exercises.",
        r"\delta = \frac1n \ln\frac{x_1}{x_{n+1}} = \frac{2\pi\zeta}{\sqrt{1-\zeta^2}},"
        r"\qquad \zeta = \frac{\delta}{\sqrt{4\pi^2 + \delta^2}}",
        (
            Link("Read δ off the peaks, Fig. 6.1.2", "damping_regimes", {"preset": "fig-6.1.2"}),
            Link("Identify ζ and ωn from a measured free decay", "identify"),
            Link("Beams: a cantilever as one spring and one mass", "beams"),
            Link("Exercises that check your answers", "exercises"),
        ),
    ),
)

#: What a student should see on each page, keyed by the page's file name (without ``.py``).
NOTICES: dict[str, tuple[str, ...]] = {
    "guide": (
        "The steps follow the paper: each link opens a page with the system of that step "
        "already set, so you can change one value at a time from there.",
    ),
    "exercises": (
        "Predict first, on paper: the chart and the worked solution appear when you are right, "
        "when you ask after a try, or after three tries.",
        "The seed fixes your system: the same seed gives the same numbers to check with others, "
        "and the link in the address bar opens your exercise and seed anywhere.",
    ),
    "classroom": (
        "Answer before the key is shown: the teacher sees how the room answered, how many made "
        "each usual mistake, and no names unless they choose to show them.",
        "Every try is kept: a reload, a lost connection or a restarted server brings back what "
        "you typed and how many tries you have had.",
    ),
    "time_response": (
        "In free underdamped motion the displacement touches the dashed envelope ±X e^(−σt) a "
        "time arcsin(ζ)/ωd after each crest, so the crests sit just inside it and fall by the "
        "ratio e^(−δ) every cycle; v and a decay at the same rate, inside envelopes of their own.",
        "In free vibration without damping, velocity leads displacement by a quarter period "
        "(90°) and acceleration is opposite to displacement, a = −ωn² x; underdamped, velocity "
        "leads by 90° + arcsin ζ (97.2° at ζ = 0.125).",
    ),
    "frequency_response": (
        "The amplification k|H| is 1 at low frequency and 1/(2ζ) at resonance, β = 1; for "
        "ζ < 1/√2 its peak lies just below resonance, at β = √(1 − 2ζ²). Well above resonance "
        "it falls as 1/β².",
        "The phase lag ψ passes 90° at β = 1 for every ζ > 0: less damping makes that passage "
        "steeper.",
    ),
    "damping_regimes": (
        "Released from rest, the critically damped curve is the fastest to return without "
        "crossing zero; the overdamped one is slower, the underdamped one overshoots.",
        "In the s-plane the roots move along a circle of radius ωn as c grows, meet at −ωn at "
        "critical damping, then split along the real axis.",
    ),
    "forced_vibration": (
        "The total motion is the free part plus the particular part x_p. With damping the free "
        "part is a transient that fades and x_p, the steady state, remains; without damping "
        "neither fades, and at ω = ωn x_p itself grows as t: no steady state.",
        "Without damping and ω near ωn the amplitude swells and fades: the beat period is "
        "2π/|ωn − ω|.",
    ),
    "energy_phase": (
        "Kinetic and potential energy trade places twice per period; with damping and no force "
        "acting, their sum falls by exactly the energy the damper has dissipated (a force adds "
        "the work it does).",
        "In the phase plane a free undamped motion is a closed ellipse; damping makes it spiral "
        "into the origin, or run into it without circling at and above critical damping.",
    ),
    "animation": (
        "Free and undamped, the mass is fastest at equilibrium, the kinetic bar at its peak; "
        "damped, just before it, where spring and damper forces balance. At the turning points "
        "the potential bar peaks: the spring stretched most at one, compressed most at the other.",
        "Hung under gravity the mass rests Δ = mg/k lower and swings with the same period, the "
        "spring stretched most at the bottom, least at the top. The damper's bar only grows.",
    ),
    "stiffness_elements": (
        "A cantilever's tip stiffness 3EI/l³ falls with the cube of its length: doubling l "
        "makes it eight times softer and divides ωn by 2√2 ≈ 2.8.",
        "Springs in series are softer than the softest one; in parallel their stiffnesses add.",
    ),
    "dry_friction": (
        "With dry friction alone the peaks fall by the same amount 4F/k every cycle: a "
        "straight-line envelope, not the exponential of viscous damping.",
        "The mass stops for good where the spring force can no longer overcome static friction, "
        "usually away from x = 0.",
    ),
    "hysteretic_damping": (
        "The area of the force-displacement loop is the energy lost per cycle; for hysteretic "
        "damping it is π η k X², the same at every frequency.",
        "Its equivalent viscous coefficient ηk/ω falls as the frequency rises.",
    ),
    "any_excitation": (
        "After a step, an impulse or the end of a pulse the mass vibrates freely about its new "
        "rest position (P/k under a step, 0 once the force is gone): at ωd = ωn√(1 − ζ²) when "
        "underdamped, at ωn without damping, whatever the force.",
        "A periodic force is a sum of harmonics; with light damping the one closest to ωn is "
        "amplified most.",
    ),
    "identify": (
        "The peaks of a free decay fall by a constant ratio: ln of that ratio per cycle is δ, "
        "and ζ = δ/√(4π² + δ²).",
        "The fitted curve should pass through the measured points; its standard errors say how "
        "far to trust ζ and ωn.",
    ),
    "beams": (
        "A beam has many natural frequencies, not one: they grow like (βL)², so they are spaced "
        "ever further apart.",
        "The first mode's shape is close to the static deflection, which is why one SDOF model "
        "with k = 3EI/L³ and 33/140 of the beam's mass predicts the first frequency well.",
    ),
}


@dataclass(frozen=True)
class Symbol:
    """One entry of the glossary.

    Attributes
    ----------
    name : str
        Identifier, e.g. ``"omega_n"``.
    symbol : str
        The symbol in plain Unicode, e.g. ``"ωn"``.
    latex : str
        The symbol in LaTeX, e.g. ``r"\\omega_n"``.
    meaning : str
        What it is, with its formula where it has one.
    unit : str
        SI unit, or ``"dimensionless"``.
    """

    name: str
    symbol: str
    latex: str
    meaning: str
    unit: str


#: The symbols used throughout the app, in the order a course meets them.
GLOSSARY: tuple[Symbol, ...] = (
    Symbol("m", "m", "m", "mass", "kg"),
    Symbol("k", "k", "k", "stiffness of the spring: force per unit stretch", "N/m"),
    Symbol("c", "c", "c", "viscous damping coefficient: force per unit velocity", "N·s/m"),
    Symbol("x", "x", "x", "displacement of the mass from static equilibrium", "m"),
    Symbol("x0", "x₀, v₀", r"x_0, v_0", "initial displacement and velocity", "m, m/s"),
    Symbol("omega_n", "ωn", r"\omega_n", "natural circular frequency √(k/m)", "rad/s"),
    Symbol("f_n", "fn", r"f_n", "natural frequency ωn/2π", "Hz"),
    Symbol("tau", "τ", r"\tau", "period 2π/ω: time of one cycle", "s"),
    Symbol("c_c", "c_c", r"c_c", "critical damping coefficient 2√(km)", "N·s/m"),
    Symbol("zeta", "ζ", r"\zeta", "damping ratio c/c_c", "dimensionless"),
    Symbol("sigma", "σ", r"\sigma", "decay rate ζωn = c/2m of the envelope e^(−σt)", "1/s"),
    Symbol("omega_d", "ωd", r"\omega_d", "damped natural frequency ωn√(1 − ζ²)", "rad/s"),
    Symbol(
        "delta",
        "δ",
        r"\delta",
        "logarithmic decrement ln(x_i/x_(i+1)) = 2πζ/√(1 − ζ²)",
        "dimensionless",
    ),
    Symbol("X", "X", "X", "amplitude of the motion", "m"),
    Symbol(
        "phi",
        "φ",
        r"\phi",
        "phase angle of the free vibration X cos(ωn t − φ), X e^(−σt) cos(ωd t − φ) with "
        "damping (the paper's §7 writes sin(ωd t + φ′), φ′ = π/2 − φ)",
        "rad",
    ),
    Symbol("P0", "P₀", r"P_0", "amplitude of the force P₀ sin ωt", "N"),
    Symbol("omega", "ω", r"\omega", "forcing circular frequency", "rad/s"),
    Symbol("beta", "β", r"\beta", "frequency ratio ω/ωn", "dimensionless"),
    Symbol(
        "H",
        "k|H|",
        r"k\,\lvert H\rvert",
        "dynamic amplification: steady amplitude over P₀/k",
        "dimensionless",
    ),
    Symbol(
        "psi", "ψ", r"\psi", "phase lag of the steady motion behind the force", "rad (shown in °)"
    ),
    Symbol(
        "Q",
        "Q",
        "Q",
        "quality factor 1/(2ζ): the amplification at resonance, β = 1 (the peak, just below, "
        "is 1/(2ζ√(1 − ζ²)))",
        "dimensionless",
    ),
)

GLOSSARY_BY_NAME: dict[str, Symbol] = {symbol.name: symbol for symbol in GLOSSARY}


def glossary_markdown() -> str:
    """The glossary as a Markdown table (symbol, meaning, unit), for the app and the README.

    Returns
    -------
    str
        A header row, then one row per entry of :data:`GLOSSARY` in order, the symbol as inline
        LaTeX (``$…$``), rows separated by newlines.
    """
    rows = ["| symbol | meaning | unit |", "|---|---|---|"]
    rows += [f"| ${item.latex}$ | {item.meaning} | {item.unit} |" for item in GLOSSARY]
    return "\n".join(rows)
