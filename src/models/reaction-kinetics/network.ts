import type { MathNode } from 'mathjs';
import { ExpressionError, type UserExpression, parseUserExpression } from '../../core/userExpression';

/**
 * A reaction network from its text: one reaction a line (or a `;` between reactions),
 *   2A -> 2B + C : 0.5          mass action with k = 0.5
 *   C <=> D : 1, 2              reversible, forward and reverse constants
 *   A -> B : k*A/(1+A)          an explicit rate law (it reads a species)
 *   A -> B : A=1e13, Ea=8e4     Arrhenius, k = A e^{−Ea/(R T)} (Ar=, Ear= for the reverse)
 *   k = 2                       a named constant for the lines below
 *   0 -> A : 1                  a source (0 or ∅ is the empty side); `# …` is a comment.
 * Every expression is parsed by the restricted parser of userExpression and compiled to closures:
 * never evaluated as code. A mistake is a NetworkError naming the line, the column and what was
 * expected.
 */

export class NetworkError extends Error {
  constructor(
    readonly line: number,
    readonly column: number,
    readonly problem: string,
  ) {
    super(`line ${line}, column ${column}: ${problem}`);
    this.name = 'NetworkError';
  }
}

export interface Term {
  /** Index into the network's species. */
  readonly species: number;
  readonly coefficient: number;
}

/** One direction's rate: mass action with a coefficient k(T), or a law that reads the species. */
type Direction = { readonly kind: 'mass-action'; readonly k: string } | { readonly kind: 'law'; readonly law: string };

export interface Reaction {
  /** The line of the network text it was written on (1-based). */
  readonly line: number;
  /** The reaction as written, for labels. */
  readonly text: string;
  readonly reactants: readonly Term[];
  readonly products: readonly Term[];
  readonly reversible: boolean;
  readonly forward: Direction;
  readonly reverse: Direction | null;
  /** The net rate r = r_forward − r_reverse (mol/(m³·s)), over the network's symbols. */
  readonly rate: MathNode;
}

export interface Network {
  /** In the order they first appear. */
  readonly species: readonly string[];
  readonly reactions: readonly Reaction[];
  /** The named constants, in order, each an expression of T, R and the constants before it. */
  readonly constants: readonly { readonly name: string; readonly expression: UserExpression }[];
  /** What every rate reads, by position: the species, then T, then R, then the constants. */
  readonly symbols: readonly string[];
}

/**
 * Names a species may not take: the temperature, the gas constant, time, the Arrhenius keys, the
 * run's own columns, and the words the formula parser reads as constants or operators.
 */
const RESERVED = new Set(
  ['T', 'R', 't', 'Ea', 'Ar', 'Ear', 'h_step', 'conservation_drift'].concat(
    ['pi', 'e', 'Infinity', 'NaN', 'true', 'false', 'null', 'undefined'],
    ['not', 'and', 'or', 'xor', 'mod', 'to', 'in'],
  ),
);
const NAME = /^[A-Za-z][A-Za-z0-9_]*$/;
const ARROWS = ['<=>', '⇌', '->', '→'] as const;
/** Functions whose derivative carries two copies of their arguments: nested, the Jacobian grows as 2^depth. */
const KINKED = new Set(['min', 'max', 'atan2']);
const MAX_KINKS = 4;
const ARRHENIUS_KEYS = ['A', 'Ea', 'Ar', 'Ear'] as const;

/** A piece of a line with its 1-based column, so every message points into what was typed. */
interface Piece {
  readonly text: string;
  readonly column: number;
}

function trimmed(piece: Piece): Piece {
  const start = piece.text.length - piece.text.trimStart().length;
  return { text: piece.text.trim(), column: piece.column + start };
}

function slice(piece: Piece, from: number, to = piece.text.length): Piece {
  return { text: piece.text.slice(from, to), column: piece.column + from };
}

/** The pieces between top-level commas (a comma inside max(A, B) stays). */
function splitCommas(piece: Piece): Piece[] {
  const pieces: Piece[] = [];
  let depth = 0;
  let start = 0;
  for (let i = 0; i < piece.text.length; i++) {
    const c = piece.text[i];
    if (c === '(' || c === '[' || c === '{') depth++;
    else if (c === ')' || c === ']' || c === '}') depth--;
    else if (c === ',' && depth === 0) {
      pieces.push(slice(piece, start, i));
      start = i + 1;
    }
  }
  pieces.push(slice(piece, start));
  return pieces;
}

