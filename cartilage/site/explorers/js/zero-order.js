// The zero-order explorer (Section 4.1): a lookup in the e1-scaled tables of tables.zero_order_tables.
/* global T, zone, zone0, prof, map, mapper, frame, prange, div, palette, get, nearest, num, value, clean, ring,
   controls */
const E1 = get(T, "e1"), CHI = get(T, "chi"), TT = get(T, "t"), RHO = get(T, "rho");
const B1 = get(T, "b1"), P1 = get(T, "P1"), nl = get(T, "nload"), names = get(T, "loads");
const i = nearest(E1, value("e1")), c = nearest(CHI, value("chi")), k = nearest(TT, value("t"));
const l = get(controls, "load").active;
const nt = TT.length, nr = RHO.length, base = (c * nl + l) * nt + k, base0 = (c * nl + l) * nt;
const length = get(T, "length")[i], beta = get(T, "beta")[i], scale = get(T, "scale")[i];
const b = length * B1[base], b_init = length * B1[base0];
const P = []; for (let j = 0; j < nr; j++) P.push(P1[base * nr + j] * scale);
const r = Array.from(RHO, v => v * b);
const delta = get(T, "approach")[i] * B1[base] * B1[base];
// Fixed scales over t: the axes hold the largest zone and the colours span the largest centre pressure of all
// times of this e1, chi and load, so that moving t shows the zone grow and the pressure fall (creep) instead of
// rescaling them away. Over the whole table instead, a flat gap (small e1) would shrink every other view to a dot.
const bmax = length * get(T, "b1max")[c * nl + l], top = scale * get(T, "P1max")[c * nl + l];
frame.data = {x: [-1.1 * bmax, 1.1 * bmax], y: [-1.1 * bmax / beta, 1.1 * bmax / beta]};
prange.x.start = -1.05 * bmax / beta; prange.x.end = 1.05 * bmax / beta;
prange.y.start = 0; prange.y.end = 1.05 * top;
zone.data = ring(b, b / beta, 120);
zone0.data = ring(b_init, b_init / beta, 120);
const xr = r.map(v => -v).reverse().concat(r);
prof.data = {x1: xr, x2: xr.map(v => v / beta), p: P.slice().reverse().concat(P)};
// filled contours: P decreases along every ray (the zone only grows), so {P >= level} is the ellipse rho <= rho_q;
// always one patch a level (a point where a level is not reached: no contact, or above the centre pressure), since
// Bokeh fails on a patches source that becomes empty ("Out of bounds: 0 <= 0 < 0", the ramp at t = 0)
const levels = palette.length, xs = [], ys = [];
for (let q = 0; q < levels; q++) {
  const level = top * q / levels;
  let rho = 0;
  if (b > 0 && P[0] > 0 && P[0] >= level) {
    let j = 0; while (j < nr - 1 && P[j + 1] >= level) j++;
    rho = j >= nr - 1 ? 1 : RHO[j] + (RHO[j + 1] - RHO[j]) * (P[j] - level) / Math.max(P[j] - P[j + 1], 1e-300);
  }
  const e = ring(rho * b, rho * b / beta, rho > 0 ? 120 : 2);
  xs.push(e.x); ys.push(e.y);
}
map.data = {xs: xs, ys: ys, color: palette.slice()};
mapper.low = 0; mapper.high = top > 0 ? top : 1;
const head = "<b>t = " + clean(TT[k]) + ", e₁ = " + clean(E1[i]) + ", χ = " + clean(CHI[c]) + ", " + names[l]
  + ".</b> ";
div.text = b > 0 ? head + "Contact ellipse: b₀ = " + num(b, 4) + " along x₁, b₀/β₀ = " + num(b / beta, 4)
  + " along x₂ (β₀ = " + num(beta, 4) + "); approach δ⁽⁰⁾ = " + num(delta, 4)
  + "; pressure at the centre P⁽⁰⁾(0, t) = " + num(P[0], 4) + ", " + (100 * P[0] / top).toFixed(0)
  + " % of its largest over t (" + num(top, 4) + ", the top of the colour scale). Solid: the zone at t; dashed: at t = 0."
  + " Axes and colours are fixed over t for this e₁, χ and load."
  : head + "The ramp has not loaded the layers yet: there is no contact at t = 0.";
