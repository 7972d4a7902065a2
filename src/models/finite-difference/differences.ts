import type { MathNode } from 'mathjs';
import {
  ExpressionError,
  compileExpression,
  differentiate,
  formatExpression,
  parseUserExpression,
} from '../../core/userExpression';
import { leastSquaresSlope } from '../../core/leastSquares';
import { log10, pow } from '../../core/libm';

/**
 * The computing half of `finite-difference` (loaded on first use, with mathjs): the typed f, its
 * exact derivatives by symbolic differentiation, the table of |error| against h of the four
 * difference quotients and Richardson's extrapolation, and what the table shows (the slopes, the
 * round-off floor, the optimal h of each scheme).
 */

/** The schemes, in the table's column order after h. */
export const SCHEMES = ['forward', 'backward', 'central', 'central2', 'richardson'] as const;
export type Scheme = (typeof SCHEMES)[number];

/** The order of each scheme's truncation error, h^order, for an f whose derivatives do not vanish at x0. */
export const ORDERS: Readonly<Record<Scheme, number>> = {
  forward: 1,
  backward: 1,
  central: 2,
  central2: 2,
  richardson: 4,
};

/** The unit round-off of a double, 2^−53: each value of f is taken to be off by at most u·|f|. */
export const UNIT_ROUNDOFF = Number.EPSILON / 2;

/** The table spans h = 1 down to 1e-12. */
export const DECADES = 12;
/** Slopes are fitted where h ≤ this, where the leading truncation term stands for the whole error. */
export const FIT_MAX_H = 0.1;
/** … and where the error is this many times the round-off it could hold at most: truncation, not noise. */
export const TRUNCATION_MARGIN = 1000;

/** Derivatives past this size (nodes) are not taken further: f^(5) of a long formula can swell to megabytes. */
const MAX_DERIVATIVE_NODES = 4000;
/** The derivatives the schemes' truncation terms read: f′ to f^(5). */
const HIGHEST_ORDER = 5;

/**
 * For each scheme: the derivative its leading truncation term holds, its constant c in
 * c·|f^(k)|·h^order, and the constant r of its worst-case round-off r·u·F/h^(order of h in the
 * denominator), where F bounds |f| on the stencil.
 */
const ERROR_MODEL: Readonly<
  Record<Scheme, { derivative: number; truncation: number; roundoff: number; power: number }>
> = {
  // (f(x+h) − f(x))/h = f′ + h f″/2 + …; two values off by u·F each, over h.
  forward: { derivative: 2, truncation: 1 / 2, roundoff: 2, power: 1 },
  backward: { derivative: 2, truncation: 1 / 2, roundoff: 2, power: 1 },
  // (f(x+h) − f(x−h))/2h = f′ + h² f‴/6 + …
  central: { derivative: 3, truncation: 1 / 6, roundoff: 1, power: 1 },
  // (f(x+h) − 2f(x) + f(x−h))/h² = f″ + h² f⁗/12 + …; four u·F over h².
  central2: { derivative: 4, truncation: 1 / 12, roundoff: 4, power: 2 },
  // (4 D(h/2) − D(h))/3 = f′ − h⁴ f⁽⁵⁾/480 + …; (4·2uF/h + uF/h)/3 = 3uF/h.
  richardson: { derivative: 5, truncation: 1 / 480, roundoff: 3, power: 1 },
};

export interface Differentiated {
  readonly text: string;
  /** f at x. */
  readonly f: (x: number) => number;
  /**
   * f^(order) at x, for order 1 (f′) to 5, or null past the last derivative small enough to take
   * (MAX_DERIVATIVE_NODES). Each is differentiated when first asked for: the table and its check
   * read f′ and f″, and only the analysis's truncation terms read f‴ to f⁽⁵⁾, which cost a page's
   * and a worker's first frame three more passes of mathjs's simplify.
   */
  readonly derivative: (order: number) => ((x: number) => number) | null;
  /** f′ and f″ as a student reads them. */
  readonly formulas: readonly string[];
}

/** The last few functions differentiated: a slider on x0 reuses its f's derivatives. */
const cache = new Map<string, Differentiated>();
const CACHE_SIZE = 8;

