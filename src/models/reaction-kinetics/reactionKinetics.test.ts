import { describe, expect, it } from 'vitest';
import { runCommand } from '../../cli/commands';
import { modelDefaults, presetParams } from '../../core/params';
import { createRun } from '../../engine/createRun';
import { reactionAnalysis } from './kinetics';
import { type ReactionParams, reactionKinetics } from './model';
import { NetworkError, parseNetwork } from './network';
import { conservationLaws, rank, stoichiometricMatrix } from './stoichiometry';

const defaults = modelDefaults(reactionKinetics) as ReactionParams;
const preset = (name: string) =>
  presetParams(
    reactionKinetics,
    reactionKinetics.presets.find((p) => p.name === name)!,
  ) as ReactionParams;
const withNetwork = (network: string, initial: Record<string, number> = {}) =>
  ({ ...defaults, network, ...initial }) as unknown as ReactionParams;

/** Runs to tEnd and returns the final state and the run. */
function runTo(params: ReactionParams, tEnd: number, solver = reactionKinetics.solverDefaults) {
  const run = createRun(reactionKinetics, params, { solver, every: tEnd, tEnd });
  run.advanceTo(tEnd);
  return run;
}

describe('reaction-kinetics: the reader’s network', () => {
  it('has c0_A = 1 and the rest 0, one parameter per species', () => {
    expect(defaults).toMatchObject({ c0_A: 1, c0_B: 0, c0_C: 0, c0_D: 0 });
    expect(reactionKinetics.paramsFor!(defaults).map((spec) => spec.name)).toEqual([
      'network',
      'T',
      'c0_A',
      'c0_B',
      'c0_C',
      'c0_D',
    ]);
  });

  it('decays A as e^{−0.75 t} and settles at B = 2/3, C = 2/9, D = 1/9', () => {
    const short = runTo(defaults, 2);
    expect(short.state[0]).toBeCloseTo(Math.exp(-1.5), 9);
    const settled = runTo(defaults, 60);
    expect(settled.status).toBe('running');
    const [a, b, c, d] = settled.state;
    expect(a).toBeLessThan(1e-15);
    // To the solver's rtol of 1e-8.
    expect(b).toBeCloseTo(2 / 3, 8);
    expect(c).toBeCloseTo(2 / 9, 8);
    expect(d).toBeCloseTo(1 / 9, 8);
  });

  it('has rank 3 and the one law A + B + C + D, which the run keeps to round-off', () => {
    const analysis = reactionAnalysis(defaults);
    expect(analysis.stoichiometry).toEqual([
      [-1, -1, 0],
      [1, 0, 0],
      [0, 1, -1],
      [0, 0, 1],
    ]);
    expect(analysis.rank).toBe(3);
    expect(analysis.conservation).toEqual([[1, 1, 1, 1]]);
    expect(analysis.conservation_laws).toEqual(['A + B + C + D']);
    const run = runTo(defaults, 20);
    const columns = run.columns;
    expect(run.observables[columns.indexOf('conservation_drift') - 1 - 4]).toBeLessThan(1e-14);
    expect(run.observables[columns.indexOf('law_1') - 1 - 4]).toBeCloseTo(1, 14);
  });

  it('follows the exact e^{Kt}c0 of its first-order equations', () => {
    const run = createRun(reactionKinetics, defaults, {
      solver: reactionKinetics.solverDefaults,
      every: 0.5,
      tEnd: 10,
    });
    let worst = 0;
    run.advanceTo(10, (_t, state, observables) => {
      const exact = run.columns.indexOf('A_exact') - 1 - state.length;
      for (let i = 0; i < 4; i++) worst = Math.max(worst, Math.abs(state[i]! - observables[exact + i]!));
    });
    expect(worst).toBeLessThan(1e-8);
  });
});

