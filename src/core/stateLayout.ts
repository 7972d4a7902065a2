/**
 * Named offsets into a model's state vector, so code reads `y[at.vx]` rather than `y[2]`. The
 * model declares its state names once and derives both `stateNames` and the layout from them.
 */
export type StateLayout<N extends string> = { readonly [K in N]: number };

export function stateLayout<const N extends readonly string[]>(names: N): StateLayout<N[number]> {
  return Object.freeze(Object.fromEntries(names.map((name, index) => [name, index]))) as StateLayout<N[number]>;
}

/**
 * A state made of equal blocks, one entry per element of each (N phases, then N velocities): the
 * block `delta` of length n is named delta_1 … delta_n and starts at `offset.delta`.
 */
export interface StateBlocks<B extends string> {
  readonly offset: StateLayout<B>;
  /** Elements in each block. */
  readonly length: number;
  readonly names: readonly string[];
  /** The block's values: a view into `state`, not a copy. */
  block(state: Float64Array, name: B): Float64Array;
}

export function stateBlocks<const B extends readonly string[]>(blocks: B, length: number): StateBlocks<B[number]> {
  const offset = Object.freeze(Object.fromEntries(blocks.map((name, index) => [name, index * length]))) as StateLayout<
    B[number]
  >;
  let names: readonly string[] | null = null;
  return {
    offset,
    length,
    // Made on first use: 200,000 names for a large ring are wanted by the columns, not by the page.
    get names() {
      return (names ??= blocks.flatMap((name) => Array.from({ length }, (_, i) => `${name}_${i + 1}`)));
    },
    block: (state, name) => state.subarray(offset[name], offset[name] + length),
  };
}
