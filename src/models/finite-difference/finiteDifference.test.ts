import { spawnSync } from 'node:child_process';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { runCommand } from '../../cli/commands';
import { modelDefaults, presetParams } from '../../core/params';
import { runModel } from '../../engine/run';
import {
  DECADES,
  ORDERS,
  SCHEMES,
  type Scheme,
  UNIT_ROUNDOFF,
  differenceAnalysis,
  differentiated,
  errorTable,
  steps,
} from './differences';
import { type DifferenceParams, finiteDifference } from './model';

const defaults = modelDefaults(finiteDifference) as DifferenceParams;
const preset = (name: string) =>
  presetParams(
    finiteDifference,
    finiteDifference.presets.find((p) => p.name === name)!,
  ) as DifferenceParams;
const analysisOf = (p: DifferenceParams) => differenceAnalysis(p.f, p.x0, p.per_decade);
/** The table's column of a scheme, by h. */
const column = (p: DifferenceParams, scheme: Scheme) =>
  new Map(errorTable(p.f, p.x0, p.per_decade).map((row) => [row[0]!, row[1 + SCHEMES.indexOf(scheme)]!]));

describe('finite-difference: the reader’s sin x at x₀ = 1', () => {
  const analysis = analysisOf(defaults);

  it('takes the exact derivatives from the symbolic ones: cos 1 and −sin 1', () => {
    expect(analysis.exact).toBe(Math.cos(1));
    expect(analysis.exact2).toBe(-Math.sin(1));
    expect(analysis.derivative).toBe('cos(x)');
    expect(analysis.derivative2).toBe('-sin(x)');
  });

  it('has twelve decades of h from 1 down, each decade exactly its literal', () => {
    const h = steps(20);
    expect(h.length).toBe(DECADES * 20 + 1);
    expect(h[0]).toBe(1);
    expect(h.at(-1)).toBe(1e-12);
    for (let d = 0; d <= DECADES; d++) expect(h[20 * d]).toBe(Number(`1e-${d}`));
    for (let k = 1; k < h.length; k++) expect(h[k]!).toBeLessThan(h[k - 1]!);
  });

  it('fits the slopes 1, 1, 2, 2 and 4 over the truncation range', () => {
    for (const scheme of SCHEMES)
      expect(Math.abs(analysis.slopes[scheme]! - ORDERS[scheme]), scheme).toBeLessThan(0.01);
    // The ranges: from h = 0.1 down to where round-off could reach a thousandth of the error.
    expect(analysis.fits.forward!.range[1]).toBeCloseTo(0.1, 12);
    expect(analysis.fits.forward!.range[0]).toBeLessThan(1e-5);
    expect(analysis.fits.central!.range[0]).toBeLessThan(1e-3);
  });

  it('follows the leading truncation terms at h = 10⁻³: h|f″|/2, h²|f‴|/6, h²|f⁗|/12 and h⁴|f⁽⁵⁾|/480', () => {
    const h = 1e-3;
    const [s, c] = [Math.sin(1), Math.cos(1)];
    const expected: Record<Exclude<Scheme, 'richardson'>, number> = {
      forward: (h * s) / 2,
      backward: (h * s) / 2,
      central: (h * h * c) / 6,
      central2: (h * h * s) / 12,
    };
    for (const [scheme, value] of Object.entries(expected))
      expect(column(defaults, scheme as Scheme).get(h)! / value, scheme).toBeCloseTo(1, 2);
    expect(column(defaults, 'richardson').get(1e-2)! / ((1e-8 * c) / 480)).toBeCloseTo(1, 2);
  });

  it('turns at its round-off floor near h_opt and grows again below it', () => {
    for (const scheme of SCHEMES) {
      const best = analysis.h_opt[scheme]!;
      const floor = analysis.floor[scheme];
      // The measured floor is near the balance of the bounds: round-off is a bound, and the smallest
      // of a noisy curve falls where a lucky cancellation puts it, so within a decade and a half.
      expect(Math.abs(Math.log10(floor.h / best)), scheme).toBeLessThan(1.5);
      // At h = 1e-12 round-off has taken over: the error is far above the floor.
      expect(column(defaults, scheme).get(1e-12)!, scheme).toBeGreaterThan(100 * floor.error);
    }
    // The textbook figures: forward near √u ≈ 1e-8, central near ∛u ≈ 5e-6, with floors near √u and u^(2/3).
    expect(analysis.h_opt.forward).toBeGreaterThan(1e-8);
    expect(analysis.h_opt.forward).toBeLessThan(1e-7);
    expect(analysis.floor.forward.error).toBeLessThan(1e-8);
    expect(analysis.floor.central.error).toBeLessThan(1e-10);
  });
});

