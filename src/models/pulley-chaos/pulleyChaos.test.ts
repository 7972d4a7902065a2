import { describe, expect, it } from 'vitest';
import { applyPreset } from '../../core/params';
import { runModel } from '../../engine/run';
import { pulleyChaos, pulleyParams } from './model';

const defaults = pulleyParams.defaults;
const solver = pulleyChaos.solverDefaults;

/** Angular frequency from the mean spacing of upward zero crossings of x1. */
function frequencyOf(params: Record<string, number>): number {
  const result = runModel(pulleyChaos, { ...defaults, ...params }, { tEnd: 60, every: 0.001, solver });
  const crossings: number[] = [];
  for (let i = 1; i < result.rows.length; i++) {
    const [t0, a] = result.rows[i - 1]!;
    const [t1, b] = result.rows[i]!;
    if (a! < 0 && b! >= 0) crossings.push(t0! + ((t1! - t0!) * -a!) / (b! - a!));
  }
  const period = (crossings[crossings.length - 1]! - crossings[0]!) / (crossings.length - 1);
  return (2 * Math.PI) / period;
}

describe('pulley-chaos', () => {
  for (const omega of [1, 2.5]) {
    it(`oscillates at 2ω in the symmetric mode and √6·ω in the antisymmetric one (ω = ${omega})`, () => {
      expect(frequencyOf({ omega, x1: 0.001, x2: 0.001 }) / omega).toBeCloseTo(2, 4);
      expect(frequencyOf({ omega, x1: 0.001, x2: -0.001 }) / omega).toBeCloseTo(Math.sqrt(6), 4);
    });
  }

  it('reports the linear frequencies in its analysis', () => {
    const analysis = pulleyChaos.analysis!({ ...defaults, omega: 2 });
    expect(analysis.linearFrequencies.symmetric).toBe(4);
    expect(analysis.linearFrequencies.antisymmetric).toBeCloseTo(2 * Math.sqrt(6), 14);
  });

  it('keeps |ΔH/H| below 1e-8 over t = 1000 of chaotic motion with its default settings', () => {
    const result = runModel(
      pulleyChaos,
      applyPreset(
        pulleyChaos.params,
        pulleyChaos.presets.find((p) => p.name === 'complex')!,
      ),
      {
        tEnd: 1000,
        every: 1,
        solver,
      },
    );
    expect(result.status).toBe('completed');
    expect(result.invariants.H!.largest).toBeLessThan(1e-8);
  });

  it('computes H from the corrected formula (squared second velocity)', () => {
    const system = pulleyChaos.create({ ...defaults, omega: 1.5 });
    const out = new Float64Array(1);
    system.observe(0, Float64Array.of(0.3, -0.2, 0.7, -1.1), out);
    const expected =
      0.5 * ((1 + 4 * 0.09) * 0.49 + (1 + 4 * 0.04) * 1.21) + 0.5 * 2.25 * (0.25 + (0.09 + 0.04 + 2) ** 2);
    expect(out[0]).toBeCloseTo(expected, 13);
  });

  it('keeps a symmetric start symmetric at large amplitude', () => {
    const result = runModel(pulleyChaos, { ...defaults, x1: 1.6, x2: 1.6 }, { tEnd: 50, every: 0.5, solver });
    for (const row of result.rows) expect(Math.abs(row[1]! - row[2]!)).toBeLessThan(1e-9);
    const anti = runModel(pulleyChaos, { ...defaults, x1: 1.6, x2: -1.6 }, { tEnd: 50, every: 0.5, solver });
    for (const row of anti.rows) expect(Math.abs(row[1]! + row[2]!)).toBeLessThan(1e-9);
  });

  it('records Poincaré points where v2 crosses zero upward', () => {
    const result = runModel(pulleyChaos, defaults, { tEnd: 200, every: 1, solver });
    const points = result.events.filter((event) => event.name === 'poincare');
    expect(points.length).toBeGreaterThan(30);
    // At each point v2 = 0 on the trajectory, so H reduces to its x1, v1, x2 part.
    for (const point of points) {
      const { x1, v1, x2 } = point.values as { x1: number; v1: number; x2: number };
      const s = x1 * x1 + x2 * x2 + 2;
      const H = 0.5 * (1 + 4 * x1 * x1) * v1 * v1 + 0.5 * ((x1 - x2) ** 2 + s * s);
      expect(H).toBeCloseTo(13.1392, 6);
    }
  });

  it('has the five presets of the slides', () => {
    expect(pulleyChaos.presets.map((p) => [p.name, p.values.x1, p.values.x2])).toEqual([
      ['linear-symmetric', 0.2, 0.2],
      ['linear', 0.4, -0.2],
      ['nonlinear-periodic', 1.6, -1.6],
      ['nonlinear-simple', 1.6, -0.8],
      ['complex', 1.6, -0.4],
    ]);
  });
});
