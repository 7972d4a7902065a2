/**
 * The transcendental functions every run's numbers come from, the same bits on every engine.
 *
 * ECMAScript leaves the rounding of Math.sin, Math.exp, Math.pow … to the engine, and engines
 * differ: Chromium's V8 now takes LLVM's libc for sin, cos, tan and the logarithms, Node 20's V8
 * the fdlibm algorithms, and a few percent of arguments come out one bit apart. A run integrated
 * in the page and the same run printed by `simlab run` then differ in their last digits, and an
 * adaptive step size (an error estimate, a difference of nearly equal values) magnifies that to
 * 1e-8. So the numerics (src/core, src/engine, src/solvers, src/pde, the models' non-view files)
 * call these instead of Math.*; an ESLint rule keeps it so.
 *
 * These are the algorithms of fdlibm (Sun's freely distributable libm, 1993) as V8 ≤ 11 ran
 * them: the same polynomials, the same argument reductions (Payne–Hanek for |x| ≥ 2^19·π/2, so
 * sin(1e300) is right too) and the same order of operations, so where Node's V8 still runs fdlibm
 * the results equal its Math.* bit for bit, which tests/core/libm.test.ts checks. Every function
 * is within 1 ulp of the exact value (fdlibm's bound), also checked there against mpmath. Only
 * IEEE arithmetic is used (+ − × ÷ and √, all correctly rounded in every engine) and the words of
 * a double, read through one typed-array pair: no allocation per call.
 *
 * Math.abs, min, max, sqrt, floor, ceil, round, trunc, sign and imul are exact in IEEE and stay.
 */

// --- the words of a double ---------------------------------------------------------------------

const scratch = new Float64Array(1);
const scratchWords = new Uint32Array(scratch.buffer);
/** Which of the two 32-bit words holds the sign and exponent: the platform's byte order, read once. */
const HIGH = new Uint8Array(Uint16Array.of(1).buffer)[0] === 1 ? 1 : 0;
const LOW = 1 - HIGH;

/** The sign, exponent and top 20 fraction bits of x, as a signed 32-bit integer (fdlibm's `hx`). */
function highWord(x: number): number {
  scratch[0] = x;
  return scratchWords[HIGH]! | 0;
}

/** The low 32 fraction bits of x, unsigned. */
function lowWord(x: number): number {
  scratch[0] = x;
  return scratchWords[LOW]!;
}

/** The double whose words are `high` and `low` (each taken modulo 2^32). */
function fromWords(high: number, low: number): number {
  scratchWords[HIGH] = high;
  scratchWords[LOW] = low;
  return scratch[0]!;
}

/** x with its low word replaced: `withLowWord(x, 0)` keeps x's top 21 bits, fdlibm's exact "high part". */
function withLowWord(x: number, low: number): number {
  scratch[0] = x;
  scratchWords[LOW] = low;
  return scratch[0];
}

function withHighWord(x: number, high: number): number {
  scratch[0] = x;
  scratchWords[HIGH] = high;
  return scratch[0];
}

const TWO_1023 = 8.98846567431157953865e307;
/** 2^-1022 · 2^53: a step down that keeps the value normal, so that only the last step rounds. */
const TWO_M969 = 2.004168360008972778e-292;

/** x·2^n, rounded once (as C's scalbn): the steps before the last are exact. */
function scalbn(x: number, n: number): number {
  let y = x;
  let e = n;
  if (e > 1023) {
    y *= TWO_1023;
    e -= 1023;
    if (e > 1023) {
      y *= TWO_1023;
      e = Math.min(e - 1023, 1023);
    }
  } else if (e < -1022) {
    y *= TWO_M969;
    e += 969;
    if (e < -1022) {
      y *= TWO_M969;
      e = Math.max(e + 969, -1022);
    }
  }
  return y * fromWords((0x3ff + e) << 20, 0);
}

// --- argument reduction for the trigonometric functions --------------------------------------

/** 2/π in 24-bit chunks, 1584 bits: enough for the reduction of any double. */
const TWO_OVER_PI = Int32Array.of(
  0xa2f983,
  0x6e4e44,
  0x1529fc,
  0x2757d1,
  0xf534dd,
  0xc0db62,
  0x95993c,
  0x439041,
  0xfe5163,
  0xabdebb,
  0xc561b7,
  0x246e3a,
  0x424dd2,
  0xe00649,
  0x2eea09,
  0xd1921c,
  0xfe1deb,
  0x1cb129,
  0xa73ee8,
  0x8235f5,
  0x2ebb44,
  0x84e99c,
  0x7026b4,
  0x5f7e41,
  0x3991d6,
  0x398353,
  0x39f49c,
  0x845f8b,
  0xbdf928,
  0x3b1ff8,
  0x97ffde,
  0x05980f,
  0xef2f11,
  0x8b5a0a,
  0x6d1f6d,
  0x367ecf,
  0x27cb09,
  0xb74f46,
  0x3f669e,
  0x5fea2d,
  0x7527ba,
  0xc7ebe5,
  0xf17b3d,
  0x0739f7,
  0x8a5292,
  0xea6bfb,
  0x5fb11f,
  0x8d5d08,
  0x560330,
  0x46fc7b,
  0x6babf0,
  0xcfbc20,
  0x9af436,
  0x1da9e3,
  0x91615e,
  0xe61b08,
  0x659985,
  0x5f14a0,
  0x68408d,
  0xffd880,
  0x4d7327,
  0x310606,
  0x1556ca,
  0x73a8c9,
  0x60e27b,
  0xc08c6b,
);

/** High words of n·π/2, n = 1…32: an argument that shares one may cancel, and takes more of π. */
const NEAR_MULTIPLES_OF_PIO2 = Int32Array.of(
  0x3ff921fb,
  0x400921fb,
  0x4012d97c,
  0x401921fb,
  0x401f6a7a,
  0x4022d97c,
  0x4025fdbb,
  0x402921fb,
  0x402c463a,
  0x402f6a7a,
  0x4031475c,
  0x4032d97c,
  0x40346b9c,
  0x4035fdbb,
  0x40378fdb,
  0x403921fb,
  0x403ab41b,
  0x403c463a,
  0x403dd85a,
  0x403f6a7a,
  0x40407e4c,
  0x4041475c,
  0x4042106c,
  0x4042d97c,
  0x4043a28c,
  0x40446b9c,
  0x404534ac,
  0x4045fdbb,
  0x4046c6cb,
  0x40478fdb,
  0x404858eb,
  0x404921fb,
);

const INV_PIO2 = 6.36619772367581382433e-1; // 53 bits of 2/π
// π/2 as three 33-bit pieces, each with the tail of the sum so far: n·piece is exact for n < 2^20.
const PIO2_1 = 1.57079632673412561417;
const PIO2_1T = 6.07710050650619224932e-11;
const PIO2_2 = 6.0771005063039659766e-11;
const PIO2_2T = 2.02226624879595063154e-21;
const PIO2_3 = 2.0222662487111664558e-21;
const PIO2_3T = 8.47842766036889956997e-32;
const TWO24 = 16777216;
const TWON24 = 5.9604644775390625e-8;

/** π/2 in 24-bit pieces, for the product with the reduced fraction of x·2/π. */
const PIO2_PIECES = Float64Array.of(
  1.57079625129699707031,
  7.54978941586159635335e-8,
  5.39030252995776476554e-15,
  3.28200341580791294123e-22,
  1.27065575308067607349e-29,
  1.22933308981111328932e-36,
  2.73370053816464559624e-44,
  2.16741683877804819444e-51,
);