/** What does not read in the text of f (its column and what was expected), or null. */
export function checkFunction(text: string): string | null {
  try {
    parseUserExpression(text, ['x']);
    return null;
  } catch (error) {
    if (error instanceof ExpressionError) return error.message;
    throw error;
  }
}

/** f and its derivatives, parsed (never executed) and differentiated once per text. */
export function differentiated(text: string): Differentiated {
  const known = cache.get(text);
  if (known) return known;
  const expression = parseUserExpression(text, ['x']);
  // nodes[k − 1] is f^(k), taken in order as far as asked, and not past one too large to take further.
  const nodes: MathNode[] = [];
  const compiled: ((x: number) => number)[] = [];
  const derivative = (order: number) => {
    while (nodes.length < Math.min(order, HIGHEST_ORDER)) {
      const last = nodes.at(-1) ?? expression.node;
      if (nodes.length > 0 && last.filter(() => true).length > MAX_DERIVATIVE_NODES) break;
      const next = differentiate(last, 'x');
      // Compiled before either list grows: a derivative that does not compile leaves them in step.
      const atXOfNext = atX(compileExpression(next, ['x']));
      nodes.push(next);
      compiled.push(atXOfNext);
    }
    return compiled[order - 1] ?? null;
  };
  derivative(2);
  const result: Differentiated = {
    text,
    f: atX(compileExpression(expression, ['x'])),
    derivative,
    formulas: nodes.slice(0, 2).map(formatExpression),
  };
  if (cache.size >= CACHE_SIZE) cache.delete(cache.keys().next().value!);
  cache.set(text, result);
  return result;
}

function atX(compiled: (values: Float64Array) => number): (x: number) => number {
  const values = new Float64Array(1);
  return (x) => {
    values[0] = x;
    return compiled(values);
  };
}

/**
 * The steps of the table: h = 10^(−k/perDecade), k = 0 … 12·perDecade, from 1 down. Each whole
 * decade is its literal (1e-4, read correctly rounded, where pow(10, −4) may be an ulp off), and a
 * step between two decades is the decade's literal times a power of ten below 1.
 */
export function steps(perDecade: number): Float64Array {
  return Float64Array.from({ length: DECADES * perDecade + 1 }, (_, k) => {
    const decade = Math.floor(k / perDecade);
    const within = k - decade * perDecade;
    const literal = Number(`1e-${decade}`);
    return within === 0 ? literal : literal * pow(10, -within / perDecade);
  });
}

/** The difference quotients at one step h, and the values of f they read. */
export interface Quotients {
  readonly forward: number;
  readonly backward: number;
  readonly central: number;
  readonly central2: number;
  readonly richardson: number;
  /** The largest |f| the quotients read (for the round-off bound). */
  readonly largest: number;
}

/** The four difference quotients and Richardson's extrapolation of the central one, at x0 with step h. */
export function quotients(f: (x: number) => number, x0: number, h: number): Quotients {
  const here = f(x0);
  const right = f(x0 + h);
  const left = f(x0 - h);
  const halfRight = f(x0 + h / 2);
  const halfLeft = f(x0 - h / 2);
  const central = (right - left) / (2 * h);
  const centralHalf = (halfRight - halfLeft) / h;
  return {
    forward: (right - here) / h,
    backward: (here - left) / h,
    central,
    central2: (right - 2 * here + left) / (h * h),
    richardson: (4 * centralHalf - central) / 3,
    largest: Math.max(Math.abs(here), Math.abs(right), Math.abs(left), Math.abs(halfRight), Math.abs(halfLeft)),
  };
}

/** The exact values each scheme approximates: f′(x0), and f″(x0) for central2. */
function exactOf(scheme: Scheme, exact: number, exact2: number): number {
  return scheme === 'central2' ? exact2 : exact;
}

/**
 * Where the table's stencils read f: x0 ± h and x0 ± h/2 for every h, with x0 itself. The first
 * place where f or a derivative the table needs is not finite, as a message, or null.
 */
