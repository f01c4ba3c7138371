// The physical explorer (Section 2): the zero-order closed form in SI units; evaluate() and findings() are
// printed by sympy from cartilage.symbolic.formulation.physical_zero_order (static.physical_code).
// In the reading the reader picks, the first order at the instant of loading: the stored views of
// tables.physical_first_order_view (the same lookup, tested against it), scaled by this zero order.
/* global zone, zone0, zone1, div, evaluate, findings, num, value, clean, ring, get, controls, kinematics, P */
const NAMES = ["delta", "peak", "axis_1", "axis_2", "estimate"];  // tables.PHYSICAL_SCALARS
const firstOrder = (e1, e2, w) => {
  const where = [];
  for (const [name, v] of [["eps_hat", w], ["e1", e1], ["e2", e2]]) {
    const g = get(P, name), last = g[g.length - 1];
    if (!(v >= g[0] - 1e-9 && v <= last + 1e-9)) {
      return {status: "outside the table", text: name + " = " + num(v, 3) + " is outside the explorer's first-order "
        + "table (" + clean(g[0]) + " to " + clean(last) + "): cartilage.physical.solve(..., order=1) computes it"};
    }
    const f = (v - g[0]) / (g[1] - g[0]), k = Math.min(Math.max(Math.floor(f), 0), g.length - 2);
    where.push([k, f - k]);
  }
  const n1 = get(P, "e1").length, n2 = get(P, "e2").length, nq = get(P, "psi").length, ns = NAMES.length;
  const status = get(P, "status"), scalars = get(P, "scalars"), beta = get(P, "beta"), R = get(P, "R");
  const acc = new Array(ns + 1 + nq).fill(0);
  for (let c = 0; c < 8; c++) {
    const bits = [(c >> 2) & 1, (c >> 1) & 1, c & 1];
    const index = ((where[0][0] + bits[0]) * n1 + where[1][0] + bits[1]) * n2 + where[2][0] + bits[2];
    if (status[index] >= 2) {
      return {status: status[index] === 3 ? "not converged" : "outside the model",
              text: get(P, "messages")[get(P, "message")[index]]};
    }
    let weight = 1;
    for (let d = 0; d < 3; d++) weight *= bits[d] ? where[d][1] : 1 - where[d][1];
    for (let s = 0; s < ns; s++) acc[s] += weight * scalars[index * ns + s];
    acc[ns] += weight * beta[index];
    for (let q = 0; q < nq; q++) acc[ns + 1 + q] += weight * R[index * nq + q];
  }
  const out = {beta: acc[ns], R: acc.slice(ns + 1)};
  NAMES.forEach((name, s) => { out[name] = acc[s]; });
  out.status = out.estimate > get(P, "warn") / 100 ? "doubtful" : "valid";
  return out;
};
// the first-order contour in mm, closed, from the first quadrant (symmetric in both axes)
const contour = (b0, v) => {
  const psi = get(P, "psi"), x = [], y = [], n = psi.length;
  const at = q => [b0 * v.R[q] * Math.cos(psi[q]), b0 * v.R[q] * Math.sin(psi[q]) / v.beta];
  for (let q = 0; q < n; q++) { const [a, b] = at(q); x.push(a); y.push(b); }
  for (let q = n - 1; q >= 0; q--) { const [a, b] = at(q); x.push(-a); y.push(b); }
  for (let q = 0; q < n; q++) { const [a, b] = at(q); x.push(-a); y.push(-b); }
  for (let q = n - 1; q >= 0; q--) { const [a, b] = at(q); x.push(a); y.push(-b); }
  return {x: x, y: y};
};
const pct = v => (v >= 1 ? "+" : "\u2212") + Math.abs(100 * (v - 1)).toFixed(1) + " %";
const r = evaluate();
if (typeof r === "string") {
  zone.data = {x: [], y: []}; zone0.data = {x: [], y: []}; zone1.data = {x: [], y: []};
  div.text = "<span style='color:#b00000'>" + r + "</span>";
} else {
  zone0.data = ring(1e3 * r.semi_axis_1_0, 1e3 * r.semi_axis_2_0, 120);
  zone.data = ring(1e3 * r.semi_axis_1_t, 1e3 * r.semi_axis_2_t, 120);
  const dirs = r.swapped ? ["second", "first"] : ["first", "second"];
  const e2 = r.e2_squared > 0 ? Math.sqrt(r.e2_squared).toFixed(3) : "n/a";
  // the tangential term of the chosen reading (cartilage.physical.Joint.tangential_term and eps_hat)
  const reading = kinematics[get(controls, "kinematics").active];
  const weights = {"none": 0, "consistent": r.eps_hat_consistent, "as printed": -r.eps_hat, "horizontal": r.eps_hat};
  const formed = reading === "none" || reading === "consistent" || r.e2_squared > 0, w = weights[reading];
  // the words of the sign: as eps of the first-order explorer, which at its defaults shows what each sign does
  const sign = w > 0 ? "positive, as ε > 0 in the first-order explorer (there: a larger approach, a narrower zone)"
    : "negative, as ε < 0 in the first-order explorer (there: a smaller approach, a wider zone)";
  const eps_hat = !formed ? "n/a (B̃/Ã ≤ 0: not of the paper's form in this reading)"
    : w.toFixed(3) + " (" + (w === 0 ? "zero: no tangential term" : sign) + ")";
  // the first order in this reading, drawn beside the zero order (nothing to draw without a term)
  let first = "";
  zone1.data = {x: [], y: []};
  if (reading === "none") {
    first = "first order: the zero order (no tangential term)";
  } else if (!formed) {
    first = "first order: none (the term is not of the paper's form in this reading)";
  } else {
    const v = firstOrder(r.e1, reading === "consistent" ? r.e1 : Math.sqrt(r.e2_squared), w);
    if (v.status === "valid" || v.status === "doubtful") {
      zone1.data = contour(1e3 * r.semi_axis_1_0, v);
      first = "<b>first order at t = 0</b> (dotted): approach " + (1e6 * r.approach_0 * v.delta).toFixed(0)
        + " \u03bcm (" + pct(v.delta) + "), peak pressure " + (r.peak_0 * v.peak / 1e6).toFixed(2) + " MPa ("
        + pct(v.peak) + "), semi-axes " + (1e3 * r.semi_axis_1_0 * v.axis_1).toFixed(2) + " x "
        + (1e3 * r.semi_axis_2_0 * v.axis_2).toFixed(2) + " mm; its estimated error in the approach "
        + (100 * v.estimate).toFixed(1) + " %" + (v.status === "doubtful" ? " (doubtful: above "
        + get(P, "warn") + " %)" : "");
    } else {
      first = "first order at t = 0: no view here, because at a neighbouring point of the explorer's table it is "
        + v.status + ": " + v.text;
    }
  }
  div.text = "<b>Zero order, step load F = " + value("F") + " N, at t = 0 (dashed) and t = " + value("t")
    + " s (solid).</b><br>x₁ is the joint's " + dirs[0] + " direction (the more curved), x₂ its " + dirs[1] + ".<br>"
    + "semi-axes " + (1e3 * r.semi_axis_1_0).toFixed(2) + " x " + (1e3 * r.semi_axis_2_0).toFixed(2)
    + " mm at t = 0, " + (1e3 * r.semi_axis_1_t).toFixed(2) + " x " + (1e3 * r.semi_axis_2_t).toFixed(2)
    + " mm at t<br>"
    + "e₁ = " + r.e1.toFixed(3) + ", e₂ = " + e2 + "; μ = Am = " + num(r.mu, 3) + " Pa/m⁴<br>"
    + "χ = " + num(r.chi, 3) + " 1/s (creep time " + r.creep_time.toFixed(0) + " s)<br>"
    + "tangential reading \u201c" + reading + "\u201d: ε̂ = " + eps_hat + "<br>" + first + "<br>"
    + "strain δ*/(h₁ + h₂): " + r.strain_0.toFixed(3) + " at t = 0, " + r.strain_t.toFixed(3) + " at t<br>"
    + "peak pressure " + (r.peak_0 / 1e6).toFixed(2) + " MPa at t = 0<br>approach δ* = "
    + (1e6 * r.approach_0).toFixed(0) + " μm at t = 0; h/b = " + r.h_over_b.toFixed(3);
  const outside = findings(r);
  div.text += outside.length
    ? "<br><span style='color:#b00000'><b>Outside the model</b>: " + outside.map(f => f.message).join("; ")
      + ".</span>"
    : "<br>Within the model's limits (strain, zone against the radii, h/b, drainage time).";
}
