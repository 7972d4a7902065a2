import { type OdeModel, numberParam } from '../../core/model';

/**
 * Two pulleys of mass m run on the parabolic cable y = x² + 1 and handle y = −x² − 1 (lengths in
 * units of c, half their closest distance), joined by a rubber rope of zero natural length and
 * stiffness k; no friction, no gravity. With ω = √(k/m), Lagrange's equations give
 *   (1 + 4x₁²) v̇₁ = −4x₁v₁² − ω²[x₁ − x₂ + 2x₁(x₁² + x₂² + 2)]   (and 1 ↔ 2),
 * and the energy H = ½[(1+4x₁²)v₁² + (1+4x₂²)v₂²] + ½ω²[(x₁−x₂)² + (x₁²+x₂²+2)²] is conserved.
 * (The slides' H drops the square on the second velocity.)
 */

export const pulleyChaos: OdeModel = {
  kind: 'ode',
  id: 'pulley-chaos',
  title: 'Two pulleys and a rubber rope',
  chapter: 'A',
  chapterTitle: 'The Art of Computer Simulation',
  summary: 'A frictionless two-pulley system that is periodic for small motion and chaotic for large, with a live Poincaré map.',
  params: [
    { name: 'omega', label: 'ω = √(k/m)', unit: 'rad/s', kind: 'number', min: 0.1, max: 5, default: 1, group: 'physical' },
    { name: 'x1', label: 'x₁(0)', unit: 'c', kind: 'number', min: -4, max: 4, default: 1.6, group: 'initial' },
    { name: 'x2', label: 'x₂(0)', unit: 'c', kind: 'number', min: -4, max: 4, default: -0.4, group: 'initial' },
    { name: 'v1', label: 'v₁(0)', unit: 'c/s', kind: 'number', min: -10, max: 10, default: 0, group: 'initial' },
    { name: 'v2', label: 'v₂(0)', unit: 'c/s', kind: 'number', min: -10, max: 10, default: 0, group: 'initial' },
  ],
  presets: [
    { name: 'linear-symmetric', label: 'Linear, symmetric (0.2, 0.2)', values: { x1: 0.2, x2: 0.2 } },
    { name: 'linear', label: 'Linear (0.4, −0.2)', values: { x1: 0.4, x2: -0.2 } },
    { name: 'nonlinear-periodic', label: 'Nonlinear periodic (1.6, −1.6)', values: { x1: 1.6, x2: -1.6 } },
    { name: 'nonlinear-simple', label: 'Nonlinear simple (1.6, −0.8)', values: { x1: 1.6, x2: -0.8 } },
    { name: 'complex', label: 'Complex (1.6, −0.4)', values: { x1: 1.6, x2: -0.4 } },
  ],
  stateNames: ['x1', 'x2', 'v1', 'v2'],
  observableNames: ['H'],
  invariants: [{ observable: 'H' }],
  eventNames: ['poincare'],
  defaults: { tEnd: 100, every: 0.05 },
  solverDefaults: { method: 'dop853', rtol: 1e-11, atol: 1e-12, dt: 0.001 },
  create(p) {
    const omega2 = numberParam(p, 'omega') ** 2;
    return {
      initialState: () => Float64Array.of(numberParam(p, 'x1'), numberParam(p, 'x2'), numberParam(p, 'v1'), numberParam(p, 'v2')),
      derivative(_t, y, dydt) {
        const x1 = y[0]!;
        const x2 = y[1]!;
        const v1 = y[2]!;
        const v2 = y[3]!;
        const s = x1 * x1 + x2 * x2 + 2;
        dydt[0] = v1;
        dydt[1] = v2;
        dydt[2] = -(4 * x1 * v1 * v1 + omega2 * (x1 - x2 + 2 * x1 * s)) / (1 + 4 * x1 * x1);
        dydt[3] = -(4 * x2 * v2 * v2 + omega2 * (x2 - x1 + 2 * x2 * s)) / (1 + 4 * x2 * x2);
      },
      observe(_t, y, out) {
        const x1 = y[0]!;
        const x2 = y[1]!;
        const v1 = y[2]!;
        const v2 = y[3]!;
        const s = x1 * x1 + x2 * x2 + 2;
        out[0] = 0.5 * ((1 + 4 * x1 * x1) * v1 * v1 + (1 + 4 * x2 * x2) * v2 * v2) + 0.5 * omega2 * ((x1 - x2) ** 2 + s * s);
      },
      events: [
        {
          name: 'poincare',
          direction: 1,
          action: 'record',
          valueNames: ['x1', 'v1', 'x2'],
          value: (_t, y) => y[3]!,
          values(_t, y, out) {
            out[0] = y[0]!;
            out[1] = y[2]!;
            out[2] = y[1]!;
          },
        },
      ],
    };
  },
  analysis(p) {
    const omega = numberParam(p, 'omega');
    return {
      linearFrequencies: { symmetric: 2 * omega, antisymmetric: Math.sqrt(6) * omega },
      linearPeriods: { symmetric: Math.PI / omega, antisymmetric: (2 * Math.PI) / (Math.sqrt(6) * omega) },
    };
  },
};
