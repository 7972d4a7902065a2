import { eigs } from 'mathjs';
import { describe, expect, it } from 'vitest';
import { runSweepCommand } from '../../cli/commands';
import { FrequencyResponse } from '../../core/modal';
import { type FromSweepWorker, answerSweepJob } from '../../engine/sweep';
import type { SweepPort } from '../../engine/sweepPool';
import { type RunResult, runModel } from '../../engine/run';
import { building, buildingAnalysis, buildingMatrices, buildingParams, buildingSystem, groundForce } from './model';

const defaults = buildingParams.defaults;
type Overrides = Partial<typeof defaults>;

function run(values: Overrides, tEnd: number, every = 0.01, rtol = building.solverDefaults.rtol): RunResult {
  const solver = { ...building.solverDefaults, rtol };
  const result = runModel(building, { ...defaults, ...values }, { tEnd, every, solver });
  expect(result.status, result.message ?? '').toBe('completed');
  return result;
}

function column(result: RunResult, name: string): number[] {
  const index = result.columns.indexOf(name);
  expect(index, name).toBeGreaterThanOrEqual(0);
  return result.rows.map((row) => row[index]!);
}

/** A sweep worker answered in this process: the command's own logic without threads. */
function inProcess(): SweepPort {
  let reply: (message: FromSweepWorker) => void = () => {};
  return {
    post: (message) => void answerSweepJob(message).then(reply),
    listen: (answer) => (reply = answer),
    terminate: () => {},
  };
}

/** A lighter, stiffer, differently proportioned building. */
const OTHER: Overrides = { m1: 800, m2: 2500, m3: 5000, m4: 1200, k1: 2e5, k2: 3e6, k3: 6e5, k4: 9e6 };

/** Starts the floors along mode k's shape, the largest displacement `amplitude`, the roof's positive (no velocities). */
function inMode(values: Overrides, k: number, amplitude: number): Overrides {
  const shape = buildingAnalysis({ ...defaults, ...values }).modes[k]!;
  const scale = (Math.sign(shape[0]!) * amplitude) / Math.max(...shape.map(Math.abs));
  return {
    ...values,
    x1_0: scale * shape[0]!,
    x2_0: scale * shape[1]!,
    x3_0: scale * shape[2]!,
    x4_0: scale * shape[3]!,
  };
}

describe('building: natural frequencies and modes', () => {
  it('the defaults: ω = 10.85, 24.22, 33.54, 45.63 rad/s', () => {
    const { omega } = buildingAnalysis(defaults);
    [10.85, 24.22, 33.54, 45.63].forEach((expected, k) => expect(Math.abs(omega[k]! - expected)).toBeLessThan(0.005));
  });

  it('erratum: K is symmetric with −2k2 at row 2, column 3; the reader’s −k2 gives other frequencies', () => {
    const { M, K } = buildingMatrices(defaults);
    expect(K[1]![2]).toBe(-2 * defaults.k2);
    K.forEach((row, i) => row.forEach((value, j) => expect(value).toBe(K[j]![i]!)));
    const reader = K.map((row, i) => row.map((value, j) => (i === 1 && j === 2 ? -defaults.k2 : value) / M[i]![i]!));
    const readerOmega = (eigs(reader).values as number[])
      .map((value) => Math.sqrt(Number(value)))
      .sort((a, b) => a - b);
    const differs = readerOmega.some((w, k) => Math.abs(w - buildingAnalysis(defaults).omega[k]!) > 0.05);
    expect(differs).toBe(true);
  });

  it('the derivative is the four equations of motion as written, floor by floor', () => {
    const p = { ...defaults, ...OTHER, ground: 'sine' as const, ag: 2.5, Omega_g: 7 };
    const system = building.create(p);
    const y = Float64Array.of(0.01, -0.02, 0.015, 0.005, 0.3, -0.1, 0.2, -0.4);
    const dydt = new Float64Array(8);
    const t = 0.37;
    system.derivative(t, y, dydt);
    const [x1, x2, x3, x4] = y as unknown as number[] as [number, number, number, number];
    const ag = 2.5 * Math.sin(7 * t);
    const { k1, k2, k3, k4, m1, m2, m3, m4 } = p;
    const expected = [
      (2 * k1 * (x2 - x1)) / m1 - ag,
      (2 * k1 * (x1 - x2) + 2 * k2 * (x3 - x2)) / m2 - ag,
      (2 * k2 * (x2 - x3) + 2 * k3 * (x4 - x3)) / m3 - ag,
      (2 * k3 * (x3 - x4) - 2 * k4 * x4) / m4 - ag,
    ];
    for (let i = 0; i < 4; i++) {
      expect(dydt[i]).toBe(y[4 + i]);
      expect(dydt[4 + i]).toBeCloseTo(expected[i]!, 10);
    }
  });

  it('modes are M-orthonormal, K-orthogonal, and their effective masses add up to the whole building', () => {
    for (const values of [{}, OTHER]) {
      const p = { ...defaults, ...values };
      const { M, K } = buildingMatrices(p);
      const { omega, modes, effective_mass_ratio } = buildingAnalysis(p);
      modes.forEach((a, k) =>
        modes.forEach((b, l) => {
          const mass = a.reduce((sum, value, i) => sum + value * M[i]![i]! * b[i]!, 0);
          const stiffness = a.reduce(
            (sum, value, i) => sum + value * K[i]!.reduce((s, kij, j) => s + kij * b[j]!, 0),
            0,
          );
          expect(mass).toBeCloseTo(k === l ? 1 : 0, 12);
          expect(stiffness / omega[3]! ** 2).toBeCloseTo(k === l ? (omega[k]! / omega[3]!) ** 2 : 0, 10);
        }),
      );
      expect(effective_mass_ratio.reduce((sum, share) => sum + share, 0)).toBeCloseTo(1, 12);
      expect(effective_mass_ratio[0]).toBe(Math.max(...effective_mass_ratio));
    }
  });
});

