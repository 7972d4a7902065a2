/**
 * What both drivers share to keep their promise that a run finishes with every number finite or
 * stops and says why: a fast finiteness check, the last values that were all finite (where a run
 * that breaks down stops, so its last row and its message agree), and the wording of the message.
 */

/**
 * Every value finite: 0·x is 0 for finite x and NaN otherwise, so a sum tells. Four sums break
 * the chain of dependent additions: on a field it runs once a step, at a few per cent of an explicit step.
 */
export function allFinite(values: Float64Array): boolean {
  let s0 = 0;
  let s1 = 0;
  let s2 = 0;
  let s3 = 0;
  const whole = values.length - (values.length & 3);
  let i = 0;
  for (; i < whole; i += 4) {
    s0 += values[i]! * 0;
    s1 += values[i + 1]! * 0;
    s2 += values[i + 2]! * 0;
    s3 += values[i + 3]! * 0;
  }
  for (; i < values.length; i++) s0 += values[i]! * 0;
  return s0 + s1 + s2 + s3 === 0;
}

/** The index of the first non-finite value, or -1. */
export function firstNonFinite(values: Float64Array): number {
  for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i]!)) return i;
  return -1;
}

/** A time as messages print it: twelve significant digits, so it reads as the row at that time does. */
export function formatTime(t: number): string {
  return String(Number(t.toPrecision(12)));
}

/** How a failed run's message ends: where it stopped, which is where its last row is. */
export function stoppedAt(t: number, unit = 's'): string {
  return `the run stopped at t = ${formatTime(t)} ${unit}, the last time every value was finite`;
}

/**
 * The latest reported time at which the state and the observables were all finite, and their
 * values (and the modes) there. A run that breaks down goes back to these, so what it reports as
 * its end is a state it really had. Until something is kept they are NaN: a run that is not
 * finite at its start has no finite values to show.
 */
export class LastFinite {
  t = 0;
  readonly state: Float64Array;
  readonly observables: Float64Array;
  readonly modes: Int32Array;

  constructor(stateSize: number, observableCount: number, modeCount: number) {
    this.state = new Float64Array(stateSize).fill(Number.NaN);
    this.observables = new Float64Array(observableCount).fill(Number.NaN);
    this.modes = new Int32Array(modeCount);
  }

  /** Keeps these values, checked finite by the caller (a field keeps no state: it cannot go back). */
  keep(t: number, observables: Float64Array, state?: Float64Array, modes?: Int32Array): void {
    this.t = t;
    this.observables.set(observables);
    if (state) this.state.set(state);
    if (modes) this.modes.set(modes);
  }
}
