// The animation as an apparatus: drag the mass to set x0, time it with a stopwatch, read a
// reference line, play two systems together. Runs in the page beside Plotly's own animation;
// every number of the drawing comes from the figure's layout.meta.apparatus
// (sdofweb.app.charts.animation.handles), every number of the control from the data sent.
export default function (component) {
  const { data, setStateValue, setTriggerValue, parentElement } = component;
  const PLOT = "[data-testid=stPlotlyChart] .js-plotly-plot";
  const shared = (window.sdofwebApparatus ||= { played: null });
  // One apparatus at a time: a new render replaces the last one's panel, overlays and timers.
  if (shared.stop) shared.stop();
  const control = data.control; // {min, max, step, decimals}: the sidebar's x0 slider
  const attached = new Map(); // graph div -> {overlay, cleanup}
  const STILL = { mode: "immediate", frame: { duration: 0, redraw: false }, transition: { duration: 0 } };
  let stopped = false;
  let sentNarrow = null; // the width reported by this render: narrow or not
  const MAIN_COLUMN = "[data-testid=stMainBlockContainer]";

  const apparatusOf = (gd) => gd.layout && gd.layout.meta && gd.layout.meta.apparatus;
  const charts = () => [...document.querySelectorAll(PLOT)].filter(apparatusOf);
  const quiet = (promise) => promise && promise.catch && promise.catch(() => {});

  // ---- The clock: the simulated time the drawing shows now. Plotly starts keyframe i with a
  // linear transition from what is drawn to it over `duration` ms; the time shown runs along.
  function clockOf(gd) {
    return (gd.sdofClock ||= { from: 0, to: 0, wall: 0, duration: 0 });
  }
  function shownTime(gd, now = performance.now()) {
    const c = clockOf(gd);
    if (c.duration <= 0) return c.to;
    const f = Math.min(1, Math.max(0, (now - c.wall) / c.duration));
    return c.from + (c.to - c.from) * f;
  }

  // ---- The stopwatch and the reference line's switch, in the component's own element.
  const panel = document.createElement("div");
  panel.className = "sdof-tools";
  panel.innerHTML = `
    <span class="sdof-watch" role="timer" aria-live="off" aria-label="stopwatch">stopwatch <b>0.00 s</b></span>
    <button type="button" class="sdof-start">Start</button>
    <button type="button" class="sdof-reset">Reset</button>
    <label class="sdof-line-switch"><input type="checkbox" class="sdof-line-on" checked> reference line</label>`;
  parentElement.appendChild(panel);
  const face = panel.querySelector(".sdof-watch b");
  const startButton = panel.querySelector(".sdof-start");
  const watch = (shared.watch ||= { running: false, since: 0, elapsed: 0 });
  const watchedTime = () => {
    const gd = charts()[0];
    return gd ? shownTime(gd) : 0;
  };
  const reading = () =>
    watch.elapsed + (watch.running ? Math.max(0, watchedTime() - watch.since) : 0);
  // Written only when it changes: a write on every frame costs the animation its frame rate.
  const shownText = (element, text) => { if (element.textContent !== text) element.textContent = text; };
  function showWatch() {
    const seconds = reading();
    shownText(face, `${seconds.toFixed(2)} s`);
    shownText(startButton, watch.running ? "Stop" : "Start");
    panel.dataset.seconds = seconds.toFixed(4);
  }
  function run() {
    if (stopped) return;
    showWatch();
    if (watch.running) requestAnimationFrame(run);
  }
  startButton.addEventListener("click", () => {
    if (watch.running) watch.elapsed += Math.max(0, watchedTime() - watch.since);
    else watch.since = watchedTime();
    watch.running = !watch.running;
    run();
  });
  panel.querySelector(".sdof-reset").addEventListener("click", () => {
    watch.running = false;
    watch.elapsed = 0;
    showWatch();
  });
  const lineSwitch = panel.querySelector(".sdof-line-on");
  lineSwitch.checked = shared.lineOn !== false;
  lineSwitch.addEventListener("change", () => {
    shared.lineOn = lineSwitch.checked;
    attached.forEach(({ overlay }) => overlay.line.classList.toggle("sdof-hidden", !lineSwitch.checked));
  });

  // ---- Plot coordinates <-> pixels of the mechanism's axes, relative to the graph div.
  function axes(gd, app) {
    const fl = gd._fullLayout;
    const along = app.along === "x" ? fl.xaxis : fl.yaxis;
    const across = app.along === "x" ? fl.yaxis : fl.xaxis;
    const px = (axis, v) => axis._offset + axis.l2p(v);
    return {
      // a box of along and across ranges, in px: {left, top, width, height}
      box(alongRange, acrossRange) {
        const a = alongRange.map((v) => px(along, v));
        const c = acrossRange.map((v) => px(across, v));
        const [xs, ys] = app.along === "x" ? [a, c] : [c, a];
        return {
          left: Math.min(...xs), top: Math.min(...ys),
          width: Math.abs(xs[1] - xs[0]), height: Math.abs(ys[1] - ys[0]),
        };
      },
      alongAt(event) {
        const rect = gd.getBoundingClientRect();
        const p = app.along === "x" ? event.clientX - rect.left : event.clientY - rect.top;
        return along.p2l(p - along._offset);
      },
      alongPx: (v) => px(along, v),
    };
  }

  const onStep = (x) => {
    const reach = Math.min(control.max, apparatusOf(charts()[0] || {}) ? apparatusOf(charts()[0]).reach : control.max);
    const kept = Math.min(Math.max(x, Math.max(control.min, -reach)), reach);
    return Number((Math.round(kept / control.step) * control.step).toFixed(control.decimals));
  };

  // Where a key moves a value x (m) along the ruler, null for a key that does not move it.
  const KEY_STEP = 10 * control.step; // m: 0.01 m, a fifth of the ruler's ticks
  function keyTarget(key, x, reach) {
    const moves = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1, PageUp: 10, PageDown: -10 };
    if (key === "Home") return -reach;
    if (key === "End") return reach;
    return key in moves ? x + moves[key] * KEY_STEP : null;
  }

  // The drawing held still at displacement x (m): every moving trace from the affine maps.
  function hold(gd, x) {
    const app = apparatusOf(gd);
    const t = app.traces, k = app.along;
    const at = ([a, b]) => a + b * x;
    const centre = at(app.centre);
    const data = [{ ["d" + k]: at(app.spacing) }, { base: at(app.face) }, { [k]: [centre, centre] }];
    const traces = [t.spring, t.mass, t["velocity arrow"]];
    if ("force arrow" in t) {
      data.push({ [k]: [centre, centre] });
      traces.push(t["force arrow"]);
    }
    data.push({ y: [0, Math.round(app.held_energy * x * x), 0, 0] }, { text: `t = ${(0).toFixed(app.decimals)} s` }, { x: [0, 0] });
    traces.push(t.energy, t.clock, t.playhead);
    quiet(Plotly.animate(gd, { data, traces }, STILL));
    Object.assign(clockOf(gd), { from: 0, to: 0, duration: 0 });
  }

  // ---- One chart: the lane the mass slides in, the reference line, the clock's listeners.
  function attach(gd) {
    const overlay = document.createElement("div");
    overlay.className = "sdof-overlay";
    overlay.innerHTML = `
      <div class="sdof-lane" role="slider" tabindex="0" aria-label="the mass on the ruler, x₀ (m): arrow keys move it, Enter lets it go"></div>
      <div class="sdof-line" role="slider" tabindex="0" aria-label="reference line on the ruler (m)"><i></i><span></span></div>
      <div class="sdof-held sdof-hidden"></div>`;
    const lane = overlay.querySelector(".sdof-lane");
    const line = overlay.querySelector(".sdof-line");
    const held = overlay.querySelector(".sdof-held");
    overlay.line = line;
    line.classList.toggle("sdof-hidden", shared.lineOn === false);
    gd.appendChild(overlay);
    const lineState = (gd.sdofLine ||= { x: 0 });

    function place() {
      const app = apparatusOf(gd);
      if (!app || !gd._fullLayout || !gd._fullLayout.xaxis) return;
      const ax = axes(gd, app);
      const box = ax.box(app.lane_along, app.lane_across);
      Object.assign(lane.style, { left: `${box.left}px`, top: `${box.top}px`, width: `${box.width}px`, height: `${box.height}px` });
      const p = app.face[0] + app.face[1] * lineState.x;
      const span = ax.box([p, p], app.line_across);
      const grip = 24; // px: the line's grip, wider than the line itself
      if (app.along === "x") {
        Object.assign(line.style, { left: `${span.left - grip / 2}px`, top: `${span.top}px`, width: `${grip}px`, height: `${span.height}px` });
      } else {
        Object.assign(line.style, { left: `${span.left}px`, top: `${span.top - grip / 2}px`, width: `${span.width}px`, height: `${grip}px` });
      }
      line.classList.toggle("sdof-across", app.along !== "x");
      line.querySelector("span").textContent = `${lineState.x.toFixed(control.decimals)} m`;
      line.dataset.x = String(lineState.x);
    }

    // Drag the mass: it follows the pointer (by where it was grabbed) on the x0 slider's step.
    let grab = null;
    lane.addEventListener("pointerdown", (event) => {
      const app = apparatusOf(gd);
      event.preventDefault();
      lane.setPointerCapture(event.pointerId);
      const all = charts();
      all.forEach((g) => quiet(Plotly.animate(g, [null], STILL)));
      const ax = axes(gd, app);
      const mass = gd.querySelector("g.barlayer g.trace path");
      const pointer = ax.alongAt(event);
      let offset = 0;
      if (mass) {
        const r = mass.getBoundingClientRect();
        const rect = gd.getBoundingClientRect();
        const mid = app.along === "x" ? r.left + r.width / 2 - rect.left : r.top + r.height / 2 - rect.top;
        const shownCentre = (app.along === "x" ? gd._fullLayout.xaxis : gd._fullLayout.yaxis).p2l(
          mid - (app.along === "x" ? gd._fullLayout.xaxis : gd._fullLayout.yaxis)._offset);
        if (Math.abs(pointer - shownCentre) <= Math.abs(app.block) / 2) offset = shownCentre - pointer;
      }
      grab = { offset, x: null, pending: false };
      move(event);
    });
    function move(event) {
      if (!grab) return;
      const app = apparatusOf(gd);
      const centre = axes(gd, app).alongAt(event) + grab.offset;
      const x = onStep((centre - app.centre[0]) / app.centre[1]);
      if (x === grab.x) return;
      grab.x = x;
      held.textContent = `x₀ = ${x.toFixed(control.decimals)} m`;
      held.classList.remove("sdof-hidden");
      const lanePx = lane.getBoundingClientRect(), rect = gd.getBoundingClientRect();
      Object.assign(held.style, { left: `${lanePx.left - rect.left}px`, top: `${lanePx.top - rect.top - 30}px` });
      if (!grab.pending) {
        grab.pending = true;
        requestAnimationFrame(() => {
          if (!grab) return;
          grab.pending = false;
          charts().forEach((g) => hold(g, grab.x));
        });
      }
    }
    lane.addEventListener("pointermove", move);
    function release(event) {
      if (!grab) return;
      const x = grab.x;
      grab = null;
      held.classList.add("sdof-hidden");
      if (x !== null) {
        charts().forEach((g) => hold(g, x));
        setTriggerValue("released", { x0: x, at: Date.now() });
      }
    }
    lane.addEventListener("pointerup", release);
    lane.addEventListener("pointercancel", release);

    // The keyboard: arrow keys (Page Up/Down ten times as far, Home/End the ends) move the held
    // mass along the ruler by KEY_STEP m, on the slider's step; Enter or Space lets it go;
    // Escape puts it back.
    let keyed = null;
    lane.addEventListener("keydown", (event) => {
      const app = apparatusOf(gd);
      if (!app) return;
      if (event.key === "Enter" || event.key === " ") {
        event.preventDefault();
        if (keyed === null) return;
        const x = keyed;
        keyed = null;
        held.classList.add("sdof-hidden");
        setTriggerValue("released", { x0: x, at: Date.now() });
        return;
      }
      if (event.key === "Escape" && keyed !== null) {
        keyed = null;
        held.classList.add("sdof-hidden");
        charts().forEach((g) => hold(g, apparatusOf(g).x0));
        return;
      }
      const from = keyed === null ? app.x0 : keyed;
      const to = keyTarget(event.key, from, app.reach);
      if (to === null) return;
      event.preventDefault();
      if (keyed === null) charts().forEach((g) => quiet(Plotly.animate(g, [null], STILL)));
      keyed = onStep(to);
      held.textContent = `x₀ = ${keyed.toFixed(control.decimals)} m`;
      held.classList.remove("sdof-hidden");
      const lanePx = lane.getBoundingClientRect(), rect = gd.getBoundingClientRect();
      Object.assign(held.style, { left: `${lanePx.left - rect.left}px`, top: `${lanePx.top - rect.top - 30}px` });
      lane.setAttribute("aria-valuenow", String(keyed));
      lane.setAttribute("aria-valuetext", held.textContent);
      charts().forEach((g) => hold(g, keyed));
    });
    lane.addEventListener("blur", () => {
      if (keyed === null) return;
      keyed = null;
      held.classList.add("sdof-hidden");
    });

    // The reference line: dragged by its label (the handle) along the motion, it reads on the
    // ruler's scale. The line itself lets the pointer through, to the mass and the ruler's ticks
    // it crosses.
    let sliding = false;
    line.addEventListener("pointerdown", (event) => {
      event.preventDefault();
      event.target.setPointerCapture(event.pointerId);
      sliding = true;
    });
    line.addEventListener("pointermove", (event) => {
      if (!sliding) return;
      const app = apparatusOf(gd);
      const x = (axes(gd, app).alongAt(event) - app.face[0]) / app.face[1];
      const reach = 1.2 * app.reach;
      lineState.x = Number(Math.min(reach, Math.max(-reach, x)).toFixed(control.decimals));
      place();
    });
    line.addEventListener("keydown", (event) => {
      const app = apparatusOf(gd);
      if (!app) return;
      const reach = 1.2 * app.reach;
      const to = keyTarget(event.key, lineState.x, reach);
      if (to === null) return;
      event.preventDefault();
      lineState.x = Number(Math.min(reach, Math.max(-reach, to)).toFixed(control.decimals));
      line.setAttribute("aria-valuenow", String(lineState.x));
      line.setAttribute("aria-valuetext", `${lineState.x.toFixed(control.decimals)} m`);
      place();
    });
    const endSlide = () => { sliding = false; };
    line.addEventListener("pointerup", endSlide);
    line.addEventListener("pointercancel", endSlide);

    // The clock follows the keyframes Plotly starts; the other chart follows this one's buttons.
    const onFrame = (event) => {
      const app = apparatusOf(gd);
      const index = Number(String(event.name).replace("frame ", ""));
      const now = performance.now();
      const duration = (event.animation && event.animation.transition && event.animation.transition.duration) || 0;
      Object.assign(clockOf(gd), { from: shownTime(gd, now), to: index * app.step, wall: now, duration });
    };
    const onInterrupt = () => {
      const now = performance.now();
      const t = shownTime(gd, now);
      Object.assign(clockOf(gd), { from: t, to: t, wall: now, duration: 0 });
    };
    const others = () => charts().filter((g) => g !== gd);
    const onButton = (event) => others().forEach((g) => quiet(Plotly.animate(g, ...event.button.args)));
    const onSlider = (event) => {
      if (event.interaction) others().forEach((g) => quiet(Plotly.animate(g, ...event.step.args)));
    };
    gd.on("plotly_afterplot", place);
    gd.on("plotly_relayout", place);
    gd.on("plotly_animatingframe", onFrame);
    gd.on("plotly_animationinterrupted", onInterrupt);
    gd.on("plotly_buttonclicked", onButton);
    gd.on("plotly_sliderchange", onSlider);
    const cleanup = () => {
      overlay.remove();
      if (gd.removeListener) {
        gd.removeListener("plotly_afterplot", place);
        gd.removeListener("plotly_relayout", place);
        gd.removeListener("plotly_animatingframe", onFrame);
        gd.removeListener("plotly_animationinterrupted", onInterrupt);
        gd.removeListener("plotly_buttonclicked", onButton);
        gd.removeListener("plotly_sliderchange", onSlider);
      }
    };
    attached.set(gd, { overlay, place, cleanup });
    place();
  }

  // The width (px) inside the page's main column's padding, 0 before it is laid out.
  function columnWidth() {
    const column = document.querySelector(MAIN_COLUMN);
    if (!column) return 0;
    const style = getComputedStyle(column);
    return column.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
  }

  function scan() {
    if (stopped) return;
    const present = charts();
    attached.forEach((entry, gd) => {
      if (!present.includes(gd) || !gd.contains(entry.overlay)) {
        entry.cleanup();
        attached.delete(gd);
      }
    });
    present.forEach((gd) => attached.has(gd) || attach(gd));
    // A phone: tell the page the width, so that it draws the narrow layout (a relayout here
    // would be undone by the chart's own redraw). Measured on the page's column before the
    // chart is drawn (the chart spans it), so the narrow layout can come with the first draw;
    // sent once per value and render (the page answers with a new render).
    const width = present.length ? present[0].clientWidth : columnWidth();
    const narrow = width > 0 && width < data.narrow_below;
    if (width > 0 && narrow !== Boolean(data.narrow) && sentNarrow !== narrow) {
      sentNarrow = narrow;
      setStateValue("narrow", narrow);
    }
    // Released or clicked: play from the new start as soon as every chart shows it.
    if (data.play && shared.played !== data.play && present.length) {
      const ready = present.every((gd) => Math.abs(apparatusOf(gd).x0 - data.x0) < 1e-9);
      if (ready) {
        shared.played = data.play;
        present.forEach((gd) => {
          const play = gd.layout.updatemenus[0].buttons[0].args;
          quiet(Plotly.animate(gd, ...play));
        });
      }
    }
  }
  const scanner = setInterval(scan, 200);
  const placeAll = () => attached.forEach((entry) => entry.place());
  window.addEventListener("resize", placeAll);
  scan();
  run();
  const stop = () => {
    if (stopped) return;
    stopped = true;
    clearInterval(scanner);
    window.removeEventListener("resize", placeAll);
    attached.forEach((entry) => entry.cleanup());
    panel.remove();
    if (shared.stop === stop) shared.stop = null;
  };
  shared.stop = stop;
  return stop;
}
