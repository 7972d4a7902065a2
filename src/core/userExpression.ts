import {
  type FactoryFunctionMap,
  type FunctionNode,
  type MathNode,
  type SimplifyContext,
  type SimplifyRule,
  create,
  derivativeDependencies,
  parseDependencies,
  simplifyCoreDependencies,
  simplifyDependencies,
} from 'mathjs';
import { acos, asin, atan, atan2, cos, cosh, exp, log, log10, pow, sin, sinh, tan, tanh } from './libm';

/**
 * The formulas students type (a rate law `k*A/(1+A)`, a function `sin(x)*exp(x)`), turned into
 * numeric closures and symbolic derivatives without ever being executed.
 *
 * mathjs's security notes warn that its `evaluate` reaches `import`, `createUnit` and the parser
 * itself. So user text only ever goes to `parse`; the tree is then held to a whitelist (numbers,
 * the symbols the caller names, pi, e, + − * / ^ and a few elementary functions) and compiled by
 * the walker below into closures over libm, the same bits in every engine. The mathjs instance is
 * built from the factories parse, derivative and simplify need (no evaluate, no compile, and no
 * Unit: see below) and stays private.
 */

/**
 * mathjs's factories by name, gathered from its …Dependencies records. They nest and share
 * (every record holds the records of what it needs): each is read once, or the walk visits about
 * 170,000 entries for 66 factories.
 */
function factoriesOf(records: readonly object[]): Record<string, unknown> {
  const factories: Record<string, unknown> = {};
  const seen = new Set<object>();
  const visit = (record: object) => {
    if (seen.has(record)) return;
    seen.add(record);
    for (const [key, value] of Object.entries(record) as [string, unknown][]) {
      if (typeof value === 'function' && (value as { isFactory?: boolean }).isFactory) factories[key] = value;
      else if (typeof value === 'object' && value !== null) visit(value);
    }
  };
  records.forEach(visit);
  return factories;
}

/**
 * parse, derivative and simplify, without the Unit class. SymbolNode takes a Unit only where there
 * is one ('?Unit' in its dependencies); formulas here have no units (the whitelist refuses them),
 * and building Unit, with the pow, inv and det it needs, was most of the first parse's cost: 45 ms
 * with it and 16 ms without, in Node on this machine, and the page's and worker's first frame wait for it.
 */
const factories = factoriesOf([
  parseDependencies,
  derivativeDependencies,
  simplifyDependencies,
  simplifyCoreDependencies,
] as object[]);
// A mathjs that renamed it is an upgrade to look at: checked at load.
if (!factories.createUnitClass) throw new Error('mathjs no longer names its Unit factory createUnitClass');
delete factories.createUnitClass;
const math = create(factories as FactoryFunctionMap);
// mathjs builds its parser on the first parse. Built as this module loads (a model's `load`,
// which a worker started ahead of its page runs while the page builds itself), not at the first
// formula, which in the worker is on the way to the first frame.
math.parse('0');

/** A formula that does not read: where (1-based column in the text) and what would have read. */
export class ExpressionError extends Error {
  constructor(
    problem: string,
    readonly column: number,
    readonly expected: string,
  ) {
    super(`${problem} at column ${column}: expected ${expected}`);
    this.name = 'ExpressionError';
  }
}

/** A formula that passed the whitelist. Compile `node` with compileExpression, never with mathjs. */
export interface UserExpression {
  readonly node: MathNode;
  /** The caller's symbols the formula reads. */
  readonly symbols: ReadonlySet<string>;
  readonly text: string;
}

/** The functions a formula may call, with their argument counts. */
const USER_FUNCTIONS: ReadonlyMap<string, number> = new Map([
  ...['sin', 'cos', 'tan', 'asin', 'acos', 'atan', 'sinh', 'cosh', 'tanh'].map((name) => [name, 1] as const),
  ...['exp', 'log', 'log10', 'sqrt', 'abs'].map((name) => [name, 1] as const),
  ...['atan2', 'min', 'max'].map((name) => [name, 2] as const),
]);
const FUNCTION_LIST = `one of ${[...USER_FUNCTIONS.keys()].join(', ')}`;

