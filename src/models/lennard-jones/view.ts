import { formatNumber, h } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import type { Stage } from '../../ui/stage';
import { type Theme, canvasFont, canvasLine } from '../../ui/theme';
import type { FluidAnalysis, FluidParams } from './model';
import { RDF_BINS, SPEED_BINS, SPEED_RANGE, maxwellBoltzmann, stateLayout } from './system';

/** The world is this much wider than the starting box: the piston may expand it to ρ/1.5 and stay on screen. */
const WORLD_MARGIN = Math.sqrt(1.5);
/** Each press of Heat or Cool scales the temperature by this; Compress and Expand the density. */
const HEAT_STEP = 1.25;
const PISTON_STEP = 1.1;
/** Periodic images are drawn this faded, in the margin around the box. */
const IMAGE_FADE = 0.3;

type Rgb = readonly [number, number, number];

function parseColour(colour: string): Rgb {
  const hex = colour.replace('#', '');
  const full = hex.length === 3 ? [...hex].map((c) => c + c).join('') : hex.slice(0, 6);
  const value = parseInt(full, 16);
  return [(value >> 16) & 255, (value >> 8) & 255, value & 255];
}

/** 64 colours of the theme's field ramp, slow to fast, as packed little-endian RGBA words (and their faded images). */
function speedColours(theme: Theme): { solid: Uint32Array; faded: Uint32Array; background: number } {
  const ramp = theme.fieldRamp;
  const background = parseColour(theme.background);
  const pack = ([r, g, b]: Rgb) => ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0;
  const solid = new Uint32Array(64);
  const faded = new Uint32Array(64);
  for (let k = 0; k < 64; k++) {
    const f = k / 63;
    let stop = 1;
    while (stop < ramp.length - 1 && ramp[stop]![0] < f) stop++;
    const [f0, r0, g0, b0] = ramp[stop - 1]!;
    const [f1, r1, g1, b1] = ramp[stop]!;
    const s = (f - f0) / (f1 - f0);
    const rgb: Rgb = [r0 + s * (r1 - r0), g0 + s * (g1 - g0), b0 + s * (b1 - b0)];
    solid[k] = pack(rgb.map(Math.round) as unknown as Rgb);
    faded[k] = pack(
      rgb.map((c, i) => Math.round(IMAGE_FADE * c + (1 - IMAGE_FADE) * background[i]!)) as unknown as Rgb,
    );
  }
  return { solid, faded, background: pack(background) };
}

/** The pixel offsets of a disc of radius r (device pixels), row by row: made once per radius. */
function discOffsets(radius: number): Int32Array {
  const reach = Math.max(0, Math.ceil(radius - 0.5));
  const offsets: number[] = [];
  for (let dy = -reach; dy <= reach; dy++)
    for (let dx = -reach; dx <= reach; dx++) if (dx * dx + dy * dy <= radius * radius + 0.25) offsets.push(dx, dy);
  return Int32Array.from(offsets.length > 0 ? offsets : [0, 0]);
}

/**
 * The particles as discs stamped into one ImageData (no path per particle: 20,000 discs are a few
 * hundred thousand pixel writes), coloured by speed, with the periodic images faded in the margin.
 */
class ParticleImage {
  private image: ImageData | null = null;
  private words: Uint32Array = new Uint32Array(0);
  private disc: Int32Array = new Int32Array(0);
  private discRadius = -1;

