import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import * as libm from '../../src/core/libm';

/**
 * src/core/libm.ts, held two ways: (a) bit for bit to the Math.* of a V8 that runs the same fdlibm
 * algorithms (Node 20's), over random arguments across each function's range and the special
 * values; (b) independently of any engine, within 1 ulp of the exact value from mpmath.
 */

const bits = new Float64Array(1);
const words = new BigUint64Array(bits.buffer);

/** The double next to x towards +∞ (`steps` > 0) or −∞, for finite nonzero-crossing x. */
function nextTo(x: number, steps: number): number {
  bits[0] = x;
  const magnitudeUp = x >= 0 === steps > 0;
  words[0] = magnitudeUp ? words[0]! + BigInt(Math.abs(steps)) : words[0]! - BigInt(Math.abs(steps));
  return bits[0];
}

/** A seeded xorshift generator: the same arguments in every run, so a failure can be replayed. */
function generator(seed: number) {
  let state = seed >>> 0 || 1;
  const next = () => {
    state ^= state << 13;
    state ^= state >>> 17;
    state ^= state << 5;
    return (state >>> 0) / 2 ** 32;
  };
  return {
    uniform: (lo: number, hi: number) => lo + (hi - lo) * next(),
    /** Any finite double, its bits drawn uniformly (so every exponent is as likely). */
    anyDouble: () => {
      for (;;) {
        words[0] = (BigInt(Math.floor(next() * 2 ** 32)) << 32n) | BigInt(Math.floor(next() * 2 ** 32));
        if (Number.isFinite(bits[0])) return bits[0]!;
      }
    },
    /** |x| spread over exponents lo…hi, either sign. */
    logUniform: (lo: number, hi: number) => (next() < 0.5 ? -1 : 1) * Math.pow(2, lo + (hi - lo) * next()),
  };
}

type Unary = (x: number) => number;
type Draw = ReturnType<typeof generator>;

const SPECIAL = [
  0,
  -0,
  Infinity,
  -Infinity,
  NaN,
  Number.MIN_VALUE,
  -Number.MIN_VALUE,
  2.2250738585072014e-308,
  2.225073858507201e-308,
  1e-310,
  Number.EPSILON,
  1,
  -1,
  0.5,
  2,
  1e-300,
  1e300,
  1e308,
  Number.MAX_VALUE,
  -Number.MAX_VALUE,
  2 ** 1023,
  Math.PI,
  Math.E,
];
/** Multiples of π/2 and their neighbours, where sin, cos and tan cancel to their last bits. */
const NEAR_MULTIPLES_OF_PIO2 = [
  1,
  2,
  3,
  4,
  5,
  31,
  32,
  33,
  100,
  1e3,
  1e5,
  823549,
  1e6,
  1e9,
  2 ** 30,
  1e15,
  1e22,
].flatMap((k) =>
  [-2, -1, 0, 1, 2].flatMap((step) => [nextTo((k * Math.PI) / 2, step || 1), nextTo((-k * Math.PI) / 2, step || 1)]),
);
/** Where exp and expm1 overflow and underflow, and where their reductions change branch. */
const EXP_EDGES = [
  709.782712893384,
  709.7827128933841,
  709.78,
  709.79,
  710,
  -708.39641853226408,
  -708.4,
  -745.1332191019411,
  -745.1332191019412,
  -745.14,
  38.816242111356935,
  -38.816242111356935,
  0.34657359027997264,
  1.0397207708399179,
  ...[-2, -1, 1, 2].map((step) => nextTo(Math.LN2 / 2, step)),
];

