import { type FieldSystem, type Interaction, STEP_ABORTED } from '../../core/model';
import { type Boundaries, EDGES, type EdgeName, GridOperator } from '../../pde/gridOperator';
import {
  type SolveResult,
  type SolverName,
  SolverWorkspace,
  conjugateGradient,
  jacobi,
  successiveOverRelaxation,
} from '../../pde/linearSolvers';
import { Multigrid } from '../../pde/multigrid';
import { sin, hypot } from '../../core/libm';

export type Scheme = 'explicit' | 'implicit' | 'crank-nicolson';
export type InitialShape = 'uniform' | 'sine' | 'hot-spot';

export interface PlateSettings {
  readonly nx: number;
  readonly ny: number;
  readonly Lx: number;
  readonly Ly: number;
  readonly alpha: number;
  readonly conductivity: number;
  readonly scheme: Scheme;
  readonly solver: SolverName;
  readonly sorOmega: number;
  readonly tol: number;
  /** Time step; 0 means the explicit stability limit. */
  readonly dt: number;
  readonly T0: number;
  readonly initial: InitialShape;
  readonly boundaries: Boundaries;
}

/** The explicit scheme is stable for Fo ≤ 1/4, Fo = αΔt(1/Δx² + 1/Δy²)/2 (αΔt/Δx² on a square grid). */
export const FOURIER_LIMIT = 0.25;

export function gridSpacing(s: Pick<PlateSettings, 'nx' | 'ny' | 'Lx' | 'Ly'>): { dx: number; dy: number } {
  return { dx: s.Lx / (s.nx - 1), dy: s.Ly / (s.ny - 1) };
}

export function explicitLimit(s: Pick<PlateSettings, 'nx' | 'ny' | 'Lx' | 'Ly' | 'alpha'>): number {
  const { dx, dy } = gridSpacing(s);
  return 1 / (2 * s.alpha * (1 / (dx * dx) + 1 / (dy * dy)));
}

/**
 * A step below which the explicit scheme is stable with the Robin edges too: a Robin row of L_h
 * gains 2β/Δ on its diagonal, and by Gershgorin's bound the largest eigenvalue of −L_h is at most
 * 4/Δx² + 4/Δy² plus 2β/Δ for each Robin edge through a node, so forward Euler is stable for
 * Δt ≤ 2/(α·bound). A sufficient limit, not the exact one; without Robin edges it is `explicitLimit`.
 */
export function explicitLimitWithEdges(
  s: Pick<PlateSettings, 'nx' | 'ny' | 'Lx' | 'Ly' | 'alpha' | 'boundaries'>,
): number {
  const { dx, dy } = gridSpacing(s);
  const robin = (edge: EdgeName) => (s.boundaries[edge].kind === 'robin' ? s.boundaries[edge].beta : 0);
  const bound =
    4 / (dx * dx) +
    4 / (dy * dy) +
    (2 * Math.max(robin('left'), robin('right'))) / dx +
    (2 * Math.max(robin('bottom'), robin('top'))) / dy;
  return 2 / (s.alpha * bound);
}

export function fourierNumber(s: Pick<PlateSettings, 'nx' | 'ny' | 'Lx' | 'Ly' | 'alpha'>, dt: number): number {
  const { dx, dy } = gridSpacing(s);
  return (s.alpha * dt * (1 / (dx * dx) + 1 / (dy * dy))) / 2;
}

/** The operators of one step size: M⁺ = I − θΔtαL on the left, I + (1 − θ)ΔtαL on the right, and the forcing. */
class StepKit {
  readonly rhsOperator: GridOperator;
  readonly lhs: GridOperator | null;
  readonly multigrid: Multigrid | null;
  readonly forcing: Float64Array;
  hasForcing = false;

