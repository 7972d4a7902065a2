import type { MathNode } from 'mathjs';
import { MatrixExponential } from '../../core/matrixExponential';
import type { ObservableInfo, OdeSystem, ParamSpec } from '../../core/model';
import {
  compileExpression,
  differentiate,
  formatExpression,
  parseUserExpression,
  reads,
  renameSymbols,
} from '../../core/userExpression';
import { GAS_CONSTANT, type ReactionParams, reactionParams } from './model';
import { type Network, NetworkError, parseNetwork } from './network';
import { conservationLaws, lawText, rank, stoichiometricMatrix } from './stoichiometry';

/**
 * The computing half of reaction-kinetics, loaded on first use (see `load` in model.ts): the
 * network's parse, its stoichiometry, the compiled rates and Jacobian, and the exact solution of
 * first-order networks. It holds the mathjs parser and matrix exponential, too large for the
 * first script of every page.
 */

/** At most this many species: the page's controls and plot stay readable, and the Jacobian dense. */
export const MAX_SPECIES = 40;

const networks = new Map<string, Network>();

/** The network of a text that passed `checkNetwork`, parsed once. */
export function networkOf(text: string): Network {
  let network = networks.get(text);
  if (!network) {
    network = parseNetwork(text);
    // A few recent networks: a page edits one at a time, a sweep runs one.
    if (networks.size >= 8) networks.delete(networks.keys().next().value!);
    networks.set(text, network);
  }
  return network;
}

/** What is wrong with a network's text (the line, the column, what was expected), or null. */
export function checkNetwork(text: string): string | null {
  try {
    const network = networkOf(text);
    if (network.species.length > MAX_SPECIES)
      return `the network has ${network.species.length} species: at most ${MAX_SPECIES}`;
    const taken = network.species.find((name) => name.endsWith(EXACT) || name.startsWith(LAW_PREFIX));
    if (taken) return `species ${taken}: names ending in ${EXACT} or starting with ${LAW_PREFIX} are the page's own`;
    const laws = conservationLaws(stoichiometricMatrix(network));
    if (laws.some((law) => !law.every(Number.isSafeInteger)))
      return 'its conservation laws have coefficients beyond 2^53, which no number here holds exactly: a smaller network, or smaller coefficients';
    // A constant that does not depend on T is refused here, with the text; the others at each T (checkParams).
    return badCoefficient(network, Number.NaN);
  } catch (error) {
    if (error instanceof NetworkError) return error.message;
    throw error;
  }
}

const INITIAL = 'c0_';
const EXACT = '_exact';
const LAW_PREFIX = 'law_';
export const DRIFT = 'conservation_drift';
export const DRIFT_INFO: ObservableInfo = {
  label: 'largest relative drift of the conservation laws',
  symbol: 'Δm',
  unit: '1',
};

function initialSpec(species: string, first: boolean): ParamSpec {
  return {
    name: `${INITIAL}${species}`,
    label: `Initial concentration of ${species}`,
    unit: 'mol/m³',
    kind: 'number',
    min: 0,
    max: 1e4,
    // The first species starts at 1, the others empty: the reader's example and most textbook networks.
    default: first ? 1 : 0,
    scale: 'log',
    logFloor: 1e-6,
    group: 'initial',
  };
}

type Compiled = (values: Float64Array) => number;

/** What a network's values are computed from, made once a network (see `made`). */
interface Made {
  readonly stoichiometry: number[][];
  readonly laws: number[][];
  rates?: Compiled[];
  /** Each rate coefficient k(T) by its text, and each named constant in order. */
  coefficients?: Map<string, Compiled>;
  constants?: Compiled[];
  /** ∂r_j/∂c_i for each species i that rate j reads (J = N ∂r/∂c). */
  partials?: { readonly i: number; readonly j: number; readonly slope: Compiled }[];
}

const madeFor = new WeakMap<Network, Made>();

