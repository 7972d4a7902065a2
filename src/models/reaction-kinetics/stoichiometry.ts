import type { Network } from './network';

/**
 * The linear algebra of a network's stoichiometry, exact: the entries are small integers, and the
 * elimination stays in (big) integers, each row divided by its gcd after every step, so the rank
 * and the conservation laws come out exactly, with no tolerance to choose.
 */

/** N[i][j]: the moles of species i that reaction j makes (products minus reactants). */
export function stoichiometricMatrix(network: Network): number[][] {
  const matrix = network.species.map(() => network.reactions.map(() => 0));
  network.reactions.forEach((reaction, j) => {
    for (const { species, coefficient } of reaction.reactants) matrix[species]![j]! -= coefficient;
    for (const { species, coefficient } of reaction.products) matrix[species]![j]! += coefficient;
  });
  return matrix;
}

function gcd(a: bigint, b: bigint): bigint {
  let x = a < 0n ? -a : a;
  let y = b < 0n ? -b : b;
  while (y !== 0n) [x, y] = [y, x % y];
  return x;
}

/** The row divided by the gcd of its entries (a zero row stays zero). */
function reduced(row: bigint[]): bigint[] {
  const divisor = row.reduce(gcd, 0n);
  return divisor > 1n ? row.map((value) => value / divisor) : row;
}

/**
 * The integer reduced row echelon form: each pivot the only non-zero entry of its column, rows
 * divided by their gcd. In BigInt: the cross-multiplications of a large network outgrow 2^53
 * before the gcds bring them down, and a float would then lose the exact zeros the rank counts.
 */
function echelon(matrix: readonly (readonly number[])[]): { rows: bigint[][]; pivots: number[] } {
  const rows = matrix.map((row) => row.map((value) => BigInt(value)));
  const columns = rows[0]?.length ?? 0;
  const pivots: number[] = [];
  let rank = 0;
  for (let column = 0; column < columns && rank < rows.length; column++) {
    const pivot = rows.findIndex((row, i) => i >= rank && row[column] !== 0n);
    if (pivot < 0) continue;
    [rows[rank], rows[pivot]] = [rows[pivot]!, rows[rank]!];
    const lead = rows[rank]!;
    for (let i = 0; i < rows.length; i++) {
      const entry = rows[i]![column]!;
      if (i === rank || entry === 0n) continue;
      rows[i] = reduced(rows[i]!.map((value, k) => value * lead[column]! - lead[k]! * entry));
    }
    pivots.push(column);
    rank++;
  }
  return { rows, pivots };
}

export function rank(matrix: readonly (readonly number[])[]): number {
  return echelon(matrix).pivots.length;
}

/**
 * A basis of the left null space of N (vectors m with mᵀN = 0): the conservation laws mᵀc =
 * const. One vector for each free species of Nᵀ's echelon form, in smallest integers, signed so
 * that most of its entries are positive (a total of moles reads A + B + C, not −A − B − C), or on a
 * tie its first (A − B, not −A + B).
 */
export function conservationLaws(stoichiometry: readonly (readonly number[])[]): number[][] {
  const species = stoichiometry.length;
  const reactions = stoichiometry[0]?.length ?? 0;
  const transposed = Array.from({ length: reactions }, (_, j) => stoichiometry.map((row) => row[j]!));
  const { rows, pivots } = echelon(transposed);
  const laws: number[][] = [];
  for (let free = 0; free < species; free++) {
    if (pivots.includes(free)) continue;
    // Scaled so that every pivot divides evenly: the pivots' least common multiple is enough.
    const scale = pivots.reduce((product, column, p) => {
      const lead = rows[p]![column]! < 0n ? -rows[p]![column]! : rows[p]![column]!;
      return (product * lead) / gcd(product, lead);
    }, 1n);
    const law = Array.from({ length: species }, (_, i) => (i === free ? scale : 0n));
    pivots.forEach((column, p) => {
      law[column] = (-scale * rows[p]![free]!) / rows[p]![column]!;
    });
    const simplest = reduced(law).map(Number);
    const positive = simplest.filter((value) => value > 0).length;
    const negative = simplest.filter((value) => value < 0).length;
    const leading = simplest.find((value) => value !== 0)!;
    const flip = negative > positive || (negative === positive && leading < 0);
    laws.push(flip ? simplest.map((value) => -value) : simplest);
  }
  return readable(laws);
}

/** Small multiples tried when a law is made non-negative by adding another (atoms: H₂ + H₂O, 2 O₂ + H₂O). */
const MULTIPLES = [1, 2, 3, 4];

/**
 * The same span with laws that read as totals where that is easy: a law with negative entries,
 * or its negative, gets a small multiple of a non-negative one added where that clears them
 * (H₂ − 2 O₂ becomes 2 O₂ + H₂O beside H₂ + H₂O), then the laws in order of their first species.
 */
function readable(laws: number[][]): number[][] {
  const nonNegative = (law: readonly number[]) => law.every((value) => value >= 0);
  const result = laws.map((law) => [...law]);
  for (let i = 0; i < result.length; i++) {
    if (nonNegative(result[i]!)) continue;
    const fixed = result
      .filter((other, k) => k !== i && nonNegative(other))
      .flatMap((other) =>
        [1, -1].flatMap((sign) =>
          MULTIPLES.map((multiple) => result[i]!.map((value, s) => sign * value + multiple * other[s]!)),
        ),
      )
      .find(nonNegative);
    if (fixed) result[i] = reduced(fixed.map((value) => BigInt(value))).map(Number);
  }
  const first = (law: readonly number[]) => law.findIndex((value) => value !== 0);
  // −0 from a negation prints as 0 and compares equal, but JSON and the tests see it: made +0.
  return result.map((law) => law.map((value) => value + 0)).sort((a, b) => first(a) - first(b));
}

/** A conservation law as it reads: `A + B + 2 C`. */
export function lawText(law: readonly number[], species: readonly string[]): string {
  const terms = law.flatMap((coefficient, i) =>
    coefficient === 0 ? [] : [{ sign: coefficient < 0 ? '−' : '+', size: Math.abs(coefficient), name: species[i]! }],
  );
  return terms
    .map(({ sign, size, name }, i) => {
      const written = size === 1 ? name : `${size} ${name}`;
      return i === 0 ? (sign === '−' ? `−${written}` : written) : `${sign} ${written}`;
    })
    .join(' ');
}
