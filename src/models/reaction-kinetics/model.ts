import type { OdeModel } from '../../core/model';
import { type ParamsOf, defineParams, num, text } from '../../core/paramBuilders';
import type { ReactionAnalysis } from './kinetics';
import { reactionScript } from './script';

/**
 * Mass-action kinetics of a network typed as a list of reactions: dc/dt = N r(c, T), N the
 * stoichiometric matrix and r the rates (mass action, or laws as written). The Jacobian is
 * N ∂r/∂c, each ∂r_j/∂c_i differentiated symbolically once and compiled to closures. Networks are
 * often stiff (Robertson's spans eleven decades), so the default method is `auto`: explicit until
 * stiffness shows, then the L-stable Rosenbrock method.
 *
 * Parsing and differentiating typed formulas takes mathjs, too large for every page's first
 * script: the computing half is kinetics.ts, which `load` brings in before anything reads values.
 */

export const DEFAULT_NETWORK = 'A -> B : 0.5\nA -> C : 0.25\nC <=> D : 1, 2';

/** The gas constant R (J/(mol·K)), as CODATA 2018 fixes it. */
export const GAS_CONSTANT = 8.314462618;

let kinetics: typeof import('./kinetics') | null = null;

/** The computing half; every runner has awaited `load` before it reads a value. */
export function loaded(): typeof import('./kinetics') {
  if (!kinetics) throw new Error('reaction-kinetics is used before its load() finished');
  return kinetics;
}

export const reactionParams = defineParams({
  network: text({
    label: 'Reactions, one a line',
    default: DEFAULT_NETWORK,
    group: 'physical',
    check: (network) => loaded().checkNetwork(network),
  }),
  T: num({ label: 'Temperature T', unit: 'K', min: 200, max: 2000, default: 298.15, group: 'physical' }),
});

/** The network, T, and c0_<species> for each species of the network (mol/m³). */
export type ReactionParams = ParamsOf<typeof reactionParams> & { readonly [initial: `c0_${string}`]: number };

export const reactionKinetics: OdeModel<ReactionParams, ReactionAnalysis> = {
  kind: 'ode',
  id: 'reaction-kinetics',
  title: 'Reaction kinetics from a list of reactions',
  chapter: '7',
  chapterTitle: 'Heat transfer and reaction kinetics',
  summary:
    'Type a reaction network: its mass-action equations, stoichiometric matrix and conservation laws follow, solved by a stiff-aware integrator, with the exact e^{Kt}c₀ for first-order networks.',
  tryThis:
    'Pick Robertson’s network and set the speed to max: the log-t plot fills eleven decades, and auto switches to the stiff solver.',
  params: reactionParams.specs,
  paramsFor: (p) => loaded().paramsFor(p),
  presets: [
    { name: 'reader', label: 'The reader’s example: A → B, A → C, C ⇌ D', values: {} },
    {
      name: 'robertson',
      label: 'Robertson’s stiff network (eleven decades)',
      values: { network: 'A -> B : 0.04\n2B -> B + C : 3e7\nB + C -> A + C : 1e4' },
    },
    {
      name: 'chain',
      label: 'A chain A → B → C with a fast middle step',
      values: { network: 'A -> B : 1\nB -> C : 1000' },
    },
    {
      name: 'arrhenius',
      label: 'Arrhenius: a reversible step that speeds up with T',
      values: { network: 'A <=> B : A=1e6, Ea=4e4, Ar=1e3, Ear=2e4', T: 350 },
    },
    {
      name: 'michaelis-menten',
      label: 'An enzyme’s saturating rate law (Michaelis–Menten)',
      values: { network: 'vmax = 2\nKm = 0.5\nS -> P : vmax*S/(Km + S)' },
    },
  ],
  stateNames: ['A', 'B', 'C', 'D'],
  stateNamesFor: (p) => loaded().networkOf(p.network).species,
  observableNames: ['conservation_drift'],
  observableNamesFor: (p) => loaded().observablesFor(p),
  observableInfo: {
    conservation_drift: { label: 'largest relative drift of the conservation laws', symbol: 'Δm', unit: '1' },
  },
  observableInfoFor: (p) => loaded().observableInfoFor(p),
  invariants: [],
  eventNames: [],
  defaults: { tEnd: 20, every: 0.05, speed: 1 },
  // The page samples 40 a decade from a microsecond on: Robertson's network spans eleven decades,
  // and a network's fast transients are over before the first 0.05 s.
  displayEvery: () => 1e-6,
  displayPerDecade: 40,
  solverDefaults: { method: 'auto', rtol: 1e-8, atol: 1e-12, dt: 0.001 },
  checkParams: (p) => {
    const problem = loaded().badCoefficient(loaded().networkOf(p.network), p.T);
    return problem && `network ${problem}`;
  },
  async load() {
    kinetics ??= await import('./kinetics');
  },
  create: (p) => loaded().createSystem(p),
  analysis: (p) => loaded().reactionAnalysis(p),
  script: reactionScript,
};
