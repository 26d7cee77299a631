// liftsim campaign report: draws the JSON in <script id="data"> (heat
// maps, limiting Hs, the stats table, time series). No library, no file
// or network access. A script error is shown at the top of the page; when
// everything is drawn, <body data-ready="yes">.
(function () {
  "use strict";
  var errors = document.getElementById("errors");
  function showError(msg) {
    errors.hidden = false;
    var p = document.createElement("p");
    p.textContent = "This report could not be drawn: " + msg;
    errors.appendChild(p);
  }
  window.addEventListener("error", function (e) {
    showError(e.message);
  });

  var SVGNS = "http://www.w3.org/2000/svg";
  var PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"];

  function el(tag, attrs, children) {
    var e = document.createElement(tag);
    var k;
    for (k in attrs || {}) {
      if (Object.prototype.hasOwnProperty.call(attrs, k)) {
        e.setAttribute(k, attrs[k]);
      }
    }
    (children || []).forEach(function (c) {
      e.appendChild(typeof c === "string" ? document.createTextNode(c) : c);
    });
    return e;
  }

  function svgEl(tag, attrs, text) {
    var e = document.createElementNS(SVGNS, tag);
    var k;
    for (k in attrs) {
      if (Object.prototype.hasOwnProperty.call(attrs, k)) {
        e.setAttribute(k, attrs[k]);
      }
    }
    if (text !== undefined) {
      e.textContent = text;
    }
    return e;
  }

  function fmt(x) {
    if (x === null || x === undefined || !isFinite(x)) {
      return "";
    }
    return String(Math.round(x * 1e6) / 1e6);
  }

  function section(title, id) {
    var s = el("section", { id: id }, [el("h2", {}, [title])]);
    root.appendChild(s);
    return s;
  }

  // Round ticks covering [lo, hi].
  function ticks(lo, hi, n) {
    if (!(hi > lo)) {
      hi = lo + 1;
    }
    var raw = (hi - lo) / n;
    var mag = Math.pow(10, Math.floor(Math.log(raw) / Math.LN10));
    var step = mag;
    [1, 2, 5, 10].forEach(function (m) {
      if (raw > step && m * mag >= raw) {
        step = m * mag;
      }
    });
    if (raw > step) {
      step = 10 * mag;
    }
    var out = [];
    var t = Math.ceil(lo / step - 1e-9) * step;
    for (; t <= hi + step * 1e-9; t += step) {
      out.push(Math.round(t / step) * step);
    }
    return out;
  }

  // A line chart: lines = [{label, xs, ys, color}]; null ys leave gaps.
  function lineChart(title, xlabel, ylabel, lines, opts) {
    opts = opts || {};
    var W = 640, H = 300, L = 64, R = 16, T = 28, B = 44;
    var xs = [], ys = [];
    lines.forEach(function (l) {
      l.xs.forEach(function (x, i) {
        if (l.ys[i] !== null && isFinite(l.ys[i])) {
          xs.push(x);
          ys.push(l.ys[i]);
        }
      });
    });
    var x0 = Math.min.apply(null, xs.length ? xs : [0]);
    var x1 = Math.max.apply(null, xs.length ? xs : [1]);
    var y0 = opts.yFromZero ? 0 : Math.min.apply(null, ys.length ? ys : [0]);
    var y1 = Math.max.apply(null, ys.length ? ys : [1]);
    if (x1 === x0) { x0 -= 0.5; x1 += 0.5; }
    if (y1 === y0) { y0 -= 0.5; y1 += 0.5; }
    var pad = 0.05 * (y1 - y0);
    if (!opts.yFromZero) { y0 -= pad; }
    y1 += pad;
    var sx = function (x) { return L + (x - x0) / (x1 - x0) * (W - L - R); };
    var sy = function (y) { return H - B - (y - y0) / (y1 - y0) * (H - T - B); };
    var s = svgEl("svg", { viewBox: "0 0 " + W + " " + H, "class": "chart", role: "img" });
    s.appendChild(svgEl("text", { x: W / 2, y: 18, "class": "title" }, title));
    ticks(x0, x1, 8).forEach(function (t) {
      s.appendChild(svgEl("line", { x1: sx(t), x2: sx(t), y1: T, y2: H - B, "class": "grid" }));
      s.appendChild(svgEl("text", { x: sx(t), y: H - B + 16, "class": "tick x" }, fmt(t)));
    });
    ticks(y0, y1, 6).forEach(function (t) {
      s.appendChild(svgEl("line", { x1: L, x2: W - R, y1: sy(t), y2: sy(t), "class": "grid" }));
      s.appendChild(svgEl("text", { x: L - 6, y: sy(t) + 4, "class": "tick y" }, fmt(t)));
    });
    s.appendChild(svgEl("rect", { x: L, y: T, width: W - L - R, height: H - T - B, "class": "frame" }));
    s.appendChild(svgEl("text", { x: (L + W - R) / 2, y: H - 8, "class": "label" }, xlabel));
    s.appendChild(svgEl("text", {
      x: 14, y: (T + H - B) / 2, "class": "label",
      transform: "rotate(-90 14 " + (T + H - B) / 2 + ")"
    }, ylabel));
    lines.forEach(function (l, k) {
      var d = "", pen = false;
      l.xs.forEach(function (x, i) {
        var y = l.ys[i];
        if (y === null || !isFinite(y)) { pen = false; return; }
        d += (pen ? "L" : "M") + sx(x).toFixed(1) + " " + sy(y).toFixed(1);
        pen = true;
        if (opts.markers) {
          s.appendChild(svgEl("circle", { cx: sx(x), cy: sy(y), r: 3, fill: l.color }));
        }
      });
      s.appendChild(svgEl("path", { d: d, stroke: l.color, "class": "line" }));
      if (lines.length > 1) {
        var ly = T + 14 + 16 * k;
        s.appendChild(svgEl("line", { x1: W - R - 120, x2: W - R - 100, y1: ly - 4, y2: ly - 4, stroke: l.color, "class": "line" }));
        s.appendChild(svgEl("text", { x: W - R - 94, y: ly, "class": "legend" }, l.label));
      }
    });
    return s;
  }

  function facts(data) {
    var s = section("Campaign", "campaign");
    var dl = el("dl", {}, []);
    data.facts.forEach(function (f) {
      dl.appendChild(el("dt", {}, [f[0]]));
      dl.appendChild(el("dd", {}, [f[1]]));
    });
    s.appendChild(dl);
    data.notes.forEach(function (n) {
      s.appendChild(el("p", { "class": "note" }, [n]));
    });
  }

  function heatMaps(data) {
    if (!data.maps.length) {
      return;
    }
    var s = section("Operability", "operability");
    s.appendChild(el("p", { "class": "legend-row" }, [
      el("span", { "class": "cell pass" }, ["operable"]), " ",
      el("span", { "class": "cell fail" }, ["not operable"]), " ",
      el("span", { "class": "cell notrun" }, ["not run"]),
      " (the share of seeds that pass in each cell)"
    ]));
    var grid = el("div", { "class": "maps" }, []);
    s.appendChild(grid);
    data.maps.forEach(function (m) {
      var table = el("table", { "class": "heat" }, []);
      var head = el("tr", {}, [el("th", { "class": "corner" }, [(data.period_label || "") + " \\ Hs [m]"])]);
      data.hs_m.forEach(function (h) { head.appendChild(el("th", {}, [fmt(h)])); });
      head.appendChild(el("th", {}, ["limiting Hs [m]"]));
      table.appendChild(head);
      for (var p = data.periods.length - 1; p >= 0; p--) {
        var row = el("tr", {}, [el("th", {}, [fmt(data.periods[p])])]);
        m.cells[p].forEach(function (c) {
          if (c === null) {
            row.appendChild(el("td", { "class": "cell notrun" }, [""]));
          } else {
            row.appendChild(el("td", {
              "class": "cell " + (c.operable ? "pass" : "fail"),
              title: (c.operable ? "operable" : "not operable") + ", " + Math.round(100 * c.pass_fraction) + " % pass"
            }, [Math.round(100 * c.pass_fraction) + "%"]));
          }
        });
        row.appendChild(el("td", { "class": "limit" }, [fmt(m.limiting_hs_m[p])]));
        table.appendChild(row);
      }
      grid.appendChild(el("figure", {}, [
        el("figcaption", {}, [m.title + " (" + m.workable + " of " + m.run + " cells operable)"]),
        table
      ]));
    });
  }

  function limits(data) {
    if (!data.limits.length) {
      return;
    }
    var s = section("Limiting Hs", "limiting-hs");
    s.appendChild(el("p", {}, [
      "The largest Hs at each period up to which every Hs run is operable (0: the smallest fails)."
    ]));
    data.limits.forEach(function (c) {
      var lines = c.lines.map(function (l, k) {
        return {
          label: l.label,
          xs: l.points.map(function (p) { return p[0]; }),
          ys: l.points.map(function (p) { return p[1] === null ? 0 : p[1]; }),
          color: PALETTE[k % PALETTE.length]
        };
      });
      s.appendChild(lineChart(c.title, data.period_label, "limiting Hs [m]", lines, { yFromZero: true, markers: true }));
    });
  }

  function sortKey(v) {
    if (v === "") {
      return null;
    }
    var x = Number(v);
    return isNaN(x) ? v : x;
  }

  function statsTable(data) {
    var t = data.stats;
    if (!t.columns.length) {
      return;
    }
    var s = section("Statistics over the seeds", "stats");
    s.appendChild(el("p", {}, [
      (t.rows.length < t.total ? "The first " + t.rows.length + " of " + t.total + " cases (stats.csv has all). " : t.total + " cases. ") +
      "Click a column to sort by it."
    ]));
    var table = el("table", { "class": "stats" }, []);
    var thead = el("thead", {}, []);
    var tbody = el("tbody", {}, []);
    var head = el("tr", {}, []);
    var order = { col: -1, dir: 1 };
    function fill(rows) {
      tbody.textContent = "";
      rows.forEach(function (r) {
        tbody.appendChild(el("tr", {}, r.map(function (c) { return el("td", {}, [c]); })));
      });
    }
    t.columns.forEach(function (name, i) {
      var th = el("th", { scope: "col", title: "sort by " + name }, [name]);
      th.addEventListener("click", function () {
        order.dir = order.col === i ? -order.dir : 1;
        order.col = i;
        Array.prototype.forEach.call(head.children, function (h) { h.removeAttribute("aria-sort"); });
        th.setAttribute("aria-sort", order.dir > 0 ? "ascending" : "descending");
        var rows = t.rows.slice().sort(function (a, b) {
          var x = sortKey(a[i]), y = sortKey(b[i]);
          if (x === null || y === null) {
            return x === y ? 0 : (x === null ? 1 : -1);
          }
          if (typeof x !== typeof y) {
            x = String(x);
            y = String(y);
          }
          return (x < y ? -1 : x > y ? 1 : 0) * order.dir;
        });
        fill(rows);
      });
      head.appendChild(th);
    });
    thead.appendChild(head);
    table.appendChild(thead);
    table.appendChild(tbody);
    fill(t.rows);
    s.appendChild(el("div", { "class": "scroll" }, [table]));
  }

  var PLOTS = [
    { title: "Wire tension", unit: "kN", scale: 1e-3, cols: ["wire_tension_n"] },
    { title: "Hydrodynamic force on the payload", unit: "kN", scale: 1e-3, cols: ["hydro_force_up_n"] },
    { title: "Payload to surface, its reference and the wave at the payload", unit: "m", scale: 1,
      cols: ["payload_to_surface_m", "reference_payload_to_surface_m", "wave_at_payload_up_m"] },
    { title: "Winch pay-out speed", unit: "m/s", scale: 1, cols: ["winch_speed_m_s"] },
    { title: "Winch power", unit: "kW", scale: 1e-3, cols: ["winch_power_w"] }
  ];

  function timeSeries(data) {
    var s = section("Time series", "timeseries");
    if (!data.series.length) {
      s.appendChild(el("p", { "class": "note" }, ["No case-seed's time series is in this report."]));
      return;
    }
    var box = el("div", {}, []);
    function draw(k) {
      var ser = data.series[k];
      box.textContent = "";
      box.appendChild(el("p", {}, [ser.id + ": " + ser.label]));
      var byName = {};
      ser.columns.forEach(function (c) { byName[c[0]] = c[1]; });
      PLOTS.forEach(function (p) {
        var lines = p.cols.filter(function (c) { return byName[c]; }).map(function (c, j) {
          return {
            label: c,
            xs: ser.t_s,
            ys: byName[c].map(function (v) { return v === null ? null : v * p.scale; }),
            color: PALETTE[j % PALETTE.length]
          };
        });
        if (lines.length) {
          box.appendChild(lineChart(p.title, "t [s]", p.title.split(",")[0] + " [" + p.unit + "]", lines));
        }
      });
    }
    var select = el("select", { id: "series-select", "aria-label": "case-seed" }, data.series.map(function (ser, k) {
      return el("option", { value: String(k) }, [ser.id + " (" + ser.label + ")"]);
    }));
    select.addEventListener("change", function () { draw(Number(select.value)); });
    s.appendChild(el("label", {}, ["case-seed: ", select]));
    s.appendChild(box);
    draw(0);
  }

  var root = document.getElementById("report");
  var data = JSON.parse(document.getElementById("data").textContent);
  root.textContent = "";
  facts(data);
  heatMaps(data);
  limits(data);
  statsTable(data);
  timeSeries(data);
  document.body.setAttribute("data-ready", "yes");
})();