/** The reduced argument y₀ + y₁ = x − n·π/2 of the last reduction, |y₀ + y₁| ≤ π/4. */
const reduced = new Float64Array(2);
// The Payne–Hanek reduction's work arrays (fdlibm's sizes), kept between calls.
const xChunks = new Float64Array(3);
const intChunks = new Int32Array(20);
const factorChunks = new Float64Array(20);
const productChunks = new Float64Array(20);
const productPio2 = new Float64Array(20);

/**
 * fdlibm's thresholds on |x|'s high word as doubles: "high word < H" is the same test as |x| < (the
 * double with high word H and low word 0), and comparing doubles saves reading the word.
 */
const belowWord = (high: number) => fromWords(high, 0);
/** |x| ≤ π/4 (fdlibm: high word ≤ 0x3fe921fb): no reduction. */
const PIO4_BOUND = belowWord(0x3fe921fc);
/** |x| < 3π/4: n = ±1. */
const THREE_PIO4_BOUND = belowWord(0x4002d97c);
/** |x| ≤ 2^19·π/2: the reduction by pieces of π/2. */
const MEDIUM_BOUND = belowWord(0x413921fc);
/** |x| shares its high word with n·π/2 for n = 1…32 when NEAR_LOWER[n − 1] ≤ |x| < NEAR_UPPER[n − 1]. */
const NEAR_LOWER = Float64Array.from(NEAR_MULTIPLES_OF_PIO2, belowWord);
const NEAR_UPPER = Float64Array.from(NEAR_MULTIPLES_OF_PIO2, (high) => belowWord(high + 1));

/**
 * x − n·π/2 into `reduced` for π/4 < |x| < ∞, returning n (its last three bits for huge x). Up to
 * 2^19·π/2, n·π/2 is subtracted in up to three pieces of π/2, as many as the cancellation needs;
 * beyond, the Payne–Hanek reduction below.
 */
function reducePio2(x: number): number {
  const a = Math.abs(x);
  if (a < THREE_PIO4_BOUND) {
    // n = ±1, and near π/2 itself (its high word) the second piece of π/2 is needed
    const sign = x > 0 ? 1 : -1;
    let z = x - sign * PIO2_1;
    let tail = PIO2_1T;
    if (a >= NEAR_LOWER[0]! && a < NEAR_UPPER[0]!) {
      z -= sign * PIO2_2;
      tail = PIO2_2T;
    }
    const y0 = z - sign * tail;
    reduced[0] = y0;
    reduced[1] = z - y0 - sign * tail;
    return sign;
  }
  if (a < MEDIUM_BOUND) {
    const n = (a * INV_PIO2 + 0.5) | 0;
    let r = a - n * PIO2_1;
    let w = n * PIO2_1T; // good to 85 bits
    let y0 = r - w;
    if (n >= 32 || (a >= NEAR_LOWER[n - 1]! && a < NEAR_UPPER[n - 1]!)) {
      // x may be near n·π/2: the exponent lost in the subtraction tells whether more of π/2 is needed
      const exponent = (highWord(a) >> 20) & 0x7ff;
      if (exponent - ((highWord(y0) >> 20) & 0x7ff) > 16) {
        let previous = r;
        w = n * PIO2_2;
        r = previous - w;
        w = n * PIO2_2T - (previous - r - w);
        y0 = r - w; // good to 118 bits
        if (exponent - ((highWord(y0) >> 20) & 0x7ff) > 49) {
          previous = r;
          w = n * PIO2_3;
          r = previous - w;
          w = n * PIO2_3T - (previous - r - w);
          y0 = r - w; // 151 bits: every double
        }
      }
    }
    const y1 = r - y0 - w;
    if (x < 0) {
      reduced[0] = -y0;
      reduced[1] = -y1;
      return -n;
    }
    reduced[0] = y0;
    reduced[1] = y1;
    return n;
  }
  const ix = highWord(a);
  // |x| as three 24-bit integers times 2^e0
  const e0 = (ix >> 20) - 1046;
  let z = fromWords(ix - (e0 << 20), lowWord(x));
  for (let i = 0; i < 2; i++) {
    xChunks[i] = z | 0;
    z = (z - xChunks[i]!) * TWO24;
  }
  xChunks[2] = z;
  let chunks = 3;
  while (xChunks[chunks - 1] === 0) chunks--;
  const n = reduceLarge(e0, chunks);
  if (x < 0) {
    reduced[0] = -reduced[0]!;
    reduced[1] = -reduced[1]!;
    return -n;
  }
  return n;
}

/** Chunk i of x·(2/π): Σⱼ xChunks[j]·factorChunks[last + i − j]. */
function productTerm(i: number, last: number): void {
  let sum = 0;
  for (let j = 0; j <= last; j++) sum += xChunks[j]! * factorChunks[last + i - j]!;
  productChunks[i] = sum;
}

/** Terms of 2/π taken at first beyond those needed for the integer part (fdlibm's jk for 53 bits). */
const EXTRA_TERMS = 4;

/**
 * Payne–Hanek (fdlibm's __kernel_rem_pio2): the fraction of x·2/π from only those 24-bit chunks
 * of 2/π whose product with x is not a multiple of 8, so the work does not grow with x's
 * exponent; more chunks are taken while the fraction cancels to zero. Writes the fraction times
 * π/2 into `reduced` and returns n mod 8. x is xChunks[0…count−1]·2^(e0 − 24i).
 */
function reduceLarge(e0: number, count: number): number {
  const last = count - 1;
  const skipped = Math.max(0, ((e0 - 3) / 24) | 0);
  let q0 = e0 - 24 * (skipped + 1);
  for (let i = 0, j = skipped - last; i <= last + EXTRA_TERMS; i++, j++) factorChunks[i] = j < 0 ? 0 : TWO_OVER_PI[j]!;
  for (let i = 0; i <= EXTRA_TERMS; i++) productTerm(i, last);

  let top = EXTRA_TERMS;
  let n: number;
  let z: number;
  let high: number; // > 0 when the fraction is ≥ 1/2, so that n + 1 and a negative remainder are taken
  for (;;) {
    // the product's chunks, as 24-bit integers from the last
    z = productChunks[top]!;
    for (let i = 0, j = top; j > 0; i++, j--) {
      const carry = (TWON24 * z) | 0;
      intChunks[i] = z - TWO24 * carry;
      z = productChunks[j - 1]! + carry;
    }
    z = scalbn(z, q0);
    z -= 8 * Math.floor(z * 0.125); // multiples of 8 are whole turns
    n = z | 0;
    z -= n;
    high = 0;
    if (q0 > 0) {
      const bits = intChunks[top - 1]! >> (24 - q0);
      n += bits;
      intChunks[top - 1] = intChunks[top - 1]! - (bits << (24 - q0));
      high = intChunks[top - 1]! >> (23 - q0);
    } else if (q0 === 0) high = intChunks[top - 1]! >> 23;
    else if (z >= 0.5) high = 2;

    if (high > 0) {
      // fraction ≥ 1/2: take n + 1 and the remainder 1 − fraction, negated at the end
      n += 1;
      let borrowed = false;
      for (let i = 0; i < top; i++) {
        const chunk = intChunks[i]!;
        if (borrowed) intChunks[i] = 0xffffff - chunk;
        else if (chunk !== 0) {
          borrowed = true;
          intChunks[i] = 0x1000000 - chunk;
        }
      }
      if (q0 === 1) intChunks[top - 1] = intChunks[top - 1]! & 0x7fffff;
      else if (q0 === 2) intChunks[top - 1] = intChunks[top - 1]! & 0x3fffff;
      if (high === 2) {
        z = 1 - z;
        if (borrowed) z -= scalbn(1, q0);
      }
    }
    if (z !== 0) break;
    let rest = 0;
    for (let i = top - 1; i >= EXTRA_TERMS; i--) rest |= intChunks[i]!;
    if (rest !== 0) break;
    // the fraction cancelled to zero in every chunk: take as many more chunks of 2/π as were zero
    let more = 1;
    while (more <= EXTRA_TERMS && intChunks[EXTRA_TERMS - more] === 0) more++;
    for (let i = top + 1; i <= top + more; i++) {
      factorChunks[last + i] = TWO_OVER_PI[skipped + i]!;
      productTerm(i, last);
    }
    top += more;
  }

  if (z === 0) {
    // drop the zero chunks at the end
    top -= 1;
    q0 -= 24;
    while (intChunks[top] === 0) {
      top--;
      q0 -= 24;
    }
  } else {
    z = scalbn(z, -q0);
    if (z >= TWO24) {
      const carry = (TWON24 * z) | 0;
      intChunks[top] = z - TWO24 * carry;
      top += 1;
      q0 += 24;
      intChunks[top] = carry;
    } else intChunks[top] = z;
  }

  // the fraction's chunks as doubles, then times π/2
  let scale = scalbn(1, q0);
  for (let i = top; i >= 0; i--) {
    productChunks[i] = scale * intChunks[i]!;
    scale *= TWON24;
  }
  for (let i = top; i >= 0; i--) {
    let sum = 0;
    for (let k = 0; k <= EXTRA_TERMS && k <= top - i; k++) sum += PIO2_PIECES[k]! * productChunks[i + k]!;
    productPio2[top - i] = sum;
  }
  let sum = 0;
  for (let i = top; i >= 0; i--) sum += productPio2[i]!;
  reduced[0] = high === 0 ? sum : -sum;
  sum = productPio2[0]! - sum;
  for (let i = 1; i <= top; i++) sum += productPio2[i]!;
  reduced[1] = high === 0 ? sum : -sum;
  return n & 7;
}

