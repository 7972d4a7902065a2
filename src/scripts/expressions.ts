import { type MathNode, parse } from 'mathjs';

/**
 * Expression strings of the script descriptions, parsed by mathjs (never evaluated) and printed in
 * a script language by a walk over the node tree: numpy or Octave names for the functions, `**`
 * or `.^`, element-wise operators for Octave, 0- or 1-based indexing.
 */

export type Language = 'python' | 'octave';

/** How a printed expression names the symbols it meets: a state variable may be `y(3)` in Octave. */
export interface SymbolContext {
  /** The printed form of a symbol (a name, or an expression in parentheses), or undefined when the symbol is unknown here. */
  symbol(name: string): string | undefined;
  /** The printed form of element `position` (1-based, as mathjs writes it) of a vector symbol. */
  element(name: string, position: number): string | undefined;
}

/** Each function an expression may call, printed per language from its printed arguments. */
const FUNCTIONS: Readonly<Record<string, { arity: number; python: string; octave: string }>> = {
  sin: { arity: 1, python: 'np.sin', octave: 'sin' },
  cos: { arity: 1, python: 'np.cos', octave: 'cos' },
  tan: { arity: 1, python: 'np.tan', octave: 'tan' },
  exp: { arity: 1, python: 'np.exp', octave: 'exp' },
  log: { arity: 1, python: 'np.log', octave: 'log' },
  sqrt: { arity: 1, python: 'np.sqrt', octave: 'sqrt' },
  abs: { arity: 1, python: 'np.abs', octave: 'abs' },
  atan2: { arity: 2, python: 'np.arctan2', octave: 'atan2' },
  hypot: { arity: 2, python: 'np.hypot', octave: 'hypot' },
  /** Element-wise, as mathjs's max of two arguments. */
  max: { arity: 2, python: 'np.maximum', octave: 'max' },
  min: { arity: 2, python: 'np.minimum', octave: 'min' },
  sum: { arity: 1, python: 'np.sum', octave: 'sum' },
  mean: { arity: 1, python: 'np.mean', octave: 'mean' },
  dot: { arity: 2, python: 'np.dot', octave: 'dot' },
  /** The matrix–vector product: `A @ v`, `A * v`. */
  matmul: { arity: 2, python: '@', octave: '*' },
  /** Helpers the generators define in the script (HELPERS): the angle wrapped into (−π, π], a ring's window sum. */
  wrap: { arity: 1, python: 'wrap', octave: 'wrap' },
  ringsum: { arity: 2, python: 'ringsum', octave: 'ringsum' },
};

/** The helpers' definitions in each language, put in a script only when one of its expressions calls them. */
export const HELPERS: Readonly<Record<string, Readonly<Record<Language, string>>>> = {
  wrap: {
    python: 'def wrap(angle):\n    return angle - 2 * np.pi * np.round(angle / (2 * np.pi))',
    octave: 'wrap = @(angle) angle - 2 * pi * round(angle / (2 * pi));',
  },
  ringsum: {
    python:
      'def ringsum(values, k):\n    # Σ over the window of k neighbours each side, the value itself included.\n    return sum(np.roll(values, shift) for shift in range(-k, k + 1))',
    octave:
      "% Σ over the window of k neighbours each side, the value itself included.\nringsum = @(values, k) sum(values(mod((0:numel(values) - 1)' + (-k:k), numel(values)) + 1), 2);",
  },
};

const NAMED_CONSTANTS: Readonly<Record<string, Readonly<Record<Language, string>>>> = {
  pi: { python: 'np.pi', octave: 'pi' },
};

/** Binding strength: a child weaker than its place needs parentheses. */
const ADDITIVE = 1;
const MULTIPLICATIVE = 2;
const UNARY = 3;
const POWER = 4;
const ATOM = 5;

interface Printed {
  readonly text: string;
  readonly strength: number;
}

const parsed = new Map<string, MathNode>();

/** The parse tree of an expression, parsed once. */
export function parseExpression(expression: string): MathNode {
  let node = parsed.get(expression);
  if (!node) {
    node = parse(expression);
    parsed.set(expression, node);
  }
  return node;
}

/** Every function an expression calls (to know which helpers a script needs). */
export function calledFunctions(expression: string): string[] {
  return parseExpression(expression)
    .filter((node) => node.type === 'FunctionNode')
    .map((node) => (node as unknown as { fn: { name: string } }).fn.name);
}

/** Every symbol an expression reads. */
export function symbolsOf(expression: string): Set<string> {
  return new Set(
    parseExpression(expression)
      .filter((node) => node.type === 'SymbolNode')
      .map((node) => (node as unknown as { name: string }).name),
  );
}

