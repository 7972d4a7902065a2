import { describe, expect, it } from 'vitest';
import { runModel } from '../../engine/run';
import { NAIVE_STEP, ballParams, parabolaBall, reflect } from './model';

const defaults = ballParams.defaults;
const run = (overrides: Record<string, number>, tEnd: number, every = 0.5) =>
  runModel(parabolaBall, { ...defaults, ...overrides }, { tEnd, every, solver: parabolaBall.solverDefaults });

describe('parabola-ball', () => {
  it('keeps E and K to about 1e-12 over hundreds of bounces (e = 1)', () => {
    const result = run({}, 250);
    expect(result.events.filter((event) => event.name === 'bounce').length).toBeGreaterThan(300);
    expect(result.invariants.E!.largest).toBeLessThan(1e-13);
    expect(result.invariants.K!.largest).toBeLessThan(3e-12);
  });

  it('keeps E and K on a sideways throw too', () => {
    const result = run({ x0: -1, y0: 2, vx0: 2, vy0: 1, a: 2.5 }, 100);
    expect(result.events.length).toBeGreaterThan(100);
    expect(result.invariants.E!.largest).toBeLessThan(1e-13);
    expect(result.invariants.K!.largest).toBeLessThan(3e-12);
  });

  it('bounces at the analytic times when dropped on the axis', () => {
    // From rest at height y0 on x = 0: impact at T = √(2 y0/g), then every 2T.
    const result = run({ x0: 0, y0: 1.5 }, 20);
    const T = Math.sqrt((2 * 1.5) / 9.81);
    result.events.forEach((event, k) => {
      expect(Math.abs(event.t - (2 * k + 1) * T)).toBeLessThan(1e-12 * (k + 1));
      expect(Math.abs(event.values.y!)).toBeLessThan(1e-12);
    });
    expect(result.events.length).toBe(Math.floor((20 / T + 1) / 2));
  });

  it('loses the energy e² predicts at each vertical bounce', () => {
    const result = run({ x0: 0, y0: 1.5, e: 0.8 }, 1.2);
    const speedBefore = Math.sqrt(2 * 9.81 * 1.5);
    expect(result.events[0]!.values.vy).toBeCloseTo(0.8 * speedBefore, 12);
    expect(result.invariants.E!.conserved).toBe(false);
  });

  it('reflects like the slides: the incident vector rotated by 2θ about the tangent', () => {
    for (const [a, x, vx, vy] of [
      [1, 0.3, 0, -3],
      [2.5, -0.7, 1.5, -2],
      [0.1, 1.9, -4, -1],
    ] as const) {
      const v = Float64Array.of(vx, vy);
      reflect(a, 1, x, v, 0);
      // Independent construction: angle θ between incident vector and tangent (1, 2ax); b = R(2θ)·r.
      const theta = Math.atan2(2 * a * x, 1) - Math.atan2(vy, vx);
      const bx = Math.cos(2 * theta) * vx - Math.sin(2 * theta) * vy;
      const by = Math.sin(2 * theta) * vx + Math.cos(2 * theta) * vy;
      expect(v[0]).toBeCloseTo(bx, 13);
      expect(v[1]).toBeCloseTo(by, 13);
    }
  });

  it('shows the naive method losing the invariants the located impacts keep', () => {
    const params = { ...defaults };
    const result = run({}, 20, NAIVE_STEP * 10);
    const naive = parabolaBall.companions![0]!.create(params);
    const values = new Float64Array(4);
    naive.advanceTo(20);
    naive.values(values);
    const naiveDrift = Math.abs(values[2]! - 14.715) / 14.715;
    expect(naiveDrift).toBeGreaterThan(1e-3);
    expect(result.invariants.E!.largest).toBeLessThan(1e-9 * naiveDrift);
  });

  it('stops with an explanation when the ball can only slide (e = 0)', () => {
    const result = run({ e: 0 }, 10);
    expect(result.status).toBe('halted');
    expect(result.message).toMatch(/stays on the floor/);
  });

  it('rejects a start below the floor, naming the parameters', () => {
    expect(parabolaBall.checkParams!({ ...defaults, x0: 2, a: 5, y0: 1 })).toMatch(/y0=1 .*x0=2.*a=5/);
    expect(parabolaBall.checkParams!(defaults)).toBeNull();
  });
});
