import type { GridOperator } from './gridOperator';

export interface SolveResult {
  readonly iterations: number;
  /** Final ‖b − M x‖ relative to the right side with the boundary values in it (GridOperator.rightSideNorm). */
  readonly residual: number;
  readonly converged: boolean;
  /** The solve gave up at its `abortAt` time before it converged: x is a partial iterate, not an answer. */
  readonly aborted: boolean;
}

/**
 * Whether a solve should give up at iteration `iterations`: past `abortAt` (a performance.now()
 * time; Infinity: never). The clock is read every 8 iterations, each of which costs a grid sweep.
 */
export function expired(abortAt: number, iterations: number): boolean {
  return abortAt !== Number.POSITIVE_INFINITY && (iterations & 7) === 0 && performance.now() > abortAt;
}

export type SolverName = 'jacobi' | 'gauss-seidel' | 'sor' | 'cg' | 'multigrid';

/** Work arrays for the iterative solvers, allocated once for a grid. */
export class SolverWorkspace {
  readonly r: Float64Array;
  readonly p: Float64Array;
  readonly q: Float64Array;
  readonly diagonal: Float64Array;
  constructor(size: number) {
    this.r = new Float64Array(size);
    this.p = new Float64Array(size);
    this.q = new Float64Array(size);
    this.diagonal = new Float64Array(size);
  }
}

function scaleOf(op: GridOperator, x: Float64Array, b: Float64Array): number {
  return op.rightSideNorm(x, b);
}

/** Jacobi: x ← x + D⁻¹(b − M x). Converges slowly; here for teaching and comparison. */
export function jacobi(
  op: GridOperator,
  x: Float64Array,
  b: Float64Array,
  tol: number,
  maxIterations: number,
  work: SolverWorkspace,
  abortAt = Number.POSITIVE_INFINITY,
): SolveResult {
  const { r, diagonal } = work;
  op.diagonalEntries(diagonal);
  // r holds b − M x of the current x: each sweep is x ← x + D⁻¹ r, then r is renewed with the residual.
  const sweep = () => {
    for (let p = 0; p < op.size; p++) x[p] = x[p]! + r[p]! / diagonal[p]!;
  };
  return iterate(op, x, b, tol, maxIterations, r, abortAt, sweep);
}

/**
 * Sweeps x until its relative residual is at most tol, maxIterations sweeps are done or abortAt
 * passes: the loop of the stationary methods. `r` receives b − M x after every sweep.
 */
function iterate(
  op: GridOperator,
  x: Float64Array,
  b: Float64Array,
  tol: number,
  maxIterations: number,
  r: Float64Array,
  abortAt: number,
  sweep: () => void,
): SolveResult {
  const scale = scaleOf(op, x, b);
  let residual = op.residual(x, b, r) / scale;
  let iterations = 0;
  let aborted = false;
  while (residual > tol && iterations < maxIterations && !(aborted = expired(abortAt, iterations))) {
    sweep();
    iterations++;
    residual = op.residual(x, b, r) / scale;
  }
  return { iterations, residual, converged: residual <= tol, aborted };
}

/**
 * Gauss–Seidel (ω = 1) or successive over-relaxation, in red–black order: the same convergence
 * theory as the lexicographic sweep (the ordering is consistent, Young's optimal ω holds), but the
 * updates of one colour do not wait on each other, which makes a sweep several times faster.
 */
export function successiveOverRelaxation(
  op: GridOperator,
  x: Float64Array,
  b: Float64Array,
  omega: number,
  tol: number,
  maxIterations: number,
  work: SolverWorkspace,
  abortAt = Number.POSITIVE_INFINITY,
): SolveResult {
  return iterate(op, x, b, tol, maxIterations, work.r, abortAt, () => op.sweepRedBlack(x, b, omega));
}

/**
 * Conjugate gradients in the trapezoid-weighted inner product ⟨u, v⟩ = Σ W u v, in which M is
 * self-adjoint and positive definite. Unpreconditioned; directions vanish at fixed nodes.
 */
export function conjugateGradient(
  op: GridOperator,
  x: Float64Array,
  b: Float64Array,
  tol: number,
  maxIterations: number,
  work: SolverWorkspace,
  abortAt = Number.POSITIVE_INFINITY,
): SolveResult {
  const { r, p, q } = work;
  const w = op.weight;
  const n = op.size;
  const scale = scaleOf(op, x, b);
  let iterations = 0;
  let aborted = false;
  let residual = op.residual(x, b, r) / scale;
  // The recurrence's residual drifts from the true one; when it claims convergence the true
  // residual decides, and CG restarts from it if that is not yet good enough.
  for (let restart = 0; restart < 10 && residual > tol && iterations < maxIterations && !aborted; restart++) {
    let rr = 0;
    for (let k = 0; k < n; k++) {
      p[k] = r[k]!;
      rr += w[k]! * r[k]! * r[k]!;
    }
    let norm = residual * scale;
    while (norm / scale > tol && iterations < maxIterations && !(aborted = expired(abortAt, iterations))) {
      op.apply(p, q);
      let pq = 0;
      for (let k = 0; k < n; k++) pq += w[k]! * p[k]! * q[k]!;
      if (!(pq > 0)) break;
      const alpha = rr / pq;
      let rrNext = 0;
      let sum = 0;
      for (let k = 0; k < n; k++) {
        x[k] = x[k]! + alpha * p[k]!;
        const value = r[k]! - alpha * q[k]!;
        r[k] = value;
        rrNext += w[k]! * value * value;
        sum += value * value;
      }
      norm = Math.sqrt(sum);
      const beta = rrNext / rr;
      rr = rrNext;
      for (let k = 0; k < n; k++) p[k] = r[k]! + beta * p[k]!;
      iterations++;
    }
    residual = op.residual(x, b, r) / scale;
  }
  return { iterations, residual, converged: residual <= tol, aborted: aborted && residual > tol };
}
