import { type FieldModel, type ParamSpec, type ParamValues, numberParam } from '../../core/model';
import { type Boundaries, type BoundaryKind, EDGES, type EdgeName } from '../../pde/gridOperator';
import type { SolverName } from '../../pde/linearSolvers';
import { FOURIER_LIMIT, HeatPlate, type InitialShape, type PlateSettings, type Scheme, explicitLimit, fourierNumber, gridSpacing } from './plate';

const EDGE_LABEL: Record<EdgeName, string> = { left: 'Left', right: 'Right', bottom: 'Bottom', top: 'Top' };

/** The five controls of one edge; each shows only where its condition uses it. */
function edgeParams(edge: EdgeName): ParamSpec[] {
  const kindIs = (kind: BoundaryKind) => (p: ParamValues) => p[`bc_${edge}`] === kind;
  const label = EDGE_LABEL[edge];
  return [
    { name: `bc_${edge}`, label: `${label} edge`, unit: '', kind: 'choice', choices: ['dirichlet', 'neumann', 'robin'], default: 'dirichlet', group: 'boundary' },
    { name: `T_${edge}`, label: `${label}: temperature`, unit: '°C', kind: 'number', min: -100, max: 1000, default: edge === 'bottom' ? 100 : 0, group: 'boundary', relevantWhen: kindIs('dirichlet') },
    { name: `q_${edge}`, label: `${label}: inward flux (0 = insulated)`, unit: 'W/m²', kind: 'number', min: -1e6, max: 1e6, default: 0, group: 'boundary', relevantWhen: kindIs('neumann') },
    { name: `h_${edge}`, label: `${label}: film coefficient h`, unit: 'W/m²/K', kind: 'number', min: 0, max: 1e5, default: 10, group: 'boundary', relevantWhen: kindIs('robin') },
    { name: `Tinf_${edge}`, label: `${label}: ambient T∞`, unit: '°C', kind: 'number', min: -100, max: 1000, default: 0, group: 'boundary', relevantWhen: kindIs('robin') },
  ];
}

export function plateSettings(p: ParamValues): PlateSettings {
  const conductivity = numberParam(p, 'k');
  const boundaries = Object.fromEntries(
    EDGES.map((edge) => [
      edge,
      {
        kind: p[`bc_${edge}`] as BoundaryKind,
        temperature: numberParam(p, `T_${edge}`),
        flux: numberParam(p, `q_${edge}`),
        beta: numberParam(p, `h_${edge}`) / conductivity,
        ambient: numberParam(p, `Tinf_${edge}`),
      },
    ]),
  ) as unknown as Boundaries;
  return {
    nx: numberParam(p, 'nx'),
    ny: numberParam(p, 'ny'),
    Lx: numberParam(p, 'Lx'),
    Ly: numberParam(p, 'Ly'),
    alpha: numberParam(p, 'alpha'),
    conductivity,
    scheme: p.scheme as Scheme,
    solver: p.solver as SolverName,
    sorOmega: numberParam(p, 'sor_omega'),
    tol: numberParam(p, 'tol'),
    dt: numberParam(p, 'dt'),
    T0: numberParam(p, 'T0'),
    initial: p.ic as InitialShape,
    boundaries,
  };
}

const implicit = (p: ParamValues) => p.scheme !== 'explicit';
const allEdges = (values: (edge: EdgeName) => ParamValues) => Object.assign({}, ...EDGES.map(values)) as ParamValues;

/**
 * The largest grid the page offers: 1025² is 8 MB a field, which the worker can step but a frame
 * cannot ship 60 times a second; the command line takes the full range.
 */