// --- sin, cos, tan ------------------------------------------------------------------------------

// sin(x)/x − 1 ≈ S1 x² + … + S6 x¹² on [−π/4, π/4], error < 2^-58.
const S1 = -1.66666666666666324348e-1;
const S2 = 8.33333333332248946124e-3;
const S3 = -1.98412698298579493134e-4;
const S4 = 2.75573137070700676789e-6;
const S5 = -2.50507602534068634195e-8;
const S6 = 1.58969099521155010221e-10;

const TWO_M27 = 7.450580596923828125e-9;
/** 0x3fd33333 00000000, just below 0.3: above it cos takes out x²/4 first. */
const COS_SPLIT = 2.99999952316284179688e-1;
/** Above 0x3fe90000 ffffffff (0.78125), qx is 0.28125. */
const COS_FLAT = fromWords(0x3fe90000, 0xffffffff);

/** sin(x + y) for |x + y| ≤ π/4, y the tail of the reduced argument (`hasTail` false: y = 0). */
function kernelSin(x: number, y: number, hasTail: boolean): number {
  if (Math.abs(x) < TWO_M27) return x; // sin x = x in double
  const z = x * x;
  const v = z * x;
  const r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  if (!hasTail) return x + v * (S1 + z * r);
  // sin(x + y) ≈ sin x + (1 − x²/2)·y
  return x - (z * (0.5 * y - v * r) - y - v * S1);
}

// cos(x) − 1 + x²/2 ≈ C1 x⁴ + … + C6 x¹⁴ on [−π/4, π/4], error < 2^-58.
const C1 = 4.16666666666666019037e-2;
const C2 = -1.38888888888741095749e-3;
const C3 = 2.48015872894767294178e-5;
const C4 = -2.75573143513906633035e-7;
const C5 = 2.0875723212981748279e-9;
const C6 = -1.13596475577881948265e-11;

/** cos(x + y) for |x + y| ≤ π/4. */
function kernelCos(x: number, y: number): number {
  const a = Math.abs(x);
  if (a < TWO_M27) return 1;
  const z = x * x;
  const r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  if (a < COS_SPLIT) return 1 - (0.5 * z - (z * r - x * y));
  // Above 0.3, 1 − x²/2 loses bits: take out qx ≈ x²/4, |x|/4 cut to 20 fraction bits (fdlibm: its
  // high word), so that 1 − qx is exact and x²/2 − qx keeps at least a quarter of x²/2.
  const quarter = 0.25 * a;
  const cut = quarter < 0.125 ? TWO24 : 8388608; // 2^(20 − exponent of |x|/4)
  const qx = a > COS_FLAT ? 0.28125 : Math.floor(quarter * cut) / cut;
  return 1 - qx - (0.5 * z - qx - (z * r - x * y));
}

// tan(x)/x − 1 ≈ T0 x² + … + T12 x²⁶ on [0, 0.67434], error < 2^-59.2.
const T0 = 3.33333333333334091986e-1;
const T1 = 1.33333333333201242699e-1;
const T2 = 5.39682539762260521377e-2;
const T3 = 2.18694882948595424599e-2;
const T4 = 8.86323982359930005737e-3;
const T5 = 3.59207910759131235356e-3;
const T6 = 1.45620945432529025516e-3;
const T7 = 5.88041240820264096874e-4;
const T8 = 2.46463134818469906812e-4;
const T9 = 7.817944429395570923e-5;
const T10 = 7.14072491382608190305e-5;
const T11 = -1.85586374855275456654e-5;
const T12 = 2.59073051863633712884e-5;
const PIO4 = 7.85398163397448278999e-1;
const TWO_M28 = 3.7252902984619140625e-9;
const TAN_SPLIT = belowWord(0x3fe59428);
const PIO4_LO = 3.06161699786838301793e-17;

/** −1/w for w = x + r, to nearly full precision: a is split so that 1 + t·z is exact. */
function negativeReciprocal(w: number, x: number, r: number): number {
  const z = withLowWord(w, 0);
  const v = r - (z - x); // z + v = x + r
  const a = -1 / w;
  const t = withLowWord(a, 0);
  const s = 1 + t * z;
  return t + a * (s + t * v);
}

/** tan(x + y) (`odd` false) or −1/tan(x + y) (`odd` true) for |x + y| ≤ π/4. */
function kernelTan(x0: number, y0: number, odd: boolean): number {
  let x = x0;
  let y = y0;
  const negative = x < 0;
  const a = Math.abs(x);
  if (a < TWO_M28) {
    // tan x = x in double
    if (!odd) return x;
    if (x === 0) return 1 / a;
    return negativeReciprocal(x + y, x, y);
  }
  const upper = a >= TAN_SPLIT; // |x| ≥ 0.6744: tan(π/4 − y) = (1 − tan y)/(1 + tan y)
  if (upper) {
    if (negative) {
      x = -x;
      y = -y;
    }
    x = PIO4 - x + (PIO4_LO - y);
    y = 0;
  }
  const z = x * x;
  const w = z * z;
  // x⁵(T1 + x⁴T3 + …) + x⁵·x²(T2 + x⁴T4 + …), the odd and even terms in parallel
  const odds = T1 + w * (T3 + w * (T5 + w * (T7 + w * (T9 + w * T11))));
  const evens = z * (T2 + w * (T4 + w * (T6 + w * (T8 + w * (T10 + w * T12)))));
  const s = z * x;
  const r = y + z * (s * (odds + evens) + y) + T0 * s;
  const sum = x + r;
  if (upper) {
    const v = odd ? -1 : 1;
    return (negative ? -1 : 1) * (v - 2 * (x - ((sum * sum) / (sum + v) - r)));
  }
  return odd ? negativeReciprocal(sum, x, r) : sum;
}

