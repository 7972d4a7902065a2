import { type InvariantDrift, type ModelInfo, type ParamValues, observableNamesOf } from '../core/model';

type Drift = { -readonly [K in keyof InvariantDrift]: InvariantDrift[K] };

/**
 * The drift of a model's invariants from their values at a baseline (the start of the run, or a
 * state changed on purpose), measured wherever the observables are: one place for the ODE engine
 * and the field driver, so both report drift the same way.
 */
export class InvariantTracker {
  readonly entries: readonly InvariantDrift[];
  private readonly drifts: Drift[];
  /** Where each invariant sits among the observables. */
  private readonly index: Int32Array;

  constructor(model: Pick<ModelInfo, 'invariants' | 'observableNames' | 'observableNamesFor'>, params: ParamValues) {
    const names = observableNamesOf(model, params);
    this.index = Int32Array.from(model.invariants.map((inv) => names.indexOf(inv.observable)));
    this.drifts = model.invariants.map((inv) => ({
      name: inv.observable,
      initial: 0,
      current: 0,
      largest: 0,
      conserved: inv.conservedWhen ? inv.conservedWhen(params) : true,
    }));
    this.entries = this.drifts;
  }

  /** Measures from these observables on. */
  rebase(observables: Float64Array): void {
    for (let i = 0; i < this.drifts.length; i++) {
      const entry = this.drifts[i]!;
      entry.initial = observables[this.index[i]!]!;
      entry.current = 0;
      entry.largest = 0;
    }
  }

  /**
   * The relative drift (I − I0)/|I0| at these observables, and the largest so far. Absolute where
   * I0 is too small to divide by: at I0 = 0, and where the quotient overflows (I0 = 5e-324).
   */
  update(observables: Float64Array): void {
    for (let i = 0; i < this.drifts.length; i++) {
      const entry = this.drifts[i]!;
      const value = observables[this.index[i]!]!;
      const relative = (value - entry.initial) / Math.abs(entry.initial);
      const drift = Number.isFinite(relative) ? relative : value - entry.initial;
      entry.current = drift;
      if (Math.abs(drift) > entry.largest) entry.largest = Math.abs(drift);
    }
  }
}
