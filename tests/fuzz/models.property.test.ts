import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ParamError, describeAllowed, parseParam } from '../../src/core/params';
import { findModel, models } from '../../src/models/registry';
import { type Draw, drawOf, exercise, invalidValue } from './harness';

/**
 * Every model of the registry, fuzzed headless: random parameter sets drawn from the model's own
 * specs, random solver settings from the method table, a short random run under a wall-clock
 * deadline. Each run must complete with every number finite, or stop as failed or halted with a
 * message; nothing may throw. FUZZ_RUNS raises the draws per model, FUZZ_SEED changes them.
 */
const RUNS = Number(process.env.FUZZ_RUNS ?? 25);
const SEED = Number(process.env.FUZZ_SEED ?? 20261214);

describe.each(models.map((model) => [model.id, model] as const))('%s under fuzzing', (_id, model) => {
  it(`every random valid run completes finite, or fails or halts with a message (${RUNS} draws)`, () => {
    fc.assert(
      fc.property(drawOf(model), (draw) => {
        expect(exercise(model, draw)).toEqual([]);
      }),
      { seed: SEED, numRuns: RUNS },
    );
  });

  const checked = model.params.filter((spec) => spec.kind !== 'text');
  it('refuses every invalid value with a ParamError naming the parameter, the value and what is allowed', () => {
    fc.assert(
      fc.property(
        fc
          .integer({ min: 0, max: checked.length - 1 })
          .chain((i) => fc.tuple(fc.constant(checked[i]!), invalidValue(checked[i]!))),
        ([spec, raw]) => {
          let error: unknown = null;
          try {
            parseParam(spec, raw);
          } catch (thrown) {
            error = thrown;
          }
          expect(error, `${spec.name}=${String(raw)} was accepted`).toBeInstanceOf(ParamError);
          const refusal = error as ParamError;
          expect(refusal.param).toBe(spec.name);
          expect(refusal.message).toContain(`${spec.name}=${String(raw)}`);
          expect(refusal.message).toContain(describeAllowed(spec));
        },
      ),
      { seed: SEED, numRuns: 4 * RUNS },
    );
  });
});

/** Draws the fuzzing shrank to, each once a defect: they stay fixed. */
const counterexamples: readonly { readonly model: string; readonly why: string; readonly draw: Draw }[] = [
  {
    model: 'pendulum',
    why: 'a subnormal g made the small-angle period 2π√(L/g) infinite in the analysis',
    draw: {
      params: { g: 5e-324, L: 0.1, alpha: 0, A: 0, Omega: 0, theta0: 0, omega0: 0 },
      solver: { method: 'rk4', rtol: 1e-14, atol: 1e-16, dt: 0.000001 },
      window: { tEnd: 1, every: 1 },
    },
  },
  {
    model: 'pendulum',
    why: 'with a subnormal g the steady amplitude A/|ω_n² − Ω²| overflowed: a figure that overflows is left out',
    draw: {
      params: { g: 5e-324, L: 0.1, alpha: 0, A: 8.881784197001252e-15, Omega: 0, theta0: 0, omega0: -10 },
      solver: { method: 'rk4', rtol: 0.01, atol: 1e-16, dt: 0.000001 },
      window: { tEnd: 1, every: 0.02 },
    },
  },
  {
    model: 'pendulum',
    why: 'at a subnormal initial energy E0 = 5e-324 the relative drift (E − E0)/|E0| overflowed: it is absolute there',
    draw: {
      params: { g: 5e-324, L: 0.25000000000000006, alpha: 0, A: 20, Omega: 0, theta0: -1.047197551196598, omega0: 0 },
      solver: { method: 'dop853', rtol: 1e-11, atol: 1e-12, dt: 0.001 },
      window: { tEnd: 1, every: 0.02 },
    },
  },
  {
    model: 'pendulum',
    why: 'ω0 = 2e-161 without gravity: E0 underflowed to 5e-324 and the revolution time 2π/|ω0| came out infinite',
    draw: {
      params: { g: 0, L: 0.1, alpha: 0, A: 0, Omega: 0, theta0: 0, omega0: -2.2227587494850775e-161 },
      solver: { method: 'rk4', rtol: 0.01, atol: 1e-16, dt: 1 },
      window: { tEnd: 1, every: 0.02 },
    },
  },
  {
    model: 'power-grid',
    why: 'a damping of 3e-308 puts the steady frequency ΣP/ΣD near overflow: the run must fail at t = 0, saying so',
    draw: {
      params: {
        n: 2,
        topology: 'pair',
        M1: 0.1,
        M2: 0.1,
        D1: 0,
        D2: 2.781342323134002e-308,
        P1: 0,
        P2: -5,
        a12: 0,
        a: 0,
        t_fault: 0,
        t_clear: 1,
        fault_factor: 0,
      },
      solver: { method: 'rk4', rtol: 0.01, atol: 1e-16, dt: 1 },
      window: { tEnd: 1, every: 0.02 },
    },
  },
];

describe('draws the fuzzing found', () => {
  for (const { model: id, why, draw } of counterexamples)
    it(`${id}: ${why}`, () => {
      expect(exercise(findModel(id)!, draw)).toEqual([]);
    });
});