describe('finite-difference: other functions and points', () => {
  const exact: [string, number, number, number][] = [
    ['exp(x)', 0, 1, 1],
    ['x^3', 2, 12, 12],
    ['log(x)', 2, 0.5, -0.25],
    ['1/(1 + x^2)', 1, -0.5, 0.5],
    ['sqrt(x)', 4, 0.25, -1 / 32],
    ['atan(x)', 0, 1, 0],
  ];
  it.each(exact)('differentiates %s at x₀ = %d exactly: f′ = %d, f″ = %d', (f, x0, first, second) => {
    const analysis = analysisOf({ ...defaults, f, x0 });
    expect(analysis.exact).toBeCloseTo(first, 14);
    expect(analysis.exact2).toBeCloseTo(second, 14);
  });

  it('gains an order for forward and backward where f″(x₀) = 0, and gives them no h_opt', () => {
    const analysis = analysisOf(preset('inflection'));
    expect(analysis.slopes.forward).toBeCloseTo(2, 1);
    expect(analysis.slopes.backward).toBeCloseTo(2, 1);
    expect(analysis.h_opt).not.toHaveProperty('forward');
    // sin is odd about 0: the second difference is exactly 0 = f″(0) at every h, so it has no slope.
    expect(analysis.slopes).not.toHaveProperty('central2');
    expect(Math.max(...column(preset('inflection'), 'central2').values())).toBe(0);
  });

  it('has the central difference of a parabola exact: only round-off, no slope, no h_opt', () => {
    const analysis = analysisOf(preset('quadratic'));
    expect(analysis.exact).toBe(10);
    expect(analysis.slopes).not.toHaveProperty('central');
    expect(analysis.h_opt).not.toHaveProperty('central');
    expect(analysis.slopes.forward).toBeCloseTo(1, 2);
    for (const [h, error] of column(preset('quadratic'), 'central'))
      expect(error, `h = ${h}`).toBeLessThanOrEqual((8 * UNIT_ROUNDOFF * 12) / h + 1e-15);
  });

  it('keeps truncation to smaller h for a fast oscillation: sin(20x) ends its forward range lower than sin x', () => {
    expect(analysisOf(preset('fast')).exact).toBeCloseTo(20 * Math.cos(20), 12);
    expect(analysisOf(preset('fast')).h_opt.central!).toBeLessThan(analysisOf(defaults).h_opt.central!);
  });
});