const CONSTANTS: ReadonlyMap<string, number> = new Map([
  ['pi', Math.PI],
  ['e', Math.E],
]);

/**
 * Deeper than this, mathjs's recursive parser can overflow the stack (at about 300 in Node), and
 * no formula a student types comes near it.
 */
const MAX_NESTING = 32;

/**
 * A typed rate law has a few dozen tokens. The cap bounds the time and stack depth of the
 * derivative, which grows with the square of a product's length (200 factors: 0.2 s).
 */
const MAX_TOKENS = 200;

/**
 * Derivatives larger than this (in nodes, after simplifyCore) skip mathjs's full simplify, whose
 * time grows steeply with size: the derivative of (x+1)/(x+2)/…/(x+6) has 109 nodes and takes
 * 0.45 s, of …/(x+8) 181 nodes and 1.6 s, while a typed rate law's has a few dozen.
 */
const MAX_SIMPLIFIED = 120;

// --- where in the text --------------------------------------------------------------------------

/**
 * mathjs's nodes carry no positions, so a refused node is found again in the text by its token,
 * from a scan that follows mathjs's tokenizer (src/expression/parse.js, getToken) closely enough
 * to tell names, numbers, strings and operators apart.
 */
interface Token {
  readonly text: string;
  /** 0-based index into the text. */
  readonly start: number;
  readonly kind: 'name' | 'number' | 'string' | 'delimiter';
}

const DELIMITERS_2 = ['.*', './', '.^', '^|', '?.', '??', '==', '!=', '<=', '>=', '<<', '>>'];
const OPENING = '([{';
const CLOSING = ')]}';

const isDigit = (c: string | undefined) => c !== undefined && c >= '0' && c <= '9';

/** The length of the name character at text[i] (a math letter is a surrogate pair), or 0. */
function nameCharLength(text: string, i: number): number {
  if (/[a-zA-Z_$\u00C0-\u02AF\u0370-\u03FF\u2100-\u214F]/.test(text[i] ?? '')) return 1;
  return text[i] === '\uD835' && /[\uDC00-\uDFFF]/.test(text[i + 1] ?? '') ? 2 : 0;
}

/** The end of the number token at `start` (digits, one radix point, an exponent; 0x, 0b, 0o). */
function numberEnd(text: string, start: number): number {
  let i = start;
  if (/^0[xbo]/.test(text.slice(i, i + 2))) {
    i += 2;
    while (/[0-9a-zA-Z.]/.test(text[i] ?? '')) i++;
    return i;
  }
  while (isDigit(text[i])) i++;
  // as in mathjs, `2./3` is 2 ./ 3
  if (text[i] === '.' && !'/*^'.includes(text[i + 1] ?? '/')) i++;
  while (isDigit(text[i])) i++;
  if ((text[i] === 'e' || text[i] === 'E') && (isDigit(text[i + 1]) || text[i + 1] === '+' || text[i + 1] === '-')) {
    i += 2;
    while (isDigit(text[i])) i++;
  }
  return i;
}

/** Whether a quote after this token is mathjs's transpose operator rather than a string's start. */
function endsValue(token: Token | undefined): boolean {
  return token !== undefined && (token.kind !== 'delimiter' || ")]}'!".includes(token.text));
}

function scan(text: string): Token[] {
  const tokens: Token[] = [];
  let depth = 0;
  let i = 0;
  while (i < text.length) {
    const c = text[i]!;
    if (c === '#') {
      while (i < text.length && text[i] !== '\n') i++;
      continue;
    }
    // mathjs reads a line break inside brackets as a space, outside as the end of a statement
    if (c === ' ' || c === '\t' || c === '\u00A0' || (c === '\n' && depth > 0)) {
      i++;
      continue;
    }
    const two = text.slice(i, i + 2);
    let end: number;
    let kind: Token['kind'] = 'delimiter';
    if (text.startsWith('>>>', i)) end = i + 3;
    else if (DELIMITERS_2.includes(two) && !(two === '?.' && isDigit(text[i + 2]))) end = i + 2;
    else if (c === '"' || (c === "'" && !endsValue(tokens.at(-1)))) {
      kind = 'string';
      end = i + 1;
      while (end < text.length && text[end] !== c) end += text[end] === '\\' ? 2 : 1;
      end = Math.min(end + 1, text.length);
    } else if (isDigit(c) || (c === '.' && isDigit(text[i + 1]))) {
      kind = 'number';
      end = numberEnd(text, i);
    } else if (nameCharLength(text, i) > 0) {
      kind = 'name';
      end = i;
      for (let n = nameCharLength(text, end); n > 0 || isDigit(text[end]); n = nameCharLength(text, end)) {
        end += n > 0 ? n : 1;
      }
    } else end = i + 1;
    if (OPENING.includes(c)) depth++;
    else if (CLOSING.includes(c)) depth = Math.max(0, depth - 1);
    tokens.push({ text: text.slice(i, end), start: i, kind });
    i = end;
  }
  return tokens;
}