describe('building: free motion', () => {
  it('conserves E undamped and unshaken: drift below 1e-9 over 20 s, from the roof pulled and from every floor', () => {
    for (const values of [
      { x1_0: 0.05 },
      { ...OTHER, x1_0: -0.03, x2_0: 0.08, x3_0: -0.1, x4_0: 0.02 },
      { x4_0: 0.1, ag: 5, Omega_g: 30 },
    ]) {
      const result = run(values, 20, 0.05);
      const energy = column(result, 'E');
      const E0 = energy[0]!;
      expect(E0).toBeGreaterThan(0);
      for (const value of energy) expect(Math.abs(value - E0) / E0).toBeLessThan(1e-9);
      expect(result.invariants.E!.conserved).toBe(true);
    }
  });

  it('started in one mode, every floor moves as one sine: x(t) = x(0) cos ω_k t (the mode-1 preset too)', () => {
    const preset = building.presets.find((p) => p.name === 'mode-1')!.values;
    const cases: [Overrides, number, number][] = [
      [preset, 0, 2e-5],
      ...[0, 1, 2, 3].map((k): [Overrides, number, number] => [inMode(OTHER, k, 0.04), k, 1e-8]),
      [inMode({}, 3, 0.02), 3, 1e-8],
    ];
    for (const [values, k, tolerance] of cases) {
      const w = buildingAnalysis({ ...defaults, ...values }).omega[k]!;
      // A tight tolerance: ω4 of the stiff building swings 100 times in 5 s, and the default's global error would show.
      const result = run(values, 5, 0.01, 1e-13);
      const t = column(result, 't');
      ['x1', 'x2', 'x3', 'x4'].forEach((name, i) => {
        const start = [values.x1_0, values.x2_0, values.x3_0, values.x4_0][i]!;
        column(result, name).forEach((value, row) =>
          expect(Math.abs(value - start * Math.cos(w * t[row]!)), `${name}, t = ${t[row]}`).toBeLessThan(
            tolerance * Math.max(...[values.x1_0, values.x2_0, values.x3_0, values.x4_0].map((x) => Math.abs(x!))),
          ),
        );
      });
    }
  });

  it('modal damping: started in mode k, x1 = A e^{−ζωt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t), ω_d = ω√(1−ζ²)', () => {
    for (const [values, k] of [
      [{ zeta: 0.05 }, 0],
      [{ ...OTHER, zeta: 0.2 }, 1],
      [{ zeta: 0.12 }, 3],
    ] as const) {
      const start = inMode(values, k, 0.05);
      const w = buildingAnalysis({ ...defaults, ...start }).omega[k]!;
      const zeta = values.zeta;
      const wd = w * Math.sqrt(1 - zeta * zeta);
      const result = run(start, 3, 0.01);
      const t = column(result, 't');
      column(result, 'x1').forEach((value, row) => {
        const time = t[row]!;
        const exact =
          start.x1_0! *
          Math.exp(-zeta * w * time) *
          (Math.cos(wd * time) + (zeta / Math.sqrt(1 - zeta * zeta)) * Math.sin(wd * time));
        expect(Math.abs(value - exact), `t = ${time}`).toBeLessThan(1e-9);
      });
    }
  });

  it('base shear 2k4x4 is the whole building’s inertia, −Σ m_i (ẍ_i + a_g), when undamped', () => {
    const p = { ...defaults, ...OTHER, ground: 'sine' as const, ag: 3, Omega_g: 20, x2_0: 0.03 };
    const system = building.create(p);
    const result = run(p, 2, 0.1);
    const dydt = new Float64Array(8);
    const shear = column(result, 'base_shear');
    result.rows.forEach((row, i) => {
      const t = row[0]!;
      const y = Float64Array.from(row.slice(1, 9));
      system.derivative(t, y, dydt);
      const groundAcceleration = 3 * Math.sin(20 * t);
      const masses = [p.m1, p.m2, p.m3, p.m4];
      const inertia = -masses.reduce((sum, m, floor) => sum + m * (dydt[4 + floor]! + groundAcceleration), 0);
      expect(shear[i]).toBeCloseTo(inertia, 6);
      expect(shear[i]).toBeCloseTo(2 * p.k4 * y[3]!, 8);
    });
    // The drifts add up to the roof's displacement.
    const sum = ['drift_1', 'drift_2', 'drift_3', 'drift_4'].map((name) => column(result, name));
    column(result, 'x1').forEach((x1, i) => expect(sum.reduce((s, drift) => s + drift[i]!, 0)).toBeCloseTo(x1, 14));
  });
});

