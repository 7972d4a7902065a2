import type { FieldModel } from '../../core/model';
import { type ParamBuilder, type ParamsOf, choice, defineParams, int, num } from '../../core/paramBuilders';
import { type Boundaries, type BoundaryKind, EDGES, type EdgeName } from '../../pde/gridOperator';
import {
  FOURIER_LIMIT,
  HeatPlate,
  type PlateSettings,
  explicitLimit,
  explicitLimitWithEdges,
  fourierNumber,
  gridSpacing,
} from './plate';

const EDGE_LABEL: Record<EdgeName, string> = { left: 'Left', right: 'Right', bottom: 'Bottom', top: 'Top' };

type EdgeControls<E extends EdgeName> = { readonly [K in `bc_${E}`]: ParamBuilder<BoundaryKind> } & {
  readonly [K in `T_${E}` | `q_${E}` | `h_${E}` | `Tinf_${E}`]: ParamBuilder<number>;
};

/** The five controls of one edge; each shows only where its condition uses it. */
function edgeParams<E extends EdgeName>(edge: E): EdgeControls<E> {
  const label = EDGE_LABEL[edge];
  return {
    [`bc_${edge}`]: choice(['dirichlet', 'neumann', 'robin'] as const, {
      label: `${label} edge`,
      default: 'dirichlet',
      group: 'boundary',
    }),
    [`T_${edge}`]: num({
      label: `${label}: temperature`,
      unit: '°C',
      min: -100,
      max: 1000,
      default: edge === 'bottom' ? 100 : 0,
      group: 'boundary',
    }),
    [`q_${edge}`]: num({
      label: `${label}: inward flux (0 = insulated)`,
      unit: 'W/m²',
      min: -1e6,
      max: 1e6,
      default: 0,
      // From 1 W/m² to a megawatt either way, through 0 (insulated).
      scale: 'log',
      logFloor: 1,
      group: 'boundary',
    }),
    [`h_${edge}`]: num({
      label: `${label}: film coefficient h`,
      unit: 'W/m²/K',
      min: 0,
      max: 1e5,
      default: 10,
      // From still air (0.1 to 10) to boiling water (10⁴ and more), and 0, an insulated edge.
      scale: 'log',
      logFloor: 0.1,
      group: 'boundary',
    }),
    [`Tinf_${edge}`]: num({
      label: `${label}: ambient T∞`,
      unit: '°C',
      min: -100,
      max: 1000,
      default: 0,
      group: 'boundary',
    }),
  } as EdgeControls<E>;
}

type EdgeKinds = { readonly [K in `bc_${EdgeName}`]: BoundaryKind };
/** Each edge's value controls show where its condition reads them. */
function edgeRelevance<E extends EdgeName>(edge: E) {
  const kindIs = (kind: BoundaryKind) => (p: EdgeKinds) => p[`bc_${edge}`] === kind;
  type Shown = (p: EdgeKinds) => boolean;
  return {
    [`T_${edge}`]: kindIs('dirichlet'),
    [`q_${edge}`]: kindIs('neumann'),
    [`h_${edge}`]: kindIs('robin'),
    [`Tinf_${edge}`]: kindIs('robin'),
  } as {
    readonly [K in `T_${E}` | `q_${E}` | `h_${E}` | `Tinf_${E}`]: Shown;
  };
}

const implicit = (p: { readonly scheme: string }) => p.scheme !== 'explicit';

