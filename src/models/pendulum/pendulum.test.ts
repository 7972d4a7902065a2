import { wrapAngle } from '../../core/angles';
import { describe, expect, it } from 'vitest';
import { type RunResult, runModel } from '../../engine/run';
import { ellipticK, pendulum, pendulumAnalysis, pendulumEnergy, pendulumParams, separatrixRate } from './model';
import { leastSquaresSlope } from '../../core/leastSquares';

const defaults = pendulumParams.defaults;
const solver = pendulum.solverDefaults;
type Overrides = Partial<typeof defaults>;

function run(values: Overrides, tEnd: number, every = 0.05): RunResult {
  const result = runModel(pendulum, { ...defaults, ...values }, { tEnd, every, solver });
  expect(result.status, result.message ?? '').toBe('completed');
  return result;
}

/** The turning points (ω = 0) the engine located: their times and angles. */
function turns(result: RunResult): { t: number; theta: number }[] {
  return result.events
    .filter((event) => event.name === 'turn')
    .map((event) => ({ t: event.t, theta: event.values.theta! }));
}

/** The exact period of the free motion these values start, which must have one. */
function exactPeriod(values: Overrides): number {
  const analysis = pendulumAnalysis({ ...defaults, ...values });
  if (!('T_exact' in analysis)) throw new Error(`no period: the motion is ${analysis.motion}`);
  return analysis.T_exact;
}

/**
 * The first time θ reaches `level`, from the samples: θ and its derivative ω are both in every
 * row, so the crossing is found on the cubic Hermite through the two rows around it (error O(h⁴)),
 * independently of the engine's event location.
 */
function firstTimeAt(result: RunResult, level: number): number {
  const [T, TH, OM] = ['t', 'theta', 'omega'].map((name) => result.columns.indexOf(name)) as [number, number, number];
  for (let i = 1; i < result.rows.length; i++) {
    const a = result.rows[i - 1]!;
    const b = result.rows[i]!;
    if ((a[TH]! - level) * (b[TH]! - level) > 0) continue;
    const h = b[T]! - a[T]!;
    const hermite = (s: number) => {
      const s2 = s * s;
      const s3 = s2 * s;
      return (
        (2 * s3 - 3 * s2 + 1) * a[TH]! +
        (s3 - 2 * s2 + s) * h * a[OM]! +
        (-2 * s3 + 3 * s2) * b[TH]! +
        (s3 - s2) * h * b[OM]! -
        level
      );
    };
    let lo = 0;
    let hi = 1;
    for (let k = 0; k < 60; k++) {
      const mid = 0.5 * (lo + hi);
      if (hermite(lo) * hermite(mid) <= 0) hi = mid;
      else lo = mid;
    }
    return a[T]! + 0.5 * (lo + hi) * h;
  }
  throw new Error(`θ never reaches ${level}`);
}

describe('pendulum: the elliptic integral by the arithmetic–geometric mean', () => {
  it('matches published values of K(m)', () => {
    // Abramowitz & Stegun table 17.1 / DLMF 19.2; cross-checked against mpmath.ellipk.
    expect(ellipticK(0)).toBe(Math.PI / 2);
    expect(ellipticK(0.5)).toBeCloseTo(1.8540746773013719, 15);
    expect(ellipticK(0.9)).toBeCloseTo(2.5780921133481733, 14);
    expect(ellipticK(0.99)).toBeCloseTo(3.6956373629898747, 14);
    expect(ellipticK(-1)).toBeCloseTo(1.3110287771460598, 15);
    expect(ellipticK(1)).toBe(Number.POSITIVE_INFINITY);
    expect(() => ellipticK(1.5)).toThrow(/m = 1.5/);
  });

  it('has the logarithmic growth K ≈ ½ ln(16/(1 − m)) at the separatrix', () => {
    const m = 1 - 1e-12;
    expect(ellipticK(m)).toBeCloseTo(0.5 * Math.log(16 / (1 - m)), 9);
  });
});

