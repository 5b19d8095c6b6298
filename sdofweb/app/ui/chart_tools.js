// The charts' own tools: the keyboard for their controls, and the toolbar's exports.
//
// Keyboard: Plotly draws its sliders and buttons in SVG, which Tab never reaches. Over each one
// this lays a focusable stand-in (a button, or an element with the slider role) that lets the
// mouse through; a key press on it works Plotly's own control as a pointer would (a click on the
// button, a press on the slider's step), so every listener of Plotly's events (the apparatus's
// second chart, the read-outs) follows as it does for a mouse.
//
// Exports: the toolbar's camera writes the figure of the saved system, with the title and the
// caption the app put in toImageButtonOptions.sdofweb, without the chart's sliders and buttons
// and without the curves only a chart slider draws (trace.meta.control); a button beside it
// writes the plotted data as a CSV after the app's header block.
export default function () {
  const shared = (window.sdofwebChartTools ||= {});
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

  // ---- Exports.
  const exportsOf = (gd) => ((gd._context && gd._context.toImageButtonOptions) || {}).sdofweb;
  const drawn = (trace) => trace.visible !== false && trace.visible !== "legendonly"
    && !(trace.meta && trace.meta.control);
  const plain = (text) => String(text ?? "").replace(/<br\s*\/?>/gi, " ").replace(/<[^>]*>/g, "")
    .replace(/&lt;/g, "<").replace(/&gt;/g, ">").replace(/&amp;/g, "&").replace(/\s+/g, " ").trim();
  // Lines of at most `width` characters, broken between words.
  function wrap(text, width) {
    const lines = [];
    let line = "";
    for (const word of text.split(" ")) {
      if (line && line.length + 1 + word.length > width) { lines.push(line); line = word; }
      else line = line ? `${line} ${word}` : word;
    }
    return line ? [...lines, line] : lines;
  }
  const escape = (text) => text.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");

  // The figure as a report shows it: the drawn traces of the saved system, no controls, the
  // title and caption above the plots (the figure grows by their height). Also used by the tests.
  const TITLE_LINE = 24, CAPTION_LINE = 18, PAD = 10; // px
  function exportFigure(gd) {
    const info = exportsOf(gd) || {};
    const full = gd._fullLayout, margin = { ...full.margin };
    const width = full.width;
    const title = wrap(plain(info.title), Math.floor(width / 9.5));
    const caption = wrap(plain(info.caption), Math.max(40, Math.floor(width / 7.2)));
    const heading = PAD + TITLE_LINE * title.length + CAPTION_LINE * caption.length + PAD;
    const controls = (gd.layout.sliders || []).length > 0;
    const bottom = controls ? Math.min(margin.b, 70) : margin.b; // the slider's room, given back
    const height = full.height + heading - (margin.b - bottom);
    const top = margin.t + heading;
    // Annotations anchored at the plots' top edge, shifted up to the figure's top in px: unlike
    // a title of several lines, an annotation's box is placed by its whole height.
    const text = (lines, size, shift, bold) => ({
      text: lines.map((line) => (bold ? `<b>${escape(line)}</b>` : escape(line))).join("<br>"),
      xref: "paper", yref: "paper", x: 0, y: 1, xanchor: "left", yanchor: "top", align: "left",
      xshift: PAD - margin.l, yshift: top - shift, showarrow: false, font: { size },
    });
    const layout = {
      ...gd.layout, sliders: [], updatemenus: [], width, height,
      margin: { ...margin, t: top, b: bottom },
      annotations: [...(gd.layout.annotations || []),
        text(title, 17, PAD, true), text(caption, 13, PAD + TITLE_LINE * title.length, false)],
    };
    const legend = full.legend;
    if (legend && legend.yref === "container") { // as far below the heading as it was below the top
      const below = (1 - legend.y) * full.height;
      layout.legend = { ...gd.layout.legend, y: 1 - (below + heading) / height };
    }
    const data = gd.data.filter(drawn).map((trace) => ({ ...trace }));
    return { data, layout, width, height };
  }

  function download(url, name) {
    const link = document.createElement("a");
    link.href = url;
    link.download = name;
    document.body.appendChild(link);
    link.click();
    link.remove();
  }

  function downloadImage(gd) {
    const opts = gd._context.toImageButtonOptions || {};
    const { data, layout, width, height } = exportFigure(gd);
    Plotly.toImage({ data, layout, config: { displayModeBar: false } },
      { format: "png", width, height, scale: opts.scale || 2 })
      .then((url) => download(url, `${opts.filename || "sdofweb"}.png`))
      .catch((error) => console.warn("sdofweb: the figure could not be exported", error));
  }

  // A trace's points: x as drawn (x0 + i dx where the trace gives no x) and y. Numbers the app
  // sent as float32 are written to the 8 digits float32 holds (0.1, not 0.10000000149011612).
  const values = (array) => Array.from(array || [],
    array instanceof Float32Array ? (v) => Number(v.toPrecision(8)) : (v) => v);
  function points(trace) {
    const y = values(trace.y);
    const x = trace.x ? values(trace.x)
      : y.map((_, i) => (trace.x0 ?? 0) + i * (trace.dx ?? 1));
    return { x, y };
  }
  // An axis's title; for an axis without one (the upper of two panels that share x), the first
  // titled axis of its letter.
  const axisTitle = (gd, letter, id) => {
    const titleOf = (axis) => plain(axis && axis.title && axis.title.text);
    const own = titleOf(gd._fullLayout[`${letter}axis${(id || letter).slice(1)}`]);
    if (own) return own;
    const named = Object.keys(gd._fullLayout).filter((key) => key.startsWith(`${letter}axis`))
      .map((key) => titleOf(gd._fullLayout[key])).find(Boolean);
    return named || letter;
  };
  // A trace's name in a column's title; where traces share a name (a family of curves), the
  // hover box's side label tells them apart (e.g. "ζ = 0.2") if it differs among them.
  const sideLabel = (trace) =>
    plain(((trace.hovertemplate || "").match(/<extra>(.*?)<\/extra>/) || [])[1]);
  function traceName(trace, i, traces, names) {
    const name = names[i], side = sideLabel(trace);
    const sides = new Set(traces.filter((_, j) => names[j] === name).map(sideLabel));
    return sides.size > 1 && side ? `${name} (${side})` : name;
  }
  const cell = (value) => {
    if (value === null || value === undefined || Number.isNaN(value)) return "";
    const text = String(value);
    return /[",\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
  };
  const same = (a, b) => a.length === b.length && a.every((value, i) => value === b[i]);

  // The plotted data: an x column, then a y column for each trace drawn against it (traces
  // that share their x share the column), named "<trace>: <axis title>"; empty cells where a
  // column is shorter; every number as JavaScript prints it (the shortest that reads back).
  function figureCsv(gd) {
    const info = exportsOf(gd) || {};
    const columns = []; // {name, values}
    let shared = null; // the last x column and its title
    // Plotly's full data: arrays decoded (the app sends them base64-encoded), defaults filled in
    const traces = gd._fullData.filter(drawn).filter((trace) => trace.y && trace.y.length);
    const names = traces.map((trace, i) => plain(trace.name) || `trace ${i + 1}`);
    traces.forEach((trace, i) => {
      const { x, y } = points(trace);
      const name = traceName(trace, i, traces, names);
      const xTitle = axisTitle(gd, "x", trace.xaxis), yTitle = axisTitle(gd, "y", trace.yaxis);
      if (!shared || shared.title !== xTitle || !same(shared.values, x)) {
        shared = { title: xTitle, values: x };
        columns.push({ name: xTitle, values: x });
      }
      columns.push({ name: `${name}: ${yTitle}`, values: y });
    });
    const rows = Math.max(0, ...columns.map((column) => column.values.length));
    const lines = [...(info.header || []),
      `# read: pandas.read_csv(path, comment="#"); an empty cell is a point the curve does not have`,
      columns.map((column) => cell(column.name)).join(",")];
    for (let r = 0; r < rows; r++) lines.push(columns.map((column) => cell(column.values[r])).join(","));
    return lines.join("\n") + "\n";
  }

  function downloadCsv(gd) {
    const opts = gd._context.toImageButtonOptions || {};
    const blob = new Blob([figureCsv(gd)], { type: "text/csv" });
    const url = URL.createObjectURL(blob);
    download(url, `${opts.filename || "sdofweb"}.csv`);
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
  }

  const CSV_ICON = '<svg viewBox="0 0 24 24" width="16" height="16" aria-hidden="true"><path '
    + 'fill="currentColor" d="M4 3h11l5 5v13H4zm10 1.5V9h4.5zM7 12v2h3v-2zm5 0v2h5v-2zm-5 '
    + '4v2h3v-2zm5 0v2h5v-2z"/></svg>';

  // The camera of a chart the app described writes the figure of the saved system: a listener
  // on the document, in the capture phase, comes before Plotly's own on the button.
  function onCamera(event) {
    const button = event.target.closest && event.target.closest(".modebar-btn");
    const gd = button && button.closest(".js-plotly-plot");
    if (!gd || !exportsOf(gd) || !(button.getAttribute("data-title") || "").startsWith("Download plot")) return;
    event.preventDefault();
    event.stopImmediatePropagation();
    downloadImage(gd);
  }
  document.addEventListener("click", onCamera, true);

  function equipExports(gd) {
    if (!exportsOf(gd)) return;
    const camera = gd.querySelector('.modebar-btn[data-title^="Download plot"]');
    if (!camera || camera.parentElement.querySelector(".sdof-csv")) return;
    const button = document.createElement("button"); // as Plotly's own: a button Tab reaches
    button.type = "button";
    button.className = "modebar-btn sdof-csv";
    button.setAttribute("rel", "tooltip");
    button.setAttribute("data-title", "Download the plotted data as CSV");
    button.setAttribute("aria-label", "Download the plotted data as CSV");
    button.innerHTML = CSV_ICON;
    button.addEventListener("click", (event) => { event.preventDefault(); downloadCsv(gd); });
    camera.after(button);
  }
  shared.exportFigure = exportFigure;
  shared.figureCsv = figureCsv;

  function scan() {
    if (stopped) return;
    document.querySelectorAll("[data-testid=stPlotlyChart] .js-plotly-plot").forEach((gd) => {
      if (!gd._fullLayout) return;
      if (!gd.sdofKeys && gd.on) {
        gd.sdofKeys = true;
        gd.on("plotly_afterplot", () => { equip(gd); equipExports(gd); });
        gd.on("plotly_sliderchange", () => equip(gd));
      }
      equip(gd);
      equipExports(gd);
    });
  }
  const scanner = setInterval(scan, 500);
  scan();
  const stop = () => {
    stopped = true;
    clearInterval(scanner);
    document.removeEventListener("click", onCamera, true);
    if (shared.stop === stop) shared.stop = null;
  };
  shared.stop = stop;
  return stop;
}