export function problemOf(text: string, x0: number, perDecade: number): string | null {
  const { f, derivative } = differentiated(text);
  const at = (x: number) => String(Number(x.toPrecision(12)));
  if (!Number.isFinite(f(x0))) return `f=${text} is ${f(x0)} at x0=${at(x0)}: f must be finite there`;
  for (const [k, name] of [
    [0, 'f′'],
    [1, 'f″'],
  ] as const) {
    const value = derivative(k + 1)?.(x0) ?? Number.NaN;
    if (!Number.isFinite(value))
      return `${name}(x0) of f=${text} is ${value} at x0=${at(x0)}: the exact derivatives must be finite there`;
  }
  for (const h of steps(perDecade))
    for (const x of [x0 + h, x0 - h, x0 + h / 2, x0 - h / 2])
      if (!Number.isFinite(f(x)))
        return `f=${text} is ${f(x)} at x = ${at(x)} (x0 ${x > x0 ? '+' : '−'} ${at(Math.abs(x - x0))}, with x0=${at(x0)}): the table reads f at x0 ± h and x0 ± h/2 for every h from 1 to 1e-${DECADES}, so f must be finite on [x0 − 1, x0 + 1]`;
  // Finite values of f can still overflow a quotient (1e308·sin x over h²).
  for (const row of errorTable(text, x0, perDecade)) {
    const bad = row.findIndex((value) => !Number.isFinite(value));
    if (bad > 0)
      return `f=${text} is too large for the ${SCHEMES[bad - 1]} quotient: its error is ${row[bad]} at h = ${at(row[0]!)} (x0=${at(x0)}); scale f down`;
  }
  return null;
}

/**
 * The last table and analysis made, by their parameters: the check, the run, the plots' redraws
 * and the description all ask for the same ones.
 */
let lastTable: { readonly key: string; readonly rows: readonly Float64Array[] } | null = null;
let lastAnalysis: { readonly key: string; readonly analysis: DifferenceAnalysis } | null = null;
const keyOf = (text: string, x0: number, perDecade: number) => `${text}\u0000${x0}\u0000${perDecade}`;

/** The rows h, then |error| of each scheme, from h = 1 down (shared: read them, never write). */
export function errorTable(text: string, x0: number, perDecade: number): readonly Float64Array[] {
  const key = keyOf(text, x0, perDecade);
  if (lastTable?.key === key) return lastTable.rows;
  const { f, derivative } = differentiated(text);
  const exact = derivative(1)!(x0);
  const exact2 = derivative(2)!(x0);
  const rows = Array.from(steps(perDecade), (h) => {
    const q = quotients(f, x0, h);
    return Float64Array.of(h, ...SCHEMES.map((scheme) => Math.abs(q[scheme] - exactOf(scheme, exact, exact2))));
  });
  lastTable = { key, rows };
  return rows;
}

export interface SchemeFit {
  /** The least-squares slope of log10|error| against log10 h over the truncation-dominated range. */
  readonly slope: number;
  /** That range of h, smallest first. */
  readonly range: readonly [number, number];
  readonly points: number;
}

export type DifferenceAnalysis = {
  /** f′(x0) and f″(x0), from the symbolic derivatives. */
  readonly exact: number;
  readonly exact2: number;
  /** The derivatives as formulas. */
  readonly derivative: string;
  readonly derivative2: string;
  /** The nominal orders of the schemes. */
  readonly orders: Readonly<Record<Scheme, number>>;
  /**
   * The fitted slopes. A scheme with no truncation-dominated range of h (a quotient exact for this
   * f, all round-off) has none: it is left out, as every figure that does not exist is.
   */
  readonly slopes: Readonly<Partial<Record<Scheme, number>>>;
  /** The ranges of h the slopes are fitted over, and the points in each. */
  readonly fits: Readonly<Partial<Record<Scheme, SchemeFit>>>;
  /**
   * The h that balances the leading truncation term against the worst-case round-off. Left out
   * where that term's derivative vanishes at x0 (the scheme is then better than its order there)
   * or f and x0·f′ vanish together (nothing for round-off to scale with).
   */
  readonly h_opt: Readonly<Partial<Record<Scheme, number>>>;
  /** The smallest error in the table and the h it is at: the floor that round-off sets. */
  readonly floor: Readonly<Record<Scheme, { readonly h: number; readonly error: number }>>;
};