describe('pendulum: the period', () => {
  it('keeps its figures finite and right at the ends of double precision (draws the fuzzing found)', () => {
    // Without gravity one revolution takes 2π/|ω0|, however slow: E0 = ½L²ω0² underflows, the period must not.
    const slow = pendulumAnalysis({ ...defaults, g: 0, L: 0.1, theta0: 0, omega0: -2.2227587494850775e-161 });
    expect(slow.motion).toBe('rotation');
    if (slow.motion !== 'rotation') return;
    expect(Math.abs(slow.T_exact / ((2 * Math.PI) / 2.2227587494850775e-161) - 1)).toBeLessThan(1e-14);
    // A subnormal g swings as no gravity: no small-angle period, no resonance amplitude, nothing infinite.
    const weightless = pendulumAnalysis({ ...defaults, g: 5e-324, L: 0.1, A: 1e-14, Omega: 0, theta0: 0, omega0: 0 });
    expect(weightless).not.toHaveProperty('T_small');
    expect(weightless).not.toHaveProperty('steady_amplitude');
    for (const value of Object.values(weightless))
      if (typeof value === 'number') expect(Number.isFinite(value)).toBe(true);
  });

  for (const theta0 of [0.5, 1, 2, 3]) {
    it(`swings from rest at θ0 = ${theta0} with the period 4√(L/g)·K(sin²(θ0/2)) to 1e-8`, () => {
      const analysis = pendulumAnalysis({ ...defaults, theta0 });
      expect(analysis.motion).toBe('libration');
      if (analysis.motion !== 'libration') return;
      expect(analysis.T_exact).toBeCloseTo(4 * Math.sqrt(1 / 9.81) * ellipticK(Math.sin(theta0 / 2) ** 2), 14);
      expect(analysis.theta_max).toBeCloseTo(theta0, 14);
      const points = turns(run({ theta0 }, 20 * analysis.T_exact, 1));
      // From rest the bob turns back every half period, at ∓θ0.
      expect(points.length).toBeGreaterThanOrEqual(39);
      for (const point of points) expect(Math.abs(point.theta)).toBeCloseTo(theta0, 8);
      const last = points.length - 1;
      const measured = (2 * (points[last]!.t - points[0]!.t)) / last;
      expect(Math.abs(measured / analysis.T_exact - 1)).toBeLessThan(1e-8);
    });
  }

  it('takes the amplitude from the energy when the start is not at rest', () => {
    // θ0 = 0.5 with ω0 = 1: the swing reaches θmax with sin²(θmax/2) = sin²(θ0/2) + Lω0²/(4g).
    const analysis = pendulumAnalysis({ ...defaults, theta0: 0.5, omega0: 1 });
    if (analysis.motion !== 'libration') throw new Error(`expected a libration, got ${analysis.motion}`);
    const m = Math.sin(0.25) ** 2 + 1 / (4 * 9.81);
    expect(analysis.theta_max).toBeCloseTo(2 * Math.asin(Math.sqrt(m)), 14);
    const points = turns(run({ theta0: 0.5, omega0: 1 }, 10 * analysis.T_exact, 1));
    for (const point of points) expect(Math.abs(point.theta)).toBeCloseTo(analysis.theta_max, 9);
    const measured = (2 * (points[points.length - 1]!.t - points[0]!.t)) / (points.length - 1);
    expect(Math.abs(measured / analysis.T_exact - 1)).toBeLessThan(1e-8);
  });

  it('gives the time of one revolution over the top, and 2π/|ω0| without gravity', () => {
    const over = { theta0: 0, omega0: 7 };
    const analysis = pendulumAnalysis({ ...defaults, ...over });
    expect(analysis.motion).toBe('rotation');
    const revolution = firstTimeAt(run(over, 3, 0.001), 2 * Math.PI);
    expect(Math.abs(revolution / exactPeriod(over) - 1)).toBeLessThan(1e-9);
    const rotor = pendulumAnalysis({ ...defaults, g: 0, theta0: 0, omega0: 2 });
    expect(rotor.motion).toBe('rotation');
    expect(exactPeriod({ g: 0, theta0: 0, omega0: 2 })).toBeCloseTo(Math.PI, 14);
    expect(rotor).not.toHaveProperty('T_small');
  });

  it('draws the separatrix at the energy 2gL, where the period diverges', () => {
    for (const theta of [-3, -1, 0, 0.4, 2.5])
      expect(pendulumEnergy(9.81, 2, theta, separatrixRate(9.81, 2, theta))).toBeCloseTo(2 * 9.81 * 2, 12);
  });

  it('has no period on the separatrix or at rest, and says so', () => {
    expect(pendulumAnalysis({ ...defaults, theta0: Math.PI }).motion).toBe('separatrix');
    expect(pendulumAnalysis({ ...defaults, theta0: Math.PI })).not.toHaveProperty('T_exact');
    expect(pendulumAnalysis({ ...defaults, theta0: 0 }).motion).toBe('rest');
    expect(pendulumAnalysis({ ...defaults, theta0: 0 }).T_small).toBeCloseTo(2 * Math.PI * Math.sqrt(1 / 9.81), 14);
  });

  it('follows the linearised solution θ0 cos(√(g/L) t) to O(θ0³)', () => {
    const errorAt = (theta0: number) => {
      const result = run({ theta0 }, 4 * Math.PI * Math.sqrt(1 / 9.81), 0.01);
      const wn = Math.sqrt(9.81);
      return Math.max(...result.rows.map((row) => Math.abs(row[1]! - theta0 * Math.cos(wn * row[0]!))));
    };
    const coarse = errorAt(0.02);
    const fine = errorAt(0.01);
    expect(coarse / 0.02 ** 3).toBeLessThan(1);
    // Halving θ0 divides a third-order error by 8.
    expect(coarse / fine).toBeGreaterThan(7.8);
    expect(coarse / fine).toBeLessThan(8.2);
  });
});

