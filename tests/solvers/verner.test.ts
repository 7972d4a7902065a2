import { describe, expect, it } from 'vitest';
import { ExplicitRungeKutta } from '../../src/solvers/explicitRungeKutta';
import { methods } from '../../src/solvers/methods';
import type { Tableau } from '../../src/solvers/tableau';
import { type Problem, kepler, maxError, oscillator } from './problems';

/**
 * Butcher's order conditions over every rooted tree, generated here rather than listed: a tree is
 * the sorted list of its subtrees, Φ(t)_i = Π_children (A Φ(child))_i, γ(t) = |t| Π γ(child), and a
 * method has order p when Σ b_i Φ(t)_i = 1/γ(t) for every tree of up to p nodes.
 */
interface Tree {
  readonly order: number;
  readonly children: readonly Tree[];
  readonly key: string;
}

function tree(children: readonly Tree[]): Tree {
  const sorted = [...children].sort((x, y) => (x.key < y.key ? -1 : x.key > y.key ? 1 : 0));
  return {
    order: 1 + sorted.reduce((sum, child) => sum + child.order, 0),
    children: sorted,
    key: `[${sorted.map((c) => c.key).join('')}]`,
  };
}

/** All rooted trees with 1..maxOrder nodes, by order: each tree of order n + 1 is one of order n with a leaf added somewhere. */
function rootedTrees(maxOrder: number): Tree[][] {
  const leaf = tree([]);
  const byOrder: Tree[][] = [[], [leaf]];
  const grow = (t: Tree): Tree[] => [
    tree([...t.children, leaf]),
    ...t.children.flatMap((child, i) => grow(child).map((g) => tree(t.children.map((c, j) => (j === i ? g : c))))),
  ];
  for (let n = 2; n <= maxOrder; n++) {
    const unique = new Map<string, Tree>();
    for (const t of byOrder[n - 1]!) for (const g of grow(t)) unique.set(g.key, g);
    byOrder.push([...unique.values()]);
  }
  return byOrder;
}

function gamma(t: Tree): number {
  return t.children.reduce((product, child) => product * gamma(child), t.order);
}

/** The stages as one lower-triangular matrix: the method's, then f(t + h, y_new) (row b, node 1), then the dense output's extras. */
function extendedTableau(tableau: Tableau): { a: number[][]; c: number[] } {
  const a = tableau.a.map((row) => [...row]);
  const c = [...tableau.c];
  a.push([...tableau.b]);
  c.push(1);
  const dense = tableau.dense;
  const extra = dense.kind === 'dop853' ? dense : dense.kind === 'polynomial' ? dense.extra : undefined;
  if (extra) {
    a.push(...extra.extraA.map((row) => [...row]));
    c.push(...extra.extraC);
  }
  return { a, c };
}

/** Φ(t) for every stage of a (lower-triangular) matrix, memoised by tree. */
function elementaryWeights(a: number[][]): (t: Tree) => Float64Array {
  const s = a.length;
  const memo = new Map<string, Float64Array>();
  const phi = (t: Tree): Float64Array => {
    const known = memo.get(t.key);
    if (known) return known;
    const out = new Float64Array(s).fill(1);
    for (const child of t.children) {
      const inner = phi(child);
      for (let i = 0; i < s; i++) {
        let sum = 0;
        const row = a[i]!;
        for (let j = 0; j < row.length; j++) sum += row[j]! * inner[j]!;
        out[i]! *= sum;
      }
    }
    memo.set(t.key, out);
    return out;
  };
  return phi;
}

/**
 * The largest residual |Σ w_i Φ(t)_i − x^|t|/γ(t)| over the trees of each order, for weights w
 * (x = 1 for a step's solution, 0 < x < 1 for the interpolant at an interior point).
 */
function residualsByOrder(a: number[][], weights: readonly number[], maxOrder: number, x = 1): number[] {
  const phi = elementaryWeights(a);
  return rootedTrees(maxOrder).map((trees) =>
    trees.reduce((worst, t) => {
      const weights_phi = phi(t);
      let sum = 0;
      for (let i = 0; i < weights.length; i++) sum += weights[i]! * weights_phi[i]!;
      return Math.max(worst, Math.abs(sum - x ** t.order / gamma(t)));
    }, 0),
  );
}

/** Σ_j p[i][j] x^(j+1): the interpolant's weight of each stage at x. */
function denseWeights(tableau: Tableau, x: number): number[] {
  if (tableau.dense.kind !== 'polynomial') throw new Error('polynomial dense output expected');
  return tableau.dense.p.map((row) => row.reduce((sum, pj, j) => sum + pj * x ** (j + 1), 0));
}