/** sin x, within 1 ulp, for every double (NaN for ±∞ and NaN). */
export function sin(x: number): number {
  const a = Math.abs(x);
  if (a < PIO4_BOUND) return kernelSin(x, 0, false);
  if (!(a < Infinity)) return x - x; // NaN for ±∞ and NaN
  const n = reducePio2(x);
  const y0 = reduced[0]!;
  const y1 = reduced[1]!;
  switch (n & 3) {
    case 0:
      return kernelSin(y0, y1, true);
    case 1:
      return kernelCos(y0, y1);
    case 2:
      return -kernelSin(y0, y1, true);
    default:
      return -kernelCos(y0, y1);
  }
}

/** cos x, within 1 ulp, for every double. */
export function cos(x: number): number {
  const a = Math.abs(x);
  if (a < PIO4_BOUND) return kernelCos(x, 0);
  if (!(a < Infinity)) return x - x; // NaN for ±∞ and NaN
  const n = reducePio2(x);
  const y0 = reduced[0]!;
  const y1 = reduced[1]!;
  switch (n & 3) {
    case 0:
      return kernelCos(y0, y1);
    case 1:
      return -kernelSin(y0, y1, true);
    case 2:
      return -kernelCos(y0, y1);
    default:
      return kernelSin(y0, y1, true);
  }
}

/**
 * sin x into sines[i] and cos x into cosines[i]: the same bits as sin(x) and cos(x), for one
 * argument reduction instead of two (a phase model needs both of each angle).
 */
export function sinCos(x: number, sines: Float64Array, cosines: Float64Array, i: number): void {
  const a = Math.abs(x);
  if (a < PIO4_BOUND) {
    sines[i] = kernelSin(x, 0, false);
    cosines[i] = kernelCos(x, 0);
    return;
  }
  if (!(a < Infinity)) {
    sines[i] = cosines[i] = x - x; // NaN for ±∞ and NaN
    return;
  }
  const n = reducePio2(x);
  const y0 = reduced[0]!;
  const y1 = reduced[1]!;
  const s = kernelSin(y0, y1, true);
  const c = kernelCos(y0, y1);
  switch (n & 3) {
    case 0:
      sines[i] = s;
      cosines[i] = c;
      return;
    case 1:
      sines[i] = c;
      cosines[i] = -s;
      return;
    case 2:
      sines[i] = -s;
      cosines[i] = -c;
      return;
    default:
      sines[i] = -c;
      cosines[i] = s;
  }
}

/** tan x, within 1 ulp, for every double. */
export function tan(x: number): number {
  const a = Math.abs(x);
  if (a < PIO4_BOUND) return kernelTan(x, 0, false);
  if (!(a < Infinity)) return x - x; // NaN for ±∞ and NaN
  const n = reducePio2(x);
  return kernelTan(reduced[0]!, reduced[1]!, (n & 1) !== 0);
}

// --- asin, acos, atan, atan2 ---------------------------------------------------------------------

const PI = 3.141592653589793116;
const PIO2_HI = 1.570796326794896558;
const PIO2_LO = 6.12323399573676603587e-17;
const PIO4_HI = 7.85398163397448278999e-1;
// (asin(x) − x)/x³ ≈ p(x²)/q(x²) on [0, 0.5], error < 2^-58.75.
const PS0 = 1.66666666666666657415e-1;
const PS1 = -3.25565818622400915405e-1;
const PS2 = 2.01212532134862925881e-1;
const PS3 = -4.00555345006794114027e-2;
const PS4 = 7.91534994289814532176e-4;
const PS5 = 3.4793310759602116757e-5;
const QS1 = -2.40339491173441421878;
const QS2 = 2.02094576023350569471;
const QS3 = -6.8828397160545329303e-1;
const QS4 = 7.70381505559019352791e-2;

/** (asin(√t) − √t)/√t³ from the rational approximation. */
function asinRatio(t: number): number {
  const p = t * (PS0 + t * (PS1 + t * (PS2 + t * (PS3 + t * (PS4 + t * PS5)))));
  const q = 1 + t * (QS1 + t * (QS2 + t * (QS3 + t * QS4)));
  return p / q;
}

/** asin x in [−π/2, π/2], within 1 ulp; NaN outside [−1, 1]. */
export function asin(x: number): number {
  const hx = highWord(x);
  const ix = hx & 0x7fffffff;
  if (ix >= 0x3ff00000) {
    if (ix === 0x3ff00000 && lowWord(x) === 0) return x * PIO2_HI + x * PIO2_LO; // ±1
    return NaN;
  }
  if (ix < 0x3fe00000) {
    if (ix < 0x3e400000) return x; // |x| < 2^-27
    return x + x * asinRatio(x * x);
  }
  // 0.5 ≤ |x| < 1: asin x = π/2 − 2 asin √((1 − x)/2)
  const t = (1 - Math.abs(x)) * 0.5;
  const r = asinRatio(t);
  const s = Math.sqrt(t);
  let result: number;
  if (ix >= 0x3fef3333) {
    result = PIO2_HI - (2 * (s + s * r) - PIO2_LO); // |x| > 0.975
  } else {
    // s = f + c with f exact (21 bits), c its correction, so that π/4 − 2f is exact
    const f = withLowWord(s, 0);
    const c = (t - f * f) / (s + f);
    result = PIO4_HI - (2 * s * r - (PIO2_LO - 2 * c) - (PIO4_HI - 2 * f));
  }
  return hx > 0 ? result : -result;
}

/** acos x in [0, π], within 1 ulp; NaN outside [−1, 1]. */
export function acos(x: number): number {
  const hx = highWord(x);
  const ix = hx & 0x7fffffff;
  if (ix >= 0x3ff00000) {
    if (ix === 0x3ff00000 && lowWord(x) === 0) return hx > 0 ? 0 : PI + 2 * PIO2_LO;
    return NaN;
  }
  if (ix < 0x3fe00000) {
    if (ix <= 0x3c600000) return PIO2_HI + PIO2_LO; // |x| < 2^-57
    return PIO2_HI - (x - (PIO2_LO - x * asinRatio(x * x)));
  }
  if (hx < 0) {
    // x < −0.5: acos x = π − 2 asin √((1 + x)/2)
    const z = (1 + x) * 0.5;
    const s = Math.sqrt(z);
    return PI - 2 * (s + (asinRatio(z) * s - PIO2_LO));
  }
  // x > 0.5: acos x = 2 asin √((1 − x)/2), with √ split into an exact high part and its correction
  const z = (1 - x) * 0.5;
  const s = Math.sqrt(z);
  const f = withLowWord(s, 0);
  const c = (z - f * f) / (s + f);
  return 2 * (f + (asinRatio(z) * s + c));
}

/** atan at 0.5, 1, 1.5 and ∞, each as a head and a tail. */
const ATAN_HI = Float64Array.of(
  4.63647609000806093515e-1,
  7.85398163397448278999e-1,
  9.82793723247329054082e-1,
  1.570796326794896558,
);
const ATAN_LO = Float64Array.of(
  2.26987774529616870924e-17,
  3.06161699786838301793e-17,
  1.39033110312309984516e-17,
  6.12323399573676603587e-17,
);
// atan(x)/x − 1 ≈ −(AT0 x² − AT1 x⁴ + …) on [0, 7/16].
const AT0 = 3.33333333333329318027e-1;
const AT1 = -1.99999999998764832476e-1;
const AT2 = 1.42857142725034663711e-1;
const AT3 = -1.1111110405462355788e-1;
const AT4 = 9.09088713343650656196e-2;
const AT5 = -7.69187620504482999495e-2;
const AT6 = 6.66107313738753120669e-2;
const AT7 = -5.83357013379057348645e-2;
const AT8 = 4.97687799461593236017e-2;
const AT9 = -3.6531572744216915527e-2;
const AT10 = 1.62858201153657823623e-2;

