import { describe, expect, it } from 'vitest';
import type { CrossingEvent, ModeSpec, OdeModel, OdeSystem, SolverSettings, TimeEvent } from '../../src/core/model';
import { runModel } from '../../src/engine/run';
import { Simulation } from '../../src/engine/simulation';

/** A one-state model y' = −y + u around a system the test writes; the observables are y and u. */
function relaxation(
  system: () => Omit<OdeSystem, 'initialState' | 'observe'> & {
    readonly input: (t: number, modes: Int32Array) => number;
  },
): OdeModel {
  return {
    kind: 'ode',
    id: 'test-relaxation',
    title: 'relaxation',
    chapter: 'T',
    chapterTitle: 'tests',
    summary: '',
    params: [],
    presets: [],
    stateNames: ['y'],
    observableNames: ['y', 'u'],
    observableInfo: { y: { label: 'y', symbol: 'y', unit: '1' }, u: { label: 'input u', symbol: 'u', unit: '1' } },
    invariants: [],
    eventNames: [],
    defaults: { tEnd: 5, every: 0.1 },
    solverDefaults: { method: 'dopri5', rtol: 1e-10, atol: 1e-12, dt: 0.1 },
    create() {
      const { input, ...rest } = system();
      return {
        initialState: () => Float64Array.of(0),
        observe(t, y, out, modes) {
          out[0] = y[0]!;
          out[1] = input(t, modes!);
        },
        ...rest,
      };
    },
  };
}

const switched = (name: string, time: number, value: number, extra: Partial<TimeEvent> = {}): TimeEvent => ({
  name,
  time,
  valueNames: ['y'],
  values: (_t, y, out) => out.set(y),
  apply(_t, _y, modes) {
    modes[0] = value;
    return null;
  },
  ...extra,
});

const drive: ModeSpec[] = [{ name: 'drive', initial: 0 }];
const tOn = 1.2345;
const tOff = 3.0101;
/** y' = −y + u, y(0) = 0, u = 1 on [tOn, tOff), else 0. */
function exactPulse(t: number): number {
  if (t < tOn) return 0;
  const atOff = 1 - Math.exp(-(tOff - tOn));
  return t < tOff ? 1 - Math.exp(-(t - tOn)) : atOff * Math.exp(-(t - tOff));
}

/** The pulse as modes switched by time events: the engine lands on both switching times. */
const pulseByEvents = relaxation(() => ({
  modes: drive,
  timeEvents: [switched('off', tOff, 0), switched('on', tOn, 1)],
  derivative(_t, y, dydt, modes) {
    dydt[0] = -y[0]! + modes![0]!;
  },
  input: (_t, modes) => modes[0]!,
  events: [],
}));

/** The same pulse read off the clock inside f: the stepper steps across both jumps of f. */
const pulseByClock = relaxation(() => ({
  derivative(t, y, dydt) {
    dydt[0] = -y[0]! + (t >= tOn && t < tOff ? 1 : 0);
  },
  input: (t) => (t >= tOn && t < tOff ? 1 : 0),
  events: [],
}));

function largestError(model: OdeModel, solver: SolverSettings): number {
  const result = runModel(model, {}, { tEnd: 5, every: 0.01, solver });
  return Math.max(...result.rows.map(([t, y]) => Math.abs(y! - exactPulse(t!))));
}