export const heatPlate: FieldModel = {
  kind: 'field',
  id: 'heat-plate',
  title: 'Heat conduction in a plate',
  chapter: '7',
  chapterTitle: 'Heat transfer and reaction kinetics',
  summary: 'A 2-D plate by explicit, implicit and Crank–Nicolson steps, any mix of boundary conditions, and five linear solvers up to multigrid.',
  params: [
    { name: 'Lx', label: 'Width Lx', unit: 'm', kind: 'number', min: 0.01, max: 10, default: 1, group: 'physical' },
    { name: 'Ly', label: 'Height Ly', unit: 'm', kind: 'number', min: 0.01, max: 10, default: 1, group: 'physical' },
    { name: 'alpha', label: 'Diffusivity α', unit: 'm²/s', kind: 'number', min: 1e-7, max: 1, default: 1e-4, scale: 'log', group: 'physical' },
    { name: 'k', label: 'Conductivity k', unit: 'W/m/K', kind: 'number', min: 0.01, max: 500, default: 1, scale: 'log', group: 'physical' },
    { name: 'T0', label: 'Initial temperature T₀', unit: '°C', kind: 'number', min: -100, max: 1000, default: 0, group: 'initial' },
    { name: 'ic', label: 'Initial shape', unit: '', kind: 'choice', choices: ['uniform', 'sine', 'hot-spot'], default: 'uniform', group: 'initial' },
    { name: 'nx', label: 'Nodes in x', unit: '', kind: 'integer', min: 3, max: 1025, default: 65, group: 'numerics' },
    { name: 'ny', label: 'Nodes in y', unit: '', kind: 'integer', min: 3, max: 1025, default: 65, group: 'numerics' },
    { name: 'scheme', label: 'Time scheme', unit: '', kind: 'choice', choices: ['explicit', 'implicit', 'crank-nicolson'], default: 'crank-nicolson', group: 'numerics' },
    { name: 'dt', label: 'Time step Δt (0 = explicit limit)', unit: 's', kind: 'number', min: 0, max: 1e6, default: 0, scale: 'log', group: 'numerics' },
    { name: 'solver', label: 'Linear solver', unit: '', kind: 'choice', choices: ['jacobi', 'gauss-seidel', 'sor', 'cg', 'multigrid'], default: 'multigrid', group: 'numerics', relevantWhen: implicit },
    { name: 'sor_omega', label: 'SOR ω', unit: '', kind: 'number', min: 1, max: 1.99, default: 1.8, group: 'numerics', relevantWhen: (p) => implicit(p) && p.solver === 'sor' },
    { name: 'tol', label: 'Solver tolerance', unit: '', kind: 'number', min: 1e-12, max: 1e-2, default: 1e-8, scale: 'log', group: 'numerics', relevantWhen: implicit },
    ...EDGES.flatMap(edgeParams),
  ],
  presets: [
    { name: 'hot-base', label: 'Heat source at the base (bottom 100 °C)', values: {} },
    { name: 'sine-decay', label: 'Sine mode decaying, all edges 0 °C', values: { ic: 'sine', T0: 100, T_bottom: 0 } },
    {
      name: 'insulated-hot-spot',
      label: 'Hot spot in an insulated plate',
      values: { ic: 'hot-spot', T0: 100, ...allEdges((edge) => ({ [`bc_${edge}`]: 'neumann' })) },
    },
    {
      name: 'cooling',
      label: 'Warm plate cooling by convection',
      values: { T0: 100, ...allEdges((edge) => ({ [`bc_${edge}`]: 'robin', [`h_${edge}`]: 50 })) },
    },
    { name: 'explicit-unstable', label: 'Explicit, Δt 20 % above its limit', values: { scheme: 'explicit', dt: 0.7324 } },
    { name: 'stiff-implicit', label: 'Crank–Nicolson at Fo = 10', values: { dt: 24.414 } },
  ],
  stateNames: [],
  observableNames: ['T_center', 'T_mean', 'T_max', 'iterations', 'residual'],
  invariants: [{ observable: 'T_mean', conservedWhen: (p) => EDGES.every((edge) => p[`bc_${edge}`] === 'neumann' && p[`q_${edge}`] === 0) }],
  eventNames: [],
  defaults: { tEnd: 600, every: 10, speed: 200 },
  create: (params) => new HeatPlate(plateSettings(params)),
  analysis(p) {
    const settings = plateSettings(p);
    const { dx, dy } = gridSpacing(settings);
    const limit = explicitLimit(settings);
    const dt = settings.dt > 0 ? settings.dt : limit;
    return { dx, dy, dt, explicitLimit: limit, fourier: fourierNumber(settings, dt), fourierLimit: FOURIER_LIMIT };
  },
  displayEvery(p) {
    // Every 20 steps, and at least every 10 s: plots fill in whether a step is 10 s or 10 ms.
    const { dt } = this.analysis!(p) as { dt: number };
    return Math.min(10, 20 * dt);
  },
  warnings(p) {
    const { fourier, explicitLimit: limit, dt } = this.analysis!(p) as { fourier: number; explicitLimit: number; dt: number };
    return p.scheme === 'explicit' && fourier > FOURIER_LIMIT
      ? [
          `Δt = ${dt.toPrecision(4)} s is above the explicit limit ${limit.toPrecision(4)} s: Fo = ${Number(fourier.toPrecision(3))} > ${FOURIER_LIMIT}. The explicit scheme will blow up, and the run stops when it does.`,
        ]
      : [];
  },
};