/** atan x in [−π/2, π/2], within 1 ulp. */
export function atan(x: number): number {
  const hx = highWord(x);
  const ix = hx & 0x7fffffff;
  if (ix >= 0x44100000) {
    // |x| ≥ 2^66: ±π/2 (or NaN)
    if (x !== x) return x + x;
    return hx > 0 ? ATAN_HI[3]! + ATAN_LO[3]! : -ATAN_HI[3]! - ATAN_LO[3]!;
  }
  // Reduce to |t| ≤ 7/16 with atan x = atan c + atan((x − c)/(1 + c x)), c = 1/2, 1, 3/2 or ∞.
  let id = -1;
  let t = x;
  if (ix < 0x3fdc0000) {
    if (ix < 0x3e400000) return x; // |x| < 2^-27
  } else {
    const a = Math.abs(x);
    if (ix < 0x3ff30000) {
      if (ix < 0x3fe60000) {
        id = 0;
        t = (2 * a - 1) / (2 + a);
      } else {
        id = 1;
        t = (a - 1) / (a + 1);
      }
    } else if (ix < 0x40038000) {
      id = 2;
      t = (a - 1.5) / (1 + 1.5 * a);
    } else {
      id = 3;
      t = -1 / a;
    }
  }
  const z = t * t;
  const w = z * z;
  // the odd and even terms of the series in z, summed apart
  const s1 = z * (AT0 + w * (AT2 + w * (AT4 + w * (AT6 + w * (AT8 + w * AT10)))));
  const s2 = w * (AT1 + w * (AT3 + w * (AT5 + w * (AT7 + w * AT9))));
  if (id < 0) return t - t * (s1 + s2);
  const result = ATAN_HI[id]! - (t * (s1 + s2) - ATAN_LO[id]! - t);
  return hx < 0 ? -result : result;
}

const PI_O_4 = 7.85398163397448279e-1;
const PI_O_2 = 1.570796326794896558;
const PI_LO = 1.2246467991473531772e-16;

/** The angle of (x, y) in [−π, π], within 1 ulp, with IEEE's signed zeros and infinities. */
export function atan2(y: number, x: number): number {
  if (x !== x || y !== y) return x + y;
  if (x === 1) return atan(y);
  const hx = highWord(x);
  const hy = highWord(y);
  const ix = hx & 0x7fffffff;
  const iy = hy & 0x7fffffff;
  const quadrant = ((hy >> 31) & 1) | ((hx >> 30) & 2); // 2·sign(x) + sign(y)
  if (y === 0) {
    if (quadrant < 2) return y; // ±0 for x > 0 or +0
    return quadrant === 2 ? PI : -PI;
  }
  if (x === 0) return hy < 0 ? -PI_O_2 : PI_O_2;
  if (ix === 0x7ff00000) {
    if (iy === 0x7ff00000) {
      const angle = quadrant < 2 ? PI_O_4 : 3 * PI_O_4;
      return (quadrant & 1) === 0 ? angle : -angle;
    }
    const angle = quadrant < 2 ? 0 : PI;
    return (quadrant & 1) === 0 ? angle : -angle;
  }
  if (iy === 0x7ff00000) return hy < 0 ? -PI_O_2 : PI_O_2;
  const exponentGap = (iy - ix) >> 20;
  let z: number;
  let sector = quadrant;
  if (exponentGap > 60) {
    // |y/x| > 2^60
    z = PI_O_2 + 0.5 * PI_LO;
    sector &= 1;
  } else if (hx < 0 && exponentGap < -60) z = 0;
  else z = atan(Math.abs(y / x));
  switch (sector) {
    case 0:
      return z;
    case 1:
      return -z;
    case 2:
      return PI - (z - PI_LO);
    default:
      return z - PI_LO - PI;
  }
}

// --- exp, expm1 -----------------------------------------------------------------------------------

const LN2_HI = 6.9314718036912381649e-1; // 32 bits: k·LN2_HI is exact for |k| < 2^21
const LN2_LO = 1.90821492927058770002e-10;
const INV_LN2 = 1.442695040888963387;
const EXP_OVERFLOW = 7.09782712893383973096e2;
const EXP_UNDERFLOW = -7.4513321910194110842e2;
// r(eʳ + 1)/(eʳ − 1) ≈ 2 + P1 r² + … + P5 r¹⁰ on [0, ln2/2], error < 2^-59.
const P1 = 1.66666666666666019037e-1;
const P2 = -2.77777777770155933842e-3;
const P3 = 6.61375632143793436117e-5;
const P4 = -1.6533902205465251539e-6;
const P5 = 4.13813679705723846039e-8;
const TWOM1000 = 9.3326361850321887899e-302;
/** V8 returns the double nearest e for exp(1), which fdlibm's algorithm misses by one bit. */
const E = 2.718281828459045;

/** eˣ, within 1 ulp: x = k ln2 + r, |r| ≤ ln2/2, and eʳ from a rational approximation. */
export function exp(x: number): number {
  const word = highWord(x);
  const negative = word < 0;
  const hx = word & 0x7fffffff;
  if (hx >= 0x40862e42) {
    // |x| ≥ 709.78…
    if (hx >= 0x7ff00000) {
      if (x !== x) return x + x;
      return negative ? 0 : x;
    }
    if (x > EXP_OVERFLOW) return Infinity;
    if (x < EXP_UNDERFLOW) return 0;
  }
  let k = 0;
  let hi = 0;
  let lo = 0;
  let r = x;
  if (hx > 0x3fd62e42) {
    // |x| > ln2/2
    if (hx < 0x3ff0a2b2) {
      // and < 1.5 ln2: k = ±1
      if (x === 1) return E;
      hi = negative ? x + LN2_HI : x - LN2_HI;
      lo = negative ? -LN2_LO : LN2_LO;
      k = negative ? -1 : 1;
    } else {
      k = (INV_LN2 * x + (negative ? -0.5 : 0.5)) | 0;
      hi = x - k * LN2_HI;
      lo = k * LN2_LO;
    }
    r = hi - lo;
  } else if (hx < 0x3e300000) return 1 + x; // |x| < 2^-28
  const t = r * r;
  const c = r - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
  if (k === 0) return 1 - ((r * c) / (c - 2) - r);
  const y = 1 - (lo - (r * c) / (2 - c) - hi);
  if (k >= -1021) {
    if (k === 1024) return y * 2 * TWO_1023;
    return y * fromWords(0x3ff00000 + (k << 20), 0);
  }
  return y * fromWords(0x3ff00000 + ((k + 1000) << 20), 0) * TWOM1000;
}

// R1(r²) ≈ 1 + Q1 r²/2 + … for eʳ − 1 = r + r²/2 + r³/2·(…), the Qᵢ scaled by 2ⁱ, error < 2^-61.
const Q1 = -3.33333333333331316428e-2;
const Q2 = 1.58730158725481460165e-3;
const Q3 = -7.93650757867487942473e-5;
const Q4 = 4.00821782732936239552e-6;
const Q5 = -2.01099218183624371326e-7;
/**
 * 2^1023 as V8 writes it in expm1, "8.98846567431158e+307": two ulps above 2^1023, kept so that
 * expm1 near its overflow equals V8's.
 */
