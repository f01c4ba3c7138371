// The physical explorer (Section 2): the zero-order closed form in SI units; evaluate() and findings() are
// printed by sympy from cartilage.symbolic.formulation.physical_zero_order (static.physical_code).
/* global zone, zone0, div, evaluate, findings, num, value, ring, get, controls, kinematics */
const r = evaluate();
if (typeof r === "string") {
  zone.data = {x: [], y: []}; zone0.data = {x: [], y: []};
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
  div.text = "<b>Zero order, step load F = " + value("F") + " N, at t = 0 (dashed) and t = " + value("t")
    + " s (solid).</b><br>x₁ is the joint's " + dirs[0] + " direction (the more curved), x₂ its " + dirs[1] + ".<br>"
    + "semi-axes " + (1e3 * r.semi_axis_1_0).toFixed(2) + " x " + (1e3 * r.semi_axis_2_0).toFixed(2)
    + " mm at t = 0, " + (1e3 * r.semi_axis_1_t).toFixed(2) + " x " + (1e3 * r.semi_axis_2_t).toFixed(2)
    + " mm at t<br>"
    + "e₁ = " + r.e1.toFixed(3) + ", e₂ = " + e2 + "; μ = Am = " + num(r.mu, 3) + " Pa/m⁴<br>"
    + "χ = " + num(r.chi, 3) + " 1/s (creep time " + r.creep_time.toFixed(0) + " s)<br>"
    + "tangential reading \u201c" + reading + "\u201d: ε̂ = " + eps_hat + "<br>"
    + "strain δ*/(h₁ + h₂): " + r.strain_0.toFixed(3) + " at t = 0, " + r.strain_t.toFixed(3) + " at t<br>"
    + "peak pressure " + (r.peak_0 / 1e6).toFixed(2) + " MPa at t = 0<br>approach δ* = "
    + (1e6 * r.approach_0).toFixed(0) + " μm at t = 0; h/b = " + r.h_over_b.toFixed(3);
  const outside = findings(r);
  div.text += outside.length
    ? "<br><span style='color:#b00000'><b>Outside the model</b>: " + outside.map(f => f.message).join("; ")
      + ".</span>"
    : "<br>Within the model's limits (strain, zone against the radii, h/b, drainage time).";
}