export const plateParams = defineParams(
  {
    Lx: num({ label: 'Width Lx', unit: 'm', min: 0.01, max: 10, default: 1, group: 'physical' }),
    Ly: num({ label: 'Height Ly', unit: 'm', min: 0.01, max: 10, default: 1, group: 'physical' }),
    alpha: num({
      label: 'Diffusivity α',
      unit: 'm²/s',
      min: 1e-7,
      max: 1,
      default: 1e-4,
      scale: 'log',
      group: 'physical',
    }),
    k: num({
      label: 'Conductivity k',
      unit: 'W/m/K',
      min: 0.01,
      max: 500,
      default: 1,
      scale: 'log',
      group: 'physical',
    }),
    T0: num({ label: 'Initial temperature T₀', unit: '°C', min: -100, max: 1000, default: 0, group: 'initial' }),
    ic: choice(['uniform', 'sine', 'hot-spot'] as const, {
      label: 'Initial shape',
      default: 'uniform',
      group: 'initial',
    }),
    nx: int({ label: 'Nodes in x', min: 3, max: 1025, default: 65, group: 'numerics' }),
    ny: int({ label: 'Nodes in y', min: 3, max: 1025, default: 65, group: 'numerics' }),
    scheme: choice(['explicit', 'implicit', 'crank-nicolson'] as const, {
      label: 'Time scheme',
      default: 'crank-nicolson',
      group: 'numerics',
    }),
    dt: num({
      label: 'Time step Δt (0 = explicit limit)',
      unit: 's',
      min: 0,
      max: 1e6,
      default: 0,
      // 0 has its own position; then from 1 µs (the explicit limit of a fine grid of copper) up.
      scale: 'log',
      logFloor: 1e-6,
      group: 'numerics',
    }),
    solver: choice(['jacobi', 'gauss-seidel', 'sor', 'cg', 'multigrid'] as const, {
      label: 'Linear solver',
      default: 'multigrid',
      group: 'numerics',
    }),
    sor_omega: num({ label: 'SOR ω', min: 1, max: 1.99, default: 1.8, group: 'numerics' }),
    tol: num({ label: 'Solver tolerance', min: 1e-12, max: 1e-2, default: 1e-8, scale: 'log', group: 'numerics' }),
    ...edgeParams('left'),
    ...edgeParams('right'),
    ...edgeParams('bottom'),
    ...edgeParams('top'),
  },
  {
    solver: implicit,
    sor_omega: (p) => implicit(p) && p.solver === 'sor',
    tol: implicit,
    ...edgeRelevance('left'),
    ...edgeRelevance('right'),
    ...edgeRelevance('bottom'),
    ...edgeRelevance('top'),
  },
);
export type PlateParams = ParamsOf<typeof plateParams>;

export function plateSettings(p: PlateParams): PlateSettings {
  const conductivity = p.k;
  const boundaries = Object.fromEntries(
    EDGES.map((edge) => [
      edge,
      {
        kind: p[`bc_${edge}`],
        temperature: p[`T_${edge}`],
        flux: p[`q_${edge}`],
        beta: p[`h_${edge}`] / conductivity,
        ambient: p[`Tinf_${edge}`],
      },
    ]),
  ) as unknown as Boundaries;
  return {
    nx: p.nx,
    ny: p.ny,
    Lx: p.Lx,
    Ly: p.Ly,
    alpha: p.alpha,
    conductivity,
    scheme: p.scheme,
    solver: p.solver,
    sorOmega: p.sor_omega,
    tol: p.tol,
    dt: p.dt,
    T0: p.T0,
    initial: p.ic,
    boundaries,
  };
}

export function plateAnalysis(p: PlateParams) {
  const settings = plateSettings(p);
  const { dx, dy } = gridSpacing(settings);
  const limit = explicitLimit(settings);
  const edgeLimit = explicitLimitWithEdges(settings);
  const dt = settings.dt > 0 ? settings.dt : edgeLimit;
  return {
    dx,
    dy,
    dt,
    explicitLimit: limit,
    /** The step the explicit scheme is stable below for certain: lower than `explicitLimit` with a Robin edge. */
    explicitLimitWithEdges: edgeLimit,
    fourier: fourierNumber(settings, dt),
    fourierLimit: FOURIER_LIMIT,
  };
}

