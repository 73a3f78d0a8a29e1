// symnurbs explorer: the page, part 2 -- the nine methods, the exact panel and explain,
// data sources, uploads, downloads, the hooks for scripts (window.symnurbs), start-up.
"use strict";
(function () {
  const X = window.symnurbsExplorer;
  const { G, S, $, clone, post, draw, schedule, setStatus, settled, setHover, syncControls, attachControls, attachTable,
          attachBasisHover, FIXED, METHODS, METHOD_COLORS } = X;

  // -- the nine methods -----------------------------------------------------------------------
  let methodsSeq = 0;
  async function loadMethods() {
    const my = ++methodsSeq;
    const input = clone(S.input);
    const weights = Array.isArray(input.weights) ? "centroid" : input.weights;
    const t0 = performance.now();
    $("metrics").textContent = "computing the nine methods…";
    document.querySelector('.error[data-for="methods"]').textContent = "";
    const curves = Promise.all(Object.values(METHODS).map(([knots, parametrization]) =>
      post("/api/preview", { ...input, knots, parametrization, weights })));  // drawn from the decimals
    const [table, answers] = await Promise.all([post("/api/compare", { points: input.points, degree: input.degree, weights }), curves]);
    if (my !== methodsSeq) return;
    if (table.status !== 200) {
      document.querySelector('.error[data-for="methods"]').textContent = `${table.data.error}: ${table.data.message}`;
      $("metrics").textContent = "";
      return;
    }
    S.methods = { table: table.data,
                  curves: answers.map((a) => (a.status === 200 ? { ...a.data, coordinates: G.coordinatesOf(a.data) } : null)),
                  ms: performance.now() - t0 };
    drawMetrics(); draw();
  }

  function drawMetrics() {
    const t = S.methods.table;
    const head = `<tr><th>#</th><th>knots</th><th>H</th>${t.metrics.map((m) => `<th title="${m.definition}">${m.label}</th>`).join("")}</tr>`;
    const rows = t.methods.map((m, j) => `<tr data-method="${m.number}"><td><span class="swatch" style="background:${METHOD_COLORS[j]}"></span>${m.number}</td>`
      + `<td>${m.knots}</td><td>${m.parametrization}</td>`
      + (m.metrics ? t.metrics.map((k) => { const v = m.metrics[k.key]; return `<td>${v ? `${v.value} [${v.rank ?? "–"}]` : ""}</td>`; }).join("")
        : `<td colspan="${t.metrics.length}">${m.status}: ${m.error}</td>`) + "</tr>").join("");
    $("metrics").innerHTML = `<table>${head}${rows}</table><p class="hint">value [rank], rank 1 best; computed in ${Math.round(S.methods.ms)} ms</p>`;
  }

  // -- the exact panel and explain ------------------------------------------------------------
  function tex(latex, target) {
    try { window.katex.render(latex, target, { displayMode: true, throwOnError: false, strict: "ignore", maxExpand: 5000 }); }
    catch (e) { target.textContent = latex; }
  }

  let panelSeq = 0;
  async function loadPanel() {
    if (!S.result) return;
    const my = ++panelSeq;
    const digits = $("digits").value;
    const body = { ...clone(S.resultInput), span: S.span, digits: digits === "" ? null : +digits, symbolic: $("symbolic").checked };
    if (S.span >= S.result.coordinates.length) body.span = S.span = 0;
    const r = await post("/api/panel", body, true);
    if (my !== panelSeq || r.status === 409) return;  // 409: a newer curve of this tab ended it; its own panel follows
    document.querySelector('.error[data-for="panel"]').textContent = r.status === 200 ? "" : `${r.data.error}: ${r.data.message}`;
    if (r.status === 200) drawPanel(r.data);
  }

  function drawPanel(d) {
    const host = $("exact");
    host.innerHTML = "";
    $("exact-span").textContent = `— span ${d.span}: u ∈ [${d.interval.join(", ")}${d.span === S.result.coordinates.length - 1 ? "]" : ")"}`;
    const items = [["H", d.H], ["U", d.U], ["w", d.w], ...d.P.map((p) => [`P${p.index}`, p]), ["x(u)", d.x]];
    for (const [name, q] of items) {
      const box = document.createElement("div");
      box.className = "quantity"; box.dataset.quantity = name;
      const math = document.createElement("div");
      math.className = "math"; math.dataset.latex = q.latex;
      tex(q.latex, math);
      box.appendChild(math);
      const tools = document.createElement("div");
      tools.className = "ids";
      const copyTex = document.createElement("button");
      copyTex.textContent = "copy LaTeX"; copyTex.onclick = () => copy(q.latex);
      const copyCheck = document.createElement("button");
      copyCheck.textContent = "copy check"; copyCheck.onclick = () => copy(q.check.join("\n"));
      tools.append(copyTex, copyCheck, " explain: ");
      for (const id of q.ids) {
        const b = document.createElement("button");
        b.textContent = id; b.className = "explain-id"; b.onclick = () => explain(id);
        tools.appendChild(b);
      }
      box.appendChild(tools);
      host.appendChild(box);
    }
  }

  async function copy(text) {
    try { await navigator.clipboard.writeText(text); setStatus("copied"); }
    catch (e) {
      const t = document.createElement("textarea"); t.value = text; document.body.appendChild(t); t.select();
      document.execCommand("copy"); t.remove(); setStatus("copied");
    }
    window.symnurbs.lastCopied = text;
  }

  async function explain(id) {
    $("explain-box").hidden = false;
    $("explain-id").textContent = id;
    $("explain").innerHTML = "<li>deriving…</li>";
    const r = await post("/api/explain", { ...clone(S.resultInput), id });
    document.querySelector('.error[data-for="id"]').textContent = r.status === 200 ? "" : `${r.data.error}: ${r.data.message}`;
    $("explain").innerHTML = "";
    if (r.status !== 200) return;
    $("explain-id").textContent = `${r.data.id}: ${r.data.quantity}`;
    for (const step of r.data.steps) {
      const li = document.createElement("li");
      const words = step.text.split(": ")[0];
      if (words !== step.text && words.length < 80) { const p = document.createElement("div"); p.textContent = words; li.appendChild(p); }
      const m = document.createElement("div"); m.className = "math"; tex(step.latex, m); li.appendChild(m);
      $("explain").appendChild(li);
    }
    window.symnurbs.lastExplain = r.data;
  }

  // -- data sources, upload, downloads ----------------------------------------------------------
  function setPoints(points) {
    S.input.points = points;
    S.hoverU = null;
    $("hover").textContent = "hover the curve or the basis plots: u, C(u) certified, the nonzero N_i,p";
    if (Array.isArray(S.input.weights)) S.input.weights = "centroid";
    if (S.input.degree >= points.length) S.input.degree = Math.max(1, Math.min(3, points.length - 1));
    syncControls(); S.result = null; S.shown = null; S.methods = null; draw(); schedule();
    if ($("show-methods").checked) loadMethods();
  }

  async function loadSources(start) {
    const r = await fetch("/api/sources").then((x) => x.json());
    const sel = $("source");
    S.sources = r.sources;
    r.sources.forEach((s, i) => sel.add(new Option(`${s.name}: ${s.title}`, String(i))));
    if (!r.sources.some((s) => s.name === start.name)) {
      S.sources.push({ name: start.name, title: "the file given to symnurbs serve", points: start.points });
      sel.add(new Option(start.name, String(S.sources.length - 1)));
    }
    sel.value = String(S.sources.findIndex((s) => s.name === start.name));
    sel.addEventListener("change", () => setPoints(clone(S.sources[+sel.value].points)));
  }

  function attachUpload() {
    $("upload").addEventListener("change", async () => {
      const file = $("upload").files[0];
      if (!file) return;
      $("upload-error").textContent = "";
      const text = await file.text();
      const r = await post("/api/parse", { text, name: file.name });
      if (r.status !== 200) { $("upload-error").textContent = `${r.data.error}: ${r.data.message}`; return; }
      const dims = new Set(r.data.points.map((q) => q.length));
      if (dims.size !== 1 || ![2, 3].includes([...dims][0])) {
        $("upload-error").textContent = `InputError: the explorer shows 2-D and 3-D points; ${file.name} has rows of ${[...dims].join(", ")} coordinates`;
        return;
      }
      setPoints(r.data.points);
    });
  }

  function attachDownloads() {
    const formats = ["json", "latex", "c", "js", "glsl", "python", "svg", "csv", "geomdl", "dxf", "3dm"];
    formats.forEach((f) => $("download-format").add(new Option(f, f)));
    $("download").addEventListener("click", async () => {
      const format = $("download-format").value;
      const r = await post("/api/download", { ...clone(S.input), format });
      if (r.status !== 200) { setStatus(`${r.data.error}: ${r.data.message}`); return; }
      const blob = r.data instanceof Blob ? r.data : new Blob([JSON.stringify(r.data, null, 1) + "\n"], { type: "application/json" });
      save(blob, `curve.${{ json: "json", latex: "tex", c: "c", js: "mjs", glsl: "glsl", python: "py", svg: "svg", csv: "csv", geomdl: "json", dxf: "dxf", "3dm": "3dm" }[format]}`);
    });
    $("download-png").addEventListener("click", () => {
      const svg = $("views").children[0];
      const text = new XMLSerializer().serializeToString(svg);
      const img = new Image();
      img.onload = () => {
        const c = document.createElement("canvas");
        c.width = svg.clientWidth * 2; c.height = svg.clientHeight * 2;
        const g = c.getContext("2d"); g.scale(2, 2); g.drawImage(img, 0, 0);
        c.toBlob((b) => save(b, "curve.png"), "image/png");
      };
      img.src = "data:image/svg+xml;charset=utf-8," + encodeURIComponent(text);
    });
  }

  function save(blob, name) {
    const a = document.createElement("a");
    a.href = URL.createObjectURL(blob); a.download = name;
    document.body.appendChild(a); a.click(); a.remove();
    window.symnurbs.lastDownload = { name, size: blob.size };
  }

  // -- the hooks for scripts and tests ----------------------------------------------------------
  window.symnurbs = {
    state: () => ({ input: clone(S.resultInput || S.input), result: S.result ? clone(S.result) : null }),
    input: () => clone(S.input),
    settled,
    error: () => S.error,
    timings: () => S.timings.slice(),
    exactTimings: () => S.exactTimings.slice(),
    previewTimings: () => S.previewTimings.slice(),  // drag → the preview's answer in (before drawing)
    methods: () => (S.methods ? { table: S.methods.table, ms: S.methods.ms } : null),
    setInput: (input) => { Object.assign(S.input, clone(input)); syncControls(); draw(); schedule(); },
    hover: (u) => setHover(u),
    explain,
  };

  async function initFixed() {
    const blob = URL.createObjectURL(new Blob([FIXED.module], { type: "text/javascript" }));
    S.module = await import(blob);
    Object.assign(S.input, clone(FIXED.input));
    attachControls(); attachBasisHover();
    $("source").replaceWith(Object.assign(document.createElement("b"), { textContent: `${FIXED.name}: ${FIXED.title}` }));
    for (const id of ["upload", "download", "download-png", "download-format"]) $(id).closest("label, button").hidden = true;
    for (const id of ["degree", "parametrization", "knots", "weights", "show-methods", "digits", "symbolic"]) $(id).disabled = true;
    $("digits").value = String(FIXED.digits);
    syncControls(); draw();
    document.querySelectorAll("#points input, #points button").forEach((e) => { e.disabled = true; });
    schedule();
  }

  async function init() {
    if (FIXED) return initFixed();
    const start = await fetch("/api/start").then((r) => r.json());
    S.limits = start.limits;
    S.input.points = start.points;
    attachControls(); attachTable(); attachUpload(); attachDownloads(); attachBasisHover();
    await loadSources(start);
    syncControls(); draw(); schedule();
  }
  window.addEventListener("resize", () => draw());
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", init); else init();
  Object.assign(X, { loadPanel, loadMethods });
})();
