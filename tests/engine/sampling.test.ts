import { describe, expect, it } from 'vitest';
import { runCommand } from '../../src/cli/commands';
import { runModel } from '../../src/engine/run';
import { sampleTime, samplesTo, samplingText } from '../../src/engine/sampling';
import { oscillatorModel } from './fixtures';

const solver = { method: 'dop853', rtol: 1e-10, atol: 1e-12, dt: 0.01 } as const;

describe('log-spaced sampling', () => {
  it('samples at 0, then perDecade a decade from the first time on', () => {
    const log = { every: 1e-3, perDecade: 4 };
    expect([0, 1, 2, 5, 9].map((k) => sampleTime(k, log))).toEqual([0, 1e-3, 1e-3 * 10 ** 0.25, 1e-3 * 10, 1e-3 * 100]);
    expect(sampleTime(3, { every: 0.5, perDecade: 0 })).toBe(1.5);
    expect(samplingText(log)).toBe('4 a decade from 0.001 s');
  });

  it('counts the samples up to an end time as sampleTime places them', () => {
    for (const [tEnd, perDecade] of [
      [1, 4],
      [10, 3],
      [0.0099, 40],
      [1e11, 40],
      [5e-4, 10],
    ] as const) {
      const sampling = { every: 1e-3, perDecade };
      const count = samplesTo(tEnd, sampling);
      expect(sampleTime(count - 1, sampling)).toBeLessThanOrEqual(tEnd);
      expect(sampleTime(count, sampling)).toBeGreaterThan(tEnd);
    }
    expect(samplesTo(10, { every: 0.5, perDecade: 0 })).toBe(21);
  });

  it('gives the same value at a shared time as linear samples do: the steps do not depend on the sampling', () => {
    const model = oscillatorModel(() => []);
    const linear = runModel(model, { x0: 1 }, { tEnd: 10, every: 1, solver });
    const log = runModel(model, { x0: 1 }, { tEnd: 10, every: 1, perDecade: 5, solver });
    expect(log.rows.map((row) => row[0])).toEqual([0, ...Array.from({ length: 6 }, (_, k) => 10 ** (k / 5))]);
    expect(log.rows.at(-1)).toEqual(linear.rows.at(-1));
    expect(log.rows[1]).toEqual(linear.rows[1]);
    // And each sample is the closed form cos t.
    for (const [t, x] of log.rows) expect(Math.abs(x! - Math.cos(t!))).toBeLessThan(1e-9);
  });

  it('on the command line: --per-decade N, Robertson from a microsecond to 1e11 s in 41 rows a decade', () => {
    const csv = runCommand([
      'run',
      'reaction-kinetics',
      '--preset',
      'robertson',
      '--t-end',
      '1e11',
      '--every',
      '1e-6',
      '--per-decade',
      '2',
      '--format',
      'csv',
    ]);
    expect(csv.code, csv.stderr).toBe(0);
    const rows = csv.stdout.trim().split('\n').slice(1);
    // 0, then 1e-6 … 1e11: 17 decades at 2 a decade, both ends included.
    expect(rows.length).toBe(1 + 2 * 17 + 1);
    const last = rows.at(-1)!.split(',').map(Number);
    expect(last[0]).toBe(1e11);
    // A at 1e11, against scipy's Radau at rtol 1e-12: 2.0833e-8.
    expect(last[1]! / 2.0833e-8).toBeCloseTo(1, 3);
    const refused = runCommand(['run', 'pendulum', '--per-decade', '0']);
    expect(refused.code).toBe(2);
    expect(refused.stderr).toContain(
      '--per-decade=0 is not allowed: --per-decade must be a whole number from 1 to 1000',
    );
  });
});
