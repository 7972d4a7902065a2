import { describe, expect, it } from 'vitest';
import type { FieldModel, FieldSystem, Interaction } from '../../src/core/model';
import { FieldSimulation } from '../../src/engine/fieldSimulation';

/**
 * A toy field: y_i' = −k_i y_i, stepped exactly (y_i ← y_i e^{−k_i Δt}), so every number the driver
 * reports has a closed form. Observables: total = Σ y_i, scaled = y_0 e^{k_0 t} (constant), and
 * lastStep, the length of the step just taken (a per-step value, never interpolated).
 */
interface Decay {
  readonly y0: readonly number[];
  readonly rates: readonly number[];
  readonly dt: number;
  /** The step at which `step` reports a failure. */
  readonly failAtStep?: number;
}

function decayModel(observableNames: readonly string[] = ['total', 'scaled', 'lastStep']): FieldModel {
  return {
    kind: 'field',
    id: 'decay',
    title: 'Exponential decay',
    chapter: '0',
    chapterTitle: 'Tests',
    summary: '',
    params: [],
    presets: [],
    stateNames: [],
    observableNames,
    observableInfo: Object.fromEntries(observableNames.map((name) => [name, { label: name, symbol: name, unit: '1' }])),
    invariants: [{ observable: 'scaled' }],
    eventNames: [],
    defaults: { tEnd: 1, every: 0.1 },
    create: () => {
      throw new Error('the tests build the system themselves');
    },
  };
}

class DecaySystem implements FieldSystem {
  readonly state: Float64Array;
  readonly dt: number;
  readonly stepObservables = ['lastStep'];
  stepsTaken = 0;
  private lastStep = 0;
  constructor(private readonly spec: Decay) {
    this.state = Float64Array.from(spec.y0);
    this.dt = spec.dt;
  }
  step(_t: number, dt: number): string | null {
    for (let i = 0; i < this.state.length; i++) this.state[i] = this.state[i]! * Math.exp(-this.spec.rates[i]! * dt);
    this.lastStep = dt;
    this.stepsTaken++;
    return this.stepsTaken === this.spec.failAtStep ? `the toy solver gave up at step ${this.stepsTaken}` : null;
  }
  observe(t: number, out: Float64Array): void {
    let total = 0;
    for (let i = 0; i < this.state.length; i++) total += this.state[i]!;
    out[0] = total;
    out[1] = this.state[0]! * Math.exp(this.spec.rates[0]! * t);
    out[2] = this.lastStep;
  }
  counters(): Record<string, number> {
    return { evaluations: this.stepsTaken * this.state.length };
  }
  interact(action: Interaction): boolean {
    if (action.kind !== 'set') return false;
    this.state[0] = action.value;
    return true;
  }
}

const spec: Decay = { y0: [2, 1], rates: [0.5, 3], dt: 0.3 };
const exactTotal = (t: number) => spec.y0.reduce((sum, y, i) => sum + y * Math.exp(-spec.rates[i]! * t), 0);

function simulate(decay: Decay, options: { every: number; tEnd?: number }) {
  const system = new DecaySystem(decay);
  return { system, run: new FieldSimulation(decayModel(), {}, system, options) };
}

function collect(run: FieldSimulation, targets: readonly number[]) {
  const rows: number[][] = [];
  for (const target of targets)
    run.advanceTo(target, (t, state, observables) => rows.push([t, ...state, ...observables]));
  return rows;
}

