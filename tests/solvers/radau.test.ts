import { describe, expect, it } from 'vitest';
import { RadauIIA } from '../../src/solvers/radauIIA';
import { radauTableau } from '../../src/solvers/radauTableau';
import type { Derivative } from '../../src/solvers/stepper';
import { type Problem, expSin, kepler, maxError } from './problems';

describe('the Radau IIA tableau, built from its definition', () => {
  it('is RADAU5 for three stages: the nodes, the real eigenvalue of A⁻¹ and the error weights Hairer & Wanner print', () => {
    const tableau = radauTableau(3);
    const root6 = Math.sqrt(6);
    [(4 - root6) / 10, (4 + root6) / 10, 1].forEach((c, i) => expect(tableau.c[i]).toBeCloseTo(c, 15));
    // RADAU5's u1 = 30 / (6 + 81^(1/3) − 9^(1/3)), and its error weights γ0·(−13 − 7√6, −13 + 7√6, −1)/3.
    const u1 = 30 / (6 + Math.cbrt(81) - Math.cbrt(9));
    expect(1 / tableau.gamma0).toBeCloseTo(u1, 13);
    const dd = [(-13 - 7 * root6) / 3, (-13 + 7 * root6) / 3, -1 / 3];
    tableau.errorWeights.forEach((e, i) => expect(e / tableau.gamma0).toBeCloseTo(dd[i]!, 12));
  });

  it('has the nodes of the five-stage method of order 9 (Hairer’s RADAU)', () => {
    const published = [0.05710419611451768, 0.2768430136381238, 0.5835904323689168, 0.8602401356562195, 1];
    radauTableau(5).c.forEach((c, i) => expect(c).toBeCloseTo(published[i]!, 15));
  });

  for (const stages of [3, 5, 7])
    it(`satisfies B(${2 * stages - 1}) and C(${stages}) with ${stages} stages, and A⁻¹ is A's inverse`, () => {
      const { A, c, inverseA } = radauTableau(stages);
      const s = stages;
      // b is A's last row (stiffly accurate): Σ b_j c_j^(k−1) = 1/k up to k = 2s − 1, and no further.
      const quadrature = (k: number) =>
        Array.from(c).reduce((sum, cj, j) => sum + A[(s - 1) * s + j]! * cj ** (k - 1), 0);
      for (let k = 1; k <= 2 * s - 1; k++) expect(quadrature(k)).toBeCloseTo(1 / k, 12);
      expect(Math.abs(quadrature(2 * s) - 1 / (2 * s))).toBeGreaterThan(1e-8);
      for (let i = 0; i < s; i++)
        for (let k = 1; k <= s; k++) {
          const sum = Array.from(c).reduce((acc, cj, j) => acc + A[i * s + j]! * cj ** (k - 1), 0);
          expect(sum).toBeCloseTo(c[i]! ** k / k, 12);
        }
      for (let i = 0; i < s; i++)
        for (let j = 0; j < s; j++) {
          const product = Array.from({ length: s }, (_, k) => A[i * s + k]! * inverseA[k * s + j]!).reduce(
            (x, y) => x + y,
          );
          expect(product).toBeCloseTo(i === j ? 1 : 0, 10);
        }
    });

  it('interpolates through every stage: the dense polynomial of node c_i is 1 there and 0 at the others and at 0', () => {
    const { dense, c, stages } = radauTableau(5);
    for (let i = 0; i < stages; i++)
      for (let m = 0; m < stages; m++) {
        const value = Array.from({ length: stages }, (_, k) => dense[i * stages + k]! * c[m]! ** (k + 1)).reduce(
          (x, y) => x + y,
        );
        expect(value).toBeCloseTo(i === m ? 1 : 0, 11);
      }
  });
});

describe('the Radau IIA stepper', () => {
  // Fixed steps in the asymptotic range, each converged by Newton (no step retried).
  for (const { stages, problem, steps } of [
    { stages: 3, problem: expSin, steps: [0.05, 0.025, 0.0125] },
    { stages: 5, problem: kepler, steps: [0.1, 0.05] },
  ] satisfies { stages: number; problem: Problem; steps: number[] }[])
    it(`is of order ${2 * stages - 1} with ${stages} stages on ${problem.name}, with an interpolant of order ${stages} inside the steps`, () => {
      const tEnd = 3;
      const endErrors: number[] = [];
      const denseErrors: number[] = [];
      const out = new Float64Array(problem.n);
      for (const h of steps) {
        const run = new RadauIIA('radau9', stages, problem, { rtol: 1e-12, atol: 1e-12, fixedStep: h });
        run.reset(problem.t0, problem.y0);
        let dense = 0;
        while (run.t < tEnd - 1e-12) {
          run.step(tEnd);
          for (const theta of [0.3, 0.7]) {
            const time = run.tOld + theta * run.hLast;
            run.denseAt(time, out);
            dense = Math.max(dense, maxError(out, problem.exact(time)));
          }
        }
        expect(run.rejected).toBe(0);
        endErrors.push(maxError(run.y, problem.exact(tEnd)));
        denseErrors.push(dense);
      }
      const order = (errors: number[]) => Math.log2(errors[errors.length - 2]! / errors[errors.length - 1]!);
      expect(endErrors[endErrors.length - 1]!).toBeGreaterThan(1e-14);
      expect(order(endErrors)).toBeGreaterThan(2 * stages - 1.5);
      expect(order(endErrors)).toBeLessThan(2 * stages + 1);
      expect(order(denseErrors)).toBeGreaterThan(stages);
    });

  it('keeps its Jacobian and its LU while Newton converges fast: a linear stiff system needs only a few', () => {
    // y′ = A y with eigenvalues −1 and −1e4: the Jacobian never changes.
    const linear: Derivative = (_t, y, dydt) => {
      dydt[0] = -y[0]! + y[1]!;
      dydt[1] = -1e4 * y[1]!;
    };
    const run = new RadauIIA('radau9', 5, { n: 2, derivative: linear }, { rtol: 1e-8, atol: 1e-10 });
    run.reset(0, Float64Array.of(1, 1));
    while (run.t < 10) expect(run.step(10), run.failure ?? '').toBe(true);
    const exact1 = (1 + 1 / 9999) * Math.exp(-10) - (1 / 9999) * Math.exp(-1e5);
    expect(Math.abs(run.y[0]! - exact1)).toBeLessThan(1e-10);
    expect(run.jacobians).toBeLessThan(run.steps / 2);
    expect(run.factorizations).toBeLessThan(run.steps * 2);
  });

  it('refuses, naming the size and the way out, a system too large for its Newton matrix', () => {
    expect(
      () => new RadauIIA('radau9', 5, { n: 200, derivative: () => undefined }, { rtol: 1e-6, atol: 1e-9 }),
    ).toThrow(
      "method=radau9 is not allowed: method must be an explicit method for 200 states: radau9's Newton system of 5 stages × 200 states allows at most 500 unknowns (100 states)",
    );
  });
});