describe('pendulum: energy', () => {
  it('conserves E to 1e-9 over 100 periods of a large swing with the default solver', () => {
    const theta0 = 2.5;
    const T = exactPeriod({ theta0 });
    const result = run({ theta0 }, 100 * T, 0.1);
    expect(result.invariants.E!.conserved).toBe(true);
    expect(result.invariants.E!.largest).toBeLessThan(1e-9);
  });

  it('computes E = ½L²ω² + gL(1 − cos θ) per unit mass', () => {
    const system = pendulum.create({ ...defaults, g: 9.5, L: 2 });
    const out = new Float64Array(1);
    system.observe(0, Float64Array.of(0.7, -1.3), out);
    expect(out[0]).toBeCloseTo(0.5 * 4 * 1.69 + 9.5 * 2 * (1 - Math.cos(0.7)), 13);
  });

  it('loses energy at the rate αL²ω² when damped and undriven', () => {
    const result = run({ alpha: 0.3, theta0: 2 }, 20, 0.01);
    expect(result.invariants.E!.conserved).toBe(false);
    const E = result.rows.map((row) => row[3]!);
    for (let i = 1; i < E.length; i++) expect(E[i]!).toBeLessThanOrEqual(E[i - 1]! + 1e-12);
    // dE/dt = −αL²ω², integrated over the samples by the trapezoid rule.
    let lost = 0;
    for (let i = 1; i < result.rows.length; i++)
      lost += 0.5 * 0.01 * 0.3 * (result.rows[i - 1]![2]! ** 2 + result.rows[i]![2]! ** 2);
    expect((E[0]! - E[E.length - 1]!) / lost).toBeCloseTo(1, 4);
  });
});