describe('field driver', () => {
  it('samples at exact multiples of every, interpolating between the exact step ends', () => {
    const { run } = simulate(spec, { every: 0.25, tEnd: 2 });
    const rows = collect(run, [2]);
    expect(rows.map((row) => row[0])).toEqual(Array.from({ length: 9 }, (_, k) => k * 0.25));
    for (const [t, total, , lastStep] of rows as [number, number, number, number][]) {
      if (t === 0) {
        expect(total).toBe(exactTotal(0));
        expect(lastStep).toBe(0);
        continue;
      }
      // The step across t: whole steps of 0.3 up to 1.8, then the last one of 0.2 onto tEnd.
      const end = Math.min(Math.ceil(t / spec.dt - 1e-9) * spec.dt, 2);
      const start = end === 2 ? 6 * spec.dt : end - spec.dt;
      const expected = exactTotal(start) + ((t - start) / (end - start)) * (exactTotal(end) - exactTotal(start));
      expect(Math.abs(total - expected)).toBeLessThan(1e-14);
      expect(lastStep).toBeCloseTo(end - start, 14);
    }
  });

  it('lands on tEnd with a shorter last step, whatever the slices the caller asks for', () => {
    const whole = simulate(spec, { every: 0.25, tEnd: 2 });
    const sliced = simulate(spec, { every: 0.25, tEnd: 2 });
    const rowsWhole = collect(whole.run, [5]);
    const rowsSliced = collect(sliced.run, [0.1, 0.35, 0.61, 1.2, 1.79, 1.95, 2, 3]);
    expect(rowsSliced).toEqual(rowsWhole);
    for (const { run } of [whole, sliced]) {
      expect(run.t).toBe(2);
      expect(run.status).toBe('running');
      expect(run.stats).toEqual({ steps: 7, evaluations: 14 });
      run.state.forEach((y, i) =>
        expect(Math.abs(y - spec.y0[i]! * Math.exp(-spec.rates[i]! * 2))).toBeLessThan(1e-15),
      );
      expect(run.observables[2]).toBeCloseTo(0.2, 14);
    }
  });

  it('reports at the last whole step before the target when there is no tEnd', () => {
    const { run } = simulate(spec, { every: 0 });
    run.advanceTo(1);
    // Steps end on exact multiples of Δt (3·0.3, not 0.3 + 0.3 + 0.3).
    expect(run.t).toBe(3 * 0.3);
    expect(Math.abs(run.observables[0]! - exactTotal(0.9))).toBeLessThan(1e-15);
  });

  it('tracks the invariant drift and measures it from a deliberate change on', () => {
    const { run } = simulate(spec, { every: 0.1, tEnd: 10 });
    run.advanceTo(10);
    const drift = run.drift[0]!;
    expect(drift.name).toBe('scaled');
    expect(drift.conserved).toBe(true);
    expect(drift.largest).toBeLessThan(1e-13);
    expect(drift.current).toBe((run.observables[1]! - drift.initial) / drift.initial);
    run.interact({ kind: 'set', x: 0, y: 0, radius: 0, value: 5 });
    expect(run.drift[0]!.initial).toBe(5 * Math.exp(0.5 * 10));
    expect(run.drift[0]!.largest).toBe(0);
    run.interact({ kind: 'ignored', x: 0, y: 0, radius: 0, value: 7 });
    expect(run.state[0]).toBe(5);
  });

  it('stops at the deadline without losing time, and goes on from there', () => {
    const { run, system } = simulate(spec, { every: 0.25, tEnd: 2 });
    const rows: number[][] = [];
    const sink = (t: number, _state: Float64Array, observables: Float64Array) => rows.push([t, ...observables]);
    expect(run.advanceTo(2, sink, performance.now() - 1)).toBe(false);
    expect(run.t).toBe(0);
    expect(system.stepsTaken).toBe(0);
    expect(run.advanceTo(2, sink)).toBe(true);
    expect(run.t).toBe(2);
    expect(rows.length).toBe(9);
  });

  it('fails when the state becomes non-finite, naming the time, and never samples the bad numbers', () => {
    // Growth e^{300 t} overflows at the third step of 1 s: e^{900} > 1.8e308.
    const { run } = simulate({ y0: [1], rates: [-300], dt: 1 }, { every: 1, tEnd: 10 });
    const rows = collect(run, [10]);
    expect(run.status).toBe('failed');
    expect(run.message).toMatch(/state became non-finite at t = 3 s .*: the run stopped at t = 2 s/);
    // It ends where its values were last finite, the last row: e^{600} at t = 2.
    expect(run.t).toBe(2);
    expect(run.observables[0]).toBe(rows[2]![1]);
    expect(Math.abs(run.observables[0]! / Math.exp(600) - 1)).toBeLessThan(1e-12);
    expect(rows.map((row) => row[0])).toEqual([0, 1, 2]);
    for (const row of rows) for (const value of row) expect(Number.isFinite(value)).toBe(true);
    // A failed run stays where it stopped.
    expect(run.advanceTo(20)).toBe(true);
    expect(run.t).toBe(2);
  });

  it('fails when an observable becomes non-finite although the state is finite', () => {
    // Each value is finite; their sum overflows.
    const { run } = simulate({ y0: [1e308, 1e308], rates: [0, 0], dt: 0.5 }, { every: 0.5, tEnd: 1 });
    expect(run.status).toBe('failed');
    expect(run.message).toMatch(/total became non-finite at t = 0 s/);
    expect(collect(run, [1])).toEqual([]);
  });

  it('ends as failed at the step the model gives up, with its message', () => {
    const { run } = simulate({ ...spec, failAtStep: 4 }, { every: 0.25, tEnd: 2 });
    const rows = collect(run, [2]);
    expect(run.status).toBe('failed');
    expect(run.message).toBe('the toy solver gave up at step 4');
    expect(run.t).toBe(4 * 0.3);
    // The samples up to the last good step (0.9 s): none from the step that failed.
    expect(rows.map((row) => row[0])).toEqual([0, 0.25, 0.5, 0.75]);
    expect(Math.abs(run.observables[0]! - exactTotal(1.2))).toBeLessThan(1e-15);
  });

  it('rejects a step observable that is not an observable, and a step that is not positive', () => {
    expect(() => new FieldSimulation(decayModel(['total', 'scaled']), {}, new DecaySystem(spec), { every: 1 })).toThrow(
      /lastStep is not an observable/,
    );
    expect(() => new FieldSimulation(decayModel(), {}, new DecaySystem({ ...spec, dt: 0 }), { every: 1 })).toThrow(
      /time step 0/,
    );
  });
});