const verner = [methods.vern7, methods.vern9];
// Round-off of double coefficients (entries up to ~36 in Vern9's A, ~1e4 in its interpolant).
const SATISFIED = 1e-12;
// A condition that fails fails by far more than round-off.
const VIOLATED = 1e-7;

describe('rooted trees', () => {
  it('are generated in the numbers Cayley counted (OEIS A000081)', () => {
    expect(rootedTrees(10).map((trees) => trees.length)).toEqual([0, 1, 1, 2, 4, 9, 20, 48, 115, 286, 719]);
  });

  it('give the elementary weights and densities of the named trees', () => {
    // Tall tree of order 3 (Σ b a c = 1/6) and bushy tree of order 4 (Σ b c³ = 1/4).
    const [, , , third, fourth] = rootedTrees(4);
    expect(third!.map(gamma).sort()).toEqual([3, 6]);
    expect(fourth!.map(gamma).sort((x, y) => x - y)).toEqual([4, 8, 12, 24]);
  });
});

describe.each(verner)('Verner tableau $name', (tableau) => {
  const p = tableau.order;
  const error = tableau.error;
  if (error?.kind !== 'embedded') throw new Error(`${tableau.name}: an embedded error estimate expected`);
  const q = error.errorOrder;
  const e = error.e;

  it('has rows that sum to c, in the method and in the interpolant’s extra stages', () => {
    const { a, c } = extendedTableau(tableau);
    a.forEach((row, i) => expect(Math.abs(row.reduce((x, y) => x + y, 0) - c[i]!)).toBeLessThan(1e-14));
  });

  it(`has weights of order exactly ${p}: every tree up to ${p} nodes holds, some of ${p + 1} fail`, () => {
    const residuals = residualsByOrder(
      tableau.a.map((row) => [...row]),
      tableau.b,
      p + 1,
    );
    expect(Math.abs(tableau.b.reduce((x, y) => x + y, 0) - 1)).toBeLessThan(1e-15);
    for (let order = 1; order <= p; order++) expect(residuals[order]!).toBeLessThan(SATISFIED);
    expect(residuals[p + 1]!).toBeGreaterThan(VIOLATED);
  });

  it(`has an embedded solution of order exactly ${q}`, () => {
    // b̂ = b − e over stages 0..stages; the last weight (f(t + h, y_new)) is 0 for these pairs.
    expect(e[tableau.stages]).toBe(0);
    const bHat = tableau.b.map((bi, i) => bi - e[i]!);
    const residuals = residualsByOrder(
      tableau.a.map((row) => [...row]),
      bHat,
      q + 1,
    );
    for (let order = 1; order <= q; order++) expect(residuals[order]!).toBeLessThan(SATISFIED);
    expect(residuals[q + 1]!).toBeGreaterThan(VIOLATED);
  });

  it(`has an interpolant of order ${p} at interior points that ends on the step solution`, () => {
    const { a } = extendedTableau(tableau);
    for (const x of [0.25, 0.5, 0.8]) {
      const residuals = residualsByOrder(a, denseWeights(tableau, x), p + 1, x);
      for (let order = 1; order < p; order++) expect(residuals[order]!).toBeLessThan(SATISFIED);
      // Vern7's published interpolant meets its 7th-order conditions only to ≈ 1e-7 (measured: at
      // most 2.8e-7, over the trees with one subtree at the root); Vern9's meets all of its own to round-off.
      expect(residuals[p]!).toBeLessThan(tableau.name === 'vern7' ? 1e-6 : SATISFIED);
      expect(residuals[p + 1]!).toBeGreaterThan(VIOLATED);
    }
    const atOne = denseWeights(tableau, 1);
    atOne.forEach((w, i) => expect(Math.abs(w - (tableau.b[i] ?? 0))).toBeLessThan(1e-11));
  });
});

function fixedStepper(tableau: Tableau, problem: Problem, h: number): ExplicitRungeKutta {
  return new ExplicitRungeKutta(tableau, problem.derivative, problem.n, {
    rtol: 1,
    atol: 1,
    fixedStep: h,
    adaptive: false,
  });
}