/** Each function with the arguments it is held on: its range, a wider one, and its edges. */
const UNARY: { name: keyof typeof libm & keyof Math; ranges: ((draw: Draw) => number)[]; edges: number[] }[] = [
  {
    name: 'sin',
    ranges: [(d) => d.uniform(-7, 7), (d) => d.uniform(-1e6, 1e6), (d) => d.anyDouble()],
    edges: NEAR_MULTIPLES_OF_PIO2,
  },
  {
    name: 'cos',
    ranges: [(d) => d.uniform(-7, 7), (d) => d.uniform(-1e6, 1e6), (d) => d.anyDouble()],
    edges: NEAR_MULTIPLES_OF_PIO2,
  },
  {
    name: 'tan',
    ranges: [(d) => d.uniform(-7, 7), (d) => d.uniform(-1e6, 1e6), (d) => d.anyDouble()],
    edges: NEAR_MULTIPLES_OF_PIO2,
  },
  {
    name: 'asin',
    ranges: [(d) => d.uniform(-1, 1), (d) => d.logUniform(-60, 0)],
    edges: [0.975, 0.5, -0.5, 1.0000000000000002],
  },
  { name: 'acos', ranges: [(d) => d.uniform(-1, 1), (d) => d.logUniform(-60, 0)], edges: [0.975, 0.5, -0.5, -1] },
  {
    name: 'atan',
    ranges: [(d) => d.uniform(-4, 4), (d) => d.anyDouble()],
    edges: [0.4375, 0.6875, 1.1875, 2.4375, 2 ** 66],
  },
  {
    name: 'exp',
    ranges: [(d) => d.uniform(-3, 3), (d) => d.uniform(-746, 710), (d) => d.logUniform(-60, 10)],
    edges: EXP_EDGES,
  },
  {
    name: 'expm1',
    ranges: [(d) => d.uniform(-3, 3), (d) => d.uniform(-50, 710), (d) => d.logUniform(-60, 10)],
    edges: EXP_EDGES,
  },
  {
    name: 'log',
    ranges: [(d) => d.uniform(0.5, 2), (d) => Math.abs(d.anyDouble())],
    edges: [1 - 2 ** -20, 1 + 2 ** -20, Math.SQRT2],
  },
  {
    name: 'log1p',
    ranges: [(d) => d.uniform(-1, 2), (d) => d.logUniform(-60, 0), (d) => Math.abs(d.anyDouble())],
    edges: [-1, -0.2929, 0.4142, 2 ** 53],
  },
  {
    name: 'log2',
    ranges: [(d) => d.uniform(0.5, 2), (d) => Math.abs(d.anyDouble())],
    edges: [Math.SQRT2, Math.SQRT1_2, 1024],
  },
  { name: 'log10', ranges: [(d) => d.uniform(0.5, 2), (d) => Math.abs(d.anyDouble())], edges: [10, 100, 1e22, 1e-5] },
];

const BINARY: { name: 'atan2' | 'pow' | 'hypot'; draws: ((draw: Draw) => [number, number])[] }[] = [
  {
    name: 'atan2',
    draws: [(d) => [d.uniform(-10, 10), d.uniform(-10, 10)], (d) => [d.anyDouble(), d.anyDouble()]],
  },
  {
    name: 'pow',
    draws: [
      (d) => [d.uniform(0, 10), d.uniform(-30, 30)],
      (d) => [Math.abs(d.anyDouble()), d.uniform(-2, 2)],
      (d) => [d.uniform(0.999, 1.001), d.logUniform(20, 40)],
      (d) => [-d.uniform(0, 10), Math.round(d.uniform(-40, 40))],
      (d) => [d.uniform(1, 3), d.uniform(-1100, 1030)],
    ],
  },
  { name: 'hypot', draws: [(d) => [d.uniform(-10, 10), d.uniform(-10, 10)], (d) => [d.anyDouble(), d.anyDouble()]] },
];

/** pow's special cases (ECMAScript's table, with (±1)^±∞ = NaN): every pair of these. */
const POW_BASES = [
  0,
  -0,
  1,
  -1,
  0.5,
  -0.5,
  2,
  -2,
  -8,
  Infinity,
  -Infinity,
  NaN,
  1e-310,
  1 + 2 ** -52,
  1 - 2 ** -53,
  10,
];
const POW_EXPONENTS = [
  0,
  -0,
  1,
  -1,
  2,
  -2,
  3,
  -3,
  0.5,
  -0.5,
  1.5,
  Infinity,
  -Infinity,
  NaN,
  2 ** 31 + 1,
  2 ** 53,
  2 ** 64 + 2 ** 12,
  -1075,
  1024,
  1e10,
];

const SAMPLES = 100_000;
const same = (a: number, b: number) => Object.is(a, b) || (Number.isNaN(a) && Number.isNaN(b));

