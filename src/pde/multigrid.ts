import { type Boundaries, GridOperator } from './gridOperator';
import { type SolveResult, SolverWorkspace, conjugateGradient, expired } from './linearSolvers';
import { log } from '../core/libm';

interface Level {
  readonly op: GridOperator;
  readonly x: Float64Array;
  readonly b: Float64Array;
  readonly r: Float64Array;
  /** Whether this level is half the next-finer one in x (else the same nodes), likewise y. */
  readonly coarsenedX: boolean;
  readonly coarsenedY: boolean;
}

/** A dimension of n nodes halves when n − 1 is even and the coarse grid keeps at least 3 nodes. */
function halves(n: number): boolean {
  return (n - 1) % 2 === 0 && (n - 1) / 2 + 1 >= 3;
}

const PRE_SMOOTHING = 2;
/** Jacobi spectral radius up to which smoothing alone beats V-cycles (Fo ≤ ¼ on a square grid). */
const SMOOTHING_ONLY_RADIUS = 0.5;

/** The Jacobi iteration's spectral radius for M = I − cL: (2cx + 2cy)/(1 + 2cx + 2cy), from above. */
function jacobiRadius(op: GridOperator): number {
  const offDiagonal = 2 * op.cx + 2 * op.cy;
  return offDiagonal / (1 + offDiagonal);
}
const POST_SMOOTHING = 2;

/**
 * Geometric multigrid V-cycles for M = I − c L_h: red–black Gauss–Seidel smoothing, full-weighting
 * restriction (mirrored at the edges, matching the ghost-node rows), bilinear prolongation, the
 * operator rediscretised on each coarser grid with the same boundary kinds, and conjugate
 * gradients on the coarsest. Each dimension halves while it can (2^k + 1 nodes halve all the way
 * down); a dimension that cannot stays, so any grid works, if less well.
 */
export class Multigrid {
  private readonly levels: Level[] = [];
  private readonly coarseWork: SolverWorkspace;
  private readonly fineResidual: Float64Array;
  /** Sweeps the last smoothing-only solve took (the next one's first guess). */
  private lastSweeps = 0;

  constructor(fine: GridOperator) {
    this.fineResidual = new Float64Array(fine.size);
    let op = fine;
    let coarsenedX = false;
    let coarsenedY = false;
    for (;;) {
      this.levels.push({
        op,
        x: new Float64Array(op.size),
        b: new Float64Array(op.size),
        r: new Float64Array(op.size),
        coarsenedX,
        coarsenedY,
      });
      coarsenedX = halves(op.nx);
      coarsenedY = halves(op.ny);
      if ((!coarsenedX && !coarsenedY) || op.size <= 25) break;
      const nx = coarsenedX ? (op.nx - 1) / 2 + 1 : op.nx;
      const ny = coarsenedY ? (op.ny - 1) / 2 + 1 : op.ny;
      const zeroed = homogeneous(op.boundaries);
      op = new GridOperator(nx, ny, coarsenedX ? 2 * op.dx : op.dx, coarsenedY ? 2 * op.dy : op.dy, op.c, zeroed);
    }
    this.coarseWork = new SolverWorkspace(this.levels[this.levels.length - 1]!.op.size);
  }

  /** V-cycles from the given x until the relative residual (GridOperator.rightSideNorm) is at most tol. */
  solve(
    x: Float64Array,
    b: Float64Array,
    tol: number,
    maxCycles: number,
    abortAt = Number.POSITIVE_INFINITY,
  ): SolveResult {
    const fine = this.levels[0]!.op;
    const scale = fine.rightSideNorm(x, b);
    const radius = jacobiRadius(fine);
    if (radius <= SMOOTHING_ONLY_RADIUS) return this.relax(x, b, tol, maxCycles * 8, scale, radius, abortAt);
    let residual = fine.residual(x, b, this.fineResidual) / scale;
    let iterations = 0;
    let aborted = false;
    // A V-cycle costs a few sweeps: the clock is read before each one.
    while (residual > tol && iterations < maxCycles && !(aborted = expired(abortAt, 0))) {
      this.cycle(0, x, b);
      iterations++;
      residual = fine.residual(x, b, this.fineResidual) / scale;
    }
    return { iterations, residual, converged: residual <= tol, aborted };
  }

