import { pow } from '../../core/libm';
import type { FieldModel } from '../../core/model';
import { type ParamsOf, choice, defineParams, int, num } from '../../core/paramBuilders';
import { DENSITY_RANGE, LennardJonesFluid, SKIN } from './system';
import { RANDOM_DENSITY_LIMIT } from './start';

export const fluidParams = defineParams(
  {
    N: int({ label: 'particles N', min: 2, max: 20000, default: 400, scale: 'log', group: 'physical' }),
    rho: num({
      label: 'density ρ',
      unit: 'σ⁻²',
      min: DENSITY_RANGE[0],
      max: DENSITY_RANGE[1],
      default: 0.5,
      group: 'physical',
    }),
    T0: num({ label: 'initial temperature T₀', unit: 'ε/k', min: 0.01, max: 5, default: 1, group: 'initial' }),
    lattice: choice(['square', 'hex', 'random'] as const, { label: 'start', default: 'square', group: 'initial' }),
    // A seed names a sequence; a slider over 2³¹ of them means nothing: a number field alone.
    seed: int({ label: 'random seed', min: 1, max: 2147483647, default: 1, slider: false, group: 'initial' }),
    thermostat: choice(['none', 'berendsen'] as const, { label: 'thermostat', default: 'none', group: 'physical' }),
    T_target: num({ label: 'thermostat temperature', unit: 'ε/k', min: 0.01, max: 5, default: 1, group: 'physical' }),
    tau: num({
      label: 'thermostat time τ',
      unit: 'τ',
      min: 0.01,
      max: 10,
      default: 1,
      scale: 'log',
      group: 'physical',
    }),
    dt: num({
      label: 'time step Δt',
      unit: 'τ',
      min: 0.0005,
      max: 0.02,
      default: 0.005,
      scale: 'log',
      group: 'numerics',
    }),
    rc: num({ label: 'cut-off r_c', unit: 'σ', min: 1.5, max: 5, default: 2.5, group: 'numerics' }),
    pairs: choice(['cells', 'all'] as const, { label: 'pair search', default: 'cells', group: 'numerics' }),
  },
  {
    T_target: (p) => p.thermostat !== 'none',
    tau: (p) => p.thermostat !== 'none',
  },
);
export type FluidParams = ParamsOf<typeof fluidParams>;

export function fluidAnalysis(p: FluidParams) {
  const side = Math.sqrt(p.N / p.rho);
  return {
    /** Box side √(N/ρ) (σ). */
    side,
    /** Where the force vanishes, 2^{1/6} σ. */
    r_min: pow(2, 1 / 6),
    /** V''(r_min) = 144·2^{−4/3} ε/σ²: the spring of a bound pair, which oscillates at √(V''/μ), μ = ½. */
    curvature: 144 * pow(2, -4 / 3),
    /** The neighbour list's reach rc + skin (σ), LAMMPS's `neighbor 0.3 bin`. */
    list_range: p.rc + SKIN,
    /** Degrees of freedom of the temperature, 2N − 2 as LAMMPS counts them in 2-D. */
    degrees_of_freedom: 2 * p.N - 2,
  };
}
export type FluidAnalysis = ReturnType<typeof fluidAnalysis>;

export const lennardJones: FieldModel<FluidParams, FluidAnalysis> = {
  kind: 'field',
  id: 'lennard-jones',
  title: 'Lennard-Jones fluid: molecular dynamics',
  chapter: '4',
  chapterTitle: 'Control volumes and molecular dynamics',
  tryThis: 'Press Cool a few times and watch g(r) grow the peaks of a solid; press Heat and it melts back to a gas.',
  summary:
    'Particles with the Lennard-Jones pair potential in a periodic box, by velocity Verlet with cell and neighbour lists: temperature and pressure as averages over particles, g(r), and the Maxwell–Boltzmann speeds, against LAMMPS.',
  params: fluidParams.specs,
  presets: [
    { name: 'lammps-nve', label: 'N = 400 at ρ = 0.5, T₀ = 1, no thermostat (LAMMPS’s test)', values: {} },
    { name: 'gas', label: 'Dilute gas (ρ = 0.05, T = 1)', values: { rho: 0.05, lattice: 'random' } },
    {
      name: 'condensing',
      label: 'Gas cooled to T = 0.3: droplets condense',
      values: { rho: 0.3, lattice: 'random', thermostat: 'berendsen', T_target: 0.3, tau: 0.5 },
    },
    {
      name: 'liquid',
      label: 'Dense liquid (ρ = 0.75, T = 0.6)',
      values: { rho: 0.75, T0: 0.6, thermostat: 'berendsen', T_target: 0.6 },
    },
    {
      name: 'solid',
      label: 'Hexagonal solid (ρ = 0.9, T = 0.2)',
      values: { rho: 0.9, T0: 0.2, lattice: 'hex', thermostat: 'berendsen', T_target: 0.2 },
    },
    { name: 'twenty-thousand', label: 'N = 20,000 particles', values: { N: 20000 } },
  ],
  stateNames: [],
  observableNames: ['KE', 'PE', 'E', 'T', 'P'],
  observableInfo: {
    KE: { label: 'kinetic energy per particle', symbol: 'KE', unit: 'ε' },
    PE: { label: 'potential energy per particle', symbol: 'PE', unit: 'ε' },
    E: { label: 'total energy per particle', symbol: 'E', unit: 'ε' },
    T: { label: 'kinetic temperature (2N − 2 degrees of freedom)', symbol: 'T', unit: 'ε/k' },
    P: { label: 'virial pressure', symbol: 'P', unit: 'ε/σ²' },
  },
  // E per particle is near 0 in a warm gas: a drift relative to E₀ would be large for nothing.
  invariants: [{ observable: 'E', drift: 'absolute', conservedWhen: (p) => p.thermostat === 'none' }],
  eventNames: [],
  timeUnit: 'τ',
  defaults: { tEnd: 10, every: 0.05, speed: 2 },
  create: (params) =>
    new LennardJonesFluid({
      n: params.N,
      rho: params.rho,
      T0: params.T0,
      thermostat: params.thermostat,
      targetTemperature: params.T_target,
      tau: params.tau,
      dt: params.dt,
      rc: params.rc,
      seed: params.seed,
      lattice: params.lattice,
      pairs: params.pairs,
    }),
  extraOutputs: ['state'],
  analysis: fluidAnalysis,
  checkParams(p) {
    const side = Math.sqrt(p.N / p.rho);
    if (side < 2 * p.rc)
      return `N=${p.N} at rho=${p.rho} makes a box of side ${Number(side.toPrecision(4))} σ, narrower than 2·rc = ${2 * p.rc} σ (rc=${p.rc}): a particle would meet its own image; take more particles, a lower density or a shorter rc`;
    if (p.thermostat === 'berendsen' && p.tau < p.dt)
      return `tau=${p.tau} is shorter than dt=${p.dt}: Berendsen's thermostat would overshoot its temperature in one step; take tau ≥ dt`;
    if (p.lattice === 'random' && p.rho > RANDOM_DENSITY_LIMIT)
      return `lattice=random cannot place particles 0.9 σ apart at rho=${p.rho}: it needs rho ≤ ${RANDOM_DENSITY_LIMIT}; use lattice=square or hex`;
    return null;
  },
  displayEvery: () => 0.05,
};
