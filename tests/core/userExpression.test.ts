import fc from 'fast-check';
import { all, create } from 'mathjs';
import { describe, expect, it } from 'vitest';
import {
  ExpressionError,
  compileExpression,
  differentiate,
  formatExpression,
  parseUserExpression,
} from '../../src/core/userExpression';

const SYMBOLS = ['x', 'A', 'k'];

/** Node 20's V8 (11.x) runs fdlibm for Math's functions, as src/core/libm.ts does: the same bits. */
const RUNS_FDLIBM = Number(process.versions.v8.split('.')[0]) <= 11;

/** The formula's value with x, A and k as given. */
function valueOf(text: string, x: number, A = 2, k = 3): number {
  return compileExpression(parseUserExpression(text, SYMBOLS), SYMBOLS)(Float64Array.of(x, A, k));
}

/** The ExpressionError a text raises (the test fails when it raises none, or another error). */
function refusal(text: string, symbols: readonly string[] = SYMBOLS): ExpressionError {
  try {
    parseUserExpression(text, symbols);
  } catch (error) {
    if (error instanceof ExpressionError) return error;
    throw error;
  }
  throw new Error(`${JSON.stringify(text)} was accepted`);
}

/** |a − b| within `tolerance`, relative where |b| is above 1; ±∞ and NaN exactly. */
function expectNear(actual: number, expected: number, tolerance: number) {
  if (!Number.isFinite(expected)) return expect(actual).toBe(expected);
  expect(Math.abs(actual - expected)).toBeLessThanOrEqual(tolerance * Math.max(1, Math.abs(expected)));
}