  /**
   * At small Fourier numbers M is close to I: the smoother alone removes every error component
   * fast, and coarse-grid corrections would only cost. Then the solve is red–black SOR with
   * Young's optimal ω (red–black ordering is consistently ordered), whose contraction ω − 1 says
   * how many sweeps to take before looking at the residual again. `iterations` counts sweeps.
   */
  private relax(
    x: Float64Array,
    b: Float64Array,
    tol: number,
    maxSweeps: number,
    scale: number,
    radius: number,
    abortAt: number,
  ): SolveResult {
    const fine = this.levels[0]!.op;
    const omega = 2 / (1 + Math.sqrt(1 - radius * radius));
    const contraction = Math.max(omega - 1, 1e-3);
    // Successive time steps need about as many sweeps each: take one fewer than last time before
    // the first look at the residual, instead of paying for a residual up front.
    let batch = Math.max(0, this.lastSweeps - 1);
    let sweeps = 0;
    let residual: number;
    let aborted = false;
    for (;;) {
      for (let k = 0; k < batch && sweeps < maxSweeps; k++, sweeps++) fine.sweepRedBlack(x, b, omega);
      residual = fine.residual(x, b, this.fineResidual) / scale;
      if (residual <= tol || sweeps >= maxSweeps || (aborted = expired(abortAt, 0))) break;
      batch = Math.max(1, Math.ceil(log(tol / residual) / log(contraction)));
    }
    this.lastSweeps = sweeps;
    return { iterations: sweeps, residual, converged: residual <= tol, aborted };
  }

  private cycle(depth: number, x: Float64Array, b: Float64Array): void {
    const level = this.levels[depth]!;
    const op = level.op;
    if (depth === this.levels.length - 1) {
      conjugateGradient(op, x, b, 1e-12, 4 * op.size, this.coarseWork);
      return;
    }
    for (let s = 0; s < PRE_SMOOTHING; s++) op.sweepRedBlack(x, b, 1);
    op.residual(x, b, level.r);
    const coarse = this.levels[depth + 1]!;
    restrict(level.r, op, coarse.b, coarse.op, coarse.coarsenedX, coarse.coarsenedY);
    coarse.x.fill(0);
    this.cycle(depth + 1, coarse.x, coarse.b);
    prolongAdd(coarse.x, coarse.op, x, op, coarse.coarsenedX, coarse.coarsenedY);
    for (let s = 0; s < POST_SMOOTHING; s++) op.sweepRedBlack(x, b, 1);
  }
}

/** The same boundary kinds with zero data: coarse grids solve for corrections. */
function homogeneous(boundaries: Boundaries): Boundaries {
  const zero = (edge: Boundaries['left']) => ({ ...edge, temperature: 0, flux: 0, ambient: 0 });
  return {
    left: zero(boundaries.left),
    right: zero(boundaries.right),
    bottom: zero(boundaries.bottom),
    top: zero(boundaries.top),
  };
}

