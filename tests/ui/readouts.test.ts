import { describe, expect, it } from 'vitest';
import { shownDrift } from '../../src/ui/readouts';

const reading = (initial: number, current: number, largest = Math.abs(current)) => ({
  name: 'E',
  initial,
  current,
  largest,
  conserved: true,
});

describe('shownDrift: relative where I0 sets a scale, absolute where it does not', () => {
  it('keeps the engine’s relative drift when I0 is of the run’s size', () => {
    expect(shownDrift(reading(2, 1e-9, 3e-9), 2, false)).toEqual({ absolute: false, current: 1e-9, largest: 3e-9 });
  });

  it('shows the engine’s absolute drift as it is when I0 is 0', () => {
    // The engine could not divide by 0: its figure is I − I0 already.
    expect(shownDrift(reading(0, 24, 24), 24, false)).toEqual({ absolute: true, current: 24, largest: 24 });
  });

  it('turns a relative drift from a near-0 I0 into I − I0', () => {
    // I0 = 1e-12 J from round-off, the energy now 5 J: relative 5e12 means nothing; absolute 5 J does.
    const shown = shownDrift(reading(-1e-12, 5e12, 5e12), 5, false);
    expect(shown.absolute).toBe(true);
    expect(shown.current).toBeCloseTo(5, 12);
    expect(shown.largest).toBeCloseTo(5, 12);
  });

  it('is absolute where the model says so, even from a large I0 (a mean temperature in °C)', () => {
    const shown = shownDrift(reading(0.775, 24, 24), 100, true);
    expect(shown).toEqual({ absolute: true, current: 24 * 0.775, largest: 24 * 0.775 });
  });

  it('is absolute at I0 = 0 even before the run has a scale', () =>
    expect(shownDrift(reading(0, 0, 0), 0, false).absolute).toBe(true));
});
