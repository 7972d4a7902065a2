import { exp } from '../../core/libm';
import { ParamError } from '../../core/params';
import { formatTime } from '../../engine/finite';
import type { FieldSystem, Interaction } from '../../core/model';
import { seededRandom } from '../../core/random';
import { LennardJonesBox, type PairMethod } from './md';
import { type Lattice, drawVelocities, placeParticles } from './start';

export type Thermostat = 'none' | 'berendsen';

export interface FluidSettings {
  readonly n: number;
  readonly rho: number;
  readonly T0: number;
  readonly thermostat: Thermostat;
  readonly targetTemperature: number;
  readonly tau: number;
  readonly dt: number;
  readonly rc: number;
  readonly seed: number;
  readonly lattice: Lattice;
  readonly pairs: PairMethod;
}

/** LAMMPS's `neighbor 0.3 bin`. */
export const SKIN = 0.3;
/** Bins of g(r) over 0 … rc, and of the speed histogram over 0 … SPEED_RANGE·√T. */
export const RDF_BINS = 100;
export const SPEED_BINS = 60;
export const SPEED_RANGE = 4;
/** The distributions are sampled every this many steps, into an exponential window of WINDOW samples. */
const SAMPLE_EVERY = 10;
const WINDOW = 40;
/** A particle moving this far (σ) in one step was not resolved by it: the run stops there, naming dt. */
export const LARGEST_MOVE = 0.5;
/** The densities the parameter allows, and the piston too. */
export const DENSITY_RANGE = [0.05, 1.2] as const;

/**
 * Where each part of the state is: the box side (it changes with the piston), the positions and
 * velocities, then the window-averaged g(r) and speed histogram (in units of √T), which the worker
 * computes so the page only draws.
 */
export function stateLayout(n: number) {
  const x = 1;
  const y = x + n;
  const vx = y + n;
  const vy = vx + n;
  const rdf = vy + n;
  const speeds = rdf + RDF_BINS;
  return { side: 0, x, y, vx, vy, rdf, speeds, length: speeds + SPEED_BINS };
}

/** 2-D Maxwell–Boltzmann density of the speed in units of √T: u e^{−u²/2}. */
export function maxwellBoltzmann(u: number): number {
  return u * exp(-0.5 * u * u);
}

/**
 * The Lennard-Jones fluid as a field system: velocity Verlet with an optional Berendsen
 * thermostat (LAMMPS's `fix temp/berendsen`: velocities scaled each step by
 * √(1 + (dt/τ)(T_target/T − 1))), observables as LAMMPS's thermo output gives them in 2-D, and the
 * page's actions: heat, cool, the piston and a particle dragged on a spring.
 */
export class LennardJonesFluid implements FieldSystem {
  readonly state: Float64Array;
  readonly dt: number;
  readonly box: LennardJonesBox;
  private readonly layout: ReturnType<typeof stateLayout>;
  private readonly dof: number;
  private stepsTaken = 0;
  private readonly rdfSample: Float64Array;
  private readonly speedSample: Float64Array;
  private samplesTaken = 0;

  constructor(private readonly settings: FluidSettings) {
    const { n } = settings;
    this.dt = settings.dt;
    this.layout = stateLayout(n);
    this.state = new Float64Array(this.layout.length);
    const view = (offset: number) => this.state.subarray(offset, offset + n);
    const { x, y, vx, vy } = this.layout;
    this.box = new LennardJonesBox(
      { n, rho: settings.rho, rc: settings.rc, skin: SKIN, pairs: settings.pairs },
      { x: view(x), y: view(y), vx: view(vx), vy: view(vy) },
    );
    this.dof = Math.max(1, 2 * n - 2);
    this.rdfSample = new Float64Array(RDF_BINS);
    this.speedSample = new Float64Array(SPEED_BINS);
    const random = seededRandom(settings.seed);
    const refused = placeParticles(this.box, settings.lattice, random);
    if (refused) throw new ParamError('lattice', settings.lattice, '', refused);
    drawVelocities(this.box, settings.T0, random);
    this.box.refresh();
    this.sampleDistributions();
    this.publish();
  }

  temperature(): number {
    return (2 * this.box.kineticEnergy()) / this.dof;
  }

  step(t: number, dt: number): string | null {
    const moved = this.box.step(dt, LARGEST_MOVE);
    if (!(moved <= LARGEST_MOVE)) {
      const distance = Number.isFinite(moved) ? `${Number(moved.toPrecision(2))} σ` : 'farther than the box';
      return `dt=${this.settings.dt} is too large for this fluid: at t = ${formatTime(t + dt)} τ a particle would move ${distance} in one step, a collision the step does not resolve, and the run would blow up; the state is kept as it was at t = ${formatTime(t)} τ; lower dt (0.005 resolves the collisions of T up to about 5)`;
    }
    if (this.settings.thermostat === 'berendsen') {
      const temperature = this.temperature();
      if (temperature > 0) {
        const factor = Math.sqrt(
          Math.max(0, 1 + (dt / this.settings.tau) * (this.settings.targetTemperature / temperature - 1)),
        );
        this.scaleVelocities(factor);
      }
    }
    this.stepsTaken++;
    if (this.stepsTaken % SAMPLE_EVERY === 0) this.sampleDistributions();
    this.publish();
    return null;
  }