/** Full weighting (¼, ½, ¼ in each halved dimension), mirrored across the edges. */
function restrict(
  fine: Float64Array,
  fineOp: GridOperator,
  coarse: Float64Array,
  coarseOp: GridOperator,
  halvedX: boolean,
  halvedY: boolean,
): void {
  const fnx = fineOp.nx;
  const fny = fineOp.ny;
  const cnx = coarseOp.nx;
  const cny = coarseOp.ny;
  const mirror = (k: number, n: number) => (k < 0 ? -k : k >= n ? 2 * (n - 1) - k : k);
  // Interior coarse nodes of a fully halved grid: the 9-point stencil without any mirroring.
  if (halvedX && halvedY) {
    for (let J = 1; J < cny - 1; J++) {
      const centreRow = 2 * J * fnx;
      for (let I = 1; I < cnx - 1; I++) {
        const p = centreRow + 2 * I;
        coarse[J * cnx + I] =
          0.25 * fine[p]! +
          0.125 * (fine[p - 1]! + fine[p + 1]! + fine[p - fnx]! + fine[p + fnx]!) +
          0.0625 * (fine[p - fnx - 1]! + fine[p - fnx + 1]! + fine[p + fnx - 1]! + fine[p + fnx + 1]!);
      }
    }
  }
  for (let J = 0; J < cny; J++) {
    const j = halvedY ? 2 * J : J;
    const boundaryRow = J === 0 || J === cny - 1;
    for (let I = 0; I < cnx; I++) {
      if (halvedX && halvedY && !boundaryRow && I > 0 && I < cnx - 1) continue;
      const P = J * cnx + I;
      if (coarseOp.fixed[P]) {
        coarse[P] = 0;
        continue;
      }
      const i = halvedX ? 2 * I : I;
      let sum = 0;
      for (let dj = halvedY ? -1 : 0; dj <= (halvedY ? 1 : 0); dj++) {
        const wy = halvedY ? (dj === 0 ? 0.5 : 0.25) : 1;
        const row = mirror(j + dj, fny) * fnx;
        for (let di = halvedX ? -1 : 0; di <= (halvedX ? 1 : 0); di++) {
          const wx = halvedX ? (di === 0 ? 0.5 : 0.25) : 1;
          sum += wx * wy * fine[row + mirror(i + di, fnx)]!;
        }
      }
      coarse[P] = sum;
    }
  }
}

/** Bilinear interpolation of the coarse correction, added to the fine x at free nodes. */
function prolongAdd(
  coarse: Float64Array,
  coarseOp: GridOperator,
  fine: Float64Array,
  fineOp: GridOperator,
  halvedX: boolean,
  halvedY: boolean,
): void {
  const cnx = coarseOp.nx;
  const fnx = fineOp.nx;
  const fny = fineOp.ny;
  if (halvedX && halvedY) {
    // Interior fine rows, by parity; the boundary rows and columns (where fixed nodes are) below.
    for (let j = 1; j < fny - 1; j++) {
      const J = j >> 1;
      const odd = (j & 1) === 1;
      const row = j * fnx;
      const c0 = J * cnx;
      const c1 = c0 + cnx;
      for (let i = 1; i < fnx - 1; i++) {
        const I = i >> 1;
        let value: number;
        if ((i & 1) === 0) value = odd ? 0.5 * (coarse[c0 + I]! + coarse[c1 + I]!) : coarse[c0 + I]!;
        else if (!odd) value = 0.5 * (coarse[c0 + I]! + coarse[c0 + I + 1]!);
        else value = 0.25 * (coarse[c0 + I]! + coarse[c0 + I + 1]! + coarse[c1 + I]! + coarse[c1 + I + 1]!);
        fine[row + i] = fine[row + i]! + value;
      }
    }
  }
  for (let j = 0; j < fny; j++) {
    const boundaryRow = j === 0 || j === fny - 1;
    const J0 = halvedY ? j >> 1 : j;
    const oddY = halvedY && (j & 1) === 1;
    for (let i = 0; i < fnx; i++) {
      if (halvedX && halvedY && !boundaryRow && i > 0 && i < fnx - 1) continue;
      const p = j * fnx + i;
      if (fineOp.fixed[p]) continue;
      const I0 = halvedX ? i >> 1 : i;
      const oddX = halvedX && (i & 1) === 1;
      const a = coarse[J0 * cnx + I0]!;
      let value: number;
      if (!oddX && !oddY) value = a;
      else if (oddX && !oddY) value = 0.5 * (a + coarse[J0 * cnx + I0 + 1]!);
      else if (!oddX && oddY) value = 0.5 * (a + coarse[(J0 + 1) * cnx + I0]!);
      else
        value =
          0.25 * (a + coarse[J0 * cnx + I0 + 1]! + coarse[(J0 + 1) * cnx + I0]! + coarse[(J0 + 1) * cnx + I0 + 1]!);
      fine[p] = fine[p]! + value;
    }
  }
}