  constructor(
    readonly settings: PlateSettings,
    readonly dt: number,
    private readonly boundaryTerms: Float64Array,
    source: Float64Array,
  ) {
    const { nx, ny, alpha, boundaries } = settings;
    const { dx, dy } = gridSpacing(settings);
    const theta = settings.scheme === 'explicit' ? 0 : settings.scheme === 'implicit' ? 1 : 0.5;
    this.rhsOperator = new GridOperator(nx, ny, dx, dy, -(1 - theta) * dt * alpha, boundaries);
    this.lhs = theta > 0 ? new GridOperator(nx, ny, dx, dy, theta * dt * alpha, boundaries) : null;
    this.multigrid = this.lhs && settings.solver === 'multigrid' ? new Multigrid(this.lhs) : null;
    this.forcing = new Float64Array(nx * ny);
    this.updateForcing(source);
  }

  /** Δt(α g + α q/k) at the free nodes. */
  updateForcing(source: Float64Array): void {
    const { alpha, conductivity } = this.settings;
    const fixed = this.rhsOperator.fixed;
    this.hasForcing = false;
    for (let p = 0; p < this.forcing.length; p++) {
      const value = fixed[p] ? 0 : this.dt * alpha * (this.boundaryTerms[p]! + source[p]! / conductivity);
      this.forcing[p] = value;
      if (value !== 0) this.hasForcing = true;
    }
  }
}

const MAX_SWEEPS = 20000;
const MAX_CYCLES = 100;
const EXPLICIT_STEP: SolveResult = Object.freeze({ iterations: 0, residual: 0, converged: true, aborted: false });

/**
 * 2-D transient conduction, ∂T/∂t = α∇²T + q/(ρ c_p), by the θ-method on the node grid:
 *   (I − θΔtα L) T⁺ = (I + (1 − θ)Δtα L) T + Δt(α g + α q/k),
 * θ = 0 explicit (forward Euler), 1 implicit (backward Euler), ½ Crank–Nicolson; g is the constant
 * part of the boundary rows and ρ c_p = k/α. Implicit steps are solved by the chosen iterative
 * solver, warm-started from the last field, to a relative residual `tol`.
 */
export class HeatPlate implements FieldSystem {
  state: Float64Array;
  readonly dt: number;
  readonly fourier: number;
  /** The solver's iterations and residual describe a step, not an instant. */
  readonly stepObservables = ['iterations', 'residual'] as const;

  private totalIterations = 0;
  private next: Float64Array;
  /** Two steps back, for the implicit schemes' extrapolated warm start. */
  private older: Float64Array;
  private readonly rhs: Float64Array;
  private readonly source: Float64Array;
  private readonly boundaryTerms: Float64Array;
  private readonly kit: StepKit;
  /** A shorter last step that lands on tEnd, built when needed. */
  private finalKit: StepKit | null = null;
  private readonly rhsOperator: GridOperator;
  private readonly workspace: SolverWorkspace;
  private lastSolve: SolveResult = EXPLICIT_STEP;
  private readonly blowUpBound: number;
  /** The explicit step is above its limit (by Fo, or by the Robin edges'): watch for the blow-up. */
  private readonly guarded: boolean;
  /** How many whole steps back `next` and `older` hold valid fields (0–2), for the warm start. */
  private history = 0;

  constructor(private readonly settings: PlateSettings) {
    const { nx, ny } = settings;
    const { dx, dy } = gridSpacing(settings);
    const size = nx * ny;
    // dt = 0: the largest step the explicit scheme is stable at for certain, Robin edges included.
    this.dt = settings.dt > 0 ? settings.dt : explicitLimitWithEdges(settings);
    this.fourier = fourierNumber(settings, this.dt);
    this.state = new Float64Array(size);
    this.next = new Float64Array(size);
    this.older = new Float64Array(size);
    this.rhs = new Float64Array(size);
    this.source = new Float64Array(size);
    this.boundaryTerms = new Float64Array(size);
    this.workspace = new SolverWorkspace(size);
    const b = settings.boundaries;
    new GridOperator(nx, ny, dx, dy, 0, b).boundaryForcing(settings.conductivity, this.boundaryTerms);
    this.kit = new StepKit(settings, this.dt, this.boundaryTerms, this.source);
    this.rhsOperator = this.kit.rhsOperator;
    this.initialise();
    let bound = 1;
    for (let p = 0; p < size; p++) bound = Math.max(bound, Math.abs(this.state[p]!));
    for (const edge of EDGES) bound = Math.max(bound, Math.abs(b[edge].temperature), Math.abs(b[edge].ambient));
    // A stable scheme keeps T near this range; a thousand times beyond it is the instability.
    this.blowUpBound = 1e3 * bound;
    this.guarded = settings.scheme === 'explicit' && this.dt > explicitLimitWithEdges(settings) * (1 + 1e-12);
  }

