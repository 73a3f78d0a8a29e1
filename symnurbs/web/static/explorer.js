// symnurbs explorer: the page, part 1 -- state, requests, the plot, pointer input,
// basis plots, the points table and the controls (explorer-ui.js has the rest).
// Plain JavaScript and SVG; every value shown comes from the server (exact or
// certified); the drawing uses the certified decimals.
"use strict";
(function () {
  const G = window.symnurbsGeometry;
  const X = (window.symnurbsExplorer = window.symnurbsExplorer || {});  // shared with explorer-ui.js
  const SVG = "http://www.w3.org/2000/svg";
  const AXES = ["x", "y", "z"];
  const METHOD_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                         "#bcbd22"];
  const METHODS = { 1: ["uniform", "uniform"], 2: ["uniform", "chord"], 3: ["uniform", "centripetal"],
                    4: ["average", "uniform"], 5: ["average", "chord"], 6: ["average", "centripetal"],
                    7: ["centroid", "uniform"], 8: ["centroid", "chord"], 9: ["centroid", "centripetal"] };
  const $ = (id) => document.getElementById(id);
  const tab = Math.random().toString(36).slice(2, 10);
  const S = {
    input: { points: [], degree: 3, parametrization: "uniform", knots: "uniform", weights: "centroid" },
    result: null, resultInput: null, error: null,
    seq: 0, inFlight: false, dirty: false, pending: 0,
    span: 0, hoverU: null, panels: {}, methods: null, samples: [], drag: null, timings: [], previewTimings: [], exactTimings: [], shown: null,
  };
  const clone = (x) => JSON.parse(JSON.stringify(x));
  const el = (name, attrs, parent) => {
    const e = document.createElementNS(SVG, name);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (parent) parent.appendChild(e);
    return e;
  };

  // -- requests: numbered, stale answers dropped ------------------------------------------
  // A page written by `symnurbs page` carries its answers (window.SYMNURBS_FIXED): the
  // curve, every span's panel, the derivations; C(u) comes from the generated JS module.
  const FIXED = window.SYMNURBS_FIXED || null;
  const sameInput = (a, b) => JSON.stringify([a.points, a.degree, a.parametrization, a.knots, a.weights])
    === JSON.stringify([b.points, b.degree, b.parametrization, b.knots, b.weights]);
  const refused = { error: "FixedPage", message: "this page is fixed to its data set; `symnurbs serve` explores others" };

  function fixedAnswer(path, body) {
    const ok = (data) => ({ status: 200, data });
    if (path === "/api/curve" || path === "/api/preview") {
      return sameInput(body, FIXED.input) ? ok(FIXED.result) : { status: 400, data: refused };
    }
    if (path === "/api/panel") return FIXED.panels[body.span] ? ok(FIXED.panels[body.span]) : { status: 400, data: refused };
    if (path === "/api/explain") {
      return FIXED.explains[body.id] ? ok(FIXED.explains[body.id])
        : { status: 400, data: { error: "FixedPage", message: `this page carries no derivation of ${body.id}` } };
    }
    if (path === "/api/evaluate" && S.module) {
      const u = G.numberValue(body.u), r = FIXED.result, p = r.degree;
      const knots = r.knots.map(G.dec);
      const spans = r.coordinates.map(G.spanOf);
      const s = u >= 1 ? spans.length - 1 : spans.findIndex((x) => u >= x.a && u < x.b);
      let lo = knots.length - 1;
      while (lo > 0 && !(knots[lo] <= u && knots[lo + 1] > knots[lo])) lo--;
      if (u >= 1) lo = knots.length - p - 2;
      const nonzero = [];
      if (u >= 1) nonzero.push(r.control_points.length - 1);
      else for (let i = lo - p; i <= lo; i++) if (!(i === lo && u === knots[lo])) nonzero.push(i);
      return ok({ u: body.u, span: s, interval: r.coordinates[s].span.map((x) => x.exact ?? x.decimal),
                  point: S.module.evaluate(u).map((x) => ({ exact: null, decimal: x.toPrecision(15) })), nonzero,
                  doubles: true });
    }
    return { status: 400, data: refused };
  }

  let counter = 0;
  // keyed: the server ends this tab's older computation of the same kind (a drag's
  // outdated curve, a hover's outdated value); the nine methods' requests are not keyed.
  async function post(path, body, keyed) {
    const rid = `${tab}:${++counter}`;
    const headers = { "Content-Type": "application/json", "X-Symnurbs-Request": rid };
    if (keyed) headers["X-Symnurbs-Tab"] = tab;
    if (FIXED) return { ...fixedAnswer(path, clone(body)), rid, answered: rid };
    S.pending++;
    try {
      const r = await fetch(path, { method: "POST", body: JSON.stringify(body), headers });
      const answered = r.headers.get("X-Symnurbs-Request");
      const type = r.headers.get("Content-Type") || "";
      const data = type.startsWith("application/json") ? await r.json() : await r.blob();
      return { status: r.status, data, rid, answered };
    } catch (e) {
      return { status: 0, data: { error: "NetworkError", message: String(e) }, rid, answered: rid };
    } finally {
      S.pending--;
    }
  }

  function showErrors(err) {
    document.querySelectorAll(".error[data-for]").forEach((e) => {
      if (e.dataset.for !== "upload" && e.dataset.for !== "methods") e.textContent = "";
    });
    S.error = err;
    if (err) {  // nothing stale beside the message: the panel and the value under the cursor go
      $("exact").innerHTML = ""; $("exact-span").textContent = "";
      $("hover").textContent = "no curve for this input: see the message next to its control";
      const field = document.querySelector(`.error[data-for="${err.field || "points"}"]`);
      (field || document.querySelector('.error[data-for="points"]')).textContent = `${err.error}: ${err.message}`;
    }
  }

  // Send the current input; while one request is in flight, remember only the newest.
  function schedule() {
    if (S.inFlight) { S.dirty = true; return; }
    recompute();
  }

  // Decimals first: /api/preview (the certified decimals) is drawn at once; the exact
  // forms (/api/curve, the JSON contract) follow unless a newer input came meanwhile.
  async function recompute() {
    S.inFlight = true; S.dirty = false;
    const seq = ++S.seq;
    const input = clone(S.input);
    const t0 = performance.now();
    setStatus("computing…");
    const pv = await post("/api/preview", input, true);
    const answered = performance.now() - t0;
    S.inFlight = false;
    if (seq !== S.seq || pv.answered !== pv.rid || pv.status === 409) { if (S.dirty) schedule(); return; }
    if (pv.status !== 200) {
      S.result = null; S.shown = null; S.resultInput = input; showErrors(pv.data); draw(); setStatus("error");
      if (S.dirty) schedule();
      return;
    }
    S.shown = pv.data; showErrors(null);
    if (!S.shown.coordinates) S.shown.coordinates = G.coordinatesOf(S.shown);  // the span polynomials, for drawing
    draw();
    S.timings.push(performance.now() - t0);
    S.previewTimings.push(answered);
    performance.mark(`symnurbs-redrawn-${seq}`);
    setStatus(`${input.points.length} points, redrawn in ${Math.round(performance.now() - t0)} ms; exact forms…`);
    if (S.dirty) { schedule(); return; }  // a newer input: skip this one's exact forms
    const r = await post("/api/curve", input, true);
    if (seq !== S.seq || r.answered !== r.rid || r.status === 409) return;
    if (r.status === 200) {
      S.result = r.data; S.resultInput = input; S.panels = {};
      S.exactTimings.push(performance.now() - t0);
      setStatus(`${input.points.length} points, redrawn in ${Math.round(S.timings[S.timings.length - 1])} ms, `
        + `exact in ${Math.round(performance.now() - t0)} ms`);
      X.loadPanel(); if ($("show-methods").checked) X.loadMethods();
    } else {
      S.result = null; S.resultInput = input; showErrors(r.data); setStatus("error");
    }
  }

  function setStatus(t) { $("status").textContent = t; }
  function settled() {
    return !S.inFlight && !S.dirty && S.pending === 0 && JSON.stringify(S.input) === JSON.stringify(S.resultInput);
  }

  // -- the plot views ---------------------------------------------------------------------
  function viewsOf(dim) { return dim === 3 ? [[0, 1], [0, 2], [1, 2]] : [[0, 1]]; }

  function bounds(dim) {
    const pts = S.input.points.map((q) => q.map(G.numberValue)).filter((q) => q.every(Number.isFinite));
    if (S.shown) S.shown.control_points.forEach((p) => pts.push(p.map(G.dec)));
    const lo = [], hi = [];
    for (let d = 0; d < dim; d++) {
      lo.push(Math.min(...pts.map((q) => q[d]))); hi.push(Math.max(...pts.map((q) => q[d])));
    }
    return { lo, hi };
  }

  function gridStep() {
    const dim = S.input.points[0].length;
    const pts = S.input.points.map((q) => q.map(G.numberValue));
    let extent = 0;
    for (let d = 0; d < dim; d++) extent = Math.max(extent, Math.max(...pts.map((q) => q[d])) - Math.min(...pts.map((q) => q[d])));
    return Math.pow(10, Math.floor(Math.log10(extent || 1)) - 2);
  }

  function frame(box, a, b, svg) {
    const W = svg.clientWidth || 600, H = svg.clientHeight || 400;
    const pad = 0.08;
    let w = box.hi[a] - box.lo[a] || 1, h = box.hi[b] - box.lo[b] || 1;
    const scale = Math.min(W / (w * (1 + 2 * pad)), H / (h * (1 + 2 * pad)));
    const cx = (box.hi[a] + box.lo[a]) / 2, cy = (box.hi[b] + box.lo[b]) / 2;
    svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
    return {
      scale,
      to: (q) => [W / 2 + (q[a] - cx) * scale, H / 2 - (q[b] - cy) * scale],
      from: (X, Y) => [cx + (X - W / 2) / scale, cy - (Y - H / 2) / scale],
    };
  }

  // The whole page from S.input and S.shown; `moving`: only the views and the table
  // (a point being dragged: the curve and its basis functions wait for their preview).
  function draw(moving) {
    const dim = S.input.points[0].length;
    const views = viewsOf(dim);
    const host = $("views");
    host.classList.toggle("three", dim === 3);
    $("view-note").textContent = (dim === 3
      ? `3-D data, shown as three projections: the x–y, x–z and y–z views${FIXED ? "." : " (drag a point in any of them)."}`
      : `2-D data${FIXED ? "." : ": drag a point, click the empty plot to add one, double-click a point to remove it."}`)
      + (FIXED ? " This page is fixed to its data (written by symnurbs page): hover the curve and the basis plots, "
        + "click an id for its derivation; symnurbs serve moves the points." : "");
    while (host.children.length > views.length) host.lastChild.remove();
    while (host.children.length < views.length) {
      const svg = el("svg", { class: "view", xmlns: SVG }, host);
      attachView(svg);
    }
    if (S.sampled !== S.shown) { S.samples = S.shown ? G.sampleCurve(S.shown, 48) : []; S.sampled = S.shown; }
    const box = bounds(dim);
    views.forEach(([a, b], v) => drawView(host.children[v], a, b, box));
    if (moving !== true) drawBasis();
    drawTable();
  }

  function drawView(svg, a, b, box) {
    svg.innerHTML = "";
    svg.dataset.axes = `${a}${b}`;
    const f = frame(box, a, b, svg);
    svg._frame = f;
    el("rect", { x: 0, y: 0, width: "100%", height: "100%", fill: "#ffffff", class: "background" }, svg);
    el("text", { x: 8, y: 16, "font-size": 12, fill: "#667" }, svg).textContent = `${AXES[a]}–${AXES[b]} view`;
    const px = (q) => { const [X, Y] = f.to(q); return `${X.toFixed(1)},${Y.toFixed(1)}`; };  // a tenth of a pixel
    const path = (pts, attrs) => el("polyline", { points: pts.map(px).join(" "), fill: "none", ...attrs }, svg);
    const data = S.input.points.map((q) => q.map(G.numberValue));
    path(data, { stroke: "#bbb", "stroke-dasharray": "3 3", "stroke-width": 1 });
    if (S.methods && $("show-methods").checked) {
      S.methods.curves.forEach((c, j) => {
        if (c) path(G.sampleCurve(c, 24).map((s) => s.C), { stroke: METHOD_COLORS[j], "stroke-width": 1.5, opacity: 0.85,
                                                           class: "method-curve", "data-method": j + 1 });
      });
    }
    if (S.shown) {
      const r = S.shown;
      if ($("show-polygon").checked) {
        const P = r.control_points.map((p) => p.map(G.dec));
        path(P, { stroke: "#3a7", "stroke-width": 1, class: "control-polygon" });
        P.forEach((p, i) => {
          const [X, Y] = f.to(p);
          el("rect", { x: X - 3, y: Y - 3, width: 6, height: 6, fill: "#3a7", class: "control-point",
                       "data-control-index": i }, svg);
          el("text", { x: X + 5, y: Y + 12, "font-size": 10, fill: "#3a7" }, svg).textContent = `P${i}`;
        });
      }
      if ($("show-comb").checked) drawComb(svg, f);
      path(S.samples.map((s) => s.C), { stroke: "#1040c0", "stroke-width": 2.5, class: "curve" });
      if ($("show-knots").checked) {
        r.coordinates.forEach((piece, j) => {
          const s = G.spanOf(piece);
          const ends = j === r.coordinates.length - 1 ? [s.a, s.b] : [s.a];
          ends.forEach((u) => {
            const [X, Y] = f.to(G.evalSpan(s, u).C);
            el("circle", { cx: X, cy: Y, r: 3.5, fill: "#fff", stroke: "#c03", "stroke-width": 1.5, class: "knot-mark" }, svg);
          });
        });
      }
      if (S.hoverU !== null) {
        const s = sampleAt(S.hoverU);
        if (s) { const [X, Y] = f.to(s.C); el("circle", { cx: X, cy: Y, r: 5, fill: "none", stroke: "#f90", "stroke-width": 2 }, svg); }
      }
    }
    data.forEach((q, i) => {
      const [X, Y] = f.to(q);
      el("circle", { cx: X, cy: Y, r: 7, fill: "#d33", stroke: "#fff", "stroke-width": 1.5, class: "data-point",
                     "data-point-index": i, cursor: "grab" }, svg);
      el("text", { x: X + 8, y: Y - 8, "font-size": 11, fill: "#a22", "pointer-events": "none" }, svg).textContent = `Q${i}`;
    });
  }

  // The comb: teeth along -k (the curvature vector), scaled so that the 90th percentile
  // of |k| draws at 8 % of the data's extent; a tooth is at most twice that long.
  function drawComb(svg, f) {
    const ks = S.samples.map(G.curvatureVector);
    const sizes = ks.map((k) => Math.hypot(...k)).filter(Number.isFinite).sort((a, b) => a - b);
    const typical = sizes[Math.floor(0.9 * (sizes.length - 1))] || 1;
    const box = bounds(S.input.points[0].length);
    const extent = Math.max(...box.hi.map((h, d) => h - box.lo[d])) || 1;
    const len = 0.08 * extent / typical;
    const tips = S.samples.map((s, j) => {
      const size = Math.hypot(...ks[j]);
      const factor = size * len > 0.16 * extent ? 0.16 * extent / size : len;
      return s.C.map((c, d) => c - factor * ks[j][d]);
    });
    S.samples.forEach((s, j) => {
      const [X0, Y0] = f.to(s.C), [X1, Y1] = f.to(tips[j]);
      el("line", { x1: X0, y1: Y0, x2: X1, y2: Y1, stroke: "#c9a", "stroke-width": 0.8, class: "comb" }, svg);
    });
    el("polyline", { points: tips.map((q) => f.to(q).join(",")).join(" "), fill: "none", stroke: "#a57", "stroke-width": 1 }, svg);
  }

  function sampleAt(u) {
    if (!S.shown) return null;
    const pieces = S.shown.coordinates.map(G.spanOf);
    const j = Math.max(0, pieces.findIndex((s, k) => (u >= s.a && u < s.b) || k === pieces.length - 1));
    return { span: j, ...G.evalSpan(pieces[j], u) };
  }

  // -- pointer input: drag, add, remove, hover ----------------------------------------------
  function attachView(svg) {
    svg.addEventListener("pointerdown", (ev) => {
      const t = ev.target;
      const [a, b] = [+svg.dataset.axes[0], +svg.dataset.axes[1]];
      if (FIXED) return;  // a fixed page: hover only
      if (t.classList.contains("data-point")) {
        S.drag = { svg, index: +t.dataset.pointIndex, a, b, moved: false, pointer: ev.pointerId, x: ev.clientX, y: ev.clientY };
        svg.setPointerCapture(ev.pointerId);
        ev.preventDefault();
      } else {
        S.drag = { svg, index: null, a, b, moved: false, x: ev.clientX, y: ev.clientY };
      }
    });
    svg.addEventListener("pointermove", (ev) => {
      const d = S.drag;
      if (d && d.index !== null && d.svg === svg) {
        if (!d.moved && Math.hypot(ev.clientX - d.x, ev.clientY - d.y) < 3) return;  // a click, not yet a drag
        const [x, y] = toData(svg, ev);
        const step = gridStep();
        const q = S.input.points[d.index];
        q[d.a] = G.gridText(x, step); q[d.b] = G.gridText(y, step);
        d.moved = true;
        draw(true);
        schedule();
      } else if (!d) {
        hoverCurve(svg, ev);
      }
    });
    const end = (ev) => {
      const d = S.drag;
      S.drag = null;
      if (!d || d.svg !== svg) return;
      S.pressed = d.index !== null && !d.moved ? d.index : null;  // a point pressed without moving it
      if (d.index === null && ev.type === "pointerup" && Math.hypot(ev.clientX - d.x, ev.clientY - d.y) < 4) {
        addPoint(svg, ev, d);
      }
    };
    svg.addEventListener("pointerup", end);
    svg.addEventListener("pointercancel", end);
    svg.addEventListener("dblclick", () => {  // the pointer capture makes the svg the target: use the pressed point
      if (S.pressed !== null && S.pressed !== undefined) { removePoint(S.pressed); S.pressed = null; }
    });
    svg.addEventListener("pointerleave", () => { if (!S.drag) setHover(null); });
  }

  function toData(svg, ev) {
    const rect = svg.getBoundingClientRect();
    const vb = svg.viewBox.baseVal;
    const X = (ev.clientX - rect.left) * vb.width / rect.width, Y = (ev.clientY - rect.top) * vb.height / rect.height;
    return svg._frame.from(X, Y);
  }

  function addPoint(svg, ev, d) {
    const [x, y] = toData(svg, ev);
    const step = gridStep();
    const dim = S.input.points[0].length;
    const q = S.input.points[S.input.points.length - 1].slice();
    q[d.a] = G.gridText(x, step); q[d.b] = G.gridText(y, step);
    if (dim === 2) q.length = 2;
    S.input.points.push(q);
    if (Array.isArray(S.input.weights)) S.input.weights.push("1");
    draw(); schedule();
  }

  function removePoint(i) {
    if (S.input.points.length <= 2) return;
    S.input.points.splice(i, 1);
    if (Array.isArray(S.input.weights)) S.input.weights.splice(i, 1);
    draw(); schedule();
  }

  function hoverCurve(svg, ev) {
    if (!S.samples.length) return;
    const rect = svg.getBoundingClientRect();
    const vb = svg.viewBox.baseVal;
    const X = (ev.clientX - rect.left) * vb.width / rect.width, Y = (ev.clientY - rect.top) * vb.height / rect.height;
    let best = null, dist = 14;
    for (const s of S.samples) {
      const [sx, sy] = svg._frame.to(s.C);
      const dd = Math.hypot(sx - X, sy - Y);
      if (dd < dist) { dist = dd; best = s; }
    }
    if (best) setHover(best.u);
  }

  let hoverSeq = 0;
  async function setHover(u) {
    S.hoverU = u;
    drawBasis();
    if (u === null) return;
    const s = sampleAt(u);
    const my = ++hoverSeq;
    // the span's panel and the certified value once the cursor rests (120 ms), never
    // while a curve is computed or a point dragged (a drag starts with the pointer on
    // a data point, which lies on the curve: its panel would compete with the preview)
    await new Promise((done) => setTimeout(done, 120));
    if (my !== hoverSeq || S.inFlight || S.drag || !S.resultInput || JSON.stringify(S.resultInput) !== JSON.stringify(S.input)) return;
    if (s && s.span !== S.span) { S.span = s.span; X.loadPanel(); }
    const uText = G.gridText(Math.min(1, Math.max(0, u)), 1e-4);
    const r = await post("/api/evaluate", { ...clone(S.resultInput), u: uText }, true);
    if (my !== hoverSeq || r.status !== 200) return;
    const e = r.data;
    $("hover").textContent = `u = ${e.u}   (span ${e.span}: [${e.interval.join(", ")}${e.span === S.shown.coordinates.length - 1 ? "]" : ")"})\n`
      + (e.doubles ? `C(u) ≈ (${e.point.map((c) => c.decimal).join(", ")})   in doubles, by the generated JS module (symnurbs export --to js)\n`
        : `C(u) = (${e.point.map((c) => c.exact ?? c.decimal).join(", ")})   certified, ${e.point[0].exact ? "exact" : "every digit proven"}\n`)
      + `nonzero: ${e.nonzero.map((i) => `N_${i},${S.input.degree}`).join(", ")} (and R_i,${S.input.degree} for the same i)`;
    for (const svg of $("views").children) drawView(svg, +svg.dataset.axes[0], +svg.dataset.axes[1], bounds(S.input.points[0].length));
  }

  // -- basis functions ----------------------------------------------------------------------
  function drawBasis() {
    for (const id of ["basis", "rational"]) $(id).innerHTML = "";
    if (!S.shown) return;
    const knots = S.shown.knots.map(G.dec), w = S.shown.weights.map(G.dec);
    const p = S.shown.degree;
    const chosen = parseInt($("basis-k").value, 10);
    const k = Number.isInteger(chosen) ? Math.min(chosen, p) : p;
    const W = 800, H = 170, top = 8, bottom = 150;
    const X = (u) => 10 + u * (W - 20), Y = (v) => bottom - v * (bottom - top);
    const us = [];
    for (let j = 0; j <= 400; j++) us.push(j / 400);
    knots.forEach((u) => { if (u > 0 && u < 1) us.push(u - 1e-9, u); });
    us.sort((x, y) => x - y);
    // N_{i,p} once per u (R_{i,p} from them), N_{i,k} only for another k
    const Np = us.map((u) => G.basisAll(knots, p, u));
    const Nk = k === p ? Np : us.map((u) => G.basisAll(knots, k, u));
    const R = Np.map((N) => {
      const Wu = N.reduce((t, x, i) => t + x * w[i], 0);
      return N.map((x, i) => (Wu > 0 ? x * w[i] / Wu : 0));
    });
    for (const [id, values, count, deg] of [["basis", Nk, knots.length - 1 - k, k], ["rational", R, w.length, p]]) {
      const svg = $(id);
      el("rect", { x: 0, y: 0, width: W, height: H, fill: "#fff" }, svg);
      if (S.hoverU !== null) {
        const s = sampleAt(S.hoverU);
        const piece = S.shown.coordinates[s.span];
        const a = G.dec(piece.span[0]), b = G.dec(piece.span[1]);
        el("rect", { x: X(a), y: top, width: X(b) - X(a), height: bottom - top, fill: "#fff3c4", class: "span-highlight" }, svg);
        el("line", { x1: X(S.hoverU), x2: X(S.hoverU), y1: top, y2: bottom, stroke: "#f90" }, svg);
      }
      knots.forEach((u) => el("line", { x1: X(u), x2: X(u), y1: bottom, y2: bottom + 6, stroke: "#c03" }, svg));
      el("line", { x1: X(0), x2: X(1), y1: bottom, y2: bottom, stroke: "#999" }, svg);
      for (let i = 0; i < count; i++) {
        // each function over its support [u_i, u_{i+deg+1}] only: it is 0 elsewhere (the axis)
        const lo = knots[i], hi = knots[Math.min(i + deg + 1, knots.length - 1)];
        const pts = [];
        us.forEach((u, j) => { if (u >= lo && u <= hi) pts.push(`${X(u).toFixed(1)},${Y(values[j][i]).toFixed(1)}`); });
        el("polyline", { points: pts.join(" "), fill: "none", stroke: METHOD_COLORS[i % 9], "stroke-width": 1.5,
                         class: `${id}-function`, "data-index": i }, svg);
      }
      el("text", { x: 12, y: H - 2, "font-size": 11, fill: "#667" }, svg).textContent = "u = 0";
      el("text", { x: W - 40, y: H - 2, "font-size": 11, fill: "#667" }, svg).textContent = "u = 1";
    }
  }

  function attachBasisHover() {
    for (const id of ["basis", "rational"]) {
      $(id).addEventListener("pointermove", (ev) => {
        const rect = $(id).getBoundingClientRect();
        const u = ((ev.clientX - rect.left) / rect.width * 800 - 10) / 780;
        if (u >= 0 && u <= 1) setHover(u);
      });
    }
  }

  // -- the points table -----------------------------------------------------------------------
  function drawTable() {
    const dim = S.input.points[0].length;
    const custom = Array.isArray(S.input.weights);
    $("points").tHead.innerHTML = `<tr><th>i</th>${AXES.slice(0, dim).map((a) => `<th>${a}</th>`).join("")}`
      + `${custom ? "<th>w<sub>i</sub></th>" : ""}<th></th></tr>`;
    const body = $("points").tBodies[0];
    const shape = `${S.input.points.length}:${dim}:${custom}`;
    if (body.dataset.shape === shape) {  // same rows: update the values in place, never the field being edited
      S.input.points.forEach((q, i) => q.forEach((c, d) => {
        const f = $(`q-${i}-${d}`);
        if (f !== document.activeElement && f.value !== c) f.value = c;
      }));
      if (custom) S.input.weights.forEach((w, i) => {
        const f = $(`w-${i}`);
        if (f !== document.activeElement && f.value !== w) f.value = w;
        const r = $(`ws-${i}`);
        if (r !== document.activeElement) r.value = G.numberValue(w) || 1;
      });
      return;
    }
    body.dataset.shape = shape;
    const focused = document.activeElement && body.contains(document.activeElement) ? document.activeElement.id : null;
    body.innerHTML = "";
    S.input.points.forEach((q, i) => {
      const tr = document.createElement("tr");
      tr.innerHTML = `<td>Q<sub>${i}</sub></td>` + q.map((c, d) =>
        `<td><input class="coord" id="q-${i}-${d}" data-i="${i}" data-d="${d}" value="${c}"></td>`).join("")
        + (custom ? `<td><input class="weight" id="w-${i}" data-i="${i}" value="${S.input.weights[i]}">`
          + `<input type="range" id="ws-${i}" data-i="${i}" min="0.05" max="5" step="0.05" value="${G.numberValue(S.input.weights[i]) || 1}"></td>` : "")
        + `<td><button class="remove" data-i="${i}" title="remove Q${i}">×</button></td>`;
      body.appendChild(tr);
    });
    if (focused && $(focused)) { const f = $(focused); f.focus(); f.setSelectionRange(f.value.length, f.value.length); }
  }

  function attachTable() {
    const body = $("points").tBodies[0];
    body.addEventListener("change", (ev) => {
      const t = ev.target, i = +t.dataset.i;
      if (t.classList.contains("coord")) S.input.points[i][+t.dataset.d] = t.value.trim();
      else if (t.classList.contains("weight")) S.input.weights[i] = t.value.trim();
      else if (t.type === "range") S.input.weights[i] = t.value;
      else return;
      draw(); schedule();
    });
    body.addEventListener("input", (ev) => {
      if (ev.target.type === "range") { S.input.weights[+ev.target.dataset.i] = ev.target.value; schedule(); }
    });
    body.addEventListener("click", (ev) => {
      if (ev.target.classList.contains("remove")) removePoint(+ev.target.dataset.i);
    });
  }

  // -- controls -------------------------------------------------------------------------------
  function syncControls() {
    $("degree").value = S.input.degree;
    $("parametrization").value = S.input.parametrization;
    $("knots").value = Array.isArray(S.input.knots) ? "custom" : S.input.knots;
    $("knots-custom").hidden = !Array.isArray(S.input.knots);
    $("weights").value = Array.isArray(S.input.weights) ? "custom" : S.input.weights;
    fillK();
  }

  function fillK() {
    const p = S.input.degree, sel = $("basis-k"), old = sel.value;
    sel.innerHTML = "";
    for (let k = 0; k <= p; k++) sel.add(new Option(String(k), String(k)));
    sel.value = old !== "" && +old <= p && sel.dataset.p === String(p) ? old : String(p);
    sel.dataset.p = String(p);
  }

  function attachControls() {
    $("degree").addEventListener("change", () => {
      const v = $("degree").value.trim();
      S.input.degree = /^\d+$/.test(v) ? parseInt(v, 10) : v;
      fillK(); schedule();
    });
    $("parametrization").addEventListener("change", () => { S.input.parametrization = $("parametrization").value; schedule(); });
    $("knots").addEventListener("change", () => {
      const v = $("knots").value;
      $("knots-custom").hidden = v !== "custom";
      if (v === "custom") {
        if (S.result) $("knots-custom").value = S.result.knots.map((u) => u.exact ?? u.decimal).join(", ");
        S.input.knots = $("knots-custom").value.split(",").map((t) => t.trim()).filter((t) => t);
      } else S.input.knots = v;
      schedule();
    });
    $("knots-custom").addEventListener("change", () => {
      S.input.knots = $("knots-custom").value.split(",").map((t) => t.trim()).filter((t) => t); schedule();
    });
    $("weights").addEventListener("change", () => {
      const v = $("weights").value;
      if (v === "custom") {
        S.input.weights = S.result ? S.result.weights.map((w) => (w.exact && !/[*()]/.test(w.exact) ? w.exact
          : G.gridText(G.dec(w), 0.001))) : S.input.points.map(() => "1");
      } else S.input.weights = v;
      draw(); schedule();
    });
    for (const id of ["show-polygon", "show-knots", "show-comb"]) $(id).addEventListener("change", draw);
    $("show-methods").addEventListener("change", () => {
      $("methods-box").hidden = !$("show-methods").checked;
      if ($("show-methods").checked) X.loadMethods(); else { S.methods = null; draw(); }
    });
    $("basis-k").addEventListener("change", drawBasis);
    $("digits").addEventListener("change", () => { S.panels = {}; X.loadPanel(); });
    $("symbolic").addEventListener("change", () => { S.panels = {}; X.loadPanel(); });
  }

  Object.assign(X, { G, S, $, el, clone, post, draw, drawBasis, schedule, setStatus, settled, setHover, syncControls,
                     attachControls, attachTable, attachBasisHover, FIXED, METHODS, METHOD_COLORS, tab });
})();