function isCall(tokens: readonly Token[], i: number): boolean {
  const next = tokens[i + 1]?.text;
  return next === '(' || next === '?.';
}

/** The column of the `occurrence`-th (0-based) call of the named function. */
function callColumn(tokens: readonly Token[], name: string, occurrence: number): number | undefined {
  let seen = 0;
  for (let i = 0; i < tokens.length; i++) {
    if (tokens[i]!.kind === 'name' && tokens[i]!.text === name && isCall(tokens, i) && seen++ === occurrence) {
      return tokens[i]!.start + 1;
    }
  }
  return undefined;
}

/** The column of the first use of `name` as a whole word, not as a function or a property name. */
function symbolColumn(tokens: readonly Token[], name: string): number | undefined {
  const index = tokens.findIndex(
    (token, i) =>
      token.kind === 'name' &&
      token.text === name &&
      !isCall(tokens, i) &&
      tokens[i - 1]?.text !== '.' &&
      tokens[i - 1]?.text !== '?.',
  );
  return index < 0 ? undefined : tokens[index]!.start + 1;
}

/** A token as a message quotes it: strings as written (cut when long), the rest in quotes. */
function quote(token: string): string {
  if (token === '\n') return 'line break';
  const cut = token.length > 20 ? `${token.slice(0, 19)}…` : token;
  return cut.length > 1 && (cut.startsWith('"') || cut.startsWith("'")) ? cut : `'${cut}'`;
}

// --- parsing ------------------------------------------------------------------------------------

const OPERATORS = 'one of + - * / ^';
const VALUE = "a number, a symbol or '('";
const ALLOWED_OPERATORS = new Set(['add', 'subtract', 'multiply', 'divide', 'pow', 'unaryMinus', 'unaryPlus']);
const RELATIONS = ['<', '>', '<=', '>=', '==', '!='];