/** Parses a network; throws NetworkError. */
export function parseNetwork(text: string): Network {
  const species: string[] = [];
  const constants: { name: string; expression: UserExpression }[] = [];
  const written: Omit<Reaction, 'rate'>[] = [];
  const lines = text.split(/\r\n?|\n/);
  if (text.length > 20000) throw new NetworkError(1, 1, 'the network is longer than 20000 characters');
  lines.forEach((raw, index) => {
    const lineNumber = index + 1;
    const withoutComment = raw.includes('#') ? raw.slice(0, raw.indexOf('#')) : raw;
    let start = 0;
    for (const part of withoutComment.split(';')) {
      const piece = trimmed({ text: part, column: start + 1 });
      start += part.length + 1;
      if (piece.text === '') continue;
      const fail = (column: number, problem: string): never => {
        throw new NetworkError(lineNumber, column, problem);
      };
      const definition = /^([A-Za-z_][A-Za-z0-9_]*)\s*=(?![=>])/.exec(piece.text);
      if (definition && !ARROWS.some((arrow) => piece.text.includes(arrow))) {
        const name = definition[1]!;
        if (RESERVED.has(name) || species.includes(name) || constants.some((c) => c.name === name))
          fail(piece.column, `'${name}' is taken (by a species, a constant, T or R): name the constant otherwise`);
        const value = trimmed(slice(piece, definition[0].length));
        const expression = expressionAt(value, ['T', 'R', ...constants.map((c) => c.name)], 'a value', fail);
        constants.push({ name, expression });
        continue;
      }
      written.push({ line: lineNumber, ...parseReaction(piece, species, constants, fail) });
    }
  });
  if (written.length === 0) throw new NetworkError(1, 1, 'expected at least one reaction, such as A -> B : 0.5');
  const symbols = [...species, 'T', 'R', ...constants.map((c) => c.name)];
  const reactions = written.map((reaction) => ({ ...reaction, rate: netRate(reaction, species, symbols) }));
  return { species, reactions, constants, symbols };
}

/** The expression in `piece`, its mistakes placed in the line through `fail`. */
function expressionAt(
  piece: Piece,
  symbols: readonly string[],
  what: string,
  fail: (column: number, problem: string) => never,
): UserExpression {
  if (piece.text === '') return fail(piece.column, `expected ${what}`);
  try {
    return parseUserExpression(piece.text, symbols);
  } catch (error) {
    if (error instanceof ExpressionError)
      return fail(piece.column + error.column - 1, error.message.replace(/ at column \d+/, ''));
    throw error;
  }
}