describe('pendulum: damping and drive', () => {
  it('decays as e^{−αt/2} when damped, at small angles', () => {
    const alpha = 0.2;
    const points = turns(run({ alpha, theta0: 1e-3 }, 40, 1));
    expect(points.length).toBeGreaterThan(20);
    // Turning points sit at a fixed phase of the damped sine, so |θ| there is C·e^{−αt/2}.
    const rate = leastSquaresSlope(
      points.map((point) => point.t),
      points.map((point) => Math.log(Math.abs(point.theta))),
    );
    expect(rate / (-alpha / 2)).toBeCloseTo(1, 5);
  });

  it('settles to the steady amplitude A/√((ω_n² − Ω²)² + (αΩ)²) when driven, at small angles', () => {
    for (const Omega of [2 / 3, 1.2, 3]) {
      const values = { g: 1, L: 1, alpha: 0.5, A: 1e-3, Omega, theta0: 0 };
      const expected = 1e-3 / Math.hypot(1 - Omega * Omega, 0.5 * Omega);
      expect(pendulumAnalysis({ ...defaults, ...values }).steady_amplitude).toBeCloseTo(expected, 15);
      // The transient decays as e^{−αt/2}: gone to 1e-9 by t = 90.
      const late = turns(run(values, 120, 1)).filter((point) => point.t > 90);
      expect(late.length).toBeGreaterThan(4);
      for (const point of late) expect(Math.abs(point.theta) / expected).toBeCloseTo(1, 5);
    }
  });

  it('classifies damping as the linear equation behaves: α < 2ω_n oscillates (underdamped, not overdamped as the reader says)', () => {
    // g = L = 1: ω_n = 1, critical damping at α = 2.
    const crossingsOf = (alpha: number) =>
      run({ g: 1, L: 1, alpha, theta0: 0.01 }, 30, 0.01).rows.filter(
        (row, i, rows) => i > 0 && row[1]! * rows[i - 1]![1]! < 0,
      ).length;
    const classify = (alpha: number) => pendulumAnalysis({ ...defaults, g: 1, L: 1, alpha }).damping;
    expect(classify(0)).toBe('none');
    expect(classify(1)).toBe('underdamped');
    expect(crossingsOf(1)).toBeGreaterThan(3);
    expect(classify(2)).toBe('critical');
    expect(crossingsOf(2)).toBe(0);
    expect(classify(3)).toBe('overdamped');
    expect(crossingsOf(3)).toBe(0);
    expect(pendulumAnalysis({ ...defaults, g: 1, L: 1, alpha: 1 }).zeta).toBe(0.5);
  });
});

describe('pendulum: the chaotic drive and its stroboscope', () => {
  const chaotic = { ...defaults, ...pendulum.presets.find((preset) => preset.name === 'chaotic-drive')!.values };

  it('is the classic chaotic pendulum: g = L = 1, α = 0.5, A = 1.5, Ω = 2/3', () => {
    expect(chaotic).toMatchObject({ g: 1, L: 1, alpha: 0.5, A: 1.5, Omega: 2 / 3 });
  });

  it('strobes exactly once per drive period, at t = 2πn/Ω, with θ wrapped into (−π, π]', () => {
    const result = runModel(pendulum, chaotic, { tEnd: 200, every: 1, solver });
    const strobes = result.events.filter((event) => event.name === 'strobe');
    const period = (2 * Math.PI) / (2 / 3);
    expect(strobes.length).toBe(Math.floor(200 / period));
    strobes.forEach((event, i) => {
      expect(Math.abs(event.t - (i + 1) * period)).toBeLessThan(1e-12 * event.t);
      expect(event.values.theta_wrapped).toBeGreaterThan(-Math.PI);
      expect(event.values.theta_wrapped).toBeLessThanOrEqual(Math.PI);
    });
  });

  it('separates two starts 1e-9 apart to order one within t = 300: sensitive dependence', () => {
    const a = runModel(pendulum, chaotic, { tEnd: 300, every: 300, solver });
    const b = runModel(pendulum, { ...chaotic, theta0: chaotic.theta0 + 1e-9 }, { tEnd: 300, every: 300, solver });
    const last = (result: RunResult) => result.rows[result.rows.length - 1]!;
    expect(Math.hypot(last(a)[1]! - last(b)[1]!, last(a)[2]! - last(b)[2]!)).toBeGreaterThan(0.1);
  });

  it('wraps angles into (−π, π]', () => {
    expect(wrapAngle(3 * Math.PI)).toBeCloseTo(Math.PI, 14);
    expect(wrapAngle(-Math.PI)).toBe(Math.PI);
    expect(wrapAngle(-7)).toBeCloseTo(-7 + 2 * Math.PI, 14);
  });
});