/** What mathjs's syntax errors ask for, as the messages say it to a student. */
const SYNTAX_EXPECTED: readonly (readonly [RegExp, string])[] = [
  [/^(Value expected|Unexpected end of expression)/, 'a value'],
  [/^Parenthesis \) expected/, "')'"],
  [/^(Parenthesis \] expected|End of matrix \] expected)/, "']'"],
  [/^Digit expected/, 'a digit'],
  [/^End of string " expected/, 'a closing "'],
  [/^End of string ' expected/, "a closing '"],
  [/^(Unexpected operator|Unexpected part)/, OPERATORS],
  [/^Syntax error in part/, VALUE],
];

interface Problem {
  readonly problem: string;
  /** Undefined when the scan cannot find it; a located problem is reported first. */
  readonly column: number | undefined;
  readonly expected: string;
}

/**
 * Parses and checks a formula over the given symbols (besides pi and e, which are reserved).
 * Throws ExpressionError, naming the leftmost problem, for anything but numbers, the symbols,
 * + − * / ^ (implicit multiplication `2x` too) and the whitelisted functions; `what` (a
 * parameter's name) starts the message.
 */
export function parseUserExpression(
  text: string,
  symbols: readonly string[],
  options: { what?: string } = {},
): UserExpression {
  const fail = (problem: string, column: number, expected: string): never => {
    throw new ExpressionError(options.what === undefined ? problem : `${options.what}: ${problem}`, column, expected);
  };
  checkSymbols(symbols);
  const tokens = scan(text);
  if (tokens.length === 0) fail('empty formula', 1, 'a value');
  let depth = 0;
  for (const token of tokens) {
    if (token.kind !== 'delimiter') continue;
    if (OPENING.includes(token.text) && ++depth > MAX_NESTING) {
      fail(`${quote(token.text)} nested too deeply`, token.start + 1, `at most ${MAX_NESTING} levels of brackets`);
    } else if (CLOSING.includes(token.text)) depth = Math.max(0, depth - 1);
  }
  const excess = tokens[MAX_TOKENS];
  if (excess) fail('formula too long', excess.start + 1, `at most ${MAX_TOKENS} numbers, names and operators`);

  let node: MathNode;
  try {
    node = math.parse(text);
  } catch (error) {
    const column = error instanceof SyntaxError && 'char' in error && typeof error.char === 'number' ? error.char : 1;
    const token = tokens.find((t) => t.start === column - 1)?.text ?? text[column - 1];
    const message = error instanceof Error ? error.message : '';
    const expected = SYNTAX_EXPECTED.find(([pattern]) => pattern.test(message))?.[1] ?? 'a formula';
    return fail(`unexpected ${token === undefined ? 'end' : quote(token)}`, column, expected);
  }

  const known = new Set(symbols);
  const used = new Set<string>();
  const problems: Problem[] = [];
  const calls = new Map<string, number>();
  const refuse = (token: Token | undefined, expected: string) =>
    problems.push({
      problem: token ? `unexpected ${quote(token.text)}` : 'unexpected part',
      column: token && token.start + 1,
      expected,
    });
  /** The first operator (or named operator: and, mod, …) written as one of `texts`. */
  const written = (texts: readonly string[]) =>
    tokens.find((t) => (t.kind === 'delimiter' || t.kind === 'name') && texts.includes(t.text));

  const visit = (n: MathNode): void => {
    if (math.isParenthesisNode(n)) visit(n.content);
    else if (math.isConstantNode(n)) {
      const value: unknown = n.value;
      if (typeof value !== 'number') {
        const quoted = typeof value === 'string';
        refuse(
          tokens.find((t) => (quoted ? t.kind === 'string' : t.kind === 'name' && t.text === String(value))),
          'a number',
        );
      } else if (!Number.isFinite(value)) {
        // Infinity, NaN, or a number beyond the doubles (1e999)
        const token = tokens.find(
          (t) => t.text === String(value) || (t.kind === 'number' && !Number.isFinite(Number(t.text))),
        );
        refuse(token, 'a finite number');
      }
    } else if (math.isSymbolNode(n)) {
      if (known.has(n.name)) used.add(n.name);
      else if (CONSTANTS.has(n.name)) return;
      else if (USER_FUNCTIONS.has(n.name)) {
        problems.push({
          problem: `function '${n.name}' without argument`,
          column: symbolColumn(tokens, n.name),
          expected: `${n.name}(…)`,
        });
      } else {
        problems.push({
          problem: `unknown symbol '${n.name}'`,
          column: symbolColumn(tokens, n.name),
          expected: `one of ${[...symbols, ...CONSTANTS.keys()].join(', ')}`,
        });
      }
    } else if (math.isOperatorNode(n)) {
      if (!ALLOWED_OPERATORS.has(n.fn)) refuse(written([n.op]), OPERATORS);
      else if ((n as { isPercentage?: boolean }).isPercentage === true) refuse(written(['%']), OPERATORS);
      n.args.forEach(visit);
    } else if (math.isFunctionNode(n)) visitCall(n);
    else if (math.isAccessorNode(n)) {
      refuse(written(n.index.dotNotation ? ['.', '?.'] : ['[', '?.']), OPERATORS);
      visit(n.object);
      if (!n.index.dotNotation) n.index.dimensions.forEach(visit);
    } else if (math.isArrayNode(n)) {
      refuse(written(['[']), VALUE);
      n.items.forEach(visit);
    } else if (math.isObjectNode(n)) {
      refuse(written(['{']), VALUE);
      Object.values(n.properties).forEach(visit);
    } else if (math.isConditionalNode(n)) {
      refuse(written(['?']), OPERATORS);
      [n.condition, n.trueExpr, n.falseExpr].forEach(visit);
    } else if (math.isRangeNode(n)) {
      refuse(written([':']), OPERATORS);
      [n.start, n.end, ...(n.step ? [n.step] : [])].forEach(visit);
    } else if (math.isRelationalNode(n)) {
      refuse(written(RELATIONS), OPERATORS);
      n.params.forEach(visit);
    } else if (math.isBlockNode(n)) {
      refuse(written([';', '\n']), 'a single formula');
      n.blocks.forEach((block) => visit(block.node));
    } else if (math.isAssignmentNode(n) || math.isFunctionAssignmentNode(n)) {
      // Not into the target: in `x = 2` the `=` is the mistake, whether or not x is a symbol.
      refuse(written(['=']), "a formula without '='");
    } else refuse(undefined, VALUE);
  };

  const visitCall = (n: FunctionNode<unknown>): void => {
    if ((n as { optional?: boolean }).optional === true) refuse(written(['?.']), "'('");
    if (!math.isSymbolNode(n.fn)) {
      // Only `a.b(…)` and `a[1](…)` get here; the accessor is refused on its own.
      visit(n.fn as MathNode);
      n.args.forEach(visit);
      return;
    }
    const name = n.fn.name;
    const occurrence = calls.get(name) ?? 0;
    calls.set(name, occurrence + 1);
    const arity = USER_FUNCTIONS.get(name);
    const column = callColumn(tokens, name, occurrence);
    if (arity === undefined && (known.has(name) || CONSTANTS.has(name))) {
      problems.push({ problem: `symbol '${name}' used as a function`, column, expected: `${name}*(…) to multiply` });
    } else if (arity === undefined) {
      problems.push({ problem: `unknown function '${name}'`, column, expected: FUNCTION_LIST });
    } else if (n.args.length !== arity) {
      problems.push({
        problem: `wrong number of arguments to '${name}'`,
        column,
        expected: arity === 1 ? '1 argument' : `${arity} arguments`,
      });
    }
    // after counting this call: the calls are counted in the order they are written
    n.args.forEach(visit);
  };

  visit(node);
  const first = problems.reduce<Problem | undefined>(
    (best, p) => (best === undefined || (p.column ?? Infinity) < (best.column ?? Infinity) ? p : best),
    undefined,
  );
  if (first) fail(first.problem, first.column ?? 1, first.expected);
  return { node, symbols: used, text };
}

/** pi and e always mean the constants: mathjs's simplify rewrites log(e) to 1 whatever e stands for. */
function checkSymbols(symbols: readonly string[]): void {
  const reserved = symbols.find((name) => CONSTANTS.has(name));
  if (reserved !== undefined) throw new Error(`'${reserved}' is a constant and cannot name a symbol`);
}

// --- compiling ----------------------------------------------------------------------------------

/**
 * Every function a compiled tree may call: the user's, and those mathjs's derivative and ours
 * emit (tan′ = sec², tanh′ = sech², abs′ = sign).
 */
const UNARY: ReadonlyMap<string, (x: number) => number> = new Map([
  ['sin', sin],
  ['cos', cos],
  ['tan', tan],
  ['asin', asin],
  ['acos', acos],
  ['atan', atan],
  ['sinh', sinh],
  ['cosh', cosh],
  ['tanh', tanh],
  ['exp', exp],
  ['log', log],
  ['log10', log10],
  ['sqrt', Math.sqrt],
  ['abs', Math.abs],
  ['sec', (x: number) => 1 / cos(x)],
  ['sech', (x: number) => 1 / cosh(x)],
  ['sign', Math.sign],
]);
const BINARY: ReadonlyMap<string, (x: number, y: number) => number> = new Map([
  ['atan2', atan2],
  ['min', Math.min],
  ['max', Math.max],
]);

/**
 * Integer powers up to this are products (by squaring: at most 2·log₂ n roundings), cheaper than
 * pow and as exact as a student's formula needs.
 */
const MAX_MULTIPLIED_POWER = 32;

type Evaluator = (values: Float64Array) => number;

/** A compiled subtree; `constant` is its value when it reads no symbol, so the parent folds it. */
interface Compiled {
  readonly evaluate: Evaluator;
  readonly constant?: number;
}

const NO_VALUES = new Float64Array(0);

function constant(value: number): Compiled {
  return { evaluate: () => value, constant: value };
}

function combine(children: readonly Compiled[], evaluate: Evaluator): Compiled {
  return children.every((child) => child.constant !== undefined) ? constant(evaluate(NO_VALUES)) : { evaluate };
}

function integerPower(base: Evaluator, n: number): Evaluator {
  if (n === 0) return () => 1; // as pow: x⁰ = 1 for every x, NaN too
  if (n === 1) return base;
  if (n === 2) {
    return (values) => {
      const x = base(values);
      return x * x;
    };
  }
  const m = Math.abs(n);
  const product: Evaluator = (values) => {
    let square = base(values);
    let result = 1;
    for (let k = m; ; square *= square) {
      if (k & 1) result *= square;
      k >>>= 1;
      if (k === 0) return result;
    }
  };
  return n > 0 ? product : (values) => 1 / product(values);
}

function power(base: Compiled, exponent: Compiled): Compiled {
  const b = base.evaluate;
  const x = exponent.evaluate;
  const n = exponent.constant;
  if (n === undefined) return combine([base, exponent], (values) => pow(b(values), x(values)));
  if (Number.isInteger(n) && Math.abs(n) <= MAX_MULTIPLIED_POWER) return combine([base], integerPower(b, n));
  return combine([base], (values) => pow(b(values), n));
}

function binary(fn: string, a: Compiled, b: Compiled): Compiled {
  const f = a.evaluate;
  const g = b.evaluate;
  switch (fn) {
    case 'add':
      return combine([a, b], (values) => f(values) + g(values));
    case 'subtract':
      return combine([a, b], (values) => f(values) - g(values));
    case 'multiply':
      return combine([a, b], (values) => f(values) * g(values));
    case 'divide':
      return combine([a, b], (values) => f(values) / g(values));
    case 'pow':
      return power(a, b);
    default:
      throw new Error(`cannot compile the operator ${fn}`);
  }
}

function isEuler(node: MathNode): boolean {
  return math.isParenthesisNode(node) ? isEuler(node.content) : math.isSymbolNode(node) && node.name === 'e';
}

/**
 * The formula as a function of `values`, where values[i] is the value of symbols[i]. The walk
 * happens once, here: the result is closures over closures that allocate nothing per call.
 * A symbol missing from `symbols` is the caller's bug, an Error rather than an ExpressionError.
 */
export function compileExpression(
  expr: UserExpression | MathNode,
  symbols: readonly string[],
): (values: Float64Array) => number {
  checkSymbols(symbols);
  const index = new Map<string, number>();
  symbols.forEach((name, i) => {
    if (!index.has(name)) index.set(name, i);
  });

  const walk = (node: MathNode): Compiled => {
    if (math.isParenthesisNode(node)) return walk(node.content);
    if (math.isConstantNode(node)) {
      const value: unknown = node.value;
      if (typeof value !== 'number') throw new Error(`cannot compile the constant ${String(value)}`);
      return constant(value);
    }
    if (math.isSymbolNode(node)) {
      const i = index.get(node.name);
      if (i !== undefined) return { evaluate: (values) => values[i]! };
      const value = CONSTANTS.get(node.name);
      if (value === undefined) throw new Error(`symbol '${node.name}' is not among ${symbols.join(', ')}`);
      return constant(value);
    }
    if (math.isOperatorNode(node)) {
      const [base, exponent] = node.args;
      // e^u is exp(u), closer than pow with e rounded; mathjs writes the derivative of eᵘ as e ^ u
      if (node.fn === 'pow' && base && exponent && node.args.length === 2 && isEuler(base)) {
        const u = walk(exponent);
        const f = u.evaluate;
        return combine([u], (values) => exp(f(values)));
      }
      const args = node.args.map(walk);
      const [a, b] = args;
      if (args.length === 1 && a) {
        const f = a.evaluate;
        if (node.fn === 'unaryPlus') return a;
        if (node.fn === 'unaryMinus') return combine([a], (values) => -f(values));
      }
      // simplify leaves sums and products of any length
      if (a && b && (args.length === 2 || node.fn === 'add' || node.fn === 'multiply')) {
        return args.slice(1).reduce((left, right) => binary(node.fn, left, right), a);
      }
      throw new Error(`cannot compile the operator ${node.op} with ${args.length} arguments`);
    }
    if (math.isFunctionNode(node) && math.isSymbolNode(node.fn)) {
      const name = node.fn.name;
      const args = node.args.map(walk);
      const [a, b] = args;
      const unary = UNARY.get(name);
      if (unary && a && args.length === 1) {
        const f = a.evaluate;
        return combine(args, (values) => unary(f(values)));
      }
      const two = BINARY.get(name);
      if (two && a && b && args.length === 2) {
        const f = a.evaluate;
        const g = b.evaluate;
        return combine(args, (values) => two(f(values), g(values)));
      }
      throw new Error(`cannot compile ${name} with ${args.length} arguments`);
    }
    throw new Error(`cannot compile a ${node.type}`);
  };

  return walk(math.isNode(expr) ? expr : expr.node).evaluate;
}

// --- differentiating ----------------------------------------------------------------------------

/**
 * Functions differentiated here rather than by mathjs: it has no rule for atan2, min, max or
 * sign, and writes abs′(u) as abs(u)/u, which is NaN at 0 where sign(u) is a subgradient.
 */
const OWN_RULES = new Set(['abs', 'sign', 'atan2', 'min', 'max']);

const add = (a: MathNode, b: MathNode) => new math.OperatorNode('+', 'add', [a, b]);
const subtract = (a: MathNode, b: MathNode) => new math.OperatorNode('-', 'subtract', [a, b]);
const multiply = (a: MathNode, b: MathNode) => new math.OperatorNode('*', 'multiply', [a, b]);
const divide = (a: MathNode, b: MathNode) => new math.OperatorNode('/', 'divide', [a, b]);
const square = (a: MathNode) => new math.OperatorNode('^', 'pow', [a, new math.ConstantNode(2)]);
const call = (name: string, ...args: MathNode[]) => new math.FunctionNode(new math.SymbolNode(name), args);

/** Whether the formula reads the symbol (a rate that depends on a species). */
export function reads(node: MathNode, variable: string): boolean {
  return node.filter((n) => math.isSymbolNode(n) && n.name === variable).length > 0;
}

/**
 * d node / d variable, unsimplified. Each call of an own-rule function that reads the variable
 * stands in for a placeholder symbol Tᵢ, so mathjs applies the chain rule around it:
 * d/dv F(v, T₁, …) = ∂F/∂v + Σ ∂F/∂Tᵢ · dTᵢ/dv, with dTᵢ/dv from the rules below.
 */
function derive(node: MathNode, variable: string): MathNode {
  const own: { readonly name: string; readonly original: FunctionNode }[] = [];
  const standIn = node.transform((n) => {
    if (!math.isFunctionNode(n) || !OWN_RULES.has(n.fn.name) || !n.args.some((arg) => reads(arg, variable))) return n;
    // No parsed name can start with a NUL character, so the placeholder meets no symbol.
    const name = `\u0000${own.length}`;
    own.push({ name, original: n });
    return new math.SymbolNode(name);
  });
  let derivative = math.derivative(standIn, new math.SymbolNode(variable), { simplify: false });
  for (const { name, original } of own) {
    const outer = math.derivative(standIn, new math.SymbolNode(name), { simplify: false });
    derivative = add(derivative, multiply(outer, ownDerivative(original, variable)));
  }
  const originals = new Map(own.map(({ name, original }) => [name, original]));
  return derivative.transform((n) => (math.isSymbolNode(n) && originals.get(n.name)?.cloneDeep()) || n);
}

function ownDerivative(f: FunctionNode, variable: string): MathNode {
  const [u, w] = f.args.map((arg) => arg.cloneDeep());
  if (!u) throw new Error(`cannot differentiate ${f.fn.name} without arguments`);
  const du = derive(u, variable);
  if (f.fn.name === 'abs') return multiply(call('sign', u), du);
  if (f.fn.name === 'sign') return new math.ConstantNode(0);
  if (!w) throw new Error(`cannot differentiate ${f.fn.name} with one argument`);
  const dw = derive(w, variable);
  if (f.fn.name === 'atan2') {
    // atan2(u, w)′ = (w u′ − u w′) / (u² + w²), also where w = 0 (unlike atan(u/w)′)
    return divide(subtract(multiply(w, du), multiply(u, dw)), add(square(u.cloneDeep()), square(w.cloneDeep())));
  }
  // min and max are (u + w ∓ |u − w|) / 2, so their derivative is (u′ + w′ ∓ sign(u − w)(u′ − w′)) / 2
  const kink = multiply(call('sign', subtract(u, w)), subtract(du.cloneDeep(), dw.cloneDeep()));
  const sum = add(du, dw);
  return divide(f.fn.name === 'min' ? subtract(sum, kink) : add(sum, kink), new math.ConstantNode(2));
}

/** mathjs's rule that expands a power of a product, (n1·n2)^n3 → n1^n3·n2^n3, found by its text. */
const POWER_OF_PRODUCT = '(n1*n2)^n3 -> n1^n3 * n2^n3';

interface RealSimplify {
  readonly rules: SimplifyRule[];
  readonly context: SimplifyContext;
}
let realSimplify: RealSimplify | null = null;

/**
 * How `differentiate` simplifies, made on its first call: mathjs builds simplify and the arithmetic
 * it needs lazily, and that costs a tenth of a second or more here, which a page's first frame (and
 * every run that needs no derivative) should not wait for.
 *
 * - The context is mathjs's for real numbers (missing from its types). Its default context takes
 *   every operation for total and rewrites (x^2)^0.5 to x, whose derivative 1 is wrong for x < 0;
 *   this one also writes rate laws' derivatives shorter: k/(A + 1)^2 for k*A/(1+A).
 * - The rules are mathjs's without the expansion of a power of a product, which is wrong for real
 *   numbers ((−1·−1)^½ is 1, (−1)^½·(−1)^½ is not real) and, with n/n1 → n·n1^−1 and n^−1 → 1/n,
 *   sends simplify round a loop that never ends: (a/b)^(−x), the derivative of any (c/2)^(x − 3),
 *   froze the page. A rule list that no longer holds it once is a mathjs upgrade to look at.
 */
function simplifyForReals(): RealSimplify {
  if (realSimplify) return realSimplify;
  const rules = math.simplify.rules.filter(
    (rule) => !(typeof rule === 'object' && 's' in rule && rule.s === POWER_OF_PRODUCT),
  );
  if (rules.length !== math.simplify.rules.length - 1)
    throw new Error(`mathjs's simplify rules no longer hold '${POWER_OF_PRODUCT}' once`);
  const context = (math.simplify as typeof math.simplify & { realContext: SimplifyContext }).realContext;
  realSimplify = { rules, context };
  return realSimplify;
}

/**
 * ∂expr/∂variable, simplified by mathjs's rules as its derivative does by default, though for real
 * numbers (simplifyForReals), and only by its cheap simplifyCore where the full rules would be slow.
 * In nodes compileExpression compiles.
 */
export function differentiate(expr: UserExpression | MathNode, variable: string): MathNode {
  const core = math.simplifyCore(derive(math.isNode(expr) ? expr : expr.node, variable));
  if (core.filter(() => true).length > MAX_SIMPLIFIED) return core;
  const { rules, context } = simplifyForReals();
  try {
    return math.simplify(core, rules, {}, { context });
  } catch {
    // simplify folds a constant such as (-1)^0.5 into a complex number, then cannot write it as a node
    return core;
  }
}

/** A derivative (or any tree) as a student reads it, in mathjs's syntax. */
export function formatExpression(node: MathNode): string {
  return node.toString();
}

/** The formula with its symbols renamed (a species `lambda` printed as `c_lambda` in a Python script); function names stay. */
export function renameSymbols(node: MathNode, rename: (name: string) => string): MathNode {
  return node.transform((child, path) =>
    child.type === 'SymbolNode' && path !== 'fn' && !CONSTANTS.has((child as unknown as { name: string }).name)
      ? new math.SymbolNode(rename((child as unknown as { name: string }).name))
      : child,
  );
}