describe('compileExpression: the values of a formula', () => {
  it.each([
    ['k*A/(1+A)', 1, 2, 3, 2],
    ['2x + 3', 4, 0, 0, 11],
    ['2 x A', 4, 0.5, 0, 4],
    ['x^2', 3, 0, 0, 9],
    ['x^3', -2, 0, 0, -8],
    ['x^-2', 2, 0, 0, 0.25],
    ['x^0', 0, 0, 0, 1],
    ['x^0.5', 4, 0, 0, 2],
    ['x^40', 2, 0, 0, 1099511627776],
    ['x^A', 2, 10, 0, 1024],
    ['-x^2', 3, 0, 0, -9],
    ['2^3^2', 0, 0, 0, 512],
    ['+x - -A', 1, 2, 0, 3],
    ['(x + A) / (x - A)', 3, 1, 0, 2],
    ['x / A / k', 12, 2, 3, 2],
    ['1.5e2 + .5 + 0x10', 0, 0, 0, 166.5],
    ['log(e)', 0, 0, 0, 1],
    ['log10(1000)', 0, 0, 0, 3],
    ['sqrt(16)', 0, 0, 0, 4],
    ['abs(-3) + abs(x)', -2, 0, 0, 5],
    ['min(x, A) + max(x, A)', 3, 5, 0, 8],
    ['exp(0) + sin(0) + tanh(0) + sinh(0) + cosh(0)', 0, 0, 0, 2],
    ['cos(pi)', 0, 0, 0, -1],
    ['atan2(0, -1)', 0, 0, 0, Math.PI],
  ])('%s at x=%s, A=%s, k=%s is %s', (text, x, A, k, expected) => {
    expect(valueOf(text, x, A, k)).toBe(expected);
  });

  it.each([
    ['sin(pi/6)', 0.5],
    ['tan(pi/4)', 1],
    ['asin(1) - pi/2', 0],
    ['acos(0.5)', Math.PI / 3],
    ['atan(1)', Math.PI / 4],
    ['atan2(1, 1)', Math.PI / 4],
    ['e^2', Math.E * Math.E],
    ['exp(1) - e', 0],
    ['pi', Math.PI],
  ])('%s is %s to the last digits', (text, expected) => {
    expectNear(valueOf(text, 0), expected, 4e-16);
  });

  it('takes sinh, cosh and tanh within a few ulps of Math, from tiny to overflowing arguments', () => {
    const xs = [1e-300, 1e-10, 2e-9, 0.1, 0.3, 0.35, 0.9, 1, 1.5, 5, 21.9, 22.1, 100, 700, 709.9, 710.4, 711];
    for (const x of [...xs, ...xs.map((v) => -v)]) {
      expectNear(valueOf('sinh(x)', x), Math.sinh(x), 1e-15);
      expectNear(valueOf('cosh(x)', x), Math.cosh(x), 1e-15);
      expectNear(valueOf('tanh(x)', x), Math.tanh(x), 1e-15);
    }
    expect(valueOf('sinh(x)', 800)).toBe(Infinity);
    expect(valueOf('cosh(x)', -800)).toBe(Infinity);
    expect(valueOf('tanh(x)', -800)).toBe(-1);
    for (const f of ['sinh', 'cosh', 'tanh']) expect(valueOf(`${f}(x)`, NaN)).toBeNaN();
  });

  it.skipIf(!RUNS_FDLIBM)('takes sinh, cosh and tanh bit for bit as a V8 that runs fdlibm', () => {
    let state = 12345;
    const uniform = () => {
      state = (state * 1103515245 + 12345) % 2147483648;
      return state / 2147483648;
    };
    const mismatches: string[] = [];
    for (const name of ['sinh', 'cosh', 'tanh'] as const) {
      const f = compileExpression(parseUserExpression(`${name}(x)`, ['x']), ['x']);
      for (let i = 0; i < 20000; i++) {
        const x = (uniform() - 0.5) * [1e-8, 2, 50, 1500][i % 4]!;
        if (!Object.is(f(Float64Array.of(x)), Math[name](x))) mismatches.push(`${name}(${x})`);
      }
    }
    expect(mismatches.slice(0, 5)).toEqual([]);
  });

  it('reads values[i] as symbols[i], in the order compileExpression is given', () => {
    const expr = parseUserExpression('A - 10 * k', ['A', 'k']);
    expect(compileExpression(expr, ['k', 'A'])(Float64Array.of(1, 50))).toBe(40);
    expect(compileExpression(expr, ['z', 'A', 'k'])(Float64Array.of(99, 50, 1))).toBe(40);
  });

  it('refuses, as a bug of the caller, a symbol missing from the list and pi or e as a symbol', () => {
    const expr = parseUserExpression('A + k', ['A', 'k']);
    expect(() => compileExpression(expr, ['A'])).toThrow("symbol 'k'");
    expect(() => compileExpression(expr, ['A'])).not.toThrow(ExpressionError);
    expect(() => parseUserExpression('x', ['x', 'e'])).toThrow("'e' is a constant");
    expect(() => compileExpression(expr, ['A', 'k', 'pi'])).toThrow("'pi' is a constant");
  });
});

describe('parseUserExpression: what a formula reads', () => {
  it('names the symbols it reads, not the constants', () => {
    const expr = parseUserExpression('k * A * e^pi', ['A', 'B', 'k']);
    expect([...expr.symbols].sort()).toEqual(['A', 'k']);
    expect(expr.text).toBe('k * A * e^pi');
  });

  it('takes implicit multiplication and comments as mathjs reads them', () => {
    expect(valueOf('2(x + 1)x', 2)).toBe(12);
    expect(valueOf('x # the rest is a comment', 5)).toBe(5);
    expect(valueOf('(x\n+ 1)', 5)).toBe(6);
  });
});