/**
 * A network's stoichiometry and laws, made once: the page asks for them with every change of
 * state, and a restart with other concentrations or another T reuses its compiled rates too.
 */
function made(network: Network): Made {
  let found = madeFor.get(network);
  if (!found) {
    const stoichiometry = stoichiometricMatrix(network);
    found = { stoichiometry, laws: conservationLaws(stoichiometry) };
    madeFor.set(network, found);
  }
  return found;
}

/** The network of these values, with its stoichiometry and conservation laws. */
export function networkFacts(p: ReactionParams) {
  const network = networkOf(p.network);
  const { stoichiometry, laws } = made(network);
  return { network, stoichiometry, laws };
}

/** The values of the network's constants at T, then a buffer laid out as the rates read it. */
function symbolValues(network: Network, T: number): Float64Array {
  const values = new Float64Array(network.symbols.length);
  const n = network.species.length;
  values[n] = T;
  values[n + 1] = GAS_CONSTANT;
  const found = made(network);
  found.constants ??= network.constants.map((constant) => compileExpression(constant.expression, network.symbols));
  found.constants.forEach((constant, i) => (values[n + 2 + i] = constant(values)));
  return values;
}

/**
 * For a network of first-order reactions with constant coefficients (each direction mass action
 * with one reactant of order 1), K with dc/dt = K c; otherwise null.
 */
export function firstOrderMatrix(p: ReactionParams): number[][] | null {
  const { network, stoichiometry } = networkFacts(p);
  const values = symbolValues(network, p.T);
  const n = network.species.length;
  const K = network.species.map(() => network.species.map(() => 0));
  for (const [j, reaction] of network.reactions.entries()) {
    const directions = [
      { direction: reaction.forward, terms: reaction.reactants, sign: 1 },
      ...(reaction.reverse ? [{ direction: reaction.reverse, terms: reaction.products, sign: -1 }] : []),
    ];
    for (const { direction, terms, sign } of directions) {
      if (direction.kind !== 'mass-action' || terms.length !== 1 || terms[0]!.coefficient !== 1) return null;
      const k = coefficientAt(direction.k, network, values);
      for (let i = 0; i < n; i++) K[i]![terms[0]!.species]! += sign * stoichiometry[i]![j]! * k;
    }
  }
  return K;
}

/** A rate coefficient's value at the temperature and constants in `values`, compiled once. */
function coefficientAt(k: string, network: Network, values: Float64Array): number {
  const found = made(network);
  found.coefficients ??= new Map();
  let coefficient = found.coefficients.get(k);
  if (!coefficient) {
    coefficient = compileExpression(parseUserExpression(k, network.symbols), network.symbols);
    found.coefficients.set(k, coefficient);
  }
  return coefficient(values);
}

/**
 * A rate coefficient that is negative or not finite at temperature T, as a message naming its
 * line, or null; at T = NaN, only those that do not depend on T are looked at. Laws that read the
 * species are the user's to sign (a net rate may be negative).
 */
export function badCoefficient(network: Network, T: number): string | null {
  const values = symbolValues(network, T);
  for (const reaction of network.reactions)
    for (const [which, direction] of [
      ['forward', reaction.forward],
      ['reverse', reaction.reverse],
    ] as const) {
      if (direction?.kind !== 'mass-action') continue;
      const k = coefficientAt(direction.k, network, values);
      if (Number.isNaN(T) && Number.isNaN(k)) continue;
      if (!(k >= 0) || !Number.isFinite(k))
        return `line ${reaction.line} (${reaction.text}): the ${reaction.reversible ? `${which} ` : ''}rate constant is ${k}${Number.isNaN(T) ? '' : ` at T=${T} K`}: it must be a finite number ≥ 0`;
    }
  return null;
}

