import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { SampleHistory } from '../../src/ui/sampleHistory';

/** A history of t and one value column, filled with rows (t_i, f(t_i)). */
function historyOf(times: readonly number[], f: (t: number) => number, capacity = times.length): SampleHistory {
  const history = new SampleHistory(['t', 'h'], capacity);
  history.push(Float64Array.from(times.flatMap((t) => [t, f(t)])), 2);
  return history;
}

describe('SampleHistory.extremes: thinning that keeps spikes', () => {
  const times = Array.from({ length: 10_000 }, (_, i) => i * 1e-3);
  // A step size of 1e-2 that collapses to 1e-6 for one row at t = 4.322 (a contact), a row that every-17th-row thinning skips.
  const spike = (t: number) => (Math.abs(t - 4.322) < 5e-4 ? 1e-6 : 1e-2);

  it('keeps a one-row collapse that every-k-th-row thinning loses', () => {
    const history = historyOf(times, spike);
    const column = history.index('h');
    const line = history.extremes('t', (row) => history.at(row, column), history.length, 600);
    expect(line.x.length).toBeLessThanOrEqual(602);
    expect(Math.min(...line.y)).toBe(1e-6);
    expect(line.x[line.y.indexOf(1e-6)]).toBeCloseTo(4.322, 12);
    // The plain thinning, for contrast: the spike falls between the rows it keeps.
    expect(Math.min(...history.column('h', history.length, 600))).toBe(1e-2);
  });

  it('keeps time order, the newest row, and every row when there are few', () => {
    const history = historyOf(times, (t) => Math.sin(7 * t));
    const column = history.index('h');
    const line = history.extremes('t', (row) => history.at(row, column), history.length, 300);
    for (let i = 1; i < line.x.length; i++) expect(line.x[i]!).toBeGreaterThan(line.x[i - 1]!);
    expect(line.x[line.x.length - 1]).toBe(times[times.length - 1]);
    const few = history.extremes('t', (row) => history.at(row, column), 50, 600);
    expect(few.x).toEqual(times.slice(-50));
  });

  it('reads a ring buffer that has wrapped, and the newest rows only', () => {
    const history = historyOf(times, (t) => t, 1000);
    const column = history.index('h');
    const line = history.extremes('t', (row) => history.at(row, column), 100, 600);
    expect(line.x).toEqual(times.slice(-100));
    expect(line.y).toEqual(times.slice(-100));
  });
});

describe('SampleHistory.push', () => {
  it('keeps the newest rows in order, whatever the frames and the ring size (against a plain list)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 40 }),
        fc.array(fc.integer({ min: 0, max: 90 }), { maxLength: 12 }),
        (capacity, frames) => {
          const history = new SampleHistory(['t', 'v'], capacity);
          const all: number[] = [];
          for (const rows of frames) {
            const first = all.length;
            const frame = Float64Array.from({ length: 2 * rows }, (_, k) =>
              k % 2 === 0 ? first + k / 2 : -(first + (k - 1) / 2),
            );
            for (let row = 0; row < rows; row++) all.push(first + row);
            history.push(frame, 2);
          }
          const kept = all.slice(-capacity);
          expect(history.length).toBe(kept.length);
          kept.forEach((t, row) => {
            expect(history.at(row, 0)).toBe(t);
            expect(history.at(row, 1)).toBe(-t);
          });
        },
      ),
    );
  });
});
