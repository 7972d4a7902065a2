import { LuFactorization } from '../../solvers/linalg';
import type { GridParams } from './model';
import { sin, cos } from '../../core/libm';

/**
 * The machines and lines of a grid: machine i (1-based) is a generator (M1, D1, P1) when odd and a
 * load (M2, D2, P2) when even; two machines share the one line a12, more are joined by lines of
 * equal capacity a on a ring, a star around machine 1, or all pairs.
 */

export interface Network {
  readonly n: number;
  readonly inertia: Float64Array;
  readonly damping: Float64Array;
  readonly power: Float64Array;
  /** Lines as index pairs (0-based) with their capacities. */
  readonly from: Int32Array;
  readonly to: Int32Array;
  readonly capacity: Float64Array;
}

export function networkOf(p: GridParams): Network {
  const { n } = p;
  const inertia = new Float64Array(n);
  const damping = new Float64Array(n);
  const power = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const generator = i % 2 === 0;
    inertia[i] = generator ? p.M1 : p.M2;
    damping[i] = generator ? p.D1 : p.D2;
    power[i] = generator ? p.P1 : p.P2;
  }
  const lines: [number, number][] = [];
  if (n === 2) lines.push([0, 1]);
  else if (p.topology === 'ring') for (let i = 0; i < n; i++) lines.push([i, (i + 1) % n]);
  else if (p.topology === 'star') for (let i = 1; i < n; i++) lines.push([0, i]);
  else for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) lines.push([i, j]);
  const a = n === 2 ? p.a12 : p.a;
  return {
    n,
    inertia,
    damping,
    power,
    from: Int32Array.from(lines, ([i]) => i),
    to: Int32Array.from(lines, ([, j]) => j),
    capacity: new Float64Array(lines.length).fill(a),
  };
}

/** Writes the power each machine sends into the lines, Σj aij sin(δi − δj) × factor, into out. */
export function linePower(network: Network, delta: Float64Array, factor: number, out: Float64Array): void {
  out.fill(0, 0, network.n);
  for (let l = 0; l < network.from.length; l++) {
    const i = network.from[l]!;
    const j = network.to[l]!;
    const flow = factor * network.capacity[l]! * sin(delta[i]! - delta[j]!);
    out[i]! += flow;
    out[j]! -= flow;
  }
}

/** Σ over lines of aij (1 − cos(δi − δj)) × factor: the lines' potential energy. */
export function lineEnergy(network: Network, delta: Float64Array, factor: number): number {
  let energy = 0;
  for (let l = 0; l < network.from.length; l++)
    energy += factor * network.capacity[l]! * (1 - cos(delta[network.from[l]!]! - delta[network.to[l]!]!));
  return energy;
}

export interface OperatingPoint {
  readonly delta: Float64Array;
  /** Every machine's frequency deviation in the steady state (the common frequency Ω). */
  readonly frequency: number;
  /** False when the powers admit no synchronous state: the machines then start at δ = 0 and slip. */
  readonly synchronous: boolean;
}

/**
 * The synchronous steady state the grid starts from. With damping the common frequency is
 * Ω = ΣP/ΣD and each machine sends Pi − Di Ω into the lines; without damping all accelerate at
 * ΣP/ΣM and each sends Pi − Mi ΣP/ΣM. The angles then solve the power flow
 * Σj aij sin(δi − δj) = Qi by Newton's method from δ = 0, with δ1 = 0 as the reference, and are
 * shifted to a zero mean.
 */
export function operatingPoint(network: Network): OperatingPoint {
  const { n, damping, inertia, power } = network;
  const sum = (values: Float64Array) => values.reduce((s, x) => s + x, 0);
  const totalPower = sum(power);
  const damped = sum(damping) > 0;
  const weights = damped ? damping : inertia;
  const share = totalPower / sum(weights);
  const injection = power.map((value, i) => value - weights[i]! * share);
  const delta = new Float64Array(n);
  const flow = new Float64Array(n);
  const jacobian = new Float64Array((n - 1) * (n - 1));
  const residual = new Float64Array(n - 1);
  const lu = new LuFactorization(n - 1);
  let synchronous = false;
  for (let iteration = 0; iteration < 50; iteration++) {
    linePower(network, delta, 1, flow);
    let size = 0;
    for (let i = 1; i < n; i++) {
      residual[i - 1] = injection[i]! - flow[i]!;
      size = Math.max(size, Math.abs(residual[i - 1]!));
    }
    if (size < 1e-13 * Math.max(1, ...injection.map(Math.abs))) {
      synchronous = true;
      break;
    }
    jacobian.fill(0);
    for (let l = 0; l < network.from.length; l++) {
      const i = network.from[l]!;
      const j = network.to[l]!;
      const slope = network.capacity[l]! * cos(delta[i]! - delta[j]!);
      // ∂flow_i/∂δi = +slope, ∂flow_i/∂δj = −slope (and the same for j); row and column 0 are δ1, fixed.
      if (i > 0) jacobian[(i - 1) * (n - 1) + (i - 1)]! += slope;
      if (j > 0) jacobian[(j - 1) * (n - 1) + (j - 1)]! += slope;
      if (i > 0 && j > 0) {
        jacobian[(i - 1) * (n - 1) + (j - 1)]! -= slope;
        jacobian[(j - 1) * (n - 1) + (i - 1)]! -= slope;
      }
    }
    if (!lu.factor(jacobian)) break;
    lu.solve(residual);
    for (let i = 1; i < n; i++) delta[i]! += residual[i - 1]!;
  }
  // Only the branch where every line carries less than its capacity at an angle below π/2 is stable.
  for (let l = 0; l < network.from.length && synchronous; l++)
    if (cos(delta[network.from[l]!]! - delta[network.to[l]!]!) <= 0) synchronous = false;
  if (!synchronous) delta.fill(0);
  const mean = sum(delta) / n;
  for (let i = 0; i < n; i++) delta[i]! -= mean;
  return { delta, frequency: synchronous && damped ? share : 0, synchronous };
}