/** The observables for these values: the drift, each conservation law's total, and the exact solution where there is one. */
export function observablesFor(p: ReactionParams): string[] {
  const { network, laws } = networkFacts(p);
  return [
    DRIFT,
    ...laws.map((_, i) => `${LAW_PREFIX}${i + 1}`),
    ...(firstOrderMatrix(p) ? network.species.map((name) => `${name}${EXACT}`) : []),
  ];
}

function initialConcentrations(p: ReactionParams, network: Network): Float64Array {
  return Float64Array.from(network.species, (name) => p[`${INITIAL}${name}`] ?? 0);
}

/** The figures of the network: its stoichiometric matrix, rank and conservation laws. */
export function reactionAnalysis(p: ReactionParams) {
  const { network, stoichiometry, laws } = networkFacts(p);
  return {
    species: network.species,
    reactions: network.reactions.map((reaction) => reaction.text),
    /** N[i][j], species i, reaction j. */
    stoichiometry,
    rank: rank(stoichiometry),
    /** A basis of the left null space of N, in small integers: each m gives the conserved total mᵀc. */
    conservation: laws,
    conservation_laws: laws.map((law) => lawText(law, network.species)),
    /** Whether every reaction is of first order with constant coefficients, so that c(t) = e^{Kt} c0 is exact. */
    first_order: firstOrderMatrix(p) !== null,
  };
}
export type ReactionAnalysis = ReturnType<typeof reactionAnalysis>;

/** A matrix's non-zero entries row by row (compressed sparse rows): row r's are start[r] … start[r+1] − 1. */
function sparseRows(rows: readonly (readonly number[])[]) {
  const start = new Int32Array(rows.length + 1);
  const index: number[] = [];
  const value: number[] = [];
  rows.forEach((row, r) => {
    row.forEach((entry, c) => {
      if (entry === 0) return;
      index.push(c);
      value.push(entry);
    });
    start[r + 1] = index.length;
  });
  return { start, index: Int32Array.from(index), value: Float64Array.from(value) };
}

/**
 * The largest |mᵀ(c − c0)| over the laws, relative to the size of what each sums (Σ|m_i| c0_i),
 * or absolute where that is 0.
 */
function lawDrift(totals: Float64Array, initial: Float64Array, scales: Float64Array): number {
  let largest = 0;
  for (let l = 0; l < totals.length; l++)
    largest = Math.max(largest, Math.abs(totals[l]! - initial[l]!) / (scales[l]! > 0 ? scales[l]! : 1));
  return largest;
}

/** The parameters for these values: the network, T, and one initial concentration a species. */
export function paramsFor(p: ReactionParams): ParamSpec[] {
  const specs = [...reactionParams.specs];
  if (checkNetwork(p.network) !== null) return specs;
  return [...specs, ...networkOf(p.network).species.map((name, i) => initialSpec(name, i === 0))];
}

/** The observables' names for these values (see observablesFor). */
export function observableInfoFor(p: ReactionParams): Record<string, ObservableInfo> {
  const { network, laws } = networkFacts(p);
  const info: Record<string, ObservableInfo> = { [DRIFT]: DRIFT_INFO };
  laws.forEach((law, i) => {
    const text = lawText(law, network.species);
    info[`${LAW_PREFIX}${i + 1}`] = { label: `conserved total ${text}`, symbol: text, unit: 'mol/m³' };
  });
  if (firstOrderMatrix(p))
    for (const name of network.species)
      info[`${name}${EXACT}`] = {
        label: `exact concentration of ${name}, e^{Kt}c₀`,
        symbol: `${name}*`,
        unit: 'mol/m³',
      };
  return info;
}

/** The rates of a network, compiled once. */
function ratesOf(network: Network): Compiled[] {
  const found = made(network);
  found.rates ??= network.reactions.map((reaction) => compileExpression(reaction.rate, network.symbols));
  return found.rates;
}

/**
 * Each ∂r_j/∂c_i a rate reads, differentiated and compiled once a network, when the first Jacobian
 * is asked for: an explicit run and the page's first frame never pay for a long law's derivative.
 */
