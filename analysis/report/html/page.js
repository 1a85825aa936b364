// The results page: reads the data block sarbench embedded, keeps the view
// in the URL hash (metric, by, trial, filter, sort, x) and draws the table,
// the Vega charts and the trial map from it. Nothing is fetched.
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("sarbench-data").textContent);
  var statusEl = document.getElementById("status");
  var SVG = "http://www.w3.org/2000/svg";
  // Tableau's 10 colours, then 10 lighter ones: distinct for up to 20 groups.
  var PALETTE = ["#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7", "#9c755f",
                 "#bab0ac", "#1f77b4", "#aec7e8", "#ffbb78", "#98df8a", "#ff9896", "#c5b0d5", "#c49c94", "#f7b6d2",
                 "#dbdb8d", "#9edae5"];
  // ColorBrewer YlOrRd, as the SVG coverage plot draws the prior.
  var RAMP = ["#ffffcc", "#ffeda0", "#fed976", "#feb24c", "#fd8d3c", "#fc4e2a", "#e31a1c", "#bd0026", "#800026"];

  // ---- State in the hash -------------------------------------------------
  function readHash() {
    var s = {};
    location.hash.replace(/^#/, "").split("&").forEach(function (part) {
      if (!part) return;
      var eq = part.indexOf("=");
      var k = decodeURIComponent(eq < 0 ? part : part.slice(0, eq));
      s[k] = eq < 0 ? "" : decodeURIComponent(part.slice(eq + 1).replace(/\+/g, " "));
    });
    var state = {};
    state.metric = data.metrics.indexOf(s.metric) >= 0 ? s.metric : defaultMetric();
    var by = (s.by !== undefined ? s.by.split(",") : data.default_by).filter(function (c) {
      return data.columns.indexOf(c) >= 0;
    });
    state.by = by.length ? by : ["algorithm"];
    state.filter = s.filter || "";
    state.sort = s.sort || "";
    state.desc = s.desc === "1";
    state.x = s.x === "distance" ? "distance" : "time";
    var mapped = data.trials.filter(function (t) { return t.scene !== undefined; });
    var chosen = mapped.filter(function (t) { return t.id === s.trial; })[0];
    state.trial = chosen ? chosen.id : (mapped.length ? mapped[0].id : "");
    return state;
  }
  function writeHash(state) {
    var parts = ["metric=" + encodeURIComponent(state.metric), "by=" + state.by.map(encodeURIComponent).join(",")];
    if (state.trial) parts.push("trial=" + encodeURIComponent(state.trial));
    if (state.filter) parts.push("filter=" + encodeURIComponent(state.filter));
    if (state.sort) parts.push("sort=" + encodeURIComponent(state.sort) + (state.desc ? "&desc=1" : ""));
    if (state.x !== "time") parts.push("x=" + state.x);
    var hash = "#" + parts.join("&");
    if (location.hash !== hash) location.hash = hash;  // hashchange redraws
  }
  function update(change) {
    var state = readHash();
    Object.keys(change).forEach(function (k) { state[k] = change[k]; });
    writeHash(state);
  }
  function defaultMetric() {
    return data.metrics.indexOf("pos") >= 0 ? "pos" : data.metrics.indexOf("path_length_m") >= 0 ? "path_length_m"
                                                                                                  : data.metrics[0];
  }

  // ---- Numbers -------------------------------------------------------------
  // Integers as integers; other values to 4 significant digits (trailing
  // zeros kept, so 0.99998 reads 1.000 beside an exact 1).
  function fmt(v) {
    if (v === null || v === undefined || !isFinite(v)) return "";
    if (Number.isInteger(v)) return String(v);
    var a = Math.abs(v);
    if (a >= 1e4) return String(Math.round(v));
    if (a >= 1e-3) return Number(v).toPrecision(4);
    return Number(v).toExponential(2);
  }
  function label(name) { return data.labels[name] || name; }
  function el(tag, attrs, text) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function svgEl(tag, attrs) {
    var e = document.createElementNS(SVG, tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    return e;
  }

  // ---- Controls -------------------------------------------------------------
  function buildControls() {
    document.getElementById("inputs").textContent = "from " + data.inputs.join(", ") + " \u00b7 " +
      data.trials.length + " trials, " + data.groups.length + " groups";
    var metric = document.getElementById("metric");
    data.metrics.forEach(function (m) { metric.appendChild(el("option", { value: m }, label(m))); });
    metric.addEventListener("change", function () { update({ metric: metric.value }); });
    var by = document.getElementById("by");
    data.columns.forEach(function (c) {
      var box = el("input", { type: "checkbox", value: c, id: "by-" + c });
      box.addEventListener("change", function () {
        var chosen = [];
        by.querySelectorAll("input").forEach(function (b) { if (b.checked) chosen.push(b.value); });
        update({ by: chosen.length ? chosen : ["algorithm"] });
      });
      var l = el("label", { "for": "by-" + c });
      l.appendChild(box);
      l.appendChild(document.createTextNode(" " + label(c)));
      by.appendChild(l);
    });
    var filter = document.getElementById("filter");
    filter.addEventListener("input", function () { update({ filter: filter.value }); });
    var x = document.getElementById("x");
    x.addEventListener("change", function () { update({ x: x.value }); });
    var trial = document.getElementById("trial");
    data.trials.forEach(function (t) {
      if (t.scene === undefined) return;
      trial.appendChild(el("option", { value: t.id }, t.id + ": " + trialLabel(t)));
    });
    trial.addEventListener("change", function () { update({ trial: trial.value }); });
    if (!trial.options.length) trial.parentNode.hidden = true;
  }
  function syncControls(state) {
    document.getElementById("metric").value = state.metric;
    document.querySelectorAll("#by input").forEach(function (b) { b.checked = state.by.indexOf(b.value) >= 0; });
    var filter = document.getElementById("filter");
    if (filter.value !== state.filter) filter.value = state.filter;
    document.getElementById("x").value = state.x;
    document.getElementById("trial").value = state.trial;
  }
  // A trial by its values of the default grouping's columns.
  function trialLabel(t) {
    return data.default_by.filter(function (c) { return t.params[c] !== ""; })
      .map(function (c) { return c === "algorithm" ? t.params[c] : c + "=" + t.params[c]; }).join(", ");
  }

  // ---- Filter: words that must all appear in a row's key text --------------
  function matches(text, filter) {
    var words = filter.toLowerCase().split(/\s+/).filter(Boolean);
    text = text.toLowerCase();
    return words.every(function (w) { return text.indexOf(w) >= 0; });
  }

  // ---- Table of the report's groups ----------------------------------------
  function drawTable(state) {
    var table = document.getElementById("groups");
    table.textContent = "";
    var keys = [];
    var multi = data.groups.some(function (g) { return g.experiment !== data.groups[0].experiment; });
    if (multi) keys.push("experiment");
    data.groups.forEach(function (g) {
      Object.keys(g.key).forEach(function (k) { if (keys.indexOf(k) < 0) keys.push(k); });
    });
    // The chosen metric first, then the others in the report's order.
    var metrics = [state.metric].concat(data.metrics.filter(function (m) { return m !== state.metric; }));
    var rows = data.groups.map(function (g) {
      var cells = {};
      keys.forEach(function (k) { cells[k] = k === "experiment" ? g.experiment : (g.key[k] !== undefined ? g.key[k] : ""); });
      return { g: g, cells: cells, text: keys.map(function (k) { return k + "=" + cells[k]; }).join(" ") };
    }).filter(function (r) { return matches(r.text, state.filter); });
    function sortValue(r, col) {
      if (col === "n") return r.g.n_ok;
      if (col === "success") return r.g.success_rate;
      if (keys.indexOf(col) >= 0) {
        var n = Number(r.cells[col]);
        return r.cells[col] !== "" && isFinite(n) ? n : r.cells[col];
      }
      var m = r.g.metrics[col];
      return m && m.median !== null ? m.median : null;
    }
    if (state.sort) {
      rows.sort(function (a, b) {
        var x = sortValue(a, state.sort), y = sortValue(b, state.sort);
        if (x === null || x === undefined) return 1;  // no value: last either way
        if (y === null || y === undefined) return -1;
        var c = typeof x === "number" && typeof y === "number" ? x - y : String(x).localeCompare(String(y));
        return state.desc ? -c : c;
      });
    }
    var thead = el("thead"), tr = el("tr");
    function header(col, text, unit, cls) {
      var th = el("th", { "class": cls + (state.sort === col ? " sorted" + (state.desc ? " desc" : "") : ""),
                          title: "sort by " + text });
      th.textContent = text;
      if (unit) th.appendChild(el("span", { "class": "unit" }, " " + unit));
      th.addEventListener("click", function () {
        update({ sort: col, desc: state.sort === col ? !state.desc : false });
      });
      tr.appendChild(th);
    }
    keys.forEach(function (k) { header(k, label(k), "", "key"); });
    header("n", "ok / n", "", "");
    header("success", "success", "", "");
    metrics.forEach(function (m) {
      header(m, label(m), "median [95% CI]", m === state.metric ? "chosen" : "");
    });
    thead.appendChild(tr);
    table.appendChild(thead);
    var tbody = el("tbody");
    rows.forEach(function (r) {
      var row = el("tr");
      keys.forEach(function (k) { row.appendChild(el("td", { "class": "key" }, r.cells[k])); });
      row.appendChild(el("td", {}, r.g.n_ok + " / " + r.g.n_total));
      row.appendChild(el("td", {}, fmt(r.g.success_rate)));
      metrics.forEach(function (m) {
        var td = el("td", { "class": m === state.metric ? "chosen" : "" });
        var s = r.g.metrics[m];
        if (s && s.median !== null) {
          td.appendChild(document.createTextNode(fmt(s.median)));
          if (s.ci95[0] !== null && s.n > 1)
            td.appendChild(el("span", { "class": "ci" }, " [" + fmt(s.ci95[0]) + ", " + fmt(s.ci95[1]) + "]"));
          td.title = "n=" + s.n + ", mean " + fmt(s.mean) + ", q1 " + fmt(s.q1) + ", q3 " + fmt(s.q3);
        }
        row.appendChild(td);
      });
      tbody.appendChild(row);
    });
    table.appendChild(tbody);
    document.getElementById("table-note").textContent =
      rows.length + " of " + data.groups.length + " groups (as `sarbench report` groups them); click a header to sort";
  }

  // ---- Groups of trials for the charts --------------------------------------
  function trialGroups(state) {
    var groups = [], index = {};
    data.trials.forEach(function (t) {
      var key = state.by.map(function (c) { return t.params[c]; });
      var text = state.by.map(function (c) { return c + "=" + t.params[c]; }).join(" ");
      if (!matches(text + " " + trialLabel(t), state.filter)) return;
      var id = JSON.stringify(key);
      if (!(id in index)) {
        index[id] = groups.length;
        // Named by its non-empty values, the column named beside a number.
        var name = state.by.map(function (c, i) {
          return key[i] === "" ? "" : /^[-0-9.]+$/.test(key[i]) ? label(c) + " " + key[i] : key[i];
        }).filter(Boolean).join(", ");
        groups.push({ name: name || "all", trials: [] });
      }
      groups[index[id]].trials.push(t);
    });
    // Names stay unique: a repeated one gets its number.
    var seen = {};
    groups.forEach(function (g) {
      seen[g.name] = (seen[g.name] || 0) + 1;
      if (seen[g.name] > 1) g.name += " (" + seen[g.name] + ")";
    });
    return groups;
  }
  function quantile(sorted, p) {
    if (!sorted.length) return null;
    var h = (sorted.length - 1) * p, lo = Math.floor(h);
    return sorted[lo] + (h - lo) * ((sorted[Math.min(lo + 1, sorted.length - 1)]) - sorted[lo]);
  }

  var views = [];
  function finalize() {
    views.forEach(function (v) { v.finalize(); });
    views = [];
  }
  function vegaView(spec, container) {
    var view = new vega.View(vega.parse(spec), { renderer: "svg", container: container, hover: true });
    views.push(view);
    return view.runAsync();
  }

  // Horizontal box plots (Tukey whiskers, every trial as a dot): long group
  // names stay readable on the left.
  function drawBox(state) {
    var container = document.getElementById("box");
    container.textContent = "";
    document.getElementById("box-title").textContent = label(state.metric) + " by " + state.by.map(label).join(", ");
    var boxes = [], points = [];
    trialGroups(state).forEach(function (g) {
      var values = g.trials.filter(function (t) { return t.status === "ok"; })
        .map(function (t) { return t.values[state.metric]; })
        .filter(function (v) { return v !== null && v !== undefined; });
      var sorted = values.slice().sort(function (a, b) { return a - b; });
      if (!sorted.length) return;
      var q1 = quantile(sorted, 0.25), q3 = quantile(sorted, 0.75), iqr = q3 - q1;
      var inside = sorted.filter(function (v) { return v >= q1 - 1.5 * iqr && v <= q3 + 1.5 * iqr; });
      boxes.push({ group: g.name, q1: q1, median: quantile(sorted, 0.5), q3: q3, lo: inside[0],
                   hi: inside[inside.length - 1], n: sorted.length, of: g.trials.length });
      g.trials.forEach(function (t, i) {
        var v = t.values[state.metric];
        if (t.status === "ok" && v !== null && v !== undefined)
          points.push({ group: g.name, value: v, trial: t.id, jitter: ((i * 0.618034) % 1) - 0.5 });
      });
    });
    if (!boxes.length) {
      container.appendChild(el("p", { "class": "empty" }, "No successful trial has a value of " + state.metric + "."));
      return Promise.resolve();
    }
    var top = Math.max.apply(null, boxes.map(function (b) { return Math.max(Math.abs(b.lo), Math.abs(b.hi)); }));
    var spec = {
      $schema: "https://vega.github.io/schema/vega/v5.json",
      width: 640, height: Math.max(60, boxes.length * 26), padding: { left: 5, right: 20, top: 5, bottom: 5 },
      data: [{ name: "boxes", values: boxes }, { name: "points", values: points }],
      scales: [
        { name: "y", type: "band", domain: { data: "boxes", field: "group" }, range: "height", padding: 0.3 },
        { name: "x", type: "linear", domain: { fields: [{ data: "boxes", field: "lo" }, { data: "boxes", field: "hi" },
                                                        { data: "points", field: "value" }] },
          range: "width", nice: true, zero: false },
        { name: "colour", type: "ordinal", domain: { data: "boxes", field: "group" }, range: PALETTE }
      ],
      axes: [
        { orient: "bottom", scale: "x", title: label(state.metric), grid: true, gridColor: "#eee", labelFontSize: 12,
          titleFontSize: 13, format: top >= 1e4 ? "~s" : "~r" },
        { orient: "left", scale: "y", labelFontSize: 12, labelLimit: 320 }
      ],
      marks: [
        { type: "rule", from: { data: "boxes" }, encode: { enter: {
            y: { scale: "y", field: "group", band: 0.5 }, x: { scale: "x", field: "lo" }, x2: { scale: "x", field: "hi" },
            stroke: { value: "#555" } } } },
        { type: "rect", from: { data: "boxes" }, encode: { enter: {
            y: { scale: "y", field: "group" }, height: { scale: "y", band: 1 },
            x: { scale: "x", field: "q1" }, x2: { scale: "x", field: "q3" },
            fill: { scale: "colour", field: "group" }, fillOpacity: { value: 0.35 },
            stroke: { scale: "colour", field: "group" },
            tooltip: { signal: "{group: datum.group, median: format(datum.median, '.4~g'), q1: format(datum.q1, '.4~g'), " +
                               "q3: format(datum.q3, '.4~g'), n: datum.n + ' ok of ' + datum.of" + "}" } } } },
        { type: "rect", from: { data: "boxes" }, encode: { enter: {
            y: { scale: "y", field: "group" }, height: { scale: "y", band: 1 },
            x: { scale: "x", field: "median" }, width: { value: 2.5 }, fill: { value: "#222" } } } },
        { type: "symbol", from: { data: "points" }, encode: { enter: {
            y: { scale: "y", field: "group", band: 0.5, offset: { signal: "datum.jitter * bandwidth('y') * 0.7" } },
            x: { scale: "x", field: "value" }, size: { value: 18 }, fill: { value: "#222" }, fillOpacity: { value: 0.55 },
            tooltip: { signal: "'trial ' + datum.trial + ': ' + format(datum.value, '.4~g')" } } } }
      ]
    };
    return vegaView(spec, container);
  }

  // Each group's mean POS curve on a common grid of 120 steps (a trial's
  // curve holds its last value after it ends).
  function drawCurves(state) {
    var section = document.getElementById("curve-section");
    var container = document.getElementById("curves");
    container.textContent = "";
    if (!data.curves.length) { section.hidden = true; return Promise.resolve(); }
    section.hidden = false;
    var key = state.x === "distance" ? "distance_m" : "time_s";
    var groups = trialGroups(state).map(function (g) {
      return { name: g.name, curves: g.trials.filter(function (t) { return t.curve !== undefined; })
                                             .map(function (t) { return data.curves[t.curve]; }) };
    }).filter(function (g) { return g.curves.length; });
    if (!groups.length) {
      container.appendChild(el("p", { "class": "empty" }, "No trial of these groups saved a POS curve."));
      return Promise.resolve();
    }
    var end = 0;
    groups.forEach(function (g) { g.curves.forEach(function (c) { end = Math.max(end, c[key][c[key].length - 1] || 0); }); });
    // Long time axes in hours, then minutes; distances in km past 5 km.
    var scale = 1, unit = "s";
    if (key === "time_s") { if (end > 3 * 3600) { scale = 3600; unit = "h"; } else if (end > 600) { scale = 60; unit = "min"; } }
    else if (end > 5000) { scale = 1000; unit = "km"; } else { unit = "m"; }
    var steps = 120, rows = [];
    groups.forEach(function (g) {
      for (var i = 0; i <= steps; ++i) {
        var at = end * i / steps, sum = 0;
        g.curves.forEach(function (c) {
          var xs = c[key], lo = 0, hi = xs.length - 1, v = 0;
          if (at >= xs[hi]) v = c.pos[hi];
          else if (at >= xs[0]) {
            while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (xs[mid] <= at) lo = mid; else hi = mid; }
            var f = xs[hi] > xs[lo] ? (at - xs[lo]) / (xs[hi] - xs[lo]) : 0;
            v = c.pos[lo] + f * (c.pos[hi] - c.pos[lo]);
          }
          sum += v;
        });
        rows.push({ group: g.name, x: at / scale, pos: sum / g.curves.length, n: g.curves.length });
      }
    });
    var spec = {
      $schema: "https://vega.github.io/schema/vega/v5.json",
      width: 640, height: 320, padding: 5,
      data: [{ name: "rows", values: rows }],
      scales: [
        { name: "x", type: "linear", domain: [0, end / scale], range: "width", nice: false },
        { name: "y", type: "linear", domain: { data: "rows", field: "pos" }, range: "height", nice: true, zero: true },
        { name: "colour", type: "ordinal", domain: groups.map(function (g) { return g.name; }), range: PALETTE }
      ],
      axes: [
        { orient: "bottom", scale: "x", title: (key === "time_s" ? "time since takeoff" : "distance flown") + " (" + unit + ")",
          labelFontSize: 12, titleFontSize: 13 },
        { orient: "left", scale: "y", title: "POS (mean)", grid: true, gridColor: "#eee", labelFontSize: 12, titleFontSize: 13 }
      ],
      legends: [{ stroke: "colour", type: "symbol", symbolType: "stroke", symbolStrokeWidth: 3, labelFontSize: 12,
                  labelLimit: 280, symbolLimit: 500, orient: groups.length > 14 ? "bottom" : "right",
                  columns: groups.length > 14 ? 3 : 1, columnPadding: 14, direction: "vertical" }],
      marks: [{
        type: "group", from: { facet: { name: "series", data: "rows", groupby: "group" } },
        marks: [{ type: "line", from: { data: "series" }, encode: { enter: {
          x: { scale: "x", field: "x" }, y: { scale: "y", field: "pos" }, stroke: { scale: "colour", field: "group" },
          strokeWidth: { value: 2 } } } }]
      }]
    };
    return vegaView(spec, container);
  }

  // ---- The trial map: plain SVG --------------------------------------------
  function drawMap(state) {
    var container = document.getElementById("map");
    var note = document.getElementById("map-note");
    container.textContent = "";
    var t = data.trials.filter(function (x) { return x.id === state.trial; })[0];
    if (!t) {
      note.textContent = "No trial saved its path (run the scenario with --save-paths).";
      return;
    }
    var scene = data.scenes[t.scene];
    var xs = [], ys = [];
    function extend(p) { xs.push(p[0]); ys.push(p[1]); }
    scene.parts.forEach(function (part) { part[0].forEach(extend); });
    t.paths.forEach(function (p) { p.forEach(extend); });
    extend(scene.home);
    var x0 = Math.min.apply(null, xs), x1 = Math.max.apply(null, xs);
    var y0 = Math.min.apply(null, ys), y1 = Math.max.apply(null, ys);
    var pad = 0.04 * Math.max(x1 - x0, y1 - y0, 1);
    x0 -= pad; x1 += pad; y0 -= pad; y1 += pad;
    // The canvas follows the region's aspect ratio.
    var width = 760, height = Math.round(Math.min(900, Math.max(280, width * (y1 - y0) / (x1 - x0))));
    var k = Math.min(width / (x1 - x0), height / (y1 - y0));
    var ox = (width - k * (x1 - x0)) / 2, oy = (height - k * (y1 - y0)) / 2;
    function X(x) { return (ox + k * (x - x0)).toFixed(1); }
    function Y(y) { return (height - oy - k * (y - y0)).toFixed(1); }
    function ringPath(r) { return r.map(function (p, i) { return (i ? "L" : "M") + X(p[0]) + "," + Y(p[1]); }).join("") + "Z"; }
    var svg = svgEl("svg", { viewBox: "0 0 " + width + " " + height, width: width, height: height, role: "img",
                             "aria-label": "trial " + t.id + " path" });
    var defs = svgEl("defs");
    var hatch = svgEl("pattern", { id: "nofly", patternUnits: "userSpaceOnUse", width: 8, height: 8,
                                   patternTransform: "rotate(45)" });
    hatch.appendChild(svgEl("rect", { width: 8, height: 8, fill: "#fde0e0" }));
    hatch.appendChild(svgEl("line", { x1: 0, y1: 0, x2: 0, y2: 8, stroke: "#c0392b", "stroke-width": 2 }));
    defs.appendChild(hatch);
    var clip = svgEl("clipPath", { id: "area" });
    scene.parts.forEach(function (part) {
      clip.appendChild(svgEl("path", { d: part.map(ringPath).join(""), "clip-rule": "evenodd" }));
    });
    defs.appendChild(clip);
    svg.appendChild(defs);
    scene.parts.forEach(function (part) {
      svg.appendChild(svgEl("path", { d: part.map(ringPath).join(""), "fill-rule": "evenodd", fill: "#eef3ea" }));
    });
    // The prior over the area: each row's runs of one colour step as one rectangle.
    if (scene.prior) {
      var p = scene.prior, g = svgEl("g", { "clip-path": "url(#area)", "fill-opacity": 0.6, "shape-rendering": "crispEdges" });
      var step = function (v) { return v > 0 ? Math.min(8, Math.floor(v / 1000 * 9)) : -1; };
      for (var r = 0; r < p.rows; ++r) {
        for (var c = 0; c < p.cols;) {
          var s = step(p.values[r * p.cols + c]), e = c + 1;
          while (e < p.cols && step(p.values[r * p.cols + e]) === s) ++e;
          if (s >= 0) {
            var xa = p.x0 + c * p.block_m, xb = p.x0 + e * p.block_m, ya = p.y0 + r * p.block_m, yb = ya + p.block_m;
            // Edges from the rounded coordinates, so that neighbours meet without a seam.
            g.appendChild(svgEl("rect", { x: X(xa), y: Y(yb), width: (X(xb) - X(xa)).toFixed(1),
                                          height: (Y(ya) - Y(yb)).toFixed(1), fill: RAMP[s] }));
          }
          c = e;
        }
      }
      svg.appendChild(g);
    }
    scene.parts.forEach(function (part) {
      svg.appendChild(svgEl("path", { d: part.map(ringPath).join(""), "fill-rule": "evenodd", fill: "none",
                                      stroke: "#3d6b35", "stroke-width": 1.5 }));
    });
    scene.keep_out.forEach(function (r) {
      svg.appendChild(svgEl("path", { d: ringPath(r), fill: "none", stroke: "#c0392b", "stroke-dasharray": "4 3" }));
    });
    scene.no_fly.forEach(function (r) {
      svg.appendChild(svgEl("path", { d: ringPath(r), fill: "url(#nofly)", stroke: "#c0392b", "stroke-width": 1.2 }));
    });
    // Path colours that stand out on the yellow-to-red prior.
    var colours = ["#1f5fa8", "#111111", "#2ca02c", "#6a3d9a", "#17becf", "#8c564b", "#e377c2", "#7f7f7f"];
    t.paths.forEach(function (path, v) {
      if (!path.length) return;
      var d = path.map(function (q, i) { return (i ? "L" : "M") + X(q[0]) + "," + Y(q[1]); }).join("");
      svg.appendChild(svgEl("path", { d: d, fill: "none", stroke: colours[v % colours.length], "stroke-width": 1.6,
                                      "stroke-linejoin": "round", "stroke-opacity": 0.9 }));
    });
    scene.bases.forEach(function (b) {
      svg.appendChild(svgEl("rect", { x: X(b[0]) - 4, y: Y(b[1]) - 4, width: 8, height: 8, fill: "#fff", stroke: "#111",
                                      "stroke-width": 1.5 }));
    });
    svg.appendChild(svgEl("circle", { cx: X(scene.home[0]), cy: Y(scene.home[1]), r: 5, fill: "#111" }));
    // Scale bar: a round length near a fifth of the width.
    var target = (x1 - x0) / 5, mag = Math.pow(10, Math.floor(Math.log10(target)));
    var len = [1, 2, 5, 10].map(function (m) { return m * mag; }).filter(function (l) { return l <= target; }).pop() || mag;
    var bar = svgEl("g", { transform: "translate(" + 16 + "," + (height - 18) + ")" });
    bar.appendChild(svgEl("rect", { x: -6, y: -16, width: k * len + 12, height: 26, fill: "#fff", "fill-opacity": 0.8 }));
    bar.appendChild(svgEl("line", { x1: 0, y1: 0, x2: k * len, y2: 0, stroke: "#111", "stroke-width": 2 }));
    var txt = svgEl("text", { x: k * len / 2, y: -5, "text-anchor": "middle", "font-size": 12 });
    txt.textContent = len >= 1000 ? len / 1000 + " km" : len + " m";
    bar.appendChild(txt);
    svg.appendChild(bar);
    container.appendChild(svg);
    var legend = el("div", { "class": "legend" });
    function swatch(text, colour, edge, round) {
      var s = el("span", round ? { "class": "round" } : {}, text);
      s.style.setProperty("--swatch", colour);
      if (edge) s.style.setProperty("--edge", edge);
      legend.appendChild(s);
    }
    swatch("search area", "#eef3ea", "#3d6b35");
    if (scene.no_fly.length) swatch("no-fly zone", "#fde0e0", "#c0392b");
    if (scene.prior) swatch("prior (light to dark: low to high density, max " + fmt(scene.prior.max_density_km2) +
                            " per km\u00b2, blocks of " + fmt(scene.prior.block_m) + " m)", "linear-gradient(90deg," +
                            RAMP.join(",") + ")");
    t.paths.forEach(function (path, v) {
      swatch(t.paths.length > 1 ? "vehicle " + (v + 1) : "path", colours[v % colours.length]);
    });
    swatch("home", "#111", "#111", true);
    if (scene.bases.length) swatch("vehicle bases", "#fff", "#111");
    container.appendChild(legend);
    var values = data.metrics.filter(function (m) { return t.values[m] !== null && t.values[m] !== undefined; })
      .slice(0, 6).map(function (m) { return label(m) + " " + fmt(t.values[m]); });
    note.textContent = "trial " + t.id + " (" + data.inputs[t.set] + "): " + trialLabel(t) + ", region " +
      scene.region + ", " + t.status + (values.length ? " \u00b7 " + values.join(", ") : "");
  }

  // ---- Render ---------------------------------------------------------------
  var generation = 0;
  function render() {
    var state = readHash();
    var mine = ++generation;
    statusEl.textContent = "rendering";
    syncControls(state);
    finalize();
    drawTable(state);
    drawMap(state);
    Promise.all([drawBox(state), drawCurves(state)]).then(function () {
      if (mine !== generation || window.__sarbenchErrors.length) return;
      statusEl.textContent = "ok";
      statusEl.className = "status";
    }).catch(function (e) { window.onerror(e && e.message ? e.message : String(e)); });
  }

  buildControls();
  window.addEventListener("hashchange", render);
  render();
})();