const V8_TWO_1023 = 8.98846567431158e307;

/** eˣ − 1, within 1 ulp, accurate also where eˣ is near 1. */
export function expm1(x: number): number {
  const word = highWord(x);
  const negative = word < 0;
  const hx = word & 0x7fffffff;
  if (hx >= 0x4043687a) {
    // |x| ≥ 56 ln2
    if (hx >= 0x40862e42) {
      if (hx >= 0x7ff00000) {
        if (x !== x) return x + x;
        return negative ? -1 : x;
      }
      if (x > EXP_OVERFLOW) return Infinity;
    }
    if (negative) return -1; // eˣ < 2^-56
  }
  let k = 0;
  let c = 0;
  let r = x;
  if (hx > 0x3fd62e42) {
    let hi: number;
    let lo: number;
    if (hx < 0x3ff0a2b2) {
      hi = negative ? x + LN2_HI : x - LN2_HI;
      lo = negative ? -LN2_LO : LN2_LO;
      k = negative ? -1 : 1;
    } else {
      k = (INV_LN2 * x + (negative ? -0.5 : 0.5)) | 0;
      hi = x - k * LN2_HI;
      lo = k * LN2_LO;
    }
    r = hi - lo;
    c = hi - r - lo; // the rounding error of r
  } else if (hx < 0x3c900000) return x; // |x| < 2^-54
  const hfx = 0.5 * r;
  const hxs = r * hfx;
  const r1 = 1 + hxs * (Q1 + hxs * (Q2 + hxs * (Q3 + hxs * (Q4 + hxs * Q5))));
  const t = 3 - r1 * hfx;
  let e = hxs * ((r1 - t) / (6 - r * t));
  if (k === 0) return r - (r * e - hxs);
  e = r * (e - c) - c;
  e -= hxs;
  if (k === -1) return 0.5 * (r - e) - 0.5;
  if (k === 1) return r < -0.25 ? -2 * (e - (r + 0.5)) : 1 + 2 * (r - e);
  if (k <= -2 || k > 56) {
    const y = 1 - (e - r);
    return (k === 1024 ? y * 2 * V8_TWO_1023 : y * fromWords(0x3ff00000 + (k << 20), 0)) - 1;
  }
  const twoPowK = fromWords(0x3ff00000 + (k << 20), 0);
  if (k < 20) return (fromWords(0x3ff00000 - (0x200000 >> k), 0) - (e - r)) * twoPowK; // (1 − 2^-k) − …
  return (r - (e + fromWords((0x3ff - k) << 20, 0)) + 1) * twoPowK;
}

// --- log, log1p, log2, log10 ----------------------------------------------------------------------

const TWO54 = 1.8014398509481984e16;
// log(1 + f) = 2s + s·R(s²), s = f/(2 + f), R ≈ Lg1 s² + … + Lg7 s¹⁴ on [0, 0.1716], error < 2^-58.45.
const LG1 = 6.66666666666673513e-1;
const LG2 = 3.999999999940941908e-1;
const LG3 = 2.857142874366239149e-1;
const LG4 = 2.222219843214978396e-1;
const LG5 = 1.818357216161805012e-1;
const LG6 = 1.531383769920937332e-1;
const LG7 = 1.479819860511658591e-1;

/** ln x, within 1 ulp: x = 2^k (1 + f), √2/2 < 1 + f < √2. */
export function log(x: number): number {
  let hx = highWord(x);
  let k = 0;
  let m = x;
  if (hx < 0x00100000) {
    // x < 2^-1022: zero, negative or subnormal
    if (((hx & 0x7fffffff) | lowWord(x)) === 0) return -Infinity;
    if (hx < 0) return NaN;
    k -= 54;
    m *= TWO54;
    hx = highWord(m);
  }
  if (hx >= 0x7ff00000) return m + m;
  k += (hx >> 20) - 1023;
  hx &= 0x000fffff;
  const half = (hx + 0x95f64) & 0x100000; // the mantissa above √2: take x/2
  m = withHighWord(m, hx | (half ^ 0x3ff00000));
  k += half >> 20;
  const f = m - 1;
  if ((0x000fffff & (2 + hx)) < 3) {
    // |f| < 2^-20
    if (f === 0) return k === 0 ? 0 : k * LN2_HI + k * LN2_LO;
    const R = f * f * (0.5 - 0.33333333333333333 * f);
    return k === 0 ? f - R : k * LN2_HI - (R - k * LN2_LO - f);
  }
  const s = f / (2 + f);
  const z = s * s;
  const w = z * z;
  const R = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7))) + w * (LG2 + w * (LG4 + w * LG6));
  if (((hx - 0x6147a) | (0x6b851 - hx)) > 0) {
    // f away from 0 (1 + f outside [1.38, 1.42]): f²/2 taken out for accuracy
    const hfsq = 0.5 * f * f;
    if (k === 0) return f - (hfsq - s * (hfsq + R));
    return k * LN2_HI - (hfsq - (s * (hfsq + R) + k * LN2_LO) - f);
  }
  if (k === 0) return f - s * (f - R);
  return k * LN2_HI - (s * (f - R) - k * LN2_LO - f);
}

/** ln(1 + x), within 1 ulp, accurate also for x near 0. */
export function log1p(x: number): number {
  const hx = highWord(x);
  const ax = hx & 0x7fffffff;
  let k = 1;
  let f = 0;
  let hu = 0;
  let c = 0;
  if (hx < 0x3fda827a) {
    // 1 + x < √2
    if (ax >= 0x3ff00000) return x === -1 ? -Infinity : NaN; // x ≤ −1
    if (ax < 0x3e200000) {
      // |x| < 2^-29
      if (ax < 0x3c900000) return x; // |x| < 2^-54
      return x - x * x * 0.5;
    }
    if (hx > 0 || hx <= (0xbfd2bec4 | 0)) {
      // √2/2 ≤ 1 + x < √2: f = x is exact
      k = 0;
      f = x;
      hu = 1;
    }
  }
  if (hx >= 0x7ff00000) return x + x;
  if (k !== 0) {
    let u: number;
    if (hx < 0x43400000) {
      u = 1 + x;
      hu = highWord(u);
      k = (hu >> 20) - 1023;
      c = (k > 0 ? 1 - (u - x) : x - (u - 1)) / u; // the rounding error of 1 + x, relative
    } else {
      u = x;
      hu = highWord(u);
      k = (hu >> 20) - 1023;
      c = 0;
    }
    hu &= 0x000fffff;
    if (hu < 0x6a09e) u = withHighWord(u, hu | 0x3ff00000);
    else {
      k += 1;
      u = withHighWord(u, hu | 0x3fe00000);
      hu = (0x00100000 - hu) >> 2;
    }
    f = u - 1;
  }
  const hfsq = 0.5 * f * f;
  if (hu === 0) {
    // |f| < 2^-20
    if (f === 0) return k === 0 ? 0 : k * LN2_HI + (c + k * LN2_LO);
    const R = hfsq * (1 - 0.66666666666666666 * f);
    return k === 0 ? f - R : k * LN2_HI - (R - (k * LN2_LO + c) - f);
  }
  const s = f / (2 + f);
  const z = s * s;
  const R = z * (LG1 + z * (LG2 + z * (LG3 + z * (LG4 + z * (LG5 + z * (LG6 + z * LG7))))));
  if (k === 0) return f - (hfsq - s * (hfsq + R));
  return k * LN2_HI - (hfsq - (s * (hfsq + R) + (k * LN2_LO + c)) - f);
}