/** The arguments that differ, with both results, as a readable list (empty when all agree). */
function mismatches(args: number[][], ours: (...a: number[]) => number, theirs: (...a: number[]) => number): string[] {
  const found: string[] = [];
  for (const a of args) {
    const x = ours(...a);
    const y = theirs(...a);
    if (!same(x, y)) found.push(`(${a.join(', ')}): ${x} ≠ ${y}`);
  }
  return found;
}

/** Node 20's V8 (11.x) runs fdlibm for all of these; newer V8s take other libms for some. */
const v8Major = Number(process.versions.v8.split('.')[0]);
const runsFdlibm = v8Major <= 11;
if (!runsFdlibm)
  console.info(
    `libm: V8 ${process.versions.v8} does not run fdlibm for every Math function: the bit-for-bit comparison with Math.* is skipped (the mpmath check still runs).`,
  );

describe.skipIf(!runsFdlibm)('bit for bit the Math.* of a V8 that runs fdlibm', () => {
  for (const { name, ranges, edges } of UNARY)
    it(`${name}: ${SAMPLES.toLocaleString('en')} random arguments per range, and the special values`, () => {
      const draw = generator(name.length * 7919);
      const args = ranges.flatMap((range) => Array.from({ length: SAMPLES }, () => [range(draw)]));
      args.push(...[...SPECIAL, ...edges].flatMap((x) => [[x], [-x]]));
      // eslint-disable-next-line @typescript-eslint/unbound-method -- Math's functions do not use `this`
      const theirs = Math[name] as Unary;
      expect(mismatches(args, libm[name] as Unary, theirs).slice(0, 5)).toEqual([]);
    });

  for (const { name, draws } of BINARY)
    it(`${name}: ${SAMPLES.toLocaleString('en')} random pairs per range, and the special values`, () => {
      const draw = generator(name.length * 104729);
      const args: number[][] = draws.flatMap((pair) => Array.from({ length: SAMPLES }, () => pair(draw)));
      const specials = name === 'pow' ? POW_BASES : SPECIAL;
      const exponents = name === 'pow' ? POW_EXPONENTS : SPECIAL;
      for (const x of specials) for (const y of exponents) args.push([x, y], [-x, y]);
      // eslint-disable-next-line @typescript-eslint/unbound-method -- Math's functions do not use `this`
      const theirs = Math[name];
      expect(mismatches(args, libm[name], theirs).slice(0, 5)).toEqual([]);
    });
});

/** mpmath at 256 bits: the exact value of each function, and our error in ulps of it. */
const ULP_ERRORS = String.raw`
import json, sys, mpmath
mpmath.mp.prec = 256
exact = {
    'sin': mpmath.sin, 'cos': mpmath.cos, 'tan': mpmath.tan, 'asin': mpmath.asin, 'acos': mpmath.acos,
    'atan': mpmath.atan, 'exp': mpmath.exp, 'expm1': mpmath.expm1, 'log': mpmath.log,
    'log1p': mpmath.log1p, 'log2': lambda x: mpmath.log(x, 2), 'log10': mpmath.log10,
    'atan2': mpmath.atan2, 'pow': mpmath.power, 'hypot': lambda x, y: mpmath.sqrt(x * x + y * y),
}
for line in sys.stdin:
    case = json.loads(line)
    worst, at = 0.0, None
    for args, ours in zip(case['args'], case['ours']):
        value = exact[case['name']](*[mpmath.mpf(float(a)) for a in args])  # JSON's integers are not exact
        if value == 0:
            error = 0.0 if ours == 0 else float('inf')
        else:
            exponent = max(mpmath.frexp(value)[1] - 1, -1022)
            error = float(abs(mpmath.mpf(float(ours)) - value) / mpmath.ldexp(1, exponent - 52))
        if error > worst:
            worst, at = error, args
    print(json.dumps({'name': case['name'], 'worst': worst, 'at': at}))
`;

const hasMpmath = spawnSync('python3', ['-c', 'import mpmath'], { encoding: 'utf8' }).status === 0;
if (!hasMpmath) console.info('libm: python3 with mpmath is not installed: the check against exact values is skipped.');

