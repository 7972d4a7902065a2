import type { ParamSpec } from '../core/model';

/**
 * How a parameter's slider positions map to its values. The slider runs over the whole numbers
 * 0 … `positions`; `fromPosition` gives a value the parameter accepts (inside its range, whole for
 * an integer), and `toPosition` the position that shows a value (the nearest one, for a typed value
 * the slider cannot hit exactly). For every position p, `fromPosition(toPosition(fromPosition(p)))`
 * is `fromPosition(p)`: a value the slider gave is shown where it was picked.
 */
export interface SliderScale {
  readonly positions: number;
  toPosition(value: number): number;
  fromPosition(position: number): number;
}

/** A linear slider has about this many positions, or fewer: a step of 1, 2 or 5 times a power of ten. */
const LINEAR_POSITIONS = 1000;

/**
 * A log slider steps through three significant digits, 1.00, 1.01, … 9.99, in every decade: each
 * decade takes the same length of the track, and the values it gives are as short as they can be
 * (2.29 s, not 2.2908 s), so a link stays readable and a value from a text (a preset, an exercise's
 * 1.29 s) is on the track exactly.
 */
const STEPS_PER_DECADE = 900;
/** Grid steps per unit of the mantissa: 1.00 to 1.01 is one step. */
const STEPS_PER_UNIT = 100;

/** The slider a parameter has, or null: a choice or text, or a number that asks for its field alone (`slider: false`). */
export function sliderScale(spec: ParamSpec): SliderScale | null {
  if ((spec.kind !== 'number' && spec.kind !== 'integer') || spec.slider === false) return null;
  const { min = 0, max = 1 } = spec;
  const clamp = (value: number) => Math.min(max, Math.max(min, value));
  const settle = spec.kind === 'integer' ? (value: number) => clamp(Math.round(value)) : clamp;
  if (spec.scale !== 'log') return linearScale(spec, min, max, settle);
  if (min > 0) return magnitudeScale(min, max, settle);
  return withZero(spec, min, max, settle);
}

/**
 * Positions on the multiples of a round step (0.005 rad, 0.02 V, 1 °C), so that the values a reader
 * types (0.1, 2.5, 20) are on the track; the range's ends, where they are not multiples, are the
 * first and last positions.
 */
function linearScale(spec: ParamSpec, min: number, max: number, settle: (value: number) => number): SliderScale {
  const { digits, exponent } = roundStep((max - min) / LINEAR_POSITIONS, spec.kind === 'integer');
  const step = Number(`${digits}e${exponent}`);
  const first = Math.ceil(min / step - 1e-9);
  const last = Math.floor(max / step + 1e-9);
  // A position for each end that is not a multiple of the step.
  const below = Number(`${first * digits}e${exponent}`) > min ? 1 : 0;
  const positions = below + (last - first) + (Number(`${last * digits}e${exponent}`) < max ? 1 : 0);
  return {
    positions,
    toPosition: (value) =>
      value <= min
        ? 0
        : value >= max
          ? positions
          : Math.min(positions, Math.max(0, Math.round(value / step) - first + below)),
    fromPosition(position) {
      const multiple = first + position - below;
      if (position <= 0 && below === 1) return min;
      if (multiple > last || position >= positions) return max;
      return settle(Number(`${multiple * digits}e${exponent}`));
    },
  };
}

/** The largest step of 1, 2 or 5 times a power of ten that is at most `most` (at least 1 for an integer). */
function roundStep(most: number, whole: boolean): { digits: number; exponent: number } {
  if (whole && most <= 1) return { digits: 1, exponent: 0 };
  const exponent = Math.floor(Math.log10(most));
  const digits = [5, 2, 1].find((d) => Number(`${d}e${exponent}`) <= most) ?? 1;
  return { digits, exponent };
}

/**
 * Where a positive value sits on the three-digit grid, as a real number: 900 a decade, the
 * mantissa's hundredths within it. Whole numbers are the grid's values.
 */
function gridIndex(value: number): number {
  let decade = Math.floor(Math.log10(value));
  // log10 rounds: make sure 10^decade ≤ value < 10^(decade + 1).
  if (10 ** decade > value) decade--;
  else if (10 ** (decade + 1) <= value) decade++;
  return decade * STEPS_PER_DECADE + (value / 10 ** decade - 1) * STEPS_PER_UNIT;
}

/** The grid's value at a whole index: three significant digits, read from their decimal form so that 2.29 is 2.29. */
function gridValue(index: number): number {
  const decade = Math.floor(index / STEPS_PER_DECADE);
  const digits = STEPS_PER_UNIT + (index - decade * STEPS_PER_DECADE);
  return Number(`${digits}e${decade - 2}`);
}

/**
 * Log positions over magnitudes from `low` to `high` (both > 0): position 0 is `low`, the last one
 * `high`, and those between are the grid's values.
 */
function magnitudeScale(low: number, high: number, settle: (value: number) => number): SliderScale {
  const first = Math.floor(gridIndex(low) + 1e-9);
  const positions = Math.max(1, Math.ceil(gridIndex(high) - 1e-9) - first);
  return {
    positions,
    toPosition: (value) =>
      value <= low ? 0 : value >= high ? positions : Math.min(positions, Math.round(gridIndex(value) - first)),
    fromPosition: (position) =>
      settle(position <= 0 ? low : position >= positions ? high : gridValue(first + position)),
  };
}

/**
 * A log slider over a range that holds 0 (a step whose 0 means "automatic", a flux of either sign):
 * the magnitudes from `logFloor` up, mirrored below 0 when the range goes negative, with one
 * position for 0 itself between the two sides.
 */
function withZero(spec: ParamSpec, min: number, max: number, settle: (value: number) => number): SliderScale {
  const floor = spec.logFloor;
  if (floor === undefined || !(floor > 0) || floor >= max || (min < 0 && floor >= -min))
    throw new Error(
      `${spec.name}: a log slider over a range that holds 0 needs a logFloor between 0 and the range's ends`,
    );
  const positive = magnitudeScale(floor, max, settle);
  const negative = min < 0 ? magnitudeScale(floor, -min, (value) => value) : null;
  // Positions 0 … below − 1 are the negative side (position 0 is min), then 0, then the positive side.
  const below = negative ? negative.positions + 1 : 0;
  return {
    positions: below + 1 + positive.positions,
    toPosition(value) {
      if (value > 0) return value < floor / 2 ? below : below + 1 + positive.toPosition(value);
      if (value === 0 || !negative || -value < floor / 2) return below;
      return below - 1 - negative.toPosition(-value);
    },
    fromPosition(position) {
      if (position > below) return positive.fromPosition(position - below - 1);
      if (position === below || !negative) return settle(0);
      return settle(-negative.fromPosition(below - 1 - position));
    },
  };
}