/** The table's facts, from its rows and the exact derivatives. */
export function differenceAnalysis(text: string, x0: number, perDecade: number): DifferenceAnalysis {
  const key = keyOf(text, x0, perDecade);
  if (lastAnalysis?.key !== key) lastAnalysis = { key, analysis: analysed(text, x0, perDecade) };
  return lastAnalysis.analysis;
}

function analysed(text: string, x0: number, perDecade: number): DifferenceAnalysis {
  const { f, derivative, formulas } = differentiated(text);
  const exact = derivative(1)!(x0);
  const exact2 = derivative(2)!(x0);
  const rows = errorTable(text, x0, perDecade);
  const arguments_ = Math.abs(x0) * Math.abs(exact);
  const scale = Math.abs(f(x0)) + arguments_;
  /** Each scheme's value (its column in the rows after h), leaving out the schemes that have none. */
  // The largest |f| each row's stencil reads, with the rounding of x0 ± h: the round-off scale, once a row.
  const stencilScale = rows.map(
    (row) => quotients(f, x0, row[0]!).largest + (Math.abs(x0) + row[0]!) * Math.abs(exact),
  );
  const per = <T>(value: (scheme: Scheme, column: number) => T | null) =>
    Object.fromEntries(
      SCHEMES.flatMap((scheme, i) => {
        const found = value(scheme, i + 1);
        return found === null ? [] : [[scheme, found]];
      }),
    ) as Partial<Record<Scheme, T>>;

  const fits = per((scheme, column) => {
    const model = ERROR_MODEL[scheme];
    const x: number[] = [];
    const y: number[] = [];
    const fitted: number[] = [];
    for (const [r, row] of rows.entries()) {
      const h = row[0]!;
      if (h > FIT_MAX_H * (1 + 1e-12)) continue;
      const roundoff = (model.roundoff * UNIT_ROUNDOFF * stencilScale[r]!) / pow(h, model.power);
      const error = row[column]!;
      if (!(error > TRUNCATION_MARGIN * roundoff)) break;
      x.push(log10(h));
      y.push(log10(error));
      fitted.push(h);
    }
    if (x.length < 3) return null;
    return { slope: leastSquaresSlope(x, y), range: [fitted.at(-1)!, fitted[0]!] as const, points: x.length };
  });

  const h_opt = per((scheme) => {
    const model = ERROR_MODEL[scheme];
    const high = derivative(model.derivative)?.(x0);
    if (high === undefined || !Number.isFinite(high) || high === 0 || scale === 0) return null;
    // d/dh [c·|f^(k)|·h^p + r·u·F/h^q] = 0, with p = order and q = power: h^(p+q) = q·r·u·F / (p·c·|f^(k)|).
    const p = ORDERS[scheme];
    const q = model.power;
    const h = pow((q * model.roundoff * UNIT_ROUNDOFF * scale) / (p * model.truncation * Math.abs(high)), 1 / (p + q));
    return Number.isFinite(h) ? h : null;
  });

  const floor = per((_, column) => {
    let best = rows[0]!;
    for (const row of rows) if (row[column]! < best[column]!) best = row;
    return { h: best[0]!, error: best[column]! };
  }) as Record<Scheme, { h: number; error: number }>;

  return {
    exact,
    exact2,
    derivative: formulas[0] ?? '',
    derivative2: formulas[1] ?? '',
    orders: ORDERS,
    slopes: per((scheme) => fits[scheme]?.slope ?? null),
    fits,
    h_opt,
    floor,
  };
}

/**
 * The slope of log10|error| against log10 h, fitted by least squares over a window of `width` rows
 * centred on each row (one decade: the noise of round-off averages out, a change of regime
 * shows). Zero errors (a quotient exact at that h) are left out of a window; a window with fewer
 * than three points left has no slope (null).
 */
export function windowSlopes(h: readonly number[], error: readonly number[], width: number): (number | null)[] {
  const half = Math.floor(width / 2);
  return h.map((_, i) => {
    const x: number[] = [];
    const y: number[] = [];
    for (let j = Math.max(0, i - half); j <= Math.min(h.length - 1, i + half); j++)
      if (error[j]! > 0) {
        x.push(log10(h[j]!));
        y.push(log10(error[j]!));
      }
    return x.length >= 3 ? leastSquaresSlope(x, y) : null;
  });
}
