// symnurbs explorer: drawing geometry in floating point, from the certified decimals
// of the /api/preview answer (plain strings) or of the /api/curve one (the JSON contract).  For the picture only: every number the
// page shows as a value comes from the server, exact or certified.
"use strict";
(function () {
  // a preview's string, a num of the contract, or a number computed here
  const dec = (num) => (typeof num === "number" ? num : parseFloat(typeof num === "string" ? num : num.decimal));

  // One span of the contract: {span: [a, b], numerators: [[c_0..c_p] per axis], denominator}.
  function spanOf(piece) {
    return {
      a: dec(piece.span[0]), b: dec(piece.span[1]),
      num: piece.numerators.map((cs) => cs.map(dec)),
      den: piece.denominator.map(dec),
    };
  }

  // Value and first two derivatives of a polynomial with ascending coefficients.
  function poly3(cs, u) {
    let p = 0, d1 = 0, d2 = 0;
    for (let k = cs.length - 1; k >= 0; k--) {
      d2 = d2 * u + 2 * d1; d1 = d1 * u + p; p = p * u + cs[k];
    }
    return [p, d1, d2];
  }

  // C(u), C'(u), C''(u) on one span (homogeneous form A/w).
  function evalSpan(s, u) {
    const [w, w1, w2] = poly3(s.den, u);
    const C = [], C1 = [], C2 = [];
    for (const cs of s.num) {
      const [A, A1, A2] = poly3(cs, u);
      const c = A / w, c1 = (A1 - w1 * c) / w, c2 = (A2 - 2 * w1 * c1 - w2 * c) / w;
      C.push(c); C1.push(c1); C2.push(c2);
    }
    return { C, C1, C2 };
  }

  // The span polynomials (ascending powers of u) of the curve, for drawing: from the
  // certified decimals of the knots, weights and control points of /api/preview, in
  // floating point, by the Cox-de Boor recursion on polynomials (N_{j,p} on span i is a
  // polynomial of degree p), in the form of the contract's "coordinates" (numbers).
  function coordinatesOf(shown) {
    const U = shown.knots.map(dec), w = shown.weights.map(dec), P = shown.control_points.map((q) => q.map(dec));
    const p = shown.degree, dim = P[0].length, out = [];
    const axpy = (acc, f, poly, c0, c1) => {  // acc += f * poly * (c0 + c1 u)
      for (let k = 0; k < poly.length; k++) {
        acc[k] += f * c0 * poly[k];
        acc[k + 1] += f * c1 * poly[k];
      }
    };
    for (let i = p; i < U.length - p - 1; i++) {
      if (!(U[i] < U[i + 1])) continue;
      let N = [[1]];  // N[j - (i - d)] = N_{j,d} for j = i - d .. i
      for (let d = 1; d <= p; d++) {
        const M = [];
        for (let j = i - d; j <= i; j++) {
          const acc = new Array(d + 1).fill(0);
          const left = N[j - (i - d + 1)], right = N[j + 1 - (i - d + 1)];
          const l = U[j + d] - U[j], r = U[j + d + 1] - U[j + 1];
          if (left && l > 0) axpy(acc, 1 / l, left, -U[j], 1);
          if (right && r > 0) axpy(acc, 1 / r, right, U[j + d + 1], -1);
          M.push(acc);
        }
        N = M;
      }
      const den = new Array(p + 1).fill(0), num = [...Array(dim)].map(() => new Array(p + 1).fill(0));
      N.forEach((poly, k) => {
        const j = i - p + k;
        poly.forEach((c, e) => {
          den[e] += w[j] * c;
          for (let a = 0; a < dim; a++) num[a][e] += w[j] * P[j][a] * c;
        });
      });
      out.push({ span: [U[i], U[i + 1]], numerators: num, denominator: den });
    }
    return out;
  }

  // Samples {u, C, C1, C2} of the whole curve, `per` per span.
  function sampleCurve(result, per) {
    const out = [];
    const spans = result.coordinates.map(spanOf);
    spans.forEach((s, j) => {
      for (let k = 0; k <= per; k++) {
        if (k === per && j < spans.length - 1) break;
        const u = s.a + (s.b - s.a) * k / per;
        out.push({ u, span: j, ...evalSpan(s, u) });
      }
    });
    return out;
  }

  // The curvature vector k = (C'' - (C''.T)T)/|C'|^2 with T = C'/|C'| (any dimension).
  function curvatureVector(s) {
    const v2 = s.C1.reduce((t, x) => t + x * x, 0);
    if (!(v2 > 0)) return s.C1.map(() => 0);
    const dot = s.C1.reduce((t, x, d) => t + x * s.C2[d], 0);
    return s.C2.map((a, d) => (a - dot / v2 * s.C1[d]) / v2);
  }

  // Cox-de Boor with half-open spans, the last nonempty one closed; 0/0 := 0.
  function basisAll(knots, k, u) {
    const m = knots.length - 1;
    const last = knots[m];
    let N = [];
    let lastSpan = -1;
    for (let i = 0; i < m; i++) if (knots[i] < knots[i + 1]) lastSpan = i;
    for (let i = 0; i < m; i++) {
      const inside = knots[i] <= u && u < knots[i + 1];
      N.push(inside || (u === last && i === lastSpan) ? 1 : 0);
    }
    for (let d = 1; d <= k; d++) {
      const M = [];
      for (let i = 0; i < m - d; i++) {
        const l = knots[i + d] - knots[i], r = knots[i + d + 1] - knots[i + 1];
        M.push((l > 0 ? (u - knots[i]) / l * N[i] : 0) + (r > 0 ? (knots[i + d + 1] - u) / r * N[i + 1] : 0));
      }
      N = M;
    }
    return N;
  }

  function rationalAll(knots, p, weights, u) {
    const N = basisAll(knots, p, u);
    const W = N.reduce((t, x, i) => t + x * weights[i], 0);
    return N.map((x, i) => (W > 0 ? x * weights[i] / W : 0));
  }

  // The shortest decimal text of x on a grid of `step` (a power of ten).
  function gridText(x, step) {
    const places = Math.max(0, -Math.round(Math.log10(step)));
    let t = (Math.round(x / step) * step).toFixed(places);
    if (t.includes(".")) t = t.replace(/0+$/, "").replace(/\.$/, "");
    return t === "-0" ? "0" : t;
  }

  // Exact number text -> float (decimals and fractions such as 7/2).
  function numberValue(text) {
    const t = String(text).trim();
    const slash = t.indexOf("/");
    return slash < 0 ? parseFloat(t) : parseFloat(t.slice(0, slash)) / parseFloat(t.slice(slash + 1));
  }

  window.symnurbsGeometry = { dec, spanOf, evalSpan, sampleCurve, coordinatesOf, curvatureVector, basisAll, rationalAll, gridText,
                              numberValue };
})();