describe('time events', () => {
  const rk4: SolverSettings = { method: 'rk4', rtol: 1e-6, atol: 1e-8, dt: 0.1 };
  it('land RK4 exactly on a switch of the forcing: its fourth-order accuracy survives the jumps', () => {
    // RK4 at h = 0.1 on y' = −y + 1 is good to about 1e-6; stepping across a jump of f costs O(h).
    const landed = largestError(pulseByEvents, rk4);
    const across = largestError(pulseByClock, rk4);
    expect(landed).toBeLessThan(2e-6);
    expect(across).toBeGreaterThan(1e-3);
  });

  it('keep an adaptive method at its tolerance, and record each switch at its exact time with the state there', () => {
    const solver: SolverSettings = { method: 'dopri5', rtol: 1e-11, atol: 1e-13, dt: 0.1 };
    expect(largestError(pulseByEvents, solver)).toBeLessThan(1e-10);
    const result = runModel(pulseByEvents, {}, { tEnd: 5, every: 0.1, solver });
    expect(result.events.map((event) => [event.name, event.t])).toEqual([
      ['on', tOn],
      ['off', tOff],
    ]);
    expect(result.events[1]!.values.y).toBeCloseTo(exactPulse(tOff), 11);
  });

  it('happen at a time nearer than any step can reach, instead of failing the run (found by fuzzing)', () => {
    // A switch at 1e-131 s: the shortest step a stepper takes from t = 0 is 16ε. The pulse then starts there.
    const early = 1e-131;
    const model = relaxation(() => ({
      modes: drive,
      timeEvents: [switched('on', early, 1), switched('off', 1, 0)],
      derivative(_t, y, dydt, modes) {
        dydt[0] = -y[0]! + modes![0]!;
      },
      input: (_t, modes) => modes[0]!,
      events: [],
    }));
    for (const method of ['rk4', 'dopri5'] as const) {
      const result = runModel(
        model,
        {},
        { tEnd: 2, every: 0.5, solver: { method, rtol: 1e-10, atol: 1e-12, dt: 0.01 } },
      );
      expect(result.status, result.message ?? '').toBe('completed');
      expect(result.events.map((event) => [event.name, event.t])).toEqual([
        ['on', early],
        ['off', 1],
      ]);
      expect(result.events[0]!.values.y).toBe(0);
      expect(result.rows[1]![1]).toBeCloseTo(1 - Math.exp(-0.5), method === 'rk4' ? 8 : 9);
    }
  });

  it('show observe the mode at the reported time, though the stepper has already switched it', () => {
    const model = relaxation(() => ({
      modes: drive,
      timeEvents: [switched('on', 0.5, 1)],
      derivative(_t, y, dydt, modes) {
        dydt[0] = -y[0]! + modes![0]!;
      },
      input: (_t, modes) => modes[0]!,
      events: [],
    }));
    const simulation = new Simulation(model, {}, { solver: model.solverDefaults, every: 0.1 });
    const samples: [number, number][] = [];
    simulation.advanceTo(0.45, (t, _state, observables) => samples.push([t, observables[1]!]));
    // The stepper stands on the switch (and has applied it) while the reported time is before it.
    expect(simulation.stepper.t).toBe(0.5);
    expect(simulation.modes[0]).toBe(0);
    expect(simulation.observables[1]).toBe(0);
    simulation.advanceTo(0.5, (t, _state, observables) => samples.push([t, observables[1]!]));
    // Modes are right-continuous: at the switching time itself, the new mode.
    expect(simulation.modes[0]).toBe(1);
    simulation.advanceTo(0.8, (t, _state, observables) => samples.push([t, observables[1]!]));
    expect(samples.map(([t, u]) => [Number(t.toFixed(10)), u])).toEqual([
      [0, 0],
      [0.1, 0],
      [0.2, 0],
      [0.3, 0],
      [0.4, 0],
      [0.5, 1],
      [0.6, 1],
      [0.7, 1],
      [0.8, 1],
    ]);
  });

  it('may change the state, share a time, halt the run, or set the start when they come at t = 0', () => {
    const kick = (name: string, time: number, reason: string | null = null): TimeEvent =>
      switched(name, time, 0, {
        apply(_t, y) {
          y[0]! += 1;
          return reason;
        },
      });
    const model = relaxation(() => ({
      modes: drive,
      // Declared out of order: the engine sorts by time and keeps the declaration order within a time.
      timeEvents: [
        kick('second', 1),
        kick('third', 2, 'the test ends here'),
        kick('first', 1),
        switched('start', 0, 1),
      ],
      derivative(_t, y, dydt, modes) {
        dydt[0] = -y[0]! + modes![0]!;
      },
      input: (_t, modes) => modes[0]!,
      events: [],
    }));
    const result = runModel(
      model,
      {},
      { tEnd: 5, every: 0.5, solver: { method: 'dopri5', rtol: 1e-11, atol: 1e-13, dt: 0.1 } },
    );
    // From t = 0 the drive is on (the start event is applied, not recorded): y = 1 − e^(−t), then +2 at t = 1.
    const atOne = 1 - Math.exp(-1) + 2;
    expect(result.events.map((event) => [event.name, event.t])).toEqual([
      ['second', 1],
      ['first', 1],
      ['third', 2],
    ]);
    expect(result.events[0]!.values.y).toBeCloseTo(1 - Math.exp(-1) + 1, 10);
    expect(result.events[1]!.values.y).toBeCloseTo(atOne, 10);
    expect(result.status).toBe('halted');
    expect(result.message).toBe('the test ends here');
    const last = result.rows.at(-1)!;
    expect(last[0]).toBe(2);
    // The state reported at the switch is the one before it (as for impacts).
    expect(last[1]).toBeCloseTo(1 + (atOne - 1) * Math.exp(-1), 10);
  });
});

describe('modes switched by crossing events', () => {
  /**
   * A thermostat: y' = −y + 2h, the heater h switched off when y rises through 1.5 and on when it
   * falls through 1. From y = 0: off at ln 4, then on after ln 1.5, off after ln 2, and so on.
   */
  const threshold = (name: string, level: number, direction: 1 | -1, heater: number): CrossingEvent => ({
    name,
    direction,
    action: 'jump',
    valueNames: ['y'],
    value: (_t, y) => y[0]! - level,
    values: (_t, y, out) => out.set(y),
    apply(_t, _y, modes) {
      modes[0] = heater;
      return null;
    },
  });
  const thermostat = relaxation(() => ({
    modes: [{ name: 'heater', initial: 1 }],
    derivative(_t, y, dydt, modes) {
      dydt[0] = -y[0]! + 2 * modes![0]!;
    },
    input: (_t, modes) => modes[0]!,
    events: [threshold('off', 1.5, 1, 0), threshold('on', 1, -1, 1)],
  }));

  it('switch the equations at the located crossing: the switching times follow the closed form', () => {
    const result = runModel(thermostat, {}, { tEnd: 6, every: 0.01, solver: null });
    const expected: number[] = [Math.log(4)];
    while (expected.length < result.events.length)
      expected.push(expected.at(-1)! + (expected.length % 2 === 1 ? Math.log(1.5) : Math.log(2)));
    expect(result.events.length).toBeGreaterThanOrEqual(7);
    result.events.forEach((event, i) => {
      expect(event.name).toBe(i % 2 === 0 ? 'off' : 'on');
      expect(event.t).toBeCloseTo(expected[i]!, 9);
    });
    // Every sample reports the heater as it was at that time.
    const heaterAt = (t: number) => expected.filter((time) => time <= t).length % 2 === 0;
    for (const [t, , , u] of result.rows)
      if (expected.every((time) => Math.abs(time - t!) > 1e-6)) expect(u === 1).toBe(heaterAt(t!));
  });
});
