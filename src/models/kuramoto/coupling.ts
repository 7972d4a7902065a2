import { atan2, hypot, sin, sinCos } from '../../core/libm';
/**
 * The coupling term of oscillator i, ci = (K/n_links) Σ_j sin(θj − θi), computed in O(N) either way:
 * sin(θj − θi) = sin θj cos θi − cos θj sin θi, so the sum over j needs only the sums of cos θj and
 * sin θj, over everyone (all-to-all: the order parameter) or over a window of 2k neighbours
 * (the ring: a sliding window). Each phase costs one sin and one cos per evaluation.
 */

export type CouplingKind = 'all' | 'ring';

export class Coupling {
  private readonly cosines: Float64Array;
  private readonly sines: Float64Array;

  /**
   * @param n oscillators
   * @param strength K
   * @param neighbours k, for the ring: K/(2k) per link to each of the k nearest on either side
   */
  constructor(
    readonly n: number,
    readonly kind: CouplingKind,
    readonly strength: number,
    readonly neighbours: number,
  ) {
    this.cosines = new Float64Array(n);
    this.sines = new Float64Array(n);
  }

  /** Writes ci for the phases theta[0..n) into out[0..n). Allocates nothing. */
  evaluate(theta: Float64Array, out: Float64Array): void {
    const { n, cosines, sines } = this;
    let sumCos = 0;
    let sumSin = 0;
    for (let i = 0; i < n; i++) {
      sinCos(theta[i]!, sines, cosines, i);
      sumCos += cosines[i]!;
      sumSin += sines[i]!;
    }
    if (this.kind === 'all') {
      // K r sin(ψ − θi) with r e^{iψ} = (sumCos + i sumSin)/N.
      const a = (this.strength * sumSin) / n;
      const b = (this.strength * sumCos) / n;
      for (let i = 0; i < n; i++) out[i] = a * cosines[i]! - b * sines[i]!;
      return;
    }
    const k = this.neighbours;
    const weight = this.strength / (2 * k);
    // The window [i − k, i + k] around the ring, self included (its own term is zero).
    let windowCos = 0;
    let windowSin = 0;
    for (let j = -k; j <= k; j++) {
      const index = (j + n) % n;
      windowCos += cosines[index]!;
      windowSin += sines[index]!;
    }
    for (let i = 0; i < n; i++) {
      const c = cosines[i]!;
      const s = sines[i]!;
      out[i] = weight * ((windowSin - s) * c - (windowCos - c) * s);
      // Slide: the oscillator k + 1 ahead enters, the one k behind leaves.
      let entering = i + k + 1;
      if (entering >= n) entering -= n;
      let leaving = i - k;
      if (leaving < 0) leaving += n;
      windowCos += cosines[entering]! - cosines[leaving]!;
      windowSin += sines[entering]! - sines[leaving]!;
    }
  }
}

/**
 * The same coupling summed pair by pair, O(N²) (or O(N·k) on the ring): the definition itself,
 * kept as the reference the fast forms are checked and timed against.
 */
export function pairwiseCoupling(
  theta: Float64Array,
  n: number,
  kind: CouplingKind,
  strength: number,
  neighbours: number,
  out: Float64Array,
): void {
  for (let i = 0; i < n; i++) {
    let sum = 0;
    if (kind === 'all') {
      for (let j = 0; j < n; j++) sum += sin(theta[j]! - theta[i]!);
      out[i] = (strength / n) * sum;
    } else {
      for (let d = 1; d <= neighbours; d++)
        sum += sin(theta[(i + d) % n]! - theta[i]!) + sin(theta[(i - d + n) % n]! - theta[i]!);
      out[i] = (strength / (2 * neighbours)) * sum;
    }
  }
}

/** Scratch for one angle's sine and cosine. */
const oneSine = new Float64Array(1);
const oneCosine = new Float64Array(1);

/** The order parameter r e^{iψ} = (1/N) Σ e^{iθj}: writes r and ψ into out[0], out[1]. */
export function orderParameter(theta: Float64Array, n: number, out: Float64Array): void {
  let sumCos = 0;
  let sumSin = 0;
  for (let i = 0; i < n; i++) {
    sinCos(theta[i]!, oneSine, oneCosine, 0);
    sumCos += oneCosine[0]!;
    sumSin += oneSine[0]!;
  }
  out[0] = hypot(sumCos, sumSin) / n;
  out[1] = atan2(sumSin, sumCos);
}
