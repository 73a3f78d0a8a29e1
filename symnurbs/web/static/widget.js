// symnurbs.explore(): the explorer's plot as an anywidget front end.  geometry.js comes
// first in the same module text (window.symnurbsGeometry).  Dragging a data point sets
// the model's "input" (exact decimal strings); Python answers with "result".
const SVGNS = "http://www.w3.org/2000/svg";

function render({ model, el }) {
  const G = window.symnurbsGeometry;
  const box = document.createElement("div");
  box.className = "symnurbs-explorer";
  const note = document.createElement("div");
  note.style.cssText = "font: 12px sans-serif; color: #556; margin: 2px 0";
  const svg = document.createElementNS(SVGNS, "svg");
  svg.setAttribute("width", "640"); svg.setAttribute("height", "400");
  svg.style.cssText = "border: 1px solid #ccd; background: #fff; touch-action: none; user-select: none";
  const error = document.createElement("div");
  error.className = "error";
  error.style.cssText = "color: #b00020; font: 12px sans-serif; white-space: pre-wrap";
  box.append(note, svg, error);
  el.appendChild(box);
  let drag = null, frame = null, sent = 0;
  const node = (name, attrs) => {
    const e = document.createElementNS(SVGNS, name);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    svg.appendChild(e);
    return e;
  };

  function draw() {
    const input = model.get("input"), result = model.get("result");
    const pts = input.points.map((q) => q.map(G.numberValue));
    const all = pts.concat(result && result.control_points ? result.control_points.map((p) => p.map(G.dec)) : []);
    const lo = [0, 1].map((d) => Math.min(...all.map((q) => q[d]))), hi = [0, 1].map((d) => Math.max(...all.map((q) => q[d])));
    const W = 640, H = 400, w = hi[0] - lo[0] || 1, h = hi[1] - lo[1] || 1;
    const scale = Math.min(W / (w * 1.16), H / (h * 1.16)), cx = (hi[0] + lo[0]) / 2, cy = (hi[1] + lo[1]) / 2;
    frame = { to: (q) => [W / 2 + (q[0] - cx) * scale, H / 2 - (q[1] - cy) * scale],
              from: (X, Y) => [cx + (X - W / 2) / scale, cy - (Y - H / 2) / scale], extent: Math.max(w, h) };
    svg.innerHTML = "";
    const line = (qs, attrs) => node("polyline", { points: qs.map((q) => frame.to(q).join(",")).join(" "), fill: "none", ...attrs });
    note.textContent = `${pts.length} points, degree ${input.degree}, ${input.parametrization} parameters, `
      + `${typeof input.knots === "string" ? input.knots : "explicit"} knots, ${typeof input.weights === "string" ? input.weights : "explicit"} weights`
      + (pts[0].length === 3 ? "; 3-D data shown in the x–y view" : "") + ". Drag a point; explorer.curve has the exact curve.";
    if (result && result.coordinates) {
      line(result.control_points.map((p) => p.map(G.dec)), { stroke: "#3a7", class: "control-polygon" });
      line(G.sampleCurve(result, 40).map((s) => s.C), { stroke: "#1040c0", "stroke-width": 2.5, class: "curve" });
    }
    pts.forEach((q, i) => node("circle", { cx: frame.to(q)[0], cy: frame.to(q)[1], r: 7, fill: "#d33", stroke: "#fff",
                                           class: "data-point", "data-point-index": i, cursor: "grab" }));
    const e = model.get("error");
    error.textContent = e && e.error ? `${e.error}: ${e.message}` : "";
  }

  function send(points) {
    model.set("input", { ...model.get("input"), points });
    model.save_changes();
    sent++;
  }

  svg.addEventListener("pointerdown", (ev) => {
    if (!ev.target.classList.contains("data-point")) return;
    drag = { index: +ev.target.dataset.pointIndex, last: 0 };
    svg.setPointerCapture(ev.pointerId);
  });
  svg.addEventListener("pointermove", (ev) => {
    if (!drag) return;
    const r = svg.getBoundingClientRect();
    const [x, y] = frame.from(ev.clientX - r.left, ev.clientY - r.top);
    const step = Math.pow(10, Math.floor(Math.log10(frame.extent || 1)) - 2);
    const points = model.get("input").points.map((q) => q.slice());
    points[drag.index][0] = G.gridText(x, step); points[drag.index][1] = G.gridText(y, step);
    const now = performance.now();
    if (now - drag.last > 60) { drag.last = now; send(points); } else { drag.pending = points; }
  });
  const end = () => { if (drag && drag.pending) send(drag.pending); drag = null; };
  svg.addEventListener("pointerup", end);
  svg.addEventListener("pointercancel", end);
  model.on("change:result", draw);
  model.on("change:error", draw);
  model.on("change:input", draw);
  draw();
  return () => { model.off("change:result", draw); model.off("change:error", draw); model.off("change:input", draw); };
}

export default { render };