function parseReaction(
  piece: Piece,
  species: string[],
  constants: readonly { name: string }[],
  fail: (column: number, problem: string) => never,
): Omit<Reaction, 'rate' | 'line'> {
  const found = ARROWS.map((arrow) => ({ arrow, at: piece.text.indexOf(arrow) }))
    .filter(({ at }) => at >= 0)
    .sort((a, b) => a.at - b.at)[0];
  if (!found) return fail(piece.column, `expected '->' or '<=>' between the reactants and the products`);
  const colon = piece.text.indexOf(':', found.at);
  if (colon < 0)
    return fail(piece.column + piece.text.length, `expected ':' and the rate after the products (A -> B : 0.5)`);
  const reversible = found.arrow === '<=>' || found.arrow === '⇌';
  const side = (part: Piece): Term[] => {
    const whole = trimmed(part);
    if (whole.text === '' || whole.text === '0' || whole.text === '∅') return [];
    const terms: Term[] = [];
    let from = 0;
    for (const chunk of whole.text.split('+')) {
      const term = trimmed(slice(whole, from, from + chunk.length));
      from += chunk.length + 1;
      if (/^\d*\.\d/.test(term.text))
        return fail(term.column, `a stoichiometric coefficient must be a whole number from 1 to 20`);
      const match = /^(\d+)?\s*([^\s\d].*)?$/.exec(term.text);
      const name = match?.[2]?.trim();
      if (!match || !name)
        return fail(term.column, `expected a species, such as 2A or B, and found '${term.text || '+'}'`);
      if (!NAME.test(name))
        return fail(term.column, `'${name}' is not a species name: a letter, then letters, digits or _`);
      if (RESERVED.has(name) || constants.some((c) => c.name === name))
        return fail(
          term.column,
          `'${name}' cannot name a species: it is taken (T, R, t, a constant, a column of the run or a word of the formula parser)`,
        );
      const coefficient = match[1] === undefined ? 1 : Number(match[1]);
      if (coefficient < 1 || coefficient > 20)
        return fail(term.column, `a stoichiometric coefficient must be a whole number from 1 to 20`);
      if (!species.includes(name)) species.push(name);
      const index = species.indexOf(name);
      const same = terms.find((t) => t.species === index);
      if (same) terms[terms.indexOf(same)] = { species: index, coefficient: same.coefficient + coefficient };
      else terms.push({ species: index, coefficient });
    }
    return terms;
  };
  const reactants = side(slice(piece, 0, found.at));
  const products = side(slice(piece, found.at + found.arrow.length, colon));
  if (reactants.length === 0 && products.length === 0)
    return fail(piece.column, 'a reaction needs a species on one side at least');
  const rateText = slice(piece, colon + 1);
  const parts = splitCommas(rateText).map(trimmed);
  const keyed = parts.map((part) => /^(A|Ea|Ar|Ear)\s*=(?!=)/.exec(part.text));
  const known = [...species, 'T', 'R', ...constants.map((c) => c.name)];
  const check = (part: Piece, what: string) => expressionAt(part, known, what, fail);
  const direction = (part: Piece | undefined, which: string): Direction => {
    if (!part || part.text === '') return fail(rateText.column + rateText.text.length, `expected the ${which}rate`);
    const expression = check(part, `the ${which}rate`);
    const kinks = expression.node.filter(
      (node) => node.type === 'FunctionNode' && KINKED.has((node as unknown as { fn: { name: string } }).fn.name),
    ).length;
    if (kinks > MAX_KINKS)
      return fail(
        part.column,
        `at most ${MAX_KINKS} calls of min, max and atan2 in one rate: each doubles its derivative`,
      );
    const readsSpecies = species.some((name) => expression.symbols.has(name));
    return readsSpecies ? { kind: 'law', law: part.text } : { kind: 'mass-action', k: part.text };
  };
  let forward: Direction;
  let reverse: Direction | null = null;
  if (keyed.some((match) => match !== null)) {
    const values = new Map<string, Piece>();
    parts.forEach((part, i) => {
      const match = keyed[i];
      if (!match) return fail(part.column, `expected key=value (${ARRHENIUS_KEYS.join('=, ')}=) like the others`);
      if (values.has(match[1]!)) return fail(part.column, `${match[1]}= is given twice`);
      if (!reversible && (match[1] === 'Ar' || match[1] === 'Ear'))
        return fail(part.column, `${match[1]}= is for the reverse of a reversible reaction (<=>)`);
      const value = trimmed(slice(part, match[0].length));
      const expression = check(value, `a value for ${match[1]}=`);
      if (species.some((name) => expression.symbols.has(name)))
        return fail(value.column, `${match[1]}= must not read a species`);
      values.set(match[1]!, value);
    });
    const arrhenius = (prefactor: string, energy: string): Direction => {
      const a = values.get(prefactor);
      if (!a) return fail(rateText.column, `expected ${prefactor}= (the pre-exponential factor) with ${energy}=`);
      const ea = values.get(energy)?.text ?? '0';
      return { kind: 'mass-action', k: `(${a.text}) * exp(-(${ea}) / (R * T))` };
    };
    forward = arrhenius('A', 'Ea');
    if (reversible) reverse = arrhenius('Ar', 'Ear');
  } else {
    if (parts.length > (reversible ? 2 : 1))
      return fail(
        parts[reversible ? 2 : 1]!.column,
        reversible
          ? 'a reversible reaction takes two rates: forward, reverse'
          : `an irreversible reaction takes one rate (use <=> for a reverse one)`,
      );
    forward = direction(parts[0], reversible ? 'forward ' : '');
    if (reversible) reverse = direction(parts[1], 'reverse ');
  }
  return { text: piece.text, reactants, products, reversible, forward, reverse };
}

/** The rate of one direction as text over the symbols: k · Π c_i^ν_i, or the law as written. */
function directionRate(direction: Direction, terms: readonly Term[], species: readonly string[]): string {
  if (direction.kind === 'law') return `(${direction.law})`;
  const factors = terms.map(({ species: index, coefficient }) =>
    coefficient === 1 ? species[index]! : `${species[index]!}^${coefficient}`,
  );
  return [`(${direction.k})`, ...factors].join(' * ');
}

function netRate(reaction: Omit<Reaction, 'rate'>, species: readonly string[], symbols: readonly string[]): MathNode {
  const forward = directionRate(reaction.forward, reaction.reactants, species);
  const text = reaction.reverse
    ? `${forward} - ${directionRate(reaction.reverse, reaction.products, species)}`
    : forward;
  try {
    return parseUserExpression(text, symbols).node;
  } catch (error) {
    // Each part read on its own; together they may pass the parser's limits (a law of 150 tokens both ways).
    if (error instanceof ExpressionError)
      throw new NetworkError(reaction.line, 1, `the reaction's rate: ${error.message}`);
    throw error;
  }
}