describe('Verner pairs in the shared stepper', () => {
  // Steps in the asymptotic range, errors well above round-off. (y' = −2ty² is no test of order
  // here: on it both pairs converge two to four orders faster than their order.)
  const cases = [
    { tableau: methods.vern7, problem: oscillator, steps: [0.4, 0.2, 0.1] },
    { tableau: methods.vern7, problem: kepler, steps: [0.1, 0.05, 0.025] },
    { tableau: methods.vern9, problem: oscillator, steps: [1, 0.5, 0.25] },
    { tableau: methods.vern9, problem: kepler, steps: [0.2, 0.1, 0.05] },
  ];
  for (const { tableau, problem, steps } of cases) {
    it(`${tableau.name} converges with order ${tableau.order} on ${problem.name}`, () => {
      const tEnd = 3;
      const errors = steps.map((h) => {
        const stepper = fixedStepper(tableau, problem, h);
        stepper.reset(problem.t0, problem.y0);
        while (stepper.t < tEnd - 1e-12) stepper.step(tEnd);
        return maxError(stepper.y, problem.exact(tEnd));
      });
      const observed = Math.log2(errors[1]! / errors[2]!);
      console.log(
        `${tableau.name} on ${problem.name}: errors ${errors.map((x) => x.toExponential(2)).join(', ')}, observed order ${observed.toFixed(2)}`,
      );
      expect(errors[2]!).toBeGreaterThan(1e-14);
      expect(observed).toBeGreaterThan(tableau.order - 0.5);
      expect(observed).toBeLessThan(tableau.order + 1.5);
    });
  }

  for (const { tableau, steps } of [
    { tableau: methods.vern7, steps: [1.6, 0.8, 0.4] },
    { tableau: methods.vern9, steps: [1.6, 0.8, 0.4] },
  ]) {
    it(`${tableau.name}'s interpolant has local error of order ${tableau.order + 1} inside the step`, () => {
      // One step from a point on the exact solution; the interpolant's error at x = 0.3 and 0.6 of the
      // step is O(h^(p+1)) for an interpolant of order p. (Vern7's interpolant turns to O(h^7) once
      // errors are near 1e-13, from its 7th-order residuals above; its Kepler errors show it.)
      const t0 = 0.9;
      const errors = steps.map((h) => {
        const stepper = fixedStepper(tableau, oscillator, h);
        stepper.reset(t0, oscillator.exact(t0));
        stepper.step(t0 + h);
        const out = new Float64Array(oscillator.n);
        return Math.max(
          ...[0.3, 0.6].map((x) => {
            stepper.denseAt(t0 + x * h, out);
            return maxError(out, oscillator.exact(t0 + x * h));
          }),
        );
      });
      const observed = Math.log2(errors[1]! / errors[2]!);
      console.log(
        `${tableau.name} interpolant: errors ${errors.map((x) => x.toExponential(2)).join(', ')}, observed local order ${observed.toFixed(2)}`,
      );
      expect(errors[2]!).toBeGreaterThan(1e-15);
      expect(observed).toBeGreaterThan(tableau.order + 1 - 0.6);
      expect(observed).toBeLessThan(tableau.order + 1 + 1.5);
    });

    it(`${tableau.name} evaluates the interpolant's extra stages only when the dense output is asked for`, () => {
      const extra = tableau.dense.kind === 'polynomial' ? tableau.dense.extra!.extraC.length : 0;
      const stepper = new ExplicitRungeKutta(tableau, kepler.derivative, kepler.n, {
        rtol: 1e-10,
        atol: 1e-10,
        fixedStep: 0,
      });
      stepper.reset(0, kepler.y0);
      stepper.step(10);
      const afterStep = stepper.evaluations;
      stepper.step(10);
      expect(stepper.evaluations - afterStep).toBe(tableau.stages);
      const out = new Float64Array(kepler.n);
      stepper.denseAt((stepper.tOld + stepper.t) / 2, out);
      expect(stepper.evaluations - afterStep).toBe(tableau.stages + extra);
      stepper.denseAt(stepper.tOld + 0.1 * stepper.hLast, out);
      expect(stepper.evaluations - afterStep).toBe(tableau.stages + extra);
      // The slope at the step's end stays f(t, y), for event location.
      const slope = new Float64Array(kepler.n);
      kepler.derivative(stepper.t, stepper.y, slope);
      expect(Array.from(stepper.slopeAtEnd)).toEqual(Array.from(slope));
    });
  }

  it('both pairs, adaptive at tight tolerances, meet the Kepler orbit’s closed form', () => {
    for (const [tableau, tol, bound] of [
      [methods.vern7, 1e-10, 1e-8],
      [methods.vern9, 1e-13, 1e-11],
    ] as const) {
      const stepper = new ExplicitRungeKutta(tableau, kepler.derivative, kepler.n, {
        rtol: tol,
        atol: tol,
        fixedStep: 0,
      });
      stepper.reset(0, kepler.y0);
      const tEnd = 2 * Math.PI;
      while (stepper.t < tEnd) expect(stepper.step(tEnd)).toBe(true);
      expect(maxError(stepper.y, kepler.exact(tEnd))).toBeLessThan(bound);
    }
  });
});