  draw(
    stage: Stage,
    colours: ReturnType<typeof speedColours>,
    state: Float64Array,
    n: number,
    world: number,
    fastest: number,
  ): void {
    const ratio = window.devicePixelRatio || 1;
    const width = Math.max(1, Math.round(stage.width * ratio));
    const height = Math.max(1, Math.round(stage.height * ratio));
    if (!this.image || this.image.width !== width || this.image.height !== height) {
      this.image = stage.context.createImageData(width, height);
      this.words = new Uint32Array(this.image.data.buffer);
    }
    const layout = stateLayout(n);
    const side = state[layout.side]!;
    const scale = stage.pixelsPerUnit * ratio;
    // A disc of diameter 0.9 σ, and at least a pixel and a half across.
    const radius = Math.max(0.75, 0.45 * scale);
    if (radius !== this.discRadius) {
      this.disc = discOffsets(radius);
      this.discRadius = radius;
    }
    const { words, disc } = this;
    words.fill(colours.background);
    const origin = (world - side) / 2;
    const left = stage.screenX(origin) * ratio;
    const top = stage.screenY(origin + side) * ratio;
    const toColour = 63 / Math.max(fastest, 1e-12);
    const margin = (world - side) / 2;
    for (let i = 0; i < n; i++) {
      const x = state[layout.x + i]!;
      const y = state[layout.y + i]!;
      const vx = state[layout.vx + i]!;
      const vy = state[layout.vy + i]!;
      const shade = Math.min(63, Math.floor(Math.sqrt(vx * vx + vy * vy) * toColour));
      // The particle, and its images across each edge it is within the margin of.
      for (let image = 0; image < 9; image++) {
        const ox = (image % 3) - 1;
        const oy = Math.floor(image / 3) - 1;
        const px = x + ox * side;
        const py = y + oy * side;
        if (px < -margin || px > side + margin || py < -margin || py > side + margin) continue;
        const colour = image === 4 ? colours.solid[shade]! : colours.faded[shade]!;
        const cx = Math.round(left + px * scale);
        const cy = Math.round(top + (side - py) * scale);
        for (let k = 0; k < disc.length; k += 2) {
          const sx = cx + disc[k]!;
          const sy = cy + disc[k + 1]!;
          if (sx >= 0 && sx < width && sy >= 0 && sy < height) words[sy * width + sx] = colour;
        }
      }
    }
    stage.context.putImageData(this.image, 0, 0);
  }
}