describe('finite-difference: bad input is refused by name, never run', () => {
  const refusal = (f: string, x0 = 1) => finiteDifference.checkParams!({ ...defaults, f, x0 });
  it('names where f is not finite on the stencils', () => {
    expect(refusal('log(x)')).toMatch(/^f=log\(x\) is -Infinity at x = 0 .*x0=1.*finite on \[x0 − 1, x0 \+ 1\]/);
    expect(refusal('1/x', 0)).toMatch(/^f=1\/x is Infinity at x0=0/);
    expect(refusal('sqrt(x)', 0.5)).toMatch(/^f=sqrt\(x\) is NaN at x = -0\.5/);
    expect(refusal('sqrt(x)', 4)).toBeNull();
    // Finite values whose quotient overflows: 4·D₀(h/2) is past the largest double.
    expect(refusal('1e308*sin(x)')).toMatch(/^f=1e308\*sin\(x\) is too large for the richardson quotient/);
  });

  it('answers a formula that does not read with its column, on the command line too (exit 2)', () => {
    expect(finiteDifference.params[0]!.check!('sin(x')).toMatch(/column 6/);
    const cli = runCommand(['run', 'finite-difference', '--set', 'f=import(x)']);
    expect(cli.code).toBe(2);
    expect(cli.stderr).toMatch(/^simlab: f=import\(x\) is not allowed: unknown function 'import' at column 1/);
    expect(runCommand(['run', 'finite-difference', '--set', 'f=x = 3']).code).toBe(2);
    expect(runCommand(['run', 'finite-difference', '--set', 'f=y^2']).stderr).toMatch(/'y'/);
  });

  it('refuses the flags of a run in time, and a sweep', () => {
    expect(runCommand(['run', 'finite-difference', '--t-end', '3']).stderr).toMatch(
      /--t-end does not apply to finite-difference: it is a table over h/,
    );
    expect(runCommand(['run', 'finite-difference', '--every', '0.1']).code).toBe(2);
  });

  it('never hands over a number that is not finite, for any formula built from the whitelist', () => {
    const leaf = fc.constantFrom('x', '2', '0.5', 'pi', 'x^2', '(x - 1)', '1e300');
    const unary = fc.constantFrom('sin', 'cos', 'exp', 'log', 'sqrt', 'atan', 'tanh', 'abs');
    const formula = fc.letrec<{ node: string }>((tie) => ({
      node: fc.oneof(
        { depthSize: 'small', withCrossShrink: true },
        leaf,
        fc.tuple(unary, tie('node')).map(([name, inner]) => `${name}(${inner})`),
        fc
          .tuple(tie('node'), fc.constantFrom('+', '-', '*', '/', '^'), tie('node'))
          .map(([a, op, b]) => `(${a})${op}(${b})`),
      ),
    })).node;
    fc.assert(
      fc.property(formula, fc.double({ min: -10, max: 10, noNaN: true }), (f, x0) => {
        const params = { ...defaults, f, x0, per_decade: 4 };
        const refused = finiteDifference.checkParams!(params);
        if (refused !== null) {
          expect(refused.startsWith('f=') || refused.startsWith('f′') || refused.startsWith('f″')).toBe(true);
          return;
        }
        const result = runModel(finiteDifference, params, { tEnd: 0, every: 0, solver: null });
        expect(result.status).toBe('completed');
        expect(result.rows.length).toBe(DECADES * 4 + 1);
        for (const row of result.rows) for (const value of row) expect(Number.isFinite(value)).toBe(true);
        expect(JSON.stringify(result.analysis)).not.toMatch(/null|NaN|Infinity/);
      }),
      { numRuns: 60, seed: 20261217 },
    );
  });
});

describe('finite-difference on the command line', () => {
  it('prints h, forward, backward, central, central2 and richardson, from h = 1 to 1e-12', () => {
    const csv = runCommand(['run', 'finite-difference', '--format', 'csv']);
    expect(csv.code).toBe(0);
    const lines = csv.stdout.trim().split('\n');
    expect(lines[0]).toBe('h,forward,backward,central,central2,richardson');
    expect(lines.length).toBe(1 + DECADES * 20 + 1);
    expect(lines[1]!.startsWith('1,')).toBe(true);
    expect(lines.at(-1)!.startsWith('1e-12,')).toBe(true);
    const json = JSON.parse(runCommand(['run', 'finite-difference', '--set', 'f=exp(x)', '--set', 'x0=0']).stdout) as {
      analysis: { exact: number; exact2: number };
      status: string;
    };
    expect(json.analysis.exact).toBe(1);
    expect(json.analysis.exact2).toBe(1);
    expect(Object.keys(json.analysis)).toEqual(expect.arrayContaining(['exact', 'exact2', 'slopes', 'h_opt']));
    expect(json.status).toBe('completed');
  });
});

