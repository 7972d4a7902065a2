import { describe, expect, it } from 'vitest';
import type { MethodName } from '../../src/core/model';
import { runModel } from '../../src/engine/run';
import { Simulation } from '../../src/engine/simulation';
import { crossing, oscillatorModel } from './fixtures';

const solver = (method: MethodName) => ({ method, rtol: 1e-10, atol: 1e-12, dt: 0.01 });

describe('event location', () => {
  for (const method of ['rk4', 'dopri5', 'dop853'] as const) {
    it(`${method}: finds the zeros of cos t at (k + 1/2)π, as accurately as the trajectory`, () => {
      const model = oscillatorModel(() => [crossing('zero', 0, (_t, y) => y[0]!)]);
      const result = runModel(
        model,
        { x0: 1 },
        { tEnd: 20, every: 1, solver: { ...solver(method), rtol: 1e-12, atol: 1e-14 } },
      );
      const times = result.events.map((event) => event.t);
      expect(times).toHaveLength(6);
      times.forEach((t, k) => expect(Math.abs(t - (k + 0.5) * Math.PI)).toBeLessThan(method === 'rk4' ? 1e-8 : 1e-10));
    });
  }

  it('keeps only crossings in the asked direction', () => {
    const model = oscillatorModel(() => [crossing('up', 1, (_t, y) => y[0]!), crossing('down', -1, (_t, y) => y[0]!)]);
    const result = runModel(model, { x0: 1 }, { tEnd: 7, every: 1, solver: solver('dopri5') });
    expect(result.events.map((event) => event.name)).toEqual(['down', 'up']);
    expect(result.events[1]!.t).toBeCloseTo(1.5 * Math.PI, 10);
  });

  it('does not miss a sign change that starts and ends inside one step', () => {
    // (t − 0.5)² − 0.01 dips below zero on (0.4, 0.6) only; one RK4 step spans [0, 1].
    const model = oscillatorModel(() => [crossing('dip', 0, (t) => (t - 0.5) ** 2 - 0.01)]);
    const result = runModel(
      model,
      { x0: 1 },
      { tEnd: 1, every: 1, solver: { method: 'rk4', rtol: 1e-6, atol: 1e-9, dt: 1 } },
    );
    expect(result.events.map((event) => event.t)).toHaveLength(2);
    expect(result.events[0]!.t).toBeCloseTo(0.4, 12);
    expect(result.events[1]!.t).toBeCloseTo(0.6, 12);
  });

  it('finds a dip a fiftieth of a step wide', () => {
    const model = oscillatorModel(() => [crossing('dip', 0, (t) => (t - 0.37) ** 2 - 1e-4)]);
    const result = runModel(
      model,
      { x0: 1 },
      { tEnd: 1, every: 1, solver: { method: 'rk4', rtol: 1e-6, atol: 1e-9, dt: 1 } },
    );
    expect(result.events.map((event) => event.t)).toHaveLength(2);
    expect(result.events[0]!.t).toBeCloseTo(0.36, 12);
    expect(result.events[1]!.t).toBeCloseTo(0.38, 12);
  });

  it('locates a crossing of an exactly integrated trajectory to 1e-12 s', () => {
    // A ball in free fall, x'' = −1 from x = 1: every method integrates it exactly; x = 0 at √2.
    const fall = oscillatorModel(() => [crossing('ground', -1, (_t, y) => y[0]!, 'stop')], {
      create: () => ({
        initialState: () => Float64Array.of(1, 0),
        derivative(_t, _y, dydt) {
          dydt[0] = _y[1]!;
          dydt[1] = -1;
        },
        observe(_t, y, out) {
          out[0] = y[1]! ** 2 / 2 + y[0]!;
        },
        events: [crossing('ground', -1, (_t, y) => y[0]!, 'stop')],
      }),
    });
    for (const method of ['rk4', 'dopri5', 'dop853'] as const) {
      const result = runModel(
        fall,
        { x0: 1 },
        { tEnd: 5, every: 1, solver: { method, rtol: 1e-6, atol: 1e-9, dt: 0.3 } },
      );
      expect(Math.abs(result.events[0]!.t - Math.SQRT2)).toBeLessThan(1e-12);
    }
  });

  it('stops at a stop event and reports the state there', () => {
    const model = oscillatorModel(() => [crossing('halt', -1, (_t, y) => y[0]! - 0.5, 'stop')]);
    const result = runModel(model, { x0: 1 }, { tEnd: 10, every: 0.25, solver: solver('dop853') });
    expect(result.status).toBe('halted');
    const last = result.rows[result.rows.length - 1]!;
    expect(last[0]).toBeCloseTo(Math.acos(0.5), 10);
    expect(last[1]).toBeCloseTo(0.5, 10);
    expect(result.rows.every((row) => row[0]! <= Math.acos(0.5) + 1e-12)).toBe(true);
  });

  it('restarts from the jumped state: a ball bouncing on x = 0 with v ← −v', () => {
    const model = oscillatorModel(() => [
      { ...crossing('bounce', -1, (_t, y) => y[0]!, 'jump'), apply: (_t, y) => ((y[1] = -y[1]!), null) },
    ]);
    const result = runModel(model, { x0: 1 }, { tEnd: 10, every: 0.5, solver: solver('dopri5') });
    // |cos t| folded: bounces at π/2 + kπ, and x stays ≥ 0.
    expect(result.events.map((event) => event.t)).toHaveLength(3);
    result.events.forEach((event, k) => expect(Math.abs(event.t - (0.5 + k) * Math.PI)).toBeLessThan(1e-10));
    for (const row of result.rows) {
      expect(row[1]!).toBeGreaterThan(-1e-12);
      expect(Math.abs(row[1]! - Math.abs(Math.cos(row[0]!)))).toBeLessThan(1e-8);
    }
  });

  it('halts instead of hanging when jumps accumulate (Zeno)', () => {
    // A "jump" that changes nothing: the crossing is found again and again at the same time.
    const model = oscillatorModel(() => [
      { ...crossing('stuck', -1, (_t, y) => y[0]!, 'jump'), apply: (_t, y) => ((y[0] = 1e-300), (y[1] = -1), null) },
    ]);
    const result = runModel(model, { x0: 1 }, { tEnd: 10, every: 0.5, solver: solver('dopri5') });
    expect(result.status).toBe('halted');
    expect(result.message).toMatch(/accumulate/);
  });
});