describe('reaction-kinetics: Robertson’s stiff network', () => {
  const robertson = preset('robertson');

  it('meets the published values at t = 40 to 1e-6 relative', () => {
    // Hairer & Wanner's test set (and scipy's Radau at rtol 1e-13): y(40).
    const reference = [0.715827068719, 9.185534764557e-6, 0.284163745746];
    const run = runTo(robertson, 40, { ...reactionKinetics.solverDefaults, rtol: 1e-9, atol: 1e-14 });
    reference.forEach((value, i) => expect(Math.abs(run.state[i]! / value - 1)).toBeLessThan(1e-6));
  });

  it('runs over eleven decades with A + B + C = 1, switching to the stiff solver', () => {
    const run = createRun(reactionKinetics, robertson, {
      solver: { ...reactionKinetics.solverDefaults, rtol: 1e-6, atol: 1e-10 },
      every: 1e9,
      tEnd: 1e11,
    });
    run.advanceTo(1e11);
    expect(run.status).toBe('running');
    expect(run.t).toBe(1e11);
    // scipy's Radau at rtol 1e-12: A = 2.0833e-8, C ≈ 1 − 2.1e-8.
    expect(run.state[0]! / 2.08334e-8 - 1).toBeLessThan(1e-2);
    expect(Math.abs(run.state[0]! + run.state[1]! + run.state[2]! - 1)).toBeLessThan(1e-9);
    expect(run.drainEvents().map((event) => event.name)).toContain('stiff');
  });

  it('advises the implicit method while an explicit one is held at its stability limit', () => {
    const run = createRun(reactionKinetics, robertson, {
      solver: { ...reactionKinetics.solverDefaults, method: 'dopri5' },
      every: 0.05,
    });
    expect(run.advice).toBeNull();
    run.advanceTo(1);
    expect(run.status).toBe('running');
    expect(run.advice).toMatch(/stiff for dopri5: from t = .* use an implicit method \(rodas5p or radau9\), or auto/);
    const implicit = createRun(reactionKinetics, robertson, { solver: reactionKinetics.solverDefaults, every: 0.05 });
    implicit.advanceTo(1);
    expect(implicit.advice ?? null).toBeNull();
  });

  it('stops an explicit method within seconds with a message naming stiffness and rodas5p', () => {
    const run = createRun(reactionKinetics, robertson, {
      solver: { ...reactionKinetics.solverDefaults, method: 'dopri5' },
      every: 1,
      tEnd: 1e5,
    });
    run.advanceTo(1e5);
    expect(run.status).toBe('failed');
    expect(run.message).toMatch(/stiff/);
    expect(run.message).toMatch(/rodas5p/);
  });
});

describe('reaction-kinetics: the Jacobian', () => {
  it('is the symbolic derivative of the rates, against central differences', () => {
    const params = withNetwork(
      'k = 2\nA + B <=> C : k*exp(-1000/(R*T)), 0.3\nC -> D : sqrt(C)*sin(C)/(1 + log(1 + D^2))\n2D -> A : atan(D)*cosh(A)',
      { c0_A: 1, c0_B: 0.7, c0_C: 0.4, c0_D: 0.9 },
    );
    const system = reactionKinetics.create(params);
    const y = system.initialState();
    const n = y.length;
    const jacobian = new Float64Array(n * n);
    system.jacobian!(0, y, jacobian);
    const plus = new Float64Array(n);
    const minus = new Float64Array(n);
    for (let j = 0; j < n; j++) {
      const h = 1e-6;
      const up = y.slice();
      const down = y.slice();
      up[j]! += h;
      down[j]! -= h;
      system.derivative(0, up, plus);
      system.derivative(0, down, minus);
      for (let i = 0; i < n; i++) expect(jacobian[i * n + j]).toBeCloseTo((plus[i]! - minus[i]!) / (2 * h), 7);
    }
  });
});

describe('reaction-kinetics: stoichiometry', () => {
  it.each([
    ['A -> B : 1', 1, [[1, 1]]],
    ['A <=> B : 1, 1; B <=> C : 1, 1', 2, [[1, 1, 1]]],
    [
      '2H2 + O2 -> 2H2O : 1',
      1,
      [
        [1, 0, 1],
        [0, 2, 1],
      ],
    ],
    ['0 -> A : 1; A -> 0 : 1', 1, []],
    ['A + B -> 0 : 1', 1, [[1, -1]]],
    [
      'A + B -> C : 1; C -> A + B : 1; A -> D : 1',
      2,
      [
        [1, 0, 1, 1],
        [0, 1, 1, 0],
      ],
    ],
  ] as const)('%s has rank %d and the laws %j', (network, expectedRank, laws) => {
    const matrix = stoichiometricMatrix(parseNetwork(network));
    expect(rank(matrix)).toBe(expectedRank);
    const found = conservationLaws(matrix);
    expect(found.length).toBe(laws.length);
    // Every law found is one: mᵀN = 0, in integers.
    for (const law of found)
      for (let j = 0; j < matrix[0]!.length; j++)
        expect(law.reduce((sum, m, i) => sum + m * matrix[i]![j]!, 0)).toBe(0);
    expect(found).toEqual(laws);
  });
});