export const createView: ViewFactory<FluidParams, FluidAnalysis> = (host) => {
  const { theme } = host;
  const particles = new ParticleImage();
  let colours = speedColours(theme);
  let coloursFor = theme.name;
  /** The last state drawn: the pointer finds the particle under it there. */
  let shown: Float64Array | null = null;
  let held = -1;

  const worldSide = (p: FluidParams) => Math.sqrt(p.N / p.rho) * WORLD_MARGIN;
  const layoutOf = (p: FluidParams) => stateLayout(p.N);
  const sideOf = (state: Float64Array) => state[0]!;
  /** World coordinates to the box's, whose origin moves as the piston resizes it about the centre. */
  const toBox = (p: FluidParams, state: Float64Array, x: number, y: number) => {
    const origin = (worldSide(p) - sideOf(state)) / 2;
    return { x: x - origin, y: y - origin };
  };

  const button = (testId: string, label: string, title: string, act: () => void) => {
    const element = h('button', { type: 'button', 'data-testid': testId, title }, label);
    element.addEventListener('click', act);
    return element;
  };
  const density = () => {
    const p = host.params();
    return shown ? p.N / (sideOf(shown) * sideOf(shown)) : p.rho;
  };

  return {
    world(p) {
      const side = worldSide(p);
      return { xMin: 0, xMax: side, yMin: 0, yMax: side };
    },
    draw({ stage, state, params, observables }) {
      if (state.length !== layoutOf(params).length) {
        stage.begin(theme.background);
        return;
      }
      shown = state;
      if (coloursFor !== theme.name) {
        colours = speedColours(theme);
        coloursFor = theme.name;
      }
      const temperature = observables[3]!;
      // Colours span 0 … 2.5 √T: the fastest few percent of a Maxwell–Boltzmann gas saturate.
      particles.draw(stage, colours, state, params.N, worldSide(params), 2.5 * Math.sqrt(Math.max(temperature, 1e-6)));
      const context = stage.context;
      const ratio = window.devicePixelRatio || 1;
      context.setTransform(ratio, 0, 0, ratio, 0, 0);
      const side = sideOf(state);
      const origin = (worldSide(params) - side) / 2;
      const x0 = stage.screenX(origin);
      const y0 = stage.screenY(origin + side);
      const boxPixels = stage.screenX(origin + side) - x0;
      context.strokeStyle = theme.strong;
      context.lineWidth = canvasLine(theme, 2);
      context.strokeRect(x0, y0, boxPixels, boxPixels);
      if (held >= 0 && held < params.N) {
        const layout = layoutOf(params);
        context.strokeStyle = theme.contrast;
        context.lineWidth = canvasLine(theme, 2.5);
        context.beginPath();
        context.arc(
          stage.screenX(origin + state[layout.x + held]!),
          stage.screenY(origin + state[layout.y + held]!),
          Math.max(6, 0.7 * stage.pixelsPerUnit),
          0,
          2 * Math.PI,
        );
        context.stroke();
      }
      context.font = canvasFont(theme, 600, 14);
      context.fillStyle = theme.ink;
      context.textBaseline = 'top';
      context.fillText(
        `N = ${params.N}   ρ = ${formatNumber(params.N / (side * side), 3)}   T = ${formatNumber(temperature, 3)}`,
        8,
        6,
      );
    },
    tools() {
      const act = (kind: string, value: number) => () => host.interact({ kind, x: 0, y: 0, radius: 0, value });
      return h(
        'div',
        { class: 'tools' },
        button('heat', 'Heat', `Scale the temperature by ${HEAT_STEP}`, act('heat', HEAT_STEP)),
        button('cool', 'Cool', `Scale the temperature by 1/${HEAT_STEP}`, act('cool', 1 / HEAT_STEP)),
        button('compress', 'Compress', `Raise the density by ${PISTON_STEP}× (the piston)`, () =>
          host.interact({ kind: 'piston', x: 0, y: 0, radius: 0, value: Math.min(1.2, density() * PISTON_STEP) }),
        ),
        button('expand', 'Expand', `Lower the density by ${PISTON_STEP}× (the piston)`, () =>
          host.interact({
            kind: 'piston',
            x: 0,
            y: 0,
            radius: 0,
            value: Math.max(host.params().rho / 1.5, density() / PISTON_STEP),
          }),
        ),
      );
    },
    pointer(event) {
      const p = host.params();
      if (!shown || shown.length !== layoutOf(p).length) return false;
      const { x, y } = toBox(p, shown, event.x, event.y);
      if (event.phase === 'up') {
        const used = held >= 0;
        if (used) host.interact({ kind: 'release', x, y, radius: 0, value: held });
        held = -1;
        return used;
      }
      if (event.phase === 'move') {
        if (held < 0) return false;
        host.interact({ kind: 'pull', x, y, radius: 0, value: held });
        return true;
      }
      // Down: the particle nearest the pointer, within a finger's reach or a particle's radius.
      const layout = layoutOf(p);
      const side = sideOf(shown);
      const reach = Math.max(0.6, 20 * event.unitsPerPixel);
      let best = -1;
      let bestDistance = reach * reach;
      for (let i = 0; i < p.N; i++) {
        let dx = shown[layout.x + i]! - x;
        let dy = shown[layout.y + i]! - y;
        dx -= side * Math.round(dx / side);
        dy -= side * Math.round(dy / side);
        const d = dx * dx + dy * dy;
        if (d < bestDistance) {
          bestDistance = d;
          best = i;
        }
      }
      if (best < 0) return false;
      held = best;
      host.interact({ kind: 'grab', x, y, radius: 0, value: best });
      return true;
    },
    describe({ params, observable, state }) {
      const side = state.length > 0 ? sideOf(state) : Math.sqrt(params.N / params.rho);
      return `${params.N} particles at density ${formatNumber(params.N / (side * side), 3)}: temperature ${formatNumber(observable('T'), 3)}, pressure ${formatNumber(observable('P'), 3)}, energy ${formatNumber(observable('E'), 4)} per particle`;
    },
    plots: [
      {
        kind: 'custom',
        id: 'rdf',
        title: 'Radial distribution function g(r)',
        xLabel: 'r (σ)',
        yLabel: 'g(r)',
        traces({ state, params }) {
          const layout = layoutOf(params);
          if (!state || state.length !== layout.length) return [];
          const width = params.rc / RDF_BINS;
          const r = Array.from({ length: RDF_BINS }, (_, k) => (k + 0.5) * width);
          const g = Array.from(state.subarray(layout.rdf, layout.rdf + RDF_BINS));
          return [
            { type: 'scatter', mode: 'lines', name: 'g(r)', x: r, y: g, line: { color: theme.accent, width: 2.5 } },
            {
              type: 'scatter',
              mode: 'lines',
              name: 'ideal gas',
              x: [0, params.rc],
              y: [1, 1],
              line: { color: theme.muted, width: 1.5, dash: 'dash' },
            },
          ];
        },
        legend: true,
      },
      {
        kind: 'custom',
        id: 'speeds',
        title: 'Speeds against Maxwell–Boltzmann',
        xLabel: 'v (σ/τ)',
        yLabel: 'density',
        traces({ state, params, history }) {
          const layout = layoutOf(params);
          if (!state || state.length !== layout.length) return [];
          const temperatures = history.column('T', 1);
          const temperature = temperatures.length > 0 ? temperatures[0]! : params.T0;
          const root = Math.sqrt(Math.max(temperature, 1e-12));
          const width = SPEED_RANGE / SPEED_BINS;
          const u = Array.from({ length: SPEED_BINS }, (_, k) => (k + 0.5) * width);
          const counts = Array.from(state.subarray(layout.speeds, layout.speeds + SPEED_BINS), (c) => c / root);
          const curveU = Array.from({ length: 121 }, (_, k) => (k * SPEED_RANGE) / 120);
          return [
            {
              type: 'bar',
              name: 'particles',
              x: u.map((value) => value * root),
              y: counts,
              marker: { color: theme.accent },
              width: width * root * 0.9,
            },
            {
              type: 'scatter',
              mode: 'lines',
              name: `2-D Maxwell–Boltzmann at T = ${formatNumber(temperature, 3)}`,
              x: curveU.map((value) => value * root),
              y: curveU.map((value) => maxwellBoltzmann(value) / root),
              line: { color: theme.contrast, width: 2.5 },
            },
          ];
        },
        legend: true,
      },
      {
        kind: 'series',
        id: 'energies',
        title: 'Energy per particle',
        columns: ['KE', 'PE', 'E'],
        labels: ['kinetic', 'potential', 'total'],
        yLabel: 'ε',
      },
      { kind: 'series', id: 'temperature', title: 'Temperature', columns: ['T'], labels: ['T'], yLabel: 'T (ε/k)' },
      { kind: 'series', id: 'pressure', title: 'Virial pressure', columns: ['P'], labels: ['P'], yLabel: 'P (ε/σ²)' },
      {
        kind: 'drift',
        id: 'drift',
        title: 'Energy drift E − E₀ per particle',
        columns: ['E'],
        labels: ['E − E₀'],
        absolute: 'E − E₀ (ε)',
      },
    ],
    equations: [
      String.raw`V(r) = 4\varepsilon\left[\left(\tfrac{\sigma}{r}\right)^{12} - \left(\tfrac{\sigma}{r}\right)^{6}\right] - V(r_c),\quad r < r_c`,
      String.raw`v_{n+1/2} = v_n + \tfrac{\Delta t}{2} F(x_n),\quad x_{n+1} = x_n + \Delta t\, v_{n+1/2},\quad v_{n+1} = v_{n+1/2} + \tfrac{\Delta t}{2} F(x_{n+1})`,
      String.raw`T = \frac{\sum_i m v_i^2}{(2N - 2)\,k},\qquad P = \frac{N_f k T + \sum_{i<j} \mathbf r_{ij}\cdot \mathbf f_{ij}}{2A}`,
    ],
    notes(p, a) {
      const f = (v: number) => Number(v.toPrecision(4));
      return `<h3>Box and pairs</h3>
        <p data-testid="box">Box side √(N/ρ) = ${f(a.side)} σ, periodic, minimum-image distances; the pair
        potential is cut at r<sub>c</sub> = ${p.rc} σ and shifted to 0 there. Pairs come from a neighbour list of reach
        r<sub>c</sub> + 0.3 σ = ${f(a.list_range)} σ, built from cell lists and rebuilt only when a particle has moved
        more than half the skin (LAMMPS's <code>neighbor 0.3 bin</code>, <code>check yes</code>); <code>pairs=all</code>
        loops over every pair every step instead.</p>
        <p>T counts ${a.degrees_of_freedom} degrees of freedom (2N − 2: the total momentum is zero), and P is the virial
        pressure, both as LAMMPS prints them, so its runs compare one to one. g(r) and the speed histogram are
        averaged over the last 400 steps or so.</p>
        <p>Heat and Cool scale the velocities; Compress and Expand rescale the box (a piston); drag a particle to pull it on
        a spring. These change the running state and are not part of the link.</p>`;
    },
  };
};