function partialsOf(network: Network): NonNullable<Made['partials']> {
  const found = made(network);
  found.partials ??= network.reactions.flatMap((reaction, j) =>
    network.species.flatMap((name, i) =>
      reads(reaction.rate, name)
        ? [{ i, j, slope: compileExpression(differentiate(reaction.rate, name), network.symbols) }]
        : [],
    ),
  );
  return found.partials;
}

/** The ODE system of these values: dc/dt = N r(c, T), with the exact Jacobian N ∂r/∂c. */
export function createSystem(p: ReactionParams): OdeSystem {
  const { network, stoichiometry, laws } = networkFacts(p);
  const n = network.species.length;
  const values = symbolValues(network, p.T);
  const rates = ratesOf(network);
  let partials: NonNullable<Made['partials']> | null = null;
  const rate = new Float64Array(rates.length);
  // N is sparse: each species' reactions and coefficients, in flat arrays the hot loop reads without allocating.
  const changes = sparseRows(stoichiometry);
  const byReaction = sparseRows(network.reactions.map((_, j) => stoichiometry.map((row) => row[j]!)));
  const initial = initialConcentrations(p, network);
  const initialTotals = Float64Array.from(laws, (law) => law.reduce((sum, m, i) => sum + m * initial[i]!, 0));
  const scales = Float64Array.from(laws, (law) => law.reduce((sum, m, i) => sum + Math.abs(m) * initial[i]!, 0));
  const totals = new Float64Array(laws.length);
  const K = firstOrderMatrix(p);
  // The exact c(t) = e^{Kt} c0 of a first-order network, written into the observables after the laws.
  const exponential = K ? new MatrixExponential(Float64Array.from(K.flat()), n) : null;
  const exact = new Float64Array(n);
  const exactAt = exponential
    ? (t: number, out: Float64Array, offset: number) => {
        exponential.apply(t, initial, exact);
        out.set(exact, offset);
      }
    : null;
  const load = (y: Float64Array) => {
    for (let i = 0; i < n; i++) values[i] = y[i]!;
  };
  return {
    initialState: () => initial.slice(),
    derivative(_t, y, dydt) {
      load(y);
      for (let j = 0; j < rates.length; j++) rate[j] = rates[j]!(values);
      for (let i = 0; i < n; i++) {
        let sum = 0;
        for (let k = changes.start[i]!; k < changes.start[i + 1]!; k++)
          sum += changes.value[k]! * rate[changes.index[k]!]!;
        dydt[i] = sum;
      }
    },
    jacobian(_t, y, jacobian) {
      load(y);
      jacobian.fill(0);
      partials ??= partialsOf(network);
      for (let entry = 0; entry < partials.length; entry++) {
        const { i, j, slope } = partials[entry]!;
        const value = slope(values);
        for (let k = byReaction.start[j]!; k < byReaction.start[j + 1]!; k++) {
          const at = byReaction.index[k]! * n + i;
          jacobian[at] = jacobian[at]! + byReaction.value[k]! * value;
        }
      }
    },
    observe(t, y, out) {
      for (let l = 0; l < laws.length; l++) {
        let total = 0;
        for (let i = 0; i < n; i++) total += laws[l]![i]! * y[i]!;
        totals[l] = total;
        out[1 + l] = total;
      }
      out[0] = lawDrift(totals, initialTotals, scales);
      exactAt?.(t, out, 1 + laws.length);
    },
    events: [],
  };
}

/**
 * A network's formula as a script prints it: species as c_X and constants as k_X, so that no
 * typed name meets one a script keeps for itself (`lambda`, `np`, `in`); T and R as they are.
 */
export function scriptFormula(network: Network, node: MathNode): string {
  const constants = new Set(network.constants.map((constant) => constant.name));
  return formatExpression(
    renameSymbols(node, (name) =>
      name === 'T' || name === 'R' ? name : constants.has(name) ? `k_${name}` : `c_${name}`,
    ),
  );
}