describe('reaction-kinetics: what is refused, and how', () => {
  it.each([
    ['A > B : 1', 1, 1, /expected '->' or '<=>'/],
    ['A -> B 1', 1, 9, /expected ':'/],
    ['A -> B : 1\nA -> 2 : 1', 2, 6, /expected a species/],
    ['A -> B : import("x")', 1, 10, /unknown function 'import'/],
    ['A -> B : evaluate("1")', 1, 10, /evaluate/],
    ['A -> B : k*A', 1, 10, /k/],
    ['A -> B : 1 +', 1, 13, /./],
    ['A <=> B : 1', 1, 12, /reverse rate/],
    ['A -> B : 1, 2', 1, 13, /one rate/],
    ['T -> B : 1', 1, 1, /cannot name a species/],
    ['A -> h_step : 1', 1, 6, /cannot name a species/],
    ['A -> B : 1\rInfinity -> B : 1', 2, 1, /cannot name a species/],
    ['2.5A -> B : 1', 1, 1, /whole number/],
    ['A -> B : max(A, max(A, max(A, max(A, max(A, 1)))))', 1, 10, /at most 4 calls/],
    ['', 1, 1, /at least one reaction/],
  ])('%j: line %d, column %d', (network, line, column, problem) => {
    let error: unknown = null;
    try {
      parseNetwork(network);
    } catch (caught) {
      error = caught;
    }
    expect(error).toBeInstanceOf(NetworkError);
    expect((error as NetworkError).line).toBe(line);
    expect((error as NetworkError).column).toBe(column);
    expect((error as NetworkError).problem).toMatch(problem);
  });

  it('answers on the command line with the line and the column, exit 2, and a negative constant by its line', () => {
    const bad = runCommand(['run', 'reaction-kinetics', '--set', 'network=A -> B : 1; B => C : 2']);
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/network=.* is not allowed: line 1, column \d+: expected '->' or '<=>'/);
    const negative = runCommand(['run', 'reaction-kinetics', '--set', 'network=A -> B : -0.5']);
    expect(negative.code).toBe(2);
    expect(negative.stderr).toMatch(/line 1 .*rate constant is -0.5/);
    const unknown = runCommand(['run', 'reaction-kinetics', '--set', 'network=A -> B : 1', '--set', 'c0_Q=1']);
    expect(unknown.code).toBe(2);
    expect(unknown.stderr).toMatch(/unknown parameter 'c0_Q'.*c0_A, c0_B/);
  });

  it('runs a typed network from the command line with its own species and concentrations', () => {
    const result = runCommand([
      'run',
      'reaction-kinetics',
      '--set',
      'network=X + Y -> Z : 2',
      '--set',
      'c0_Y=0.5',
      '--t-end',
      '1',
      '--every',
      '1',
      '--format',
      'json',
    ]);
    expect(result.code).toBe(0);
    const output = JSON.parse(result.stdout) as { columns: string[]; rows: number[][] };
    expect(output.columns.slice(0, 4)).toEqual(['t', 'X', 'Y', 'Z']);
    // X + Y → Z with X0 = 1, Y0 = 0.5, k = 2: u = X − Y = 0.5 is conserved, so dY/dt = −k Y (Y + u),
    // whose solution is Y(t) = u Y0 / ((Y0 + u) e^{k u t} − Y0).
    const last = output.rows.at(-1)!;
    const u = 0.5;
    const expected = (u * 0.5) / ((0.5 + u) * Math.exp(2 * u * 1) - 0.5);
    expect(last[2]).toBeCloseTo(expected, 8);
  });
});