describe('parseUserExpression: every construct outside the whitelist, refused where it stands', () => {
  it.each([
    ['import({}, {})', 1],
    ['evaluate("1")', 1],
    ['parse("x")', 1],
    ['createUnit("foo")', 1],
    ['simplify(x)', 1],
    ['derivative(x, x)', 1],
    ['x = 2', 3],
    ['f(x) = x', 6],
    ['[1,2]', 1],
    ['{a: 1}', 1],
    ['x ? 1 : 2', 3],
    ['x > 1', 3],
    ['x == 1', 3],
    ['x < A < k', 3],
    ['"str"', 1],
    ["1 + 'str'", 5],
    ['2 cm', 3],
    ['x.y', 2],
    ['x?.y', 2],
    ['x[1]', 2],
    ['1:3', 2],
    ['true', 1],
    ['null', 1],
    ['Infinity', 1],
    ['NaN', 1],
    ['1e999', 1],
    ['x % 2', 3],
    ['x mod 2', 3],
    ['5%', 2],
    ['x!', 2],
    ["x'", 2],
    ['x .* A', 3],
    ['x and A', 3],
    ['not x', 1],
    ['~x', 1],
    ['x | A', 3],
    ['x ?? 1', 3],
    ['x to A', 3],
    ['1;2', 2],
    ['x\n2', 2],
    ['sin?.(x)', 4],
    ['x.y(2)', 2],
    ['f(1) > 2', 1],
    ['constructor(x)', 1],
    ['__proto__ + 1', 1],
  ])('%j at column %d', (text, column) => {
    expect(refusal(text).column).toBe(column);
  });

  it.each([
    ['A + y + y', 5, "unknown symbol 'y'"],
    ['2y', 2, "unknown symbol 'y'"],
    ['y2 + y', 1, "unknown symbol 'y2'"],
    ['sin + 1', 1, "function 'sin' without argument"],
    ['k(A + 1)', 1, "symbol 'k' used as a function"],
    ['e(x)', 1, "symbol 'e' used as a function"],
    ['f(x)', 1, "unknown function 'f'"],
    ['pow(x, 2)', 1, "unknown function 'pow'"],
    ['sin()', 1, "wrong number of arguments to 'sin'"],
    ['atan2(x)', 1, "wrong number of arguments to 'atan2'"],
    ['log(x, 2)', 1, "wrong number of arguments to 'log'"],
    ['sin(x) + cos(x, 1)', 10, "wrong number of arguments to 'cos'"],
    ['sin(sin(x, 1))', 5, "wrong number of arguments to 'sin'"],
  ])('%j at column %d: %s', (text, column, problem) => {
    const error = refusal(text);
    expect(error.column).toBe(column);
    expect(error.message).toMatch(new RegExp(`^${problem.replace(/[()]/g, '\\$&')} at column ${column}: `));
  });

  it('finds a symbol as a whole word, not inside a longer name', () => {
    expect(refusal('y2 + y', ['y2']).column).toBe(6);
  });

  it.each([
    ['k*(A+)', 6, "unexpected ')' at column 6: expected a value"],
    ['1 +', 4, 'unexpected end at column 4: expected a value'],
    ['sin(x', 6, "unexpected end at column 6: expected ')'"],
    ['1 2', 3, "unexpected '2' at column 3: expected one of + - * / ^"],
    ['x @ 2', 3, "unexpected '@' at column 3: expected a number, a symbol or '('"],
    ['"abc', 5, 'unexpected end at column 5: expected a closing "'],
    ['2e+', 1, "unexpected '2e+' at column 1: expected a digit"],
    ['', 1, 'empty formula at column 1: expected a value'],
    ['   ', 1, 'empty formula at column 1: expected a value'],
    ['# only a comment', 1, 'empty formula at column 1: expected a value'],
  ])('the syntax error of %j at column %d: %s', (text, column, message) => {
    const error = refusal(text);
    expect(error.column).toBe(column);
    expect(error.message).toBe(message);
  });

  it('says what was expected in one line, with the list of functions or symbols', () => {
    const unknownFunction = refusal('import({}, {})');
    expect(unknownFunction.message).toBe(
      "unknown function 'import' at column 1: expected one of sin, cos, tan, asin, acos, atan, sinh, cosh, tanh, exp, log, log10, sqrt, abs, atan2, min, max",
    );
    expect(unknownFunction.name).toBe('ExpressionError');
    expect(refusal('A + z').expected).toBe('one of x, A, k, pi, e');
    expect(refusal('x = 2').message).toBe("unexpected '=' at column 3: expected a formula without '='");
    expect(refusal('"str"').message).toBe('unexpected "str" at column 1: expected a number');
    expect(() => parseUserExpression('k*A/(1+B)', ['k', 'A'], { what: 'rate law' })).toThrow(
      "rate law: unknown symbol 'B' at column 8: expected one of k, A, pi, e",
    );
  });

  it('refuses formulas too long or too deeply nested for the parser and the derivative', () => {
    expect(refusal('('.repeat(40) + 'x' + ')'.repeat(40)).column).toBe(33);
    expect(refusal('('.repeat(1000) + 'x' + ')'.repeat(1000)).column).toBe(33);
    const long = Array.from({ length: 150 }, () => 'x').join('+');
    expect(refusal(long).message).toMatch(/^formula too long at column 201: /);
  });

  it('throws nothing but ExpressionError, for any text (fast-check)', () => {
    fc.assert(
      fc.property(fc.oneof(fc.string(), fc.string({ unit: 'binary' }), fc.string({ unit: 'grapheme' })), (text) => {
        try {
          parseUserExpression(text, SYMBOLS);
        } catch (error) {
          expect(error).toBeInstanceOf(ExpressionError);
          const column = (error as ExpressionError).column;
          expect(column).toBeGreaterThanOrEqual(1);
          expect(column).toBeLessThanOrEqual(text.length + 1);
        }
      }),
      { numRuns: 2000 },
    );
  });

  /** Texts made of the pieces of formulas, mostly allowed ones, so that many pass the whitelist. */
  const formulaLike = fc
    .array(
      fc.oneof(
        {
          weight: 6,
          arbitrary: fc.constantFrom(
            ...['x', 'A', 'k', 'e', 'pi', '2', '0.5', '1e3', ' ', '+', '-', '*', '/', '^', '(', ')', ','],
            ...['sin(', 'exp(', 'sqrt(', 'abs(', 'atan2(', 'min(', 'log10(', 'tanh(', 'acos('],
          ),
        },
        {
          weight: 1,
          arbitrary: fc.constantFrom(
            ...['y', 'import(', '=', '[', ']', '.', '!', '"', "'", '?', ':', '<', '%', ';', '{', '}', '#', '\n'],
          ),
        },
      ),
      { maxLength: 16 },
    )
    .map((pieces) => pieces.join(''));

  it('on formula-like texts: throws nothing but ExpressionError (fast-check)', () => {
    fc.assert(
      fc.property(formulaLike, (text) => {
        try {
          parseUserExpression(text, SYMBOLS);
        } catch (error) {
          expect(error).toBeInstanceOf(ExpressionError);
        }
      }),
      { numRuns: 3000 },
    );
  });
});

