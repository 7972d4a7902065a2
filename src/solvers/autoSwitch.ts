import type { ExplicitRungeKutta } from './explicitRungeKutta';
import type { Rosenbrock } from './rosenbrock';
import type { Stepper } from './stepper';

/** Where `auto` left its explicit method, and why. */
export interface MethodSwitch {
  readonly t: number;
  /** The explicit step's h·|λ| when the problem proved stiff, and that method's stability limit. */
  readonly hLambda: number;
  readonly limit: number;
}

/**
 * The `auto` method, as LSODA is: it starts explicit, cheap while the problem is not stiff, and
 * takes the implicit method from the step after the explicit one's stiffness test fires, for the
 * rest of the run. The switch is kept in `switched` for the engine to report as an event.
 * Counters are the two methods' together.
 */
export class AutoSwitching implements Stepper {
  private active: Stepper;
  switched: MethodSwitch | null = null;

  private implicitStepper: Rosenbrock | null = null;
  /** Why the implicit method could not take over (a system too large for it), if it could not. */
  private refused: string | null = null;

  constructor(
    private readonly explicit: ExplicitRungeKutta,
    /** Made at the first switch: a system that never turns stiff never builds its Jacobian storage. */
    private readonly makeImplicit: () => Rosenbrock,
  ) {
    this.active = explicit;
  }

  private get implicit(): Rosenbrock | null {
    return this.implicitStepper;
  }

  get n(): number {
    return this.active.n;
  }
  get t(): number {
    return this.active.t;
  }
  get tOld(): number {
    return this.active.tOld;
  }
  get y(): Float64Array {
    return this.active.y;
  }
  get yOld(): Float64Array {
    return this.active.yOld;
  }
  get hLast(): number {
    return this.active.hLast;
  }
  get failure(): string | null {
    return this.refused ?? this.active.failure;
  }
  get steps(): number {
    return this.explicit.steps + this.usedImplicit(this.implicit?.steps);
  }
  get rejected(): number {
    return this.explicit.rejected + this.usedImplicit(this.implicit?.rejected);
  }
  get evaluations(): number {
    return this.explicit.evaluations + this.usedImplicit(this.implicit?.evaluations);
  }
  get jacobians(): number {
    return this.usedImplicit(this.implicit?.jacobians);
  }
  get factorizations(): number {
    return this.usedImplicit(this.implicit?.factorizations);
  }
  get slopeAtStart(): Float64Array {
    return this.active.slopeAtStart;
  }
  get slopeAtEnd(): Float64Array {
    return this.active.slopeAtEnd;
  }

  /** The implicit method's count, once it has taken over in this run. */
  private usedImplicit(count: number | undefined): number {
    return this.switched ? (count ?? 0) : 0;
  }

  reset(t0: number, y0: Float64Array): void {
    this.switched = null;
    this.refused = null;
    this.active = this.explicit;
    this.explicit.reset(t0, y0);
  }

  restart(t: number, y: Float64Array): void {
    this.active.restart(t, y);
  }

  step(tBound: number): boolean {
    if (this.refused) return false;
    const explicit = this.explicit;
    if (!this.switched && explicit.stiffAt !== null) {
      let implicit: Rosenbrock;
      try {
        implicit = this.implicitStepper ??= this.makeImplicit();
      } catch (error) {
        this.refused = `the problem turned stiff at t = ${Number(explicit.t.toPrecision(6))} s, and the implicit method cannot take it over: ${error instanceof Error ? error.message : String(error)}`;
        return false;
      }
      this.switched = { t: explicit.t, ...explicit.stabilityUse };
      implicit.reset(explicit.t, explicit.y);
      this.active = implicit;
    }
    return this.active.step(tBound);
  }

  denseAt(time: number, out: Float64Array): void {
    this.active.denseAt(time, out);
  }

  denseAtOffset(offset: number, out: Float64Array): void {
    this.active.denseAtOffset(offset, out);
  }
}