/** Whether an explicit step within Fo ≤ ¼ is above the limit that the Robin edges lower (the guard watches it). */
export function aboveEdgeLimit(a: PlateAnalysis): boolean {
  return a.dt > a.explicitLimitWithEdges * (1 + 1e-12);
}
export type PlateAnalysis = ReturnType<typeof plateAnalysis>;

/** Preset values given to every edge at once. */
const allEdges = (values: (edge: EdgeName) => Partial<PlateParams>) =>
  Object.assign({}, ...EDGES.map(values)) as Partial<PlateParams>;

/**
 * The largest grid the page offers: 1025² is 8 MB a field, which the worker can step but a frame
 * cannot ship 60 times a second; the command line takes the full range.
 */
export const heatPlate: FieldModel<PlateParams, PlateAnalysis> = {
  kind: 'field',
  id: 'heat-plate',
  title: 'Heat conduction in a plate',
  chapter: '7',
  chapterTitle: 'Heat transfer and reaction kinetics',
  tryThis: 'Paint heat on the plate with the pointer, or make an edge insulated and watch the isotherms bend.',
  summary:
    'A 2-D plate by explicit, implicit and Crank–Nicolson steps, any mix of boundary conditions, and five linear solvers up to multigrid.',
  params: plateParams.specs,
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
    {
      name: 'explicit-unstable',
      label: 'Explicit, Δt 20 % above its limit',
      values: { scheme: 'explicit', dt: 0.7324 },
    },
    { name: 'stiff-implicit', label: 'Crank–Nicolson at Fo = 10', values: { dt: 24.414 } },
  ],
  stateNames: [],
  observableNames: ['T_center', 'T_mean', 'T_max', 'iterations', 'residual'],
  observableInfo: {
    T_center: { label: 'centre temperature', symbol: 'T_centre', unit: '°C' },
    T_mean: { label: 'mean temperature', symbol: 'T_mean', unit: '°C' },
    T_max: { label: 'hottest node', symbol: 'T_max', unit: '°C' },
    iterations: { label: 'solver iterations (last step)', symbol: 'iterations', unit: '1' },
    residual: { label: 'relative residual (last step)', symbol: 'residual', unit: '1' },
  },
  invariants: [
    {
      observable: 'T_mean',
      // Degrees Celsius put 0 where water freezes: a drift relative to T_mean₀ would depend on that.
      drift: 'absolute',
      conservedWhen: (p) => EDGES.every((edge) => p[`bc_${edge}`] === 'neumann' && p[`q_${edge}`] === 0),
    },
  ],
  eventNames: [],
  defaults: { tEnd: 600, every: 10, speed: 200 },
  create: (params) => new HeatPlate(plateSettings(params)),
  extraOutputs: ['field'],
  analysis: plateAnalysis,
  displayEvery(p) {
    // Every 20 steps, and at least every 10 s: plots fill in whether a step is 10 s or 10 ms.
    const { dt } = plateAnalysis(p);
    return Math.min(10, 20 * dt);
  },
  warnings(p) {
    const a = plateAnalysis(p);
    const { fourier, explicitLimit: limit, dt } = a;
    if (p.scheme !== 'explicit') return [];
    if (fourier > FOURIER_LIMIT)
      return [
        `Δt = ${dt.toPrecision(4)} s is above the explicit limit ${limit.toPrecision(4)} s: Fo = ${Number(fourier.toPrecision(3))} > ${FOURIER_LIMIT}. The explicit scheme will blow up, and the run stops when it does.`,
      ];
    if (aboveEdgeLimit(a))
      return [
        `Δt = ${dt.toPrecision(4)} s is within Fo ≤ ${FOURIER_LIMIT}, but the Robin edges' film coefficients lower the explicit limit: Δt ≤ ${a.explicitLimitWithEdges.toPrecision(4)} s is stable for certain. The explicit scheme may blow up, and the run stops when it does.`,
      ];
    return [];
  },
};