  observe(_t: number, out: Float64Array): void {
    const { n } = this.settings;
    const kinetic = this.box.kineticEnergy();
    const { potential, virial } = this.box.sums;
    const area = this.box.side * this.box.side;
    out[0] = kinetic / n;
    out[1] = potential / n;
    out[2] = (kinetic + potential) / n;
    out[3] = (2 * kinetic) / this.dof;
    // LAMMPS's compute pressure in 2-D: (dof·T + Σ r·f) / (2A), dof·T being twice the kinetic energy.
    out[4] = (2 * kinetic + virial) / (2 * area);
  }

  counters(): Record<string, number> {
    return { neighbor_builds: this.box.builds };
  }

  /**
   * `heat` and `cool` scale the velocities by √value (the temperature by value); `piston` sets the
   * density to value, rescaling the box; `grab` ties particle `value` to (x, y) by a spring,
   * `pull` moves the pointer end, `release` lets go.
   */
  interact(action: Interaction): boolean {
    const { box } = this;
    switch (action.kind) {
      case 'heat':
      case 'cool':
        if (!(action.value > 0)) return false;
        this.scaleVelocities(Math.sqrt(action.value));
        break;
      case 'piston':
        // Within the density's range, and never a box narrower than 2·rc.
        if (!(action.value >= DENSITY_RANGE[0] && action.value <= DENSITY_RANGE[1])) return false;
        if (box.n / action.value < 4 * this.settings.rc * this.settings.rc) return false;
        box.setDensity(action.value);
        this.resetWindow();
        break;
      case 'grab':
        if (!(action.value >= 0 && action.value < box.n) || !Number.isFinite(action.x + action.y)) return false;
        box.tethered = Math.floor(action.value);
        box.tetherX = action.x;
        box.tetherY = action.y;
        break;
      case 'pull':
        if (box.tethered < 0 || !Number.isFinite(action.x + action.y)) return false;
        box.tetherX = action.x;
        box.tetherY = action.y;
        break;
      case 'release':
        if (box.tethered < 0) return false;
        box.tethered = -1;
        break;
      default:
        return false;
    }
    this.publish();
    return true;
  }

  extras(options: ReadonlySet<string>): Record<string, unknown> {
    if (!options.has('state')) return {};
    const { box } = this;
    return {
      state: {
        side: box.side,
        x: Array.from(box.x),
        y: Array.from(box.y),
        vx: Array.from(box.vx),
        vy: Array.from(box.vy),
      },
    };
  }

  private scaleVelocities(factor: number): void {
    const { vx, vy, n } = this.box;
    for (let i = 0; i < n; i++) {
      vx[i]! *= factor;
      vy[i]! *= factor;
    }
  }

  private resetWindow(): void {
    this.samplesTaken = 0;
    this.sampleDistributions();
  }

  /**
   * One sample of g(r) over 0 … rc (every pair within rc once, minimum image) and of the speeds in
   * units of √T, folded into the exponential window. A pair count in the ring [r, r + dr] over
   * what an ideal gas of the same density would put there: N (N − 1)/A π ((r + dr)² − r²) / 2.
   */
  private sampleDistributions(): void {
    const { box, rdfSample, speedSample } = this;
    const { n, vx, vy } = box;
    const rc = this.settings.rc;
    const binWidth = rc / RDF_BINS;
    rdfSample.fill(0);
    box.histogramPairs(rdfSample, rc);
    // Each particle sees the other N − 1 (LAMMPS's compute rdf normalises so too).
    const others = (n - 1) / (box.side * box.side);
    for (let k = 0; k < RDF_BINS; k++) {
      const ring = Math.PI * binWidth * binWidth * ((k + 1) * (k + 1) - k * k);
      rdfSample[k] = (2 * rdfSample[k]!) / (n * others * ring);
    }
    speedSample.fill(0);
    const scale = Math.sqrt(Math.max(this.temperature(), 1e-300));
    const speedWidth = SPEED_RANGE / SPEED_BINS;
    for (let i = 0; i < n; i++) {
      const u = Math.sqrt(vx[i]! * vx[i]! + vy[i]! * vy[i]!) / scale;
      const bin = Math.floor(u / speedWidth);
      if (bin < SPEED_BINS) speedSample[bin]! += 1;
    }
    for (let k = 0; k < SPEED_BINS; k++) speedSample[k] = speedSample[k]! / (n * speedWidth);
    // The first sample fills the window; later ones blend in with weight 1/WINDOW.
    const weight = this.samplesTaken === 0 ? 1 : 1 / WINDOW;
    const { state } = this;
    const { rdf, speeds } = this.layout;
    for (let k = 0; k < RDF_BINS; k++) state[rdf + k]! += weight * (rdfSample[k]! - state[rdf + k]!);
    for (let k = 0; k < SPEED_BINS; k++) state[speeds + k]! += weight * (speedSample[k]! - state[speeds + k]!);
    this.samplesTaken++;
  }

  /** The box side into the state (the particles are there already: the box works in it). */
  private publish(): void {
    this.state[this.layout.side] = this.box.side;
  }
}