describe('random formulas of the whitelist (fast-check)', () => {
  /**
   * Formulas over x, A, k and pi. Powers only to 2, −1 and 0.5, and e never as a base: there the
   * compiled closures take the same bits as mathjs's evaluate on a V8 that runs fdlibm (x·x is
   * fdlibm's pow(x, 2), exp(u) is not pow(e, u)), so it serves as the oracle to the last bit.
   */
  const { formula } = fc.letrec<{ formula: string }>((tie) => ({
    formula: fc.oneof(
      { depthSize: 'small', maxDepth: 4 },
      fc.constantFrom('x', 'A', 'k', 'pi', '2', '0.5', '3e-1', '10'),
      fc
        .tuple(tie('formula'), fc.constantFrom('+', '-', '*', '/', ' '), tie('formula'))
        .map(([a, op, b]) => `(${a})${op}(${b})`),
      fc.tuple(tie('formula'), fc.constantFrom('2', '-1', '0.5')).map(([a, n]) => `(${a})^${n}`),
      tie('formula').map((a) => `-(${a})`),
      fc
        .tuple(fc.constantFrom('sin', 'cos', 'tan', 'asin', 'acos', 'atan', 'sinh', 'cosh', 'tanh'), tie('formula'))
        .map(([f, a]) => `${f}(${a})`),
      fc.tuple(fc.constantFrom('exp', 'log', 'log10', 'sqrt', 'abs'), tie('formula')).map(([f, a]) => `${f}(${a})`),
      fc
        .tuple(fc.constantFrom('atan2', 'min', 'max'), tie('formula'), tie('formula'))
        .map(([f, a, b]) => `${f}(${a}, ${b})`),
    ),
  }));
  const values = Float64Array.of(0.7, -1.3, 2.1);
  /**
   * Predictable: NaN, as libm gives, where mathjs would answer with a complex number (sqrt(-1)).
   * And exact comparisons: by default mathjs's min(-1, -0.9999999999999999) is the second.
   */
  const mathjs = create(all!, { predictable: true, relTol: 1e-300, absTol: 0 });

  it('pass the whitelist and compile to the value mathjs evaluates', () => {
    fc.assert(
      fc.property(formula, (text) => {
        const value = compileExpression(parseUserExpression(text, SYMBOLS), SYMBOLS)(values);
        // safe only because the text passed the whitelist: never done with user text outside a test
        const oracle: unknown = mathjs.evaluate(text, { x: 0.7, A: -1.3, k: 2.1 });
        expect(typeof oracle).toBe('number');
        expectNear(value, oracle as number, RUNS_FDLIBM ? 0 : 1e-9);
      }),
      { numRuns: 2000 },
    );
  });

  it('differentiate into trees that compile, twice over, to the value of mathjs’s unsimplified derivative', () => {
    fc.assert(
      fc.property(formula, fc.constantFrom('x', 'A', 'k'), (text, variable) => {
        const derivative = differentiate(parseUserExpression(text, SYMBOLS), variable);
        const value = compileExpression(derivative, SYMBOLS)(values);
        // mathjs has no rule for atan2, min and max, and writes abs′(u) as abs(u)/u
        if (!/atan2|min|max|abs/.test(text)) {
          const raw = mathjs.derivative(text, variable, { simplify: false });
          const oracle: unknown = raw.evaluate({ x: 0.7, A: -1.3, k: 2.1 });
          if (Number.isFinite(oracle)) expectNear(value, oracle as number, 1e-6);
        }
        expect(typeof compileExpression(differentiate(derivative, variable), SYMBOLS)(values)).toBe('number');
      }),
      { numRuns: 300 },
    );
  });
});

