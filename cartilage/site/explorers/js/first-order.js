// The first-order explorer (Section 4.2): a lookup in the stored views of tables.first_order_tables.
/* global T, zone, zone0, prof, prof0, radius, dprof, ranges, div, warn, get, nearest, num, value, clean, ring */
const EPS = get(T, "eps"), E1 = get(T, "e1"), E2 = get(T, "e2"), TT = get(T, "t"), PSI = get(T, "psi");
const U = get(T, "u"), messages = get(T, "messages");
const a = nearest(EPS, value("eps")), i = nearest(E1, value("e1")), j = nearest(E2, value("e2"));
const k = nearest(TT, value("t"));
const n1 = E1.length, n2 = E2.length, nt = TT.length, na = PSI.length, nu = U.length;
const run = (a * n1 + i) * n2 + j, v = run * nt + k, status = get(T, "status")[v];
const mirror = arr => arr.slice().reverse().concat(arr);
const Z = get(T, "Z"), z = i * nt + k, b0 = Z[4 * z], beta0 = Z[4 * z + 1], delta0 = Z[4 * z + 2];
zone0.data = ring(b0, b0 / beta0, 120);
const x0 = [], zp1 = [], zp2 = [];
for (let q = 0; q < nu; q++) {
  x0.push(Z[4 * z + 3] * U[q]); zp1.push(get(T, "ZP1")[z * nu + q]); zp2.push(get(T, "ZP2")[z * nu + q]);
}
prof0.data = {x: x0.map(x => -x).reverse().concat(x0), p1: mirror(zp1), p2: mirror(zp2)};
// the difference plots' y ranges: the extremes over eps and t at this e1 and e2 (static._first_order_differences)
const X = get(T, "extremes"), xe = 4 * (i * n2 + j), pad = v => 1.1 * v + (v >= 0 ? 1e-3 : -1e-3);
get(ranges, "radius").start = pad(Math.min(X[xe], 0)); get(ranges, "radius").end = pad(Math.max(X[xe + 1], 0));
get(ranges, "pressure").start = pad(Math.min(X[xe + 2], 0)); get(ranges, "pressure").end = pad(Math.max(X[xe + 3], 0));
// the zero-order pressure at rho = sqrt(s)/b0: cubic interpolation on the uniform rho grid of ZR (0 outside the zone)
const ZR = get(T, "ZR"), nz = ZR.length / (n1 * nt), zr = z * nz;
const P0 = rho => {
  if (!(rho < 1)) return 0;
  const h = 1 / (nz - 1), j0 = Math.min(Math.max(Math.floor(rho / h) - 1, 0), nz - 4);
  let sum = 0;
  for (let a = j0; a < j0 + 4; a++) {
    let w = 1;
    for (let c = j0; c < j0 + 4; c++) if (c !== a) w *= (rho - c * h) / ((a - c) * h);
    sum += w * ZR[zr + a];
  }
  return sum;
};
const head = "<b>t = " + clean(TT[k]) + ", ε = " + clean(EPS[a]) + ", e₁ = " + clean(E1[i]) + ", e₂ = "
  + clean(E2[j]) + ".</b> ";
if (status >= 2) {
  zone.data = {x: [], y: []};
  prof.data = {x: [], p1: [], p2: []};
  radius.data = {angle: [], change: []};
  dprof.data = {x: [], d1: [], d2: []};
  div.text = head + "<span style='color:#b00000'>" + messages[get(T, "message")[run]]
    + "</span> The zero-order solution (dashed, dotted) is still shown.";
} else {
  const S = get(T, "scalars"), R = get(T, "R");
  // the scalars of tables.SCALARS: b, beta, delta, perturbation, estimate, extent
  const b = S[6 * v], beta = S[6 * v + 1], delta = S[6 * v + 2], estimate = S[6 * v + 4], extent = S[6 * v + 5];
  const qx = [], qy = [];
  for (let q = 0; q < na; q++) {
    qx.push(b * R[v * na + q] * Math.cos(PSI[q])); qy.push(b * R[v * na + q] * Math.sin(PSI[q]) / beta);
  }
  const rx = qx.slice().reverse(), ry = qy.slice().reverse();
  zone.data = {x: qx.concat(rx.map(x => -x), qx.map(x => -x), rx),
               y: qy.concat(ry, qy.map(y => -y), ry.map(y => -y))};
  const x = [], p1 = [], p2 = [];
  for (let q = 0; q < nu; q++) {
    x.push(extent * U[q]); p1.push(get(T, "P1")[v * nu + q]); p2.push(get(T, "P2")[v * nu + q]);
  }
  prof.data = {x: x.map(y => -y).reverse().concat(x), p1: mirror(p1), p2: mirror(p2)};
  // the zone's radius against the zero-order ellipse's at the same polar angle, in %
  const angle = [], change = [];
  for (let q = 0; q < na; q++) {
    const theta = Math.atan2(qy[q], qx[q]), r0 = b0 / Math.hypot(Math.cos(theta), beta0 * Math.sin(theta));
    angle.push(theta * 180 / Math.PI); change.push(100 * (Math.hypot(qx[q], qy[q]) / r0 - 1));
  }
  radius.data = {angle: angle, change: change};
  // P - P0 along both axes at the first-order points, in % of the zero-order centre pressure
  const centre0 = ZR[zr], d1 = [], d2 = [];
  for (let q = 0; q < nu; q++) {
    d1.push(100 * (p1[q] - P0(x[q] / b0)) / centre0); d2.push(100 * (p2[q] - P0(beta0 * x[q] / b0)) / centre0);
  }
  dprof.data = {x: x.map(y => -y).reverse().concat(x), d1: mirror(d1), d2: mirror(d2)};
  // in %, to 0.01 %: at eps = 0 the marching solver and the closed form agree to 0.002 % (its time step)
  const pct = (v, v0) => (100 * (v / v0 - 1)).toFixed(2) + " %";
  // the words of tables._first_order_text
  const said = "the first-order approach may be off by about " + (100 * estimate).toFixed(1)
    + " % (the identity δ01, exact for the full problem, is missed by that much)";
  const words = status === 1
    ? "<span style='color:#b06000'>doubtful: " + said + ", more than " + warn + " %</span>"
    : "valid: " + said;
  div.text = head + "Approach: first order δ = " + num(delta, 4) + ", zero order δ⁽⁰⁾ = " + num(delta0, 4)
    + " (" + pct(delta, delta0) + "). Semi-axes: " + num(b * R[v * na], 4) + " along x₁ (" + pct(b * R[v * na], b0)
    + "), " + num(b * R[v * na + na - 1] / beta, 4) + " along x₂ (" + pct(b * R[v * na + na - 1] / beta, b0 / beta0)
    + "; zero order " + num(b0, 4) + ", " + num(b0 / beta0, 4) + "). Centre pressure " + num(p1[0], 4) + " ("
    + pct(p1[0], centre0) + " against zero order). " + words + ". Solid: first order; dashed and dotted: zero order;"
    + " below, the difference, magnified (its scale fixed over ε and t for this e₁, e₂).";
}