describe('building: ground motion and resonance', () => {
  it('damped, the motion settles on the steady response a_g·Im(X e^{iΩt}), X = (K − Ω²M + iΩB)⁻¹(−M1)', () => {
    for (const values of [
      { ground: 'sine', zeta: 0.1, ag: 2, Omega_g: 13 },
      { ...OTHER, ground: 'sine', zeta: 0.15, ag: 0.7, Omega_g: 41 },
    ] as const) {
      const p = { ...defaults, ...values };
      const response = new FrequencyResponse(buildingSystem(p));
      expect(response.solve(p.Omega_g, groundForce(p))).toBe(true);
      const result = run(values, 30, 0.01);
      const t = column(result, 't');
      ['x1', 'x2', 'x3', 'x4'].forEach((name, floor) => {
        const amplitude = p.ag * Math.hypot(response.re[floor]!, response.im[floor]!);
        column(result, name).forEach((value, row) => {
          if (t[row]! < 25) return;
          const phase = p.Omega_g * t[row]!;
          const steady = p.ag * (response.re[floor]! * Math.sin(phase) + response.im[floor]! * Math.cos(phase));
          expect(Math.abs(value - steady) / amplitude, `${name}, t = ${t[row]}`).toBeLessThan(1e-6);
        });
      });
    }
  });

  it('simlab sweep building --vary Omega_g=5:60:111 --observable x1 --stat max (ζ = 2 %): peaks at ω1…ω4 on the steady amplitude', async () => {
    const p = { ...defaults, ground: 'sine' as const, zeta: 0.02 };
    const { omega } = buildingAnalysis(p);
    const response = new FrequencyResponse(buildingSystem(p));
    const result = await runSweepCommand(
      [
        'building',
        '--set',
        'ground=sine',
        '--set',
        'zeta=0.02',
        '--vary',
        'Omega_g=5:60:111',
        '--observable',
        'x1',
        '--stat',
        'max',
      ],
      inProcess,
      2,
    );
    expect(result.stderr).toBe('');
    const output = JSON.parse(result.stdout) as {
      columns: string[];
      rows: [number, number][];
      average: { from: number };
    };
    expect(output.columns.slice(0, 2)).toEqual(['Omega_g', 'x1_max']);
    // The window is the second half, t ≥ 20 s of the default 40 s.
    expect(output.average.from).toBe(building.defaults.tEnd / 2);
    const values = output.rows.map((row) => row[0]);
    const largest = output.rows.map((row) => row[1]);
    expect(values).toHaveLength(111);
    // What is left at t = 20 s of the start-up transient, a free swing mostly in mode 1 of at most
    // about 1.5 cm decaying as e^{−ζω₁t}: 1.5e-2·e^{−0.02·10.85·20} ≈ 2e-4 m.
    const tail = 1.5e-2 * Math.exp(-p.zeta * omega[0]! * output.average.from);
    values.forEach((Omega_g, i) => {
      const steady = p.ag * response.amplitude(Omega_g, groundForce(p), 0);
      expect(Math.abs(largest[i]! - steady), `Ω_g = ${Omega_g}`).toBeLessThan(0.02 * steady + tail);
    });
    const peaks = values.filter(
      (_, i) => i > 0 && i < values.length - 1 && largest[i]! > largest[i - 1]! && largest[i]! > largest[i + 1]!,
    );
    for (const w of omega)
      expect(
        peaks.some((Omega_g) => Math.abs(Omega_g - w) <= 1.25),
        `a peak near ${w}`,
      ).toBe(true);
    expect(largest[values.indexOf(11)]!).toBe(Math.max(...largest));
  });

  it('ground none leaves a building at rest at rest, whatever a_g and Ω_g say', () => {
    const result = run({ ag: 10, Omega_g: 10.85, zeta: 0.1 }, 2, 0.1);
    for (const name of ['x1', 'x4', 'E', 'base_shear']) for (const value of column(result, name)) expect(value).toBe(0);
  });
});