describe('sampling and slicing', () => {
  it('samples at exact multiples of every, from the dense output', () => {
    const model = oscillatorModel(() => []);
    const result = runModel(model, { x0: 1 }, { tEnd: 10, every: 0.1, solver: solver('dop853') });
    expect(result.rows).toHaveLength(101);
    result.rows.forEach((row, k) => {
      expect(row[0]).toBe(k * 0.1);
      expect(Math.abs(row[1]! - Math.cos(row[0]!))).toBeLessThan(1e-9);
    });
  });

  it('gives the same trajectory however the caller slices time', () => {
    const model = oscillatorModel(() => [crossing('zero', 0, (_t, y) => y[0]!)]);
    const whole = new Simulation(model, { x0: 1 }, { solver: solver('dopri5'), every: 0.05 });
    const sliced = new Simulation(model, { x0: 1 }, { solver: solver('dopri5'), every: 0.05 });
    const a: number[] = [];
    const b: number[] = [];
    whole.advanceTo(10, (t, y) => a.push(t, y[0]!));
    for (let t = 0; t <= 10 + 1e-9; t += 1 / 60) sliced.advanceTo(Math.min(t, 10), (time, y) => b.push(time, y[0]!));
    sliced.advanceTo(10, (time, y) => b.push(time, y[0]!));
    expect(b).toEqual(a);
    expect(sliced.drainEvents()).toEqual(whole.drainEvents());
  });

  it('counts steps, rejections and evaluations', () => {
    // A step of 1/64 s is exact in binary, so 640 of them end on t = 10 itself (1000 of 0.01 s end an ulp short).
    const result = runModel(
      oscillatorModel(() => []),
      { x0: 1 },
      { tEnd: 10, every: 1, solver: { ...solver('rk4'), dt: 1 / 64 } },
    );
    expect(result.stats.steps).toBe(640);
    expect(result.stats.rejected).toBe(0);
    expect(result.stats.evaluations).toBe(4 * 640 + 1);
  });

  it('a run to tEnd is the start of a longer or endless run: steps are not shortened to land on it', () => {
    const model = oscillatorModel(() => []);
    for (const method of ['dopri5', 'rk4'] as const) {
      const short = runModel(model, { x0: 1 }, { tEnd: 3.3, every: 0.1, solver: solver(method) });
      const long = runModel(model, { x0: 1 }, { tEnd: 7, every: 0.1, solver: solver(method) });
      expect(short.rows.slice(0, -1)).toEqual(long.rows.slice(0, short.rows.length - 1));
      // The page's run has no end; paused at 3.3 s, its state is the command line's last row, to the bit.
      const endless = new Simulation(model, { x0: 1 }, { solver: solver(method), every: 0.1 });
      for (let t = 0; t < 3.3; t += 0.7) endless.advanceTo(t);
      endless.advanceTo(3.3);
      expect([endless.t, ...endless.state, ...endless.observables]).toEqual(short.rows.at(-1));
    }
  });

  it('tracks invariant drift', () => {
    const result = runModel(
      oscillatorModel(() => []),
      { x0: 1 },
      { tEnd: 100, every: 1, solver: solver('dop853') },
    );
    expect(Math.abs(result.invariants.E!.drift)).toBeLessThan(1e-8);
    expect(result.invariants.E!.largest).toBeGreaterThan(0);
  });

  it('stops with a message when the solution blows up, with no non-finite rows', () => {
    const blowUp = oscillatorModel(() => [], {
      create: () => ({
        initialState: () => Float64Array.of(1, 0),
        derivative(_t, y, dydt) {
          dydt[0] = y[0]! * y[0]!;
          dydt[1] = 0;
        },
        observe(_t, y, out) {
          out[0] = y[0]!;
        },
        events: [],
      }),
    });
    for (const method of ['rk4', 'dopri5'] as const) {
      const result = runModel(blowUp, { x0: 1 }, { tEnd: 5, every: 0.01, solver: { ...solver(method), dt: 0.01 } });
      expect(result.status).toBe('failed');
      expect(result.message).toMatch(/blowing up|non-finite/);
      for (const row of result.rows) for (const value of row) expect(Number.isFinite(value)).toBe(true);
      // The message's time is the last row's: where the run stopped, with the values it had there.
      const last = result.rows.at(-1)!;
      expect(result.message).toContain(`: the run stopped at t = ${Number(last[0]!.toPrecision(12))} s`);
    }
  });

  it('makes progress at every call with a deadline already past, and slices into the same run', () => {
    const model = oscillatorModel(() => []);
    const options = { solver: solver('dopri5'), every: 0.5, tEnd: 10 };
    const whole: number[][] = [];
    new Simulation(model, { x0: 1 }, options).advanceTo(10, (t, state) => whole.push([t, ...state]));
    const sliced = new Simulation(model, { x0: 1 }, options);
    const rows: number[][] = [];
    let calls = 0;
    for (let before = -1; sliced.t < 10; calls++) {
      expect(sliced.advanceTo(10, (t, state) => rows.push([t, ...state]), performance.now() - 1)).toBe(sliced.t >= 10);
      expect(sliced.t).toBeGreaterThan(before);
      before = sliced.t;
    }
    // One step a call, the clock being past: as many calls as steps.
    expect(calls).toBe(sliced.stats.steps);
    expect(rows).toEqual(whole);
  });

  it('stops inside one long step when its time is up, a few samples on, and slices into the same run', () => {
    // At rest the error estimate is zero and the steps grow without bound: one step holds thousands of samples.
    const model = oscillatorModel(() => []);
    const options = { solver: solver('dopri5'), every: 0.01, tEnd: 200 };
    const whole: number[][] = [];
    const complete = new Simulation(model, { x0: 0 }, options);
    complete.advanceTo(200, (t, state) => whole.push([t, ...state]));
    expect(complete.stats.steps).toBeLessThan(40);
    const sliced = new Simulation(model, { x0: 0 }, options);
    const rows: number[][] = [];
    while (sliced.t < 200) {
      const before = rows.length;
      sliced.advanceTo(200, (t, state) => rows.push([t, ...state]), performance.now() - 1);
      // The rest of the step it stood in, then one new step's: 16 each before a look at the clock.
      expect(rows.length - before).toBeLessThanOrEqual(32);
      // The reported time is at or just past the last sample's: no sample is skipped.
      const last = rows.at(-1)![0]!;
      expect(sliced.t).toBeGreaterThanOrEqual(last);
      expect(sliced.t).toBeLessThan(last + options.every);
    }
    expect(rows).toEqual(whole);
  });

  it('fails where an observable overflows although the state is finite, and never samples it', () => {
    // x = e^t; x^200 passes 1.8e308 when x > 10^(308.25/200), at t = 3.549.
    const overflow = oscillatorModel(() => [], {
      create: () => ({
        initialState: () => Float64Array.of(1, 0),
        derivative(_t, y, dydt) {
          dydt[0] = y[0]!;
          dydt[1] = 0;
        },
        observe(_t, y, out) {
          out[0] = y[0]! ** 200;
        },
        events: [],
      }),
    });
    const result = runModel(overflow, { x0: 1 }, { tEnd: 10, every: 0.5, solver: solver('dopri5') });
    expect(result.status).toBe('failed');
    expect(result.message).toBe(
      'E became non-finite at t = 4 s: the run stopped at t = 3.5 s, the last time every value was finite',
    );
    expect(result.rows.map((row) => row[0])).toEqual([0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5]);
    for (const row of result.rows) for (const value of row) expect(Number.isFinite(value)).toBe(true);
    expect(result.rows.at(-1)![1]).toBeCloseTo(Math.exp(3.5), 6);
    expect(Number.isFinite(result.invariants.E!.largest)).toBe(true);

    // Sliced into frames, the run stops at the same place, and stays there.
    const sliced = new Simulation(overflow, { x0: 1 }, { solver: solver('dopri5'), every: 0.5, tEnd: 10 });
    const times: number[] = [];
    for (let target = 0.3; target < 10; target += 0.3) sliced.advanceTo(target, (t) => times.push(t));
    expect(sliced.status).toBe('failed');
    expect(sliced.t).toBe(3.5);
    expect(times.at(-1)).toBe(3.5);
    expect(sliced.state[0]).toBeCloseTo(Math.exp(3.5), 6);
    expect(sliced.observables[0]).toBe(sliced.state[0]! ** 200);
  });
});