/** The lets, in their order, that the expressions read directly or through other lets. */
export function neededLets<L extends { readonly name: string; readonly expr: string }>(
  lets: readonly L[],
  expressions: readonly string[],
): L[] {
  const wanted = new Set(expressions.flatMap((expression) => [...symbolsOf(expression)]));
  for (let i = lets.length - 1; i >= 0; i--)
    if (wanted.has(lets[i]!.name)) for (const name of symbolsOf(lets[i]!.expr)) wanted.add(name);
  return lets.filter((entry) => wanted.has(entry.name));
}

/** The expression in the language, its symbols named by the context. Throws on what it does not know. */
export function printExpression(expression: string, language: Language, context: SymbolContext): string {
  return printNode(parseExpression(expression), language, context, expression).text;
}

function wrapIf(printed: Printed, needed: number): string {
  return printed.strength < needed ? `(${printed.text})` : printed.text;
}

function printNode(node: MathNode, language: Language, context: SymbolContext, source: string): Printed {
  const octave = language === 'octave';
  const fail = (what: string): never => {
    throw new Error(`script expression '${source}': ${what}`);
  };
  const print = (child: MathNode) => printNode(child, language, context, source);
  switch (node.type) {
    case 'ConstantNode': {
      const value = (node as unknown as { value: unknown }).value;
      if (typeof value !== 'number' || !Number.isFinite(value))
        return fail(`the constant ${String(value)} is not a finite number`);
      return { text: String(value), strength: value < 0 ? UNARY : ATOM };
    }
    case 'SymbolNode': {
      const name = (node as unknown as { name: string }).name;
      const known = context.symbol(name) ?? NAMED_CONSTANTS[name]?.[language];
      if (known === undefined) return fail(`'${name}' is not a constant, state variable, mode or let of this script`);
      // A context gives atoms: a name, y(3), or a let written out in parentheses.
      return { text: known, strength: ATOM };
    }
    case 'ParenthesisNode':
      return { text: `(${print((node as unknown as { content: MathNode }).content).text})`, strength: ATOM };
    case 'AccessorNode': {
      const { object, index } = node as unknown as {
        object: MathNode;
        index: { dimensions: MathNode[] };
      };
      const position = index.dimensions.length === 1 ? index.dimensions[0] : undefined;
      const value = position?.type === 'ConstantNode' ? (position as unknown as { value: unknown }).value : undefined;
      if (object.type !== 'SymbolNode' || typeof value !== 'number' || !Number.isInteger(value) || value < 1)
        return fail('only a named vector indexed by a whole number from 1 is allowed (v[1])');
      const name = (object as unknown as { name: string }).name;
      const text = context.element(name, value);
      if (text === undefined) return fail(`'${name}' is not a vector of this script`);
      return { text, strength: ATOM };
    }
    case 'FunctionNode': {
      const { fn, args } = node as unknown as { fn: { name: string }; args: MathNode[] };
      const entry = FUNCTIONS[fn.name];
      if (!entry)
        return fail(`the function ${fn.name} is not one the scripts know (${Object.keys(FUNCTIONS).join(', ')})`);
      if (args.length !== entry.arity) return fail(`${fn.name} takes ${entry.arity} argument(s), not ${args.length}`);
      const printed = args.map(print);
      if (fn.name === 'matmul') {
        const [matrix, vector] = printed as [Printed, Printed];
        return {
          text: `${wrapIf(matrix, POWER)} ${entry[language]} ${wrapIf(vector, POWER)}`,
          strength: MULTIPLICATIVE,
        };
      }
      return { text: `${entry[language]}(${printed.map((p) => p.text).join(', ')})`, strength: ATOM };
    }
    case 'OperatorNode': {
      const { op, fn, args } = node as unknown as { op: string; fn: string; args: MathNode[] };
      const printed = args.map(print);
      if (args.length === 1) {
        if (fn !== 'unaryMinus' && fn !== 'unaryPlus') return fail(`the operator ${op} is not allowed`);
        return { text: `${op}${wrapIf(printed[0]!, UNARY)}`, strength: UNARY };
      }
      const [left, right] = printed as [Printed, Printed];
      if (op === '^')
        return { text: `${wrapIf(left, ATOM)}${octave ? '.^' : '**'}${wrapIf(right, ATOM)}`, strength: POWER };
      const strength = op === '+' || op === '-' ? ADDITIVE : op === '*' || op === '/' ? MULTIPLICATIVE : 0;
      if (strength === 0) return fail(`the operator ${op} is not allowed (only + - * / ^)`);
      // Element-wise in Octave, so the same expression serves a scalar and a block of oscillators.
      const symbol = octave && strength === MULTIPLICATIVE ? `.${op}` : op;
      return { text: `${wrapIf(left, strength)} ${symbol} ${wrapIf(right, strength + 1)}`, strength };
    }
    default:
      return fail(`a ${node.type} is not allowed in a script expression`);
  }
}