/** log(1 + f) − f + f²/2 for √2/2 < 1 + f < √2, the kernel log2 and log10's callers scale. */
function logKernel(f: number): number {
  const s = f / (2 + f);
  const z = s * s;
  const w = z * z;
  const R = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7))) + w * (LG2 + w * (LG4 + w * LG6));
  return s * (0.5 * f * f + R);
}

const IVLN2_HI = 1.44269504072144627571; // 1/ln2, 33 bits
const IVLN2_LO = 1.67517131648865118353e-10;

/** log₂ x, within 1 ulp, exact at the powers of two (FreeBSD's e_log2.c, as V8 ≤ 11). */
export function log2(x: number): number {
  let hx = highWord(x);
  let k = 0;
  let m = x;
  if (hx < 0x00100000) {
    if (((hx & 0x7fffffff) | lowWord(x)) === 0) return -Infinity;
    if (hx < 0) return NaN;
    k -= 54;
    m *= TWO54;
    hx = highWord(m);
  }
  if (hx >= 0x7ff00000) return m + m;
  if (hx === 0x3ff00000 && lowWord(m) === 0) return 0;
  k += (hx >> 20) - 1023;
  hx &= 0x000fffff;
  const half = (hx + 0x95f64) & 0x100000;
  m = withHighWord(m, hx | (half ^ 0x3ff00000));
  k += half >> 20;
  const f = m - 1;
  const hfsq = 0.5 * f * f;
  const r = logKernel(f);
  // f − f²/2 in extra precision (hi exact to 21 bits), so that the cancellation near √2 and
  // 1/√2 costs nothing; then k added, which is exact in hi + lo only by Dekker's two-sum.
  const hi = withLowWord(f - hfsq, 0);
  const lo = f - hi - hfsq + r;
  let valueHi = hi * IVLN2_HI;
  let valueLo = (lo + hi) * IVLN2_LO + lo * IVLN2_HI;
  const sum = k + valueHi;
  valueLo += k - sum + valueHi;
  valueHi = sum;
  return valueLo + valueHi;
}

const IVLN10 = 4.34294481903251816668e-1;
const LOG10_2HI = 3.01029995663611771306e-1; // 40 bits: n·LOG10_2HI is exact
const LOG10_2LO = 3.69423907715893078616e-13;

/** log₁₀ x, within 1 ulp, exact at 10^n for n = 0…22. */
export function log10(x: number): number {
  let hx = highWord(x);
  let lx = lowWord(x);
  let k = 0;
  if (hx < 0x00100000) {
    if (((hx & 0x7fffffff) | lx) === 0) return -Infinity;
    if (hx < 0) return NaN;
    k -= 54;
    const scaled = x * TWO54;
    hx = highWord(scaled);
    lx = lowWord(scaled);
  }
  if (hx >= 0x7ff00000) return x + x;
  if (hx === 0x3ff00000 && lx === 0) return 0;
  k += (hx >> 20) - 1023;
  // x = 2^n·m with m in [1, 2) for n ≥ 0 and in [1/2, 1) for n < 0, so that log m has n's sign
  const below = k >>> 31;
  const n = k + below;
  const m = fromWords((hx & 0x000fffff) | ((0x3ff - below) << 20), lx);
  return n * LOG10_2LO + IVLN10 * log(m) + n * LOG10_2HI;
}

// --- pow ------------------------------------------------------------------------------------------

const BP = Float64Array.of(1, 1.5);
const DP_H = Float64Array.of(0, 5.84962487220764160156e-1); // log2(1.5), head
const DP_L = Float64Array.of(0, 1.35003920212974897128e-8); // and tail
const TWO53 = 9007199254740992;
// (3/2)(log x − 2s − (2/3)s³) ≈ s⁴(L1 + s²L2 + …)
const L1 = 5.99999999999994648725e-1;
const L2 = 4.28571428578550184252e-1;
const L3 = 3.33333329818377432918e-1;
const L4 = 2.72728123808534006489e-1;
const L5 = 2.30660745775561754067e-1;
const L6 = 2.06975017800338417784e-1;
const LG2_FULL = 6.93147180559945286227e-1;
const LG2_H = 6.93147182464599609375e-1;
const LG2_L = -1.90465429995776804525e-9;
const OVT = 8.0085662595372944372e-17; // −(1024 − log2(overflow + ½ulp))
const CP = 9.61796693925975554329e-1; // 2/(3 ln2)
const CP_H = 9.61796700954437255859e-1;
const CP_L = -7.02846165095275826516e-9;
const IVLN2 = 1.442695040888963387;
const IVLN2_H = 1.44269502162933349609; // 24 bits
const IVLN2_L = 1.92596299112661746887e-8;

/**
 * xʸ, nearly correctly rounded, exact for integer powers that are representable (fdlibm's e_pow.c,
 * with ECMAScript's (±1)^±∞ = NaN): log₂ x in two pieces (the head with 29 trailing zero bits),
 * y·log₂ x = n + y′ in simulated extra precision, and 2^n·e^(y′ ln2).
 */