describe('differentiate: derivatives that compile and match a finite difference', () => {
  /** The central difference of f at x, with a step that balances truncation against rounding. */
  function centralDifference(f: (x: number) => number, x: number): number {
    const h = 1e-5 * Math.max(1, Math.abs(x));
    return (f(x + h) - f(x - h)) / (2 * h);
  }

  it.each([
    ['sin(3x - 1)', [-2, -0.3, 0.4, 1.7]],
    ['cos(x^2)', [-1.2, 0.1, 0.8, 2]],
    ['tan(x/2)', [-2, 0.2, 1.3, 2.9]],
    ['asin(x/2)', [-1.5, 0, 0.4, 1.9]],
    ['acos(x/2)', [-1.9, -0.3, 0.5, 1.5]],
    ['atan(3x)', [-4, -0.2, 0, 0.7]],
    ['sinh(x)', [-3, -0.2, 0.5, 4]],
    ['cosh(2x)', [-2, -0.1, 0.3, 1.5]],
    ['tanh(x)', [-3, -0.4, 0.2, 2]],
    ['exp(-x^2)', [-1.5, -0.1, 0.6, 2]],
    ['log(x^2 + 1)', [-3, -0.5, 0, 2]],
    ['log10(x)', [0.1, 1, 7.5, 40]],
    ['sqrt(x + 3)', [-2.5, 0, 1, 6]],
    ['abs(x - 1)', [-2, 0.5, 1.5, 3]],
    ['atan2(x, 2)', [-3, -0.5, 0, 2]],
    ['atan2(1, x)', [-3, -0.5, 0, 2]],
    ['atan2(x, x^2 - 1)', [-0.5, 0.3, 1, 2]],
    ['min(x, 1)', [-1, 0.5, 2, 3]],
    ['max(x^2, 2 - x)', [-3, 0, 0.5, 2]],
    ['k*x/(1 + x)', [0, 0.5, 2, 10]],
    ['x^3 - 2x^-2 + x^2.5', [0.3, 1, 2.5, 4]],
    ['2^x + x^x + e^(2x)', [0.2, 0.9, 1.5, 2.2]],
    ['sin(abs(x)) * atan2(min(x, 1), x) + max(abs(x), 0.5)', [-2, -0.3, 0.7, 1.8]],
    // A quotient to a power of x: mathjs's own rules simplified its derivative round a loop for ever.
    ['(pi/2)^(sqrt(x^2) - pi)', [-2, -0.5, 0.7, 3]],
    ['(k/2)^(-x) * (x/3)^(x - 1)', [0.5, 1, 2, 4]],
  ])('d/dx %s', (text, points) => {
    const expr = parseUserExpression(text, ['x', 'k']);
    const f = compileExpression(expr, ['x', 'k']);
    const derivative = differentiate(expr, 'x');
    const df = compileExpression(derivative, ['x', 'k']);
    const second = compileExpression(differentiate(derivative, 'x'), ['x', 'k']);
    const at = (g: (values: Float64Array) => number) => (x: number) => g(Float64Array.of(x, 1.7));
    for (const x of points) {
      expectNear(at(df)(x), centralDifference(at(f), x), 1e-7);
      expectNear(at(second)(x), centralDifference(at(df), x), 1e-6);
    }
  });

  it('takes partial derivatives, the other symbols held fixed', () => {
    const expr = parseUserExpression('k*A*B/(1 + K*A)^2', ['A', 'B', 'k', 'K']);
    const symbols = ['A', 'B', 'k', 'K'];
    const at = Float64Array.of(0.8, 1.5, 2, 0.6);
    const f = compileExpression(expr, symbols);
    symbols.forEach((variable, i) => {
      const df = compileExpression(differentiate(expr, variable), symbols);
      const g = (v: number) => f(at.map((value, j) => (j === i ? v : value)));
      expectNear(df(at), centralDifference(g, at[i]!), 1e-7);
    });
    expect(formatExpression(differentiate(expr, 'x'))).toBe('0');
  });

  it('simplifies by mathjs rules for real numbers, and prints the result in mathjs syntax', () => {
    const symbols = ['x', 'k'];
    const format = (text: string) => formatExpression(differentiate(parseUserExpression(text, symbols), 'x'));
    expect(format('k*x/(1+x)')).toBe('k / (x + 1) ^ 2');
    expect(format('x^3')).toBe('3 * x ^ 2');
    expect(format('sin(2x)')).toBe('2 * cos(2 x)');
    expect(format('tan(x)')).toBe('sec(x) ^ 2');
    expect(format('tanh(x)')).toBe('sech(x) ^ 2');
    // Without the power-of-a-product expansion (see SIMPLIFY_RULES), 1/(x·log 10) stays one quotient.
    expect(format('log10(x)')).toBe('1 / (x * log(10))');
    expect(format('abs(x)')).toBe('sign(x)');
    expect(format('atan2(k, x)')).toBe('-(k / (k ^ 2 + x ^ 2))');
    expect(format('k*x')).toBe('k');
  });

  it.each([
    ['(x^2)^0.5', [-2, -0.5, 0.5, 2]],
    ['(-x)^0.5', [-2, -0.5]],
    ['-((-(sin(x)))^0.5)', [-2, -1]],
  ])('d/dx %s, which mathjs by default simplifies wrongly or not at all', (text, points) => {
    const expr = parseUserExpression(text, ['x']);
    const f = (x: number) => compileExpression(expr, ['x'])(Float64Array.of(x));
    const df = compileExpression(differentiate(expr, 'x'), ['x']);
    for (const x of points) expectNear(df(Float64Array.of(x)), centralDifference(f, x), 1e-7);
  });

  it('leaves the expression it differentiates as it was', () => {
    const expr = parseUserExpression('abs(x) * atan2(x, 1) + x^2 / (1 + x)', ['x']);
    const before = formatExpression(expr.node);
    differentiate(expr, 'x');
    expect(formatExpression(expr.node)).toBe(before);
  });

  it('returns large derivatives only core-simplified, without waiting on the full rules', () => {
    const tower = Array.from({ length: 20 }, () => 'x').join('^');
    const expr = parseUserExpression(tower, ['x']);
    const f = compileExpression(expr, ['x']);
    const df = compileExpression(differentiate(expr, 'x'), ['x']);
    for (const x of [0.9, 1.1]) {
      expectNear(
        df(Float64Array.of(x)),
        centralDifference((v) => f(Float64Array.of(v)), x),
        1e-6,
      );
    }
  }, 20_000);
});