describe('pendulum: the system', () => {
  it('offers the Jacobian of its derivative', () => {
    const system = pendulum.create({ ...defaults, alpha: 0.4, A: 1, Omega: 1.3 });
    const y = Float64Array.of(0.9, -0.4);
    const J = new Float64Array(4);
    system.jacobian!(0.7, y, J);
    const f0 = new Float64Array(2);
    const f1 = new Float64Array(2);
    const h = 1e-6;
    for (let j = 0; j < 2; j++) {
      const up = Float64Array.from(y);
      const down = Float64Array.from(y);
      up[j]! += h;
      down[j]! -= h;
      system.derivative(0.7, up, f1);
      system.derivative(0.7, down, f0);
      for (let i = 0; i < 2; i++) expect(J[i * 2 + j]).toBeCloseTo((f1[i]! - f0[i]!) / (2 * h), 8);
    }
  });

  it('has the presets a course needs', () => {
    expect(pendulum.presets.map((preset) => preset.name)).toEqual([
      'small-swing',
      'large-swing',
      'over-the-top',
      'damped',
      'resonance',
      'chaotic-drive',
    ]);
    for (const preset of pendulum.presets) {
      const values = { ...defaults, ...preset.values };
      if (preset.name === 'over-the-top') expect(pendulumAnalysis(values).motion).toBe('rotation');
      if (preset.name === 'damped') expect(pendulumAnalysis(values).damping).toBe('underdamped');
      if (preset.name === 'small-swing')
        expect(exactPeriod(values) / (2 * Math.PI * Math.sqrt(1 / 9.81)) - 1).toBeLessThan(1e-3);
    }
  });
});

describe('the small-angle overlay theta_exact', () => {
  /** Largest |θ − θ_exact| over a run, and the largest |θ|. */
  function apart(values: Overrides, tEnd: number): { gap: number; amplitude: number } {
    const result = run(values, tEnd);
    const theta = result.columns.indexOf('theta');
    const exact = result.columns.indexOf('theta_exact');
    let gap = 0;
    let amplitude = 0;
    for (const row of result.rows) {
      gap = Math.max(gap, Math.abs(row[theta]! - row[exact]!));
      amplitude = Math.max(amplitude, Math.abs(row[theta]!));
    }
    return { gap, amplitude };
  }

  it('starts where the pendulum starts and follows it at small angles, parting by O(θ³)', () => {
    // sin θ = θ − θ³/6: over a few periods the nonlinear pendulum drifts from the linear one by
    // a phase of order θ0²·ω_n·t/16, so the gap scales as θ0³ (a tenfold amplitude, a thousandfold gap).
    const small = apart({ theta0: 0.01 }, 10);
    const larger = apart({ theta0: 0.1 }, 10);
    const phaseGap = (theta0: number) => (theta0 ** 3 * Math.sqrt(defaults.g / defaults.L) * 10) / 16;
    expect(small.gap).toBeLessThan(2 * phaseGap(0.01));
    expect(small.gap).toBeGreaterThan(0.5 * phaseGap(0.01));
    expect(larger.gap / small.gap).toBeGreaterThan(700);
    expect(larger.gap / small.gap).toBeLessThan(1300);
    // At large angles the linear answer is plainly wrong: the overlay shows it.
    expect(apart({ theta0: 2.5 }, 10).gap).toBeGreaterThan(1);
  });

  it('includes damping and the drive: a small driven, damped swing settles on the linear steady state', () => {
    const values = { theta0: 0.02, omega0: -0.01, alpha: 0.4, A: 0.05, Omega: 2.5 };
    const { gap, amplitude } = apart(values, 40);
    expect(amplitude).toBeGreaterThan(0.005);
    expect(gap).toBeLessThan(1e-3 * amplitude);
  });
});