export function pow(x: number, y: number): number {
  const hx = highWord(x);
  const lx = lowWord(x);
  const hy = highWord(y);
  const ly = lowWord(y);
  let ix = hx & 0x7fffffff;
  const iy = hy & 0x7fffffff;
  if ((iy | ly) === 0) return 1;
  if (x !== x || y !== y) return x + y;

  // for x < 0: 0 if y is not an integer, 1 for an odd and 2 for an even one
  let yIsInt = 0;
  if (hx < 0) {
    if (iy >= 0x43400000) yIsInt = 2;
    else if (iy >= 0x3ff00000) {
      const exponent = (iy >> 20) - 0x3ff;
      if (exponent > 20) {
        const j = ly >>> (52 - exponent);
        if ((j << (52 - exponent)) >>> 0 === ly) yIsInt = 2 - (j & 1);
      } else if (ly === 0) {
        const j = iy >> (20 - exponent);
        if (j << (20 - exponent) === iy) yIsInt = 2 - (j & 1);
      }
    }
  }

  if (ly === 0) {
    if (iy === 0x7ff00000) {
      // y = ±∞
      if (((ix - 0x3ff00000) | lx) === 0) return NaN; // (±1)^±∞
      if (ix >= 0x3ff00000) return hy >= 0 ? y : 0;
      return hy < 0 ? -y : 0;
    }
    if (iy === 0x3ff00000) return hy < 0 ? 1 / x : x;
    if (hy === 0x40000000) return x * x;
    if (hy === 0x3fe00000 && hx >= 0) return Math.sqrt(x);
  }

  let ax = Math.abs(x);
  if (lx === 0 && (ix === 0x7ff00000 || ix === 0 || ix === 0x3ff00000)) {
    // x is ±0, ±∞ or ±1
    let z = hy < 0 ? 1 / ax : ax;
    if (hx < 0) {
      if (((ix - 0x3ff00000) | yIsInt) === 0) z = NaN;
      else if (yIsInt === 1) z = -z;
    }
    return z;
  }

  const positive = hx >= 0;
  if (!positive && yIsInt === 0) return NaN; // (x < 0)^(non-integer)
  const sign = !positive && yIsInt === 1 ? -1 : 1;

  let t1: number;
  let t2: number;
  if (iy > 0x41e00000) {
    // |y| > 2^31
    if (iy > 0x43f00000) {
      // |y| > 2^64: overflow or underflow unless x is 1
      if (ix <= 0x3fefffff) return hy < 0 ? Infinity : 0;
      if (ix >= 0x3ff00000) return hy > 0 ? Infinity : 0;
    }
    if (ix < 0x3fefffff) return hy < 0 ? sign * Infinity : sign * 0;
    if (ix > 0x3ff00000) return hy > 0 ? sign * Infinity : sign * 0;
    // |1 − x| ≤ 2^-20: log x = t − t²/2 + t³/3 − t⁴/4 suffices
    const t = ax - 1;
    const w = t * t * (0.5 - t * (0.3333333333333333333333 - t * 0.25));
    const u = IVLN2_H * t;
    const v = t * IVLN2_L - w * IVLN2;
    t1 = withLowWord(u + v, 0);
    t2 = v - (t1 - u);
  } else {
    let n = 0;
    if (ix < 0x00100000) {
      // subnormal x
      ax *= TWO53;
      n -= 53;
      ix = highWord(ax);
    }
    n += (ix >> 20) - 0x3ff;
    const j = ix & 0x000fffff;
    // the mantissa as 1 ≤ m < √(3/2) (k = 0), √(3/2) ≤ m < √3 (k = 1), or halved
    ix = j | 0x3ff00000;
    let k = 0;
    if (j <= 0x3988e) k = 0;
    else if (j < 0xbb67a) k = 1;
    else {
      n += 1;
      ix -= 0x00100000;
    }
    ax = withHighWord(ax, ix);

    // ss = s_h + s_l = (m − b)/(m + b), b = 1 or 1.5
    const u = ax - BP[k]!;
    const v = 1 / (ax + BP[k]!);
    const ss = u * v;
    const sH = withLowWord(ss, 0);
    const tH = fromWords(((ix >> 1) | 0x20000000) + 0x00080000 + (k << 18), 0); // m + b, head
    const tL = ax - (tH - BP[k]!);
    const sL = v * (u - sH * tH - sH * tL);
    // log m
    let s2 = ss * ss;
    let r = s2 * s2 * (L1 + s2 * (L2 + s2 * (L3 + s2 * (L4 + s2 * (L5 + s2 * L6)))));
    r += sL * (sH + ss);
    s2 = sH * sH;
    const t3H = withLowWord(3 + s2 + r, 0);
    const t3L = r - (t3H - 3 - s2);
    // u + v = ss·(1 + …)
    const uu = sH * t3H;
    const vv = sL * t3H + t3L * ss;
    // 2/(3 ln2)·(ss + …)
    const pH = withLowWord(uu + vv, 0);
    const pL = vv - (pH - uu);
    const zH = CP_H * pH;
    const zL = CP_L * pH + pL * CP + DP_L[k]!;
    // log₂ x = n + dp_h + z_h + z_l
    t1 = withLowWord(zH + zL + DP_H[k]! + n, 0);
    t2 = zL - (t1 - n - DP_H[k]! - zH);
  }

  // (y1 + y2)·(t1 + t2), y1 the head of y
  const y1 = withLowWord(y, 0);
  const pL = (y - y1) * t1 + y * t2;
  let pH = y1 * t1;
  let z = pL + pH;
  let j = highWord(z);
  const i = lowWord(z);
  if (j >= 0x40900000) {
    // z ≥ 1024
    if (((j - 0x40900000) | i) !== 0) return sign * Infinity;
    if (pL + OVT > z - pH) return sign * Infinity;
  } else if ((j & 0x7fffffff) >= 0x4090cc00) {
    // z ≤ −1075
    if (((j - (0xc090cc00 | 0)) | i) !== 0) return sign * 0;
    if (pL <= z - pH) return sign * 0;
  }
  // 2^(p_h + p_l) = 2^n · 2^(rest), |rest| ≤ 1/2
  const ij = j & 0x7fffffff;
  let k = (ij >> 20) - 0x3ff;
  let n = 0;
  if (ij > 0x3fe00000) {
    n = j + (0x00100000 >> (k + 1));
    k = ((n & 0x7fffffff) >> 20) - 0x3ff;
    const t = fromWords(n & ~(0x000fffff >> k), 0);
    n = ((n & 0x000fffff) | 0x00100000) >> (20 - k);
    if (j < 0) n = -n;
    pH -= t;
  }
  const t = withLowWord(pL + pH, 0);
  const u = t * LG2_H;
  const v = (pL - (t - pH)) * LG2_FULL + t * LG2_L;
  z = u + v;
  const w = v - (z - u);
  const tt = z * z;
  const t1r = z - tt * (P1 + tt * (P2 + tt * (P3 + tt * (P4 + tt * P5))));
  const r = (z * t1r) / (t1r - 2 - (w + z * w));
  z = 1 - (r - z);
  j = highWord(z) + (n << 20);
  if (j >> 20 <= 0)
    z = scalbn(z, n); // subnormal result
  else z = withHighWord(z, j);
  return sign * z;
}

// --- hypot ----------------------------------------------------------------------------------------

/**
 * √(x² + y²) without overflow or underflow: both scaled by the larger, then √ and the scale
 * multiplied back. ECMAScript does not fix Math.hypot's algorithm; this is the one V8 uses today
 * (its scaled, compensated sum, which for two terms is the plain sum), fixed here.
 */
export function hypot(x: number, y: number): number {
  const a = Math.abs(x);
  const b = Math.abs(y);
  if (a === Infinity || b === Infinity) return Infinity;
  if (a !== a || b !== b) return NaN;
  const largest = Math.max(a, b);
  if (largest === 0) return 0;
  const p = a / largest;
  const q = b / largest;
  return Math.sqrt(p * p + q * q) * largest;
}

// fdlibm's sinh, cosh and tanh (s_sinh.c, e_cosh.c, s_tanh.c, as V8 runs them) on exp and expm1
// above. fdlibm compares only the high word of |x| with its
// thresholds, so these are the doubles where that word starts (0x3fd62e43: just above ln2 / 2,
// 0x40862e42: just below ln(DBL_MAX)); the overflow branch squares e^(|x|/2), as e^|x| overflows
// before sinh and cosh do.
const HALF_LN2_WORD = 0.3465735912322998;
const LN_MAX_WORD = 709.7822265625;
/** 2⁻²⁸: below it sinh x and tanh x round to x. */
const TINY = 3.725290298461914e-9;

export function sinh(x: number): number {
  const a = Math.abs(x);
  const h = x < 0 ? -0.5 : 0.5;
  if (a < 22) {
    if (a < TINY) return x;
    const t = expm1(a);
    return a < 1 ? h * (2 * t - (t * t) / (t + 1)) : h * (t + t / (t + 1));
  }
  if (a < LN_MAX_WORD) return h * exp(a);
  const w = exp(0.5 * a);
  return h * w * w;
}

export function cosh(x: number): number {
  const a = Math.abs(x);
  if (a < HALF_LN2_WORD) {
    // 1 + (eᵃ − 1)² / 2eᵃ keeps the digits near 1
    const t = expm1(a);
    const w = 1 + t;
    return 1 + (t * t) / (w + w);
  }
  if (a < 22) {
    const t = exp(a);
    return 0.5 * t + 0.5 / t;
  }
  if (a < LN_MAX_WORD) return 0.5 * exp(a);
  const w = exp(0.5 * a);
  return 0.5 * w * w;
}

export function tanh(x: number): number {
  if (Number.isNaN(x)) return x;
  const a = Math.abs(x);
  if (a < TINY) return x;
  let z = 1;
  if (a < 1) {
    const t = expm1(-2 * a);
    z = -t / (t + 2);
  } else if (a < 22) z = 1 - 2 / (expm1(2 * a) + 2);
  return x < 0 ? -z : z;
}