const hasMpmath = spawnSync('python3', ['-c', 'import mpmath'], { encoding: 'utf8' }).status === 0;
if (!hasMpmath) console.log('finite-difference: python3 with mpmath is not available; the mpmath checks are skipped');

describe.skipIf(!hasMpmath)('finite-difference against mpmath at 40 digits', () => {
  // The same f in mpmath's syntax, and a point.
  const cases: [string, string, number][] = [
    ['sin(x)', 'mp.sin(x)', 1],
    ['exp(x)*cos(2x)', 'mp.exp(x)*mp.cos(2*x)', 0.3],
    ['log(1 + x^2)', 'mp.log(1 + x**2)', -1.5],
    ['tanh(3x)/(2 + x)', 'mp.tanh(3*x)/(2 + x)', 0.7],
  ];

  it.each(cases)('%s: the derivatives, and each error within round-off of the exact truncation error', (f, py, x0) => {
    const h = Array.from(steps(4));
    const script = `
import json, sys
from mpmath import mp, mpf
mp.dps = 40
f = lambda x: ${py}
x0 = mpf(${x0})
d1, d2 = mp.diff(f, x0, 1), mp.diff(f, x0, 2)
out = []
for h in json.loads(sys.argv[1]):
    h = mpf(h)
    D = lambda s: (f(x0 + s) - f(x0 - s)) / (2 * s)
    out.append([float(abs((f(x0 + h) - f(x0)) / h - d1)), float(abs((f(x0) - f(x0 - h)) / h - d1)),
                float(abs(D(h) - d1)), float(abs((f(x0 + h) - 2 * f(x0) + f(x0 - h)) / h**2 - d2)),
                float(abs((4 * D(h / 2) - D(h)) / 3 - d1))])
print(json.dumps({"d1": float(d1), "d2": float(d2), "errors": out}))`;
    const child = spawnSync('python3', ['-c', script, JSON.stringify(h)], { encoding: 'utf8' });
    expect(child.status, child.stderr).toBe(0);
    const reference = JSON.parse(child.stdout) as { d1: number; d2: number; errors: number[][] };
    const analysis = differenceAnalysis(f, x0, 4);
    expect(analysis.exact).toBeCloseTo(reference.d1, 13);
    expect(analysis.exact2).toBeCloseTo(reference.d2, 12);
    const rows = errorTable(f, x0, 4);
    const { f: fn } = differentiated(f);
    const scale = (step: number) =>
      Math.max(...[x0 - step, x0 - step / 2, x0, x0 + step / 2, x0 + step].map((x) => Math.abs(fn(x)))) +
      (Math.abs(x0) + step) * Math.abs(reference.d1);
    // The worst-case round-off of each quotient (r·u·F/h^q), doubled for libm's last-bit errors.
    const roundoff: Record<Scheme, (step: number) => number> = {
      forward: (s) => (2 * UNIT_ROUNDOFF * scale(s)) / s,
      backward: (s) => (2 * UNIT_ROUNDOFF * scale(s)) / s,
      central: (s) => (UNIT_ROUNDOFF * scale(s)) / s,
      central2: (s) => (4 * UNIT_ROUNDOFF * scale(s)) / (s * s),
      richardson: (s) => (3 * UNIT_ROUNDOFF * scale(s)) / s,
    };
    rows.forEach((row, i) =>
      SCHEMES.forEach((scheme, j) => {
        const exactTruncation = reference.errors[i]![j]!;
        const slack = 2 * roundoff[scheme](row[0]!) + 1e-15 * Math.abs(reference.d1);
        expect(Math.abs(row[1 + j]! - exactTruncation), `${scheme} at h = ${row[0]}`).toBeLessThanOrEqual(slack);
      }),
    );
  });
});