  counters(): Record<string, number> {
    return { iterations: this.totalIterations };
  }

  /** Paints a disc of temperature or of heat source (W/m³) onto the plate. */
  interact(action: Interaction): boolean {
    const { nx, ny } = this.settings;
    const { dx, dy } = gridSpacing(this.settings);
    const target =
      action.kind === 'paint-source' ? this.source : action.kind === 'paint-temperature' ? this.state : null;
    if (!target) return false;
    const fixed = this.rhsOperator.fixed;
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const p = j * nx + i;
        if (fixed[p] || hypot(i * dx - action.x, j * dy - action.y) > action.radius) continue;
        target[p] = action.value;
      }
    }
    this.history = 0;
    if (target === this.source) {
      this.kit.updateForcing(this.source);
      this.finalKit?.updateForcing(this.source);
    }
    return true;
  }

  extras(options: ReadonlySet<string>): Record<string, unknown> {
    if (!options.has('field')) return {};
    return { field: { nx: this.settings.nx, ny: this.settings.ny, values: Array.from(this.state) } };
  }

  private initialise(): void {
    const { nx, ny, T0, initial, Lx, Ly } = this.settings;
    const { dx, dy } = gridSpacing(this.settings);
    const op = this.rhsOperator;
    const radius = 0.1 * Math.min(Lx, Ly);
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const p = j * nx + i;
        const x = i * dx;
        const y = j * dy;
        if (op.fixed[p]) this.state[p] = op.dirichletValue(i, j);
        else if (initial === 'uniform') this.state[p] = T0;
        else if (initial === 'sine') this.state[p] = T0 * sin((Math.PI * x) / Lx) * sin((Math.PI * y) / Ly);
        else this.state[p] = hypot(x - Lx / 2, y - Ly / 2) <= radius ? T0 : 0;
      }
    }
  }

  /** One θ-step of Δt = dt: the whole step, or the shorter last one onto tEnd. */
  step(t: number, dt: number, abortAt = Number.POSITIVE_INFINITY): string | null | typeof STEP_ABORTED {
    const kit =
      dt === this.dt ? this.kit : (this.finalKit ??= new StepKit(this.settings, dt, this.boundaryTerms, this.source));
    const { state } = this;
    const { forcing } = kit;
    const n = state.length;
    if (!kit.lhs) {
      kit.rhsOperator.apply(state, this.next);
      if (kit.hasForcing) for (let p = 0; p < n; p++) this.next[p] = this.next[p]! + forcing[p]!;
      this.lastSolve = EXPLICIT_STEP;
      const old = this.state;
      this.state = this.next;
      this.next = old;
    } else {
      kit.rhsOperator.apply(state, this.rhs);
      if (kit.hasForcing) for (let p = 0; p < n; p++) this.rhs[p] = this.rhs[p]! + forcing[p]!;
      // Warm start: extrapolate from the last fields (quadratic from three, linear from two), an
      // O(Δt³) guess where the last field alone is O(Δt). The guess goes into the oldest buffer,
      // whose field is no longer needed.
      const previous = this.next;
      const guess = this.older;
      if (this.history >= 2) for (let p = 0; p < n; p++) guess[p] = 3 * (state[p]! - previous[p]!) + guess[p]!;
      else if (this.history === 1) for (let p = 0; p < n; p++) guess[p] = 2 * state[p]! - previous[p]!;
      else guess.set(state);
      const solved = this.solve(kit, guess, this.rhs, abortAt);
      if (solved.aborted) {
        // The state is untouched; the guess overwrote the oldest field, so the next warm start begins afresh.
        this.history = 0;
        return STEP_ABORTED;
      }
      this.lastSolve = solved;
      this.totalIterations += this.lastSolve.iterations;
      this.older = previous;
      this.next = state;
      this.state = guess;
      this.history = kit === this.kit ? Math.min(2, this.history + 1) : 0;
    }
    if (!this.lastSolve.converged)
      return `${this.settings.solver} did not reach the relative residual ${this.settings.tol} at t = ${formatTime(t + dt)} s (it stopped at ${this.lastSolve.residual.toExponential(2)} after ${this.lastSolve.iterations} ${this.settings.solver === 'multigrid' ? 'V-cycles' : 'iterations'}): choose multigrid, or a looser tol`;
    return this.guarded ? this.checkStability(t + dt) : null;
  }

  private solve(kit: StepKit, x: Float64Array, b: Float64Array, abortAt: number): SolveResult {
    const op = kit.lhs!;
    const { solver, tol, sorOmega } = this.settings;
    switch (solver) {
      case 'jacobi':
        return jacobi(op, x, b, tol, MAX_SWEEPS, this.workspace, abortAt);
      case 'gauss-seidel':
        return successiveOverRelaxation(op, x, b, 1, tol, MAX_SWEEPS, this.workspace, abortAt);
      case 'sor':
        return successiveOverRelaxation(op, x, b, sorOmega, tol, MAX_SWEEPS, this.workspace, abortAt);
      case 'cg':
        return conjugateGradient(op, x, b, tol, Math.max(MAX_SWEEPS, 4 * op.size), this.workspace, abortAt);
      case 'multigrid':
        return kit.multigrid!.solve(x, b, tol, MAX_CYCLES, abortAt);
    }
  }

  /** Stops an unstable explicit run while its numbers are still finite, and says why. */
  private checkStability(t: number): string | null {
    let largest = 0;
    for (let p = 0; p < this.state.length; p++) {
      const value = Math.abs(this.state[p]!);
      if (!(value <= largest)) largest = value;
    }
    if (largest <= this.blowUpBound) return null;
    // The last finite field stays on show; the observables say how far it went.
    const reached = `|T| reached ${largest.toExponential(2)} °C at t = ${formatTime(t)} s, so the run stopped. Lower Δt or choose an implicit scheme`;
    return this.fourier > FOURIER_LIMIT
      ? `the explicit scheme is unstable at Fourier number Fo = ${format(this.fourier)} > ${FOURIER_LIMIT} (Δt = ${format(this.dt)} s, limit ${format(explicitLimit(this.settings))} s): ${reached}`
      : `the explicit scheme is unstable at Δt = ${format(this.dt)} s: Fo = ${format(this.fourier)} is within ${FOURIER_LIMIT}, but the Robin edges' film coefficients lower the limit (Δt ≤ ${format(explicitLimitWithEdges(this.settings))} s is stable for certain). ${reached}`;
  }

  /** T_center, T_mean, T_max, and the last step's iterations and residual. */
  observe(_t: number, out: Float64Array): void {
    const { nx, ny } = this.settings;
    const T = this.state;
    const weight = this.rhsOperator.weight;
    let sum = 0;
    let total = 0;
    let largest = Number.NEGATIVE_INFINITY;
    for (let p = 0; p < T.length; p++) {
      sum += weight[p]! * T[p]!;
      total += weight[p]!;
      if (T[p]! > largest) largest = T[p]!;
    }
    // The centre node, or the mean of the two or four nodes around the centre on even grids.
    const i0 = Math.floor((nx - 1) / 2);
    const i1 = Math.ceil((nx - 1) / 2);
    const j0 = Math.floor((ny - 1) / 2);
    const j1 = Math.ceil((ny - 1) / 2);
    const centre = 0.25 * (T[j0 * nx + i0]! + T[j0 * nx + i1]! + T[j1 * nx + i0]! + T[j1 * nx + i1]!);
    out[0] = centre;
    out[1] = sum / total;
    out[2] = largest;
    out[3] = this.lastSolve.iterations;
    out[4] = this.lastSolve.residual;
  }
}

function format(value: number): string {
  return Number(value.toPrecision(4)).toString();
}

/** A time as the run's rows show it, to twelve digits: a message's time must read as its last row's. */
function formatTime(t: number): string {
  return String(Number(t.toPrecision(12)));
}
