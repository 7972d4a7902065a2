import { describe, expect, it } from 'vitest';
import type { EventRecord } from '../../core/model';
import { applyPreset, defaultParams } from '../../core/params';
import { createRun } from '../../engine/createRun';
import { G, type TankParams, tank, tankAnalysis } from './model';

const defaults = defaultParams(tank.params) as unknown as TankParams;
const preset = (name: string) =>
  applyPreset(
    tank.params,
    tank.presets.find((p) => p.name === name)!,
  );

/** Runs to tEnd and returns every sample of h, the events and the last observables. */
function run(params: TankParams, tEnd: number, every = 1) {
  const simulation = createRun(tank, params, { solver: null, every, tEnd });
  const levels: number[] = [];
  const spills: number[] = [];
  simulation.advanceTo(tEnd, (_t, state, observables) => {
    levels.push(state[0]!);
    spills.push(observables[4]!);
  });
  const events: EventRecord[] = simulation.drainEvents();
  return { simulation, levels, spills, events };
}

const area = (d: number) => (Math.PI * d * d) / 4;

describe('tank: the reader’s example', () => {
  it('falls at −2.7 mm/s with the defaults (prescribed outlets)', () => {
    // A = π m², Q_in = π/4 · 0.1² · 10, Q_out = π/4 (0.05² · 4 + 0.12² · 7): computed here by hand.
    const dhdt = ((Math.PI / 4) * (0.01 * 10 - (0.0025 * 4 + 0.0144 * 7))) / Math.PI;
    expect(dhdt * 1000).toBeCloseTo(-2.7, 10);
    expect(tankAnalysis(defaults).dhdt0).toBeCloseTo(dhdt, 15);
    const { simulation } = run(defaults, 10);
    expect(simulation.observables[0]!).toBeCloseTo(dhdt, 14);
    expect(simulation.state[0]!).toBeCloseTo(1 + 10 * dhdt, 12);
  });

  it('empties at h0/|dh/dt|, located as the event empty, and then passes only what comes in', () => {
    const { levels, events, simulation } = run(defaults, 600);
    const emptyAt = 1 / 0.0027;
    expect(events.map((event) => event.name)).toEqual(['empty']);
    expect(events[0]!.t).toBeCloseTo(emptyAt, 8);
    expect(tankAnalysis(defaults).t_empty!).toBeCloseTo(emptyAt, 9);
    expect(Math.min(...levels)).toBeGreaterThanOrEqual(0);
    expect(simulation.state[0]).toBe(0);
    // Empty: the outlets take the inflow, and the level stays at 0.
    const [dhdt, , qIn, qOut] = simulation.observables;
    expect(dhdt).toBe(0);
    expect(qOut).toBe(qIn);
  });
});

describe('tank: Torricelli', () => {
  it('drains by gravity alone in T = (A/(Cd a₃)) √(2 h₀/g)', () => {
    for (const [D, d3, Cd, h0] of [
      [2, 0.12, 0.6, 4],
      [0.5, 0.03, 0.9, 1.5],
      [7, 0.4, 0.3, 12],
    ] as const) {
      const params = { ...preset('torricelli-drain'), D, d3, Cd, h0, H: 15 };
      const T = (area(D) / (Cd * area(d3))) * Math.sqrt((2 * h0) / G);
      expect(tankAnalysis(params).t_empty!).toBeCloseTo(T, 8);
      const { events } = run(params, 1.5 * T, T / 50);
      expect(events.map((event) => event.name)).toEqual(['empty']);
      expect(Math.abs(events[0]!.t / T - 1)).toBeLessThan(1e-6);
    }
  });

  it('follows h(t) = (√h₀ − c t / 2A)² while it drains, and its jet slows as Cd √(2gh)', () => {
    const params = preset('torricelli-drain');
    const c = area(params.d3) * params.Cd * Math.sqrt(2 * G);
    const A = area(params.D);
    const { levels } = run(params, 300, 10);
    levels.forEach((h, i) => {
      const exact = (Math.sqrt(params.h0) - (c * 10 * i) / (2 * A)) ** 2;
      expect(Math.abs(h - exact)).toBeLessThan(1e-8);
    });
    const { simulation } = run(params, 100);
    expect(simulation.observables[5]!).toBeCloseTo(params.Cd * Math.sqrt(2 * G * simulation.state[0]!), 12);
  });

  it('settles at h* = (q/c)² against an inflow, as the analysis says, never emptying', () => {
    const params = preset('torricelli-balance');
    const { h_equilibrium, t_empty, t_overflow } = tankAnalysis(params);
    expect(t_empty).toBeUndefined();
    expect(t_overflow).toBeUndefined();
    const q = area(params.d1) * params.v1;
    const c = area(params.d3) * params.Cd * Math.sqrt(2 * G);
    expect(h_equilibrium).toBeCloseTo((q / c) ** 2, 12);
    const { simulation, events } = run(params, 20000, 100);
    expect(events).toEqual([]);
    expect(simulation.state[0]!).toBeCloseTo(h_equilibrium!, 6);
  });
});

describe('tank: overflow', () => {
  it('fills to the rim at the predicted time, never above it, and reports the surplus as a spill', () => {
    const params = preset('overflow');
    const { t_overflow, Q_in, Q_out } = tankAnalysis(params);
    expect(t_overflow!).toBeCloseTo((params.H - params.h0) / ((Q_in - Q_out) / area(params.D)), 9);
    const { levels, spills, events, simulation } = run(params, 200);
    expect(events.map((event) => event.name)).toEqual(['overflow']);
    expect(events[0]!.t).toBeCloseTo(t_overflow!, 8);
    expect(events[0]!.values.Q_spill).toBeCloseTo(Q_in - Q_out, 14);
    expect(Math.max(...levels)).toBeLessThanOrEqual(params.H);
    expect(simulation.state[0]).toBe(params.H);
    expect(spills[spills.length - 1]).toBeCloseTo(Q_in - Q_out, 14);
    expect(spills[0]).toBe(0);
  });

  it('starts spilling at once from a full tank whose inflow wins, and empty from an empty one that drains', () => {
    const full = run({ ...preset('overflow'), h0: 5 }, 5);
    expect(full.events).toEqual([]);
    expect(full.spills[0]).toBeGreaterThan(0);
    const empty = run({ ...defaults, h0: 0 }, 5);
    expect(empty.events).toEqual([]);
    expect(empty.levels.every((h) => h === 0)).toBe(true);
  });

  it('refuses a start above the rim, naming h0 and H', () => {
    expect(tank.checkParams!({ ...defaults, h0: 6 })).toContain('h0=6 m is above the tank height H=5 m');
  });
});
