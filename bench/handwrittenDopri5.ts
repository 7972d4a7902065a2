/**
 * The baseline for engine throughput: Dormand–Prince 5(4) for the pulley equations written out by
 * hand, with every stage unrolled, the same error norm and the same PI controller as the engine.
 * It exists only to be measured against; nothing in the lab uses it.
 */
export function handwrittenPulleyDopri5(
  omega: number,
  y0: readonly number[],
  tEnd: number,
  rtol: number,
  atol: number,
  h0: number,
) {
  const w2 = omega * omega;
  const n = 4;
  const y = Float64Array.from(y0);
  const k1 = new Float64Array(n);
  const k2 = new Float64Array(n);
  const k3 = new Float64Array(n);
  const k4 = new Float64Array(n);
  const k5 = new Float64Array(n);
  const k6 = new Float64Array(n);
  const k7 = new Float64Array(n);
  const z = new Float64Array(n);
  const yNew = new Float64Array(n);
  const f = (u: Float64Array, out: Float64Array) => {
    const x1 = u[0]!;
    const x2 = u[1]!;
    const v1 = u[2]!;
    const v2 = u[3]!;
    const s = x1 * x1 + x2 * x2 + 2;
    out[0] = v1;
    out[1] = v2;
    out[2] = -(4 * x1 * v1 * v1 + w2 * (x1 - x2 + 2 * x1 * s)) / (1 + 4 * x1 * x1);
    out[3] = -(4 * x2 * v2 * v2 + w2 * (x2 - x1 + 2 * x2 * s)) / (1 + 4 * x2 * x2);
  };
  let t = 0;
  let h = h0;
  let errorPrevious = 1e-4;
  let steps = 0;
  let rejectedBefore = false;
  f(y, k1);
  while (t < tEnd) {
    if (h > tEnd - t) h = tEnd - t;
    for (let i = 0; i < n; i++) z[i] = y[i]! + h * (1 / 5) * k1[i]!;
    f(z, k2);
    for (let i = 0; i < n; i++) z[i] = y[i]! + h * ((3 / 40) * k1[i]! + (9 / 40) * k2[i]!);
    f(z, k3);
    for (let i = 0; i < n; i++) z[i] = y[i]! + h * ((44 / 45) * k1[i]! - (56 / 15) * k2[i]! + (32 / 9) * k3[i]!);
    f(z, k4);
    for (let i = 0; i < n; i++)
      z[i] =
        y[i]! +
        h * ((19372 / 6561) * k1[i]! - (25360 / 2187) * k2[i]! + (64448 / 6561) * k3[i]! - (212 / 729) * k4[i]!);
    f(z, k5);
    for (let i = 0; i < n; i++)
      z[i] =
        y[i]! +
        h *
          ((9017 / 3168) * k1[i]! -
            (355 / 33) * k2[i]! +
            (46732 / 5247) * k3[i]! +
            (49 / 176) * k4[i]! -
            (5103 / 18656) * k5[i]!);
    f(z, k6);
    for (let i = 0; i < n; i++)
      yNew[i] =
        y[i]! +
        h *
          ((35 / 384) * k1[i]! +
            (500 / 1113) * k3[i]! +
            (125 / 192) * k4[i]! -
            (2187 / 6784) * k5[i]! +
            (11 / 84) * k6[i]!);
    f(yNew, k7);
    let sum = 0;
    for (let i = 0; i < n; i++) {
      const e =
        h *
        ((-71 / 57600) * k1[i]! +
          (71 / 16695) * k3[i]! -
          (71 / 1920) * k4[i]! +
          (17253 / 339200) * k5[i]! -
          (22 / 525) * k6[i]! +
          (1 / 40) * k7[i]!);
      const scale = atol + rtol * Math.max(Math.abs(y[i]!), Math.abs(yNew[i]!));
      sum += (e / scale) ** 2;
    }
    const error = Math.sqrt(sum / n);
    if (error <= 1) {
      let factor = error === 0 ? 10 : 0.9 * error ** -0.17 * errorPrevious ** 0.04;
      factor = Math.min(rejectedBefore ? 1 : 10, Math.max(0.2, factor));
      errorPrevious = Math.max(error, 1e-4);
      t += h;
      y.set(yNew);
      k1.set(k7);
      steps++;
      h *= factor;
      rejectedBefore = false;
    } else {
      h *= Math.max(0.2, 0.9 * error ** -0.17);
      rejectedBefore = true;
    }
  }
  return { y, steps };
}
