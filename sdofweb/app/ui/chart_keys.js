// The keyboard for the charts' own controls: Plotly draws its sliders and buttons in SVG, which
// Tab never reaches. Over each one this lays a focusable stand-in (a button, or an element with
// the slider role) that lets the mouse through; a key press on it works Plotly's own control as
// a pointer would (a click on the button, a press on the slider's step), so every listener of
// Plotly's events (the apparatus's second chart, the read-outs) follows as it does for a mouse.
export default function () {
  const shared = (window.sdofwebChartKeys ||= {});
  if (shared.stop) shared.stop();
  const STEPS = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1 };
  let stopped = false;

  function place(element, target, layer) {
    const r = target.getBoundingClientRect(), origin = layer.getBoundingClientRect();
    Object.assign(element.style, {
      left: `${r.left - origin.left}px`, top: `${r.top - origin.top}px`,
      width: `${r.width}px`, height: `${r.height}px`,
    });
  }
  const mouse = (type, target, x, y) => target.dispatchEvent(new MouseEvent(type, {
    bubbles: true, cancelable: true, view: window, clientX: x, clientY: y, button: 0,
  }));

  // A slider's visible step i pressed where a pointer would press it (its tick).
  function press(gd, group, i) {
    const rail = group.querySelector("rect.slider-rail-touch-rect");
    const tick = group.querySelectorAll("rect.slider-tick-rect")[i];
    if (!rail || !tick) return;
    const t = tick.getBoundingClientRect(), r = rail.getBoundingClientRect();
    const x = t.left + t.width / 2, y = r.top + r.height / 2;
    mouse("mousedown", rail, x, y);
    mouse("mouseup", gd, x, y);
  }
  const activeIndex = (opts) => Math.max(0, opts._visibleSteps.findIndex((s) => s._index === opts.active));

  function sliderKeys(gd, group, stand) {
    const opts = group.__data__;
    if (!opts || !opts._visibleSteps) return;
    const count = opts._visibleSteps.length;
    const now = activeIndex(opts);
    const name = ((opts.currentvalue && opts.currentvalue.prefix) || "").replace(/[=:]\s*$/, "").trim();
    stand.setAttribute("aria-label", name || (opts.name ? opts.name : "time slider"));
    stand.setAttribute("aria-valuemin", "0");
    stand.setAttribute("aria-valuemax", String(count - 1));
    stand.setAttribute("aria-valuenow", String(now));
    stand.setAttribute("aria-valuetext", String(opts._visibleSteps[now].label));
  }

  function equip(gd) {
    let layer = gd.querySelector(":scope > .sdof-keys");
    if (!layer) {
      layer = document.createElement("div");
      layer.className = "sdof-keys";
      gd.appendChild(layer);
    }
    // Buttons (updatemenus): one stand-in each, in Plotly's order.
    const buttons = [...gd.querySelectorAll("g.updatemenu-button")];
    const standIns = [...layer.querySelectorAll(":scope > button.sdof-key")];
    buttons.forEach((button, i) => {
      let stand = standIns[i];
      if (!stand) {
        stand = document.createElement("button");
        stand.type = "button";
        stand.className = "sdof-key";
        stand.addEventListener("click", () => {
          const now = gd.querySelectorAll("g.updatemenu-button")[i];
          if (now) now.dispatchEvent(new MouseEvent("click", { bubbles: true, view: window }));
        });
        layer.insertBefore(stand, layer.querySelector(":scope > .sdof-slider-key"));
      }
      stand.setAttribute("aria-label", button.textContent.trim());
      place(stand, button, layer);
    });
    standIns.slice(buttons.length).forEach((stand) => stand.remove());
    // Sliders: one stand-in with the slider role each, over its rail and ticks.
    const groups = [...gd.querySelectorAll("g.slider-group")];
    const sliders = [...layer.querySelectorAll(":scope > .sdof-slider-key")];
    groups.forEach((group, i) => {
      let stand = sliders[i];
      if (!stand) {
        stand = document.createElement("div");
        stand.className = "sdof-key sdof-slider-key";
        stand.tabIndex = 0;
        stand.setAttribute("role", "slider");
        stand.addEventListener("keydown", (event) => {
          const g = gd.querySelectorAll("g.slider-group")[i];
          const opts = g && g.__data__;
          if (!opts || !opts._visibleSteps) return;
          const count = opts._visibleSteps.length, now = activeIndex(opts);
          const page = Math.max(1, Math.round(count / 10));
          const to = {
            Home: 0, End: count - 1, PageUp: now + page, PageDown: now - page,
          }[event.key] ?? (event.key in STEPS ? now + STEPS[event.key] : null);
          if (to === null) return;
          event.preventDefault();
          press(gd, g, Math.min(count - 1, Math.max(0, to)));
          requestAnimationFrame(() => sliderKeys(gd, g, stand));
        });
        layer.appendChild(stand);
      }
      const rail = group.querySelector("rect.slider-rail-touch-rect");
      if (rail) place(stand, rail, layer);
      sliderKeys(gd, group, stand);
    });
    sliders.slice(groups.length).forEach((stand) => stand.remove());
  }

  function scan() {
    if (stopped) return;
    document.querySelectorAll("[data-testid=stPlotlyChart] .js-plotly-plot").forEach((gd) => {
      if (!gd._fullLayout) return;
      if (!gd.sdofKeys && gd.on) {
        gd.sdofKeys = true;
        gd.on("plotly_afterplot", () => equip(gd));
        gd.on("plotly_sliderchange", () => equip(gd));
      }
      equip(gd);
    });
  }
  const scanner = setInterval(scan, 500);
  scan();
  const stop = () => {
    stopped = true;
    clearInterval(scanner);
    if (shared.stop === stop) shared.stop = null;
  };
  shared.stop = stop;
  return stop;
}