/**
 * fdlibm's bound is 1 ulp, except where a rounded intermediate comes first, kept to be V8's bit for
 * bit: log10 is ivln10·log(m) + n·log10(2), log m rounded and then shrunk by 0.43 (1.65 ulps
 * measured); atan2 is atan of the rounded y/x (1.16); hypot rounds the scaled squares, the sum, √
 * and the scale back (1.48).
 */
const ULP_BOUND: Record<string, number> = { log10: 2, atan2: 2, hypot: 2 };

/** Arguments per function and range for mpmath, whose 256-bit evaluations are slow. */
const EXACT_SAMPLES = 1_500;

describe.skipIf(!hasMpmath)('within 1 ulp of the exact value (mpmath), 2 where V8 rounds first', () => {
  it('every function, on random arguments across its ranges', () => {
    const cases: { name: string; args: number[][]; ours: number[] }[] = [];
    const finiteCase = (name: string, args: number[][], f: (...a: number[]) => number) => {
      const kept = args.filter((a) => Number.isFinite(f(...a)) && f(...a) !== 0);
      cases.push({ name, args: kept, ours: kept.map((a) => f(...a)) });
    };
    for (const { name, ranges } of UNARY) {
      const draw = generator(name.length * 31);
      const args = ranges.flatMap((range) => Array.from({ length: EXACT_SAMPLES }, () => [range(draw)]));
      finiteCase(name, args, libm[name]);
    }
    for (const { name, draws } of BINARY) {
      const draw = generator(name.length * 37);
      finiteCase(
        name,
        draws.flatMap((pair) => Array.from({ length: EXACT_SAMPLES }, () => pair(draw))),
        libm[name],
      );
    }
    const run = spawnSync('python3', ['-c', ULP_ERRORS], {
      input: cases.map((c) => JSON.stringify(c)).join('\n'),
      encoding: 'utf8',
      maxBuffer: 1 << 26,
    });
    expect(run.status, run.stderr).toBe(0);
    const worst = run.stdout
      .trim()
      .split('\n')
      .map((line) => JSON.parse(line) as { name: string; worst: number; at: number[] });
    expect(worst.map((w) => w.name)).toEqual(cases.map((c) => c.name));
    console.info(worst.map((w) => `${w.name} ${w.worst.toFixed(3)} ulp`).join(', '));
    for (const { name, worst: error, at } of worst)
      expect(error, `${name} at (${at?.join(', ')})`).toBeLessThan(ULP_BOUND[name] ?? 1);
  });
});

describe('determinism', () => {
  it('sin, cos and tan reduce huge arguments exactly (Payne–Hanek), as for 1e22 and the largest double', () => {
    // sin(1e22) is a classic test of the argument reduction (Ng 1992); the values are mpmath's.
    expect(libm.sin(1e22)).toBe(-0.8522008497671888);
    expect(libm.cos(1e22)).toBe(0.523214785395139);
    expect(libm.sin(Number.MAX_VALUE)).toBe(0.004961954789184062);
  });

  it('sinCos gives the bits of sin and cos, on their ranges and special values', () => {
    const { ranges, edges } = UNARY.find((entry) => entry.name === 'sin')!;
    const draw = generator(4243);
    const args = ranges.flatMap((range) => Array.from({ length: SAMPLES }, () => range(draw)));
    args.push(...[...SPECIAL, ...edges].flatMap((x) => [x, -x]));
    const sines = new Float64Array(1);
    const cosines = new Float64Array(1);
    const differing = args.filter((x) => {
      libm.sinCos(x, sines, cosines, 0);
      return !Object.is(sines[0], libm.sin(x)) || !Object.is(cosines[0], libm.cos(x));
    });
    expect(differing.slice(0, 5)).toEqual([]);
  });

  it('hypot neither overflows nor underflows, and keeps IEEE’s infinities over NaN', () => {
    expect(libm.hypot(3e300, 4e300)).toBe(5e300);
    expect(libm.hypot(3e-320, 4e-320)).toBe(5e-320);
    expect(libm.hypot(NaN, -Infinity)).toBe(Infinity);
    expect(libm.hypot(NaN, 1)).toBeNaN();
    expect(libm.hypot(-0, 0)).toBe(0);
  });
});
