import { wrapAngle } from '../core/angles';
import type { EventRecord, ParamValues } from '../core/model';
import { type PlotFrame, PointLayer, type AxisRanges, PointStore } from './pointCloud';
import type { SampleHistory } from './sampleHistory';
import { strings } from './strings';
import type { Theme } from './theme';

/** What every kind of plot may add: layout settings merged over the shared ones (axis ranges, marked intervals). */
interface PlotExtras<P> {
  layout?(params: P): Record<string, unknown>;
}

/** A plot of a model whose parameter record is P (see ModelView). */
export type PlotSpec<P = ParamValues> = PlotExtras<P> &
  /** Columns against t over the last `window` seconds. */
  (
    | {
        readonly kind: 'series';
        readonly id: string;
        readonly title: string;
        readonly columns: readonly string[];
        /** The columns for these values, where they depend on them (one per species); labels are then the columns' names. */
        columnsFor?(params: P): readonly string[];
        readonly labels?: readonly string[];
        readonly yLabel: string;
        readonly window?: number;
        readonly logY?: boolean;
        /** Time on a log axis (a relaxation over decades): the samples after t = 0. */
        readonly logT?: boolean;
      }
    /** One column against another (a path or phase plot), the newest `points` samples. */
    | {
        readonly kind: 'path';
        readonly id: string;
        readonly title: string;
        readonly x: string;
        readonly y: string;
        readonly xLabel: string;
        readonly yLabel: string;
        readonly points?: number;
        /** x is an angle: shown wrapped into (−π, π], the line broken where it wraps (a pendulum going over the top). */
        readonly angleX?: boolean;
      }
    /** |c − c_exact| against t on a log axis, for columns with a closed form (see `closedFormPlots`). */
    | {
        readonly kind: 'difference';
        readonly id: string;
        readonly title: string;
        readonly columns: readonly string[];
      }
    /** Values recorded at an event, every one since the start (a Poincaré map). */
    | {
        readonly kind: 'events';
        readonly id: string;
        readonly title: string;
        readonly event: string;
        readonly x: string;
        readonly y: string;
        readonly xLabel: string;
        readonly yLabel: string;
      }
    /** Relative drift (I − I0)/|I0| of observables against t; I − I0 itself where `absolute` gives its axis label. */
    | {
        readonly kind: 'drift';
        readonly id: string;
        readonly title: string;
        readonly columns: readonly string[];
        readonly labels?: readonly string[];
        /** The axis label of an absolute drift (an invariant whose I0 may be near 0: an energy per particle). */
        readonly absolute?: string;
      }
    /** Traces the view builds itself from the latest state (a profile along a probe line). */
    | {
        readonly kind: 'custom';
        readonly id: string;
        readonly title: string;
        readonly xLabel: string;
        readonly yLabel: string;
        traces(data: PlotData<P>): object[];
        /** Show the traces' names (those with showlegend: false stay out). */
        readonly legend?: boolean;
        /** Changes only when the traces would (a sweep's progress): an unchanged plot is not redrawn. */
        revision?(data: PlotData<P>): unknown;
        /** Log axes (an error against a step over decades): only the positive values show. */
        readonly logX?: boolean;
        readonly logY?: boolean;
      }
  );

type PlotlyModule = typeof import('plotly.js-basic-dist-min').default;

/** An observable named `<column>_exact` is the closed form of that column: drawn dashed beside it. */
export const EXACT_SUFFIX = '_exact';

/**
 * The plots a model's page adds to its view's: where the model has closed forms (observables
 * `<column>_exact`), the difference between each and its numerical column, on a log axis.
 */
export function closedFormPlots(model: {
  readonly stateNames: readonly string[];
  readonly observableNames: readonly string[];
}): PlotSpec[] {
  const numerical = new Set([...model.stateNames, ...model.observableNames]);
  const columns = model.observableNames
    .filter((name) => name.endsWith(EXACT_SUFFIX))
    .map((name) => name.slice(0, -EXACT_SUFFIX.length))
    .filter((name) => numerical.has(name));
  if (columns.length === 0) return [];
  return [{ kind: 'difference', id: 'closed-form', title: strings.plots.closedForm, columns }];
}

/** How an axis's range is made from its values (see `axisRange`). */
export interface RangeOptions {
  /** A log axis: the range is in decades (log10, as Plotly takes it), from the positive values only. */
  readonly log?: boolean;
  /**
   * The smallest span shown, in the axis's units (decades on a log axis): values closer together
   * than this are drawn as a flat line instead of magnifying their round-off.
   */
  readonly minSpan?: number;
  /** The smallest span shown as a share of the values' magnitude (round-off is flat below it; default 1e-6). */
  readonly relativeSpan?: number;
  /** Room on each side, as a fraction of the span. */
  readonly pad?: number;
  /** Where a span too small grows: around the values (the default), or up from the lowest (a time axis). */
  readonly grow?: 'around' | 'up';
}

/** Values that agree to this relative precision are equal on a plot: a span is at least this share of their magnitude. */
const RELATIVE_RESOLUTION = 1e-6;
/** The smallest span of a linear axis whose values are all near zero (round-off at 1e-13 stays a flat line). */
const ABSOLUTE_RESOLUTION = 1e-9;
/** The span of a linear axis whose values are all exactly zero (no iterations yet): ticks at 0 and ±0.5, not ±4e-10. */
const ZERO_SPAN = 1;
/** The smallest span of a log axis, in decades: one labelled tick at least. */
const LOG_RESOLUTION = 1;
/** The range of an axis with nothing finite to show. */
const EMPTY_RANGE: [number, number] = [0, 1];

/**
 * The range [lo, hi] of an axis showing `series`, computed from their finite values (NaN and ±∞ are
 * left out; on a log axis so are zero and negative values). Every plot's axes come from here, so
 * Plotly never autoranges: it fails on spans it cannot scale (subnormal values near 1e-320). The
 * range is always finite with lo < hi and contains every value it was made from.
 */
export function axisRange(series: readonly ArrayLike<number>[], options: RangeOptions = {}): [number, number] {
  const { log = false, pad = 0, grow = 'around' } = options;
  let lo = Number.POSITIVE_INFINITY;
  let hi = Number.NEGATIVE_INFINITY;
  for (const values of series)
    for (let i = 0; i < values.length; i++) {
      const raw = values[i]!;
      if (log && !(raw > 0)) continue;
      const value = log ? Math.log10(raw) : raw;
      if (!Number.isFinite(value)) continue;
      if (value < lo) lo = value;
      if (value > hi) hi = value;
    }
  if (lo > hi) return [...EMPTY_RANGE];
  // Halves throughout: (hi − lo) overflows when the values reach ±1.8e308, their halves never do.
  const magnitude = Math.max(Math.abs(lo), Math.abs(hi));
  const floor =
    options.minSpan !== undefined && options.minSpan > 0
      ? options.minSpan
      : log
        ? LOG_RESOLUTION
        : magnitude === 0
          ? ZERO_SPAN
          : ABSOLUTE_RESOLUTION;
  const minHalf = Math.max(floor / 2, ((options.relativeSpan ?? RELATIVE_RESOLUTION) / 2) * magnitude);
  let middle = lo / 2 + hi / 2;
  let half = hi / 2 - lo / 2;
  if (half < minHalf) {
    if (grow === 'up') middle = Math.min(lo + minHalf, Number.MAX_VALUE - minHalf);
    half = minHalf;
  }
  half *= 1 + 2 * pad;
  const from = Math.max(-Number.MAX_VALUE, Math.min(lo, middle - half));
  const to = Math.min(Number.MAX_VALUE, Math.max(hi, middle + half));
  return [from, to];
}

let plotlyPromise: Promise<PlotlyModule> | null = null;
/** Plotly is large: it loads on first use, and once for the page. */
function loadPlotly(): Promise<PlotlyModule> {
  plotlyPromise ??= import('plotly.js-basic-dist-min').then((module) => module.default);
  return plotlyPromise;
}

export interface PlotData<P = ParamValues> {
  readonly history: SampleHistory;
  readonly events: readonly EventRecord[];
  /** Observables' values at t = 0 of the current run, for drift. */
  readonly initial: ReadonlyMap<string, number>;
  /** The newest state the worker sent (for custom plots), and the run's parameters. */
  readonly state: Float64Array | null;
  readonly params: P;
}

/**
 * Whether a linear axis over `range` labels its ticks with exponents: below 1e-3 and from 1e5 up,
 * Plotly writes them with a shared multiple of three ("−0.4e−12"), wider than the usual labels.
 */
function exponentTicks(spec: PlotSpec, [from, to]: readonly [number, number]): boolean {
  const magnitude = Math.max(Math.abs(from), Math.abs(to));
  return !logY(spec) && magnitude > 0 && (magnitude < 1e-3 || magnitude >= 1e5);
}

/** A plot this near the screen counts as on it: it is up to date as it scrolls in. */
const ON_SCREEN_MARGIN_PX = 150;
/** A plot off the screen is redrawn at most this often, so that it is never far behind when it comes back. */
const OFF_SCREEN_INTERVAL_MS = 2000;
/** Poincaré maps and other event scatters keep this many points; older ones are dropped first. */
const MAX_EVENT_POINTS = 30000;
/** Room around an event scatter's points, as a fraction of their span (Plotly's own padding for markers). */
const POINT_PAD = 0.05;
/**
 * An event scatter spans at least 2 % of its points' magnitude: a periodic orbit's Poincaré points
 * agree to the integration's accuracy, and magnified they would look like a cloud (chaos).
 */
const POINT_RELATIVE_SPAN = 0.02;
/** Room above and below a line, as a fraction of its span, so it does not run along the frame. */
const LINE_PAD = 0.04;
/** The smallest span of a time axis, in seconds (a run's first frames are shown over its first second). */
const TIME_RESOLUTION = 1;
/** The smallest span of a relative drift: below about 50 ε it is the round-off of the subtraction itself. */
const DRIFT_RESOLUTION = 1e-14;

/** What Plotly keeps on a plot's element once drawn: the laid-out axes and data area. */
type PlottedElement = HTMLElement & {
  _fullLayout?: {
    _size?: { l: number; t: number; w: number; h: number };
    xaxis?: { range: [number, number] };
    yaxis?: { range: [number, number] };
  };
  on?(event: string, handler: () => void): void;
};

/** The data area and axis ranges Plotly laid out on `element`, or null before its first plot. */
function plotFrame(element: PlottedElement): PlotFrame | null {
  const layout = element._fullLayout;
  const size = layout?._size;
  if (!size || !layout.xaxis || !layout.yaxis) return null;
  return { left: size.l, top: size.t, width: size.w, height: size.h, x: layout.xaxis.range, y: layout.yaxis.range };
}

/** An event scatter's points, the canvas they are painted on, and what its axes were last drawn for. */
interface PointCloud {
  readonly store: PointStore;
  readonly layer: PointLayer;
  /** The points' ranges, the parameters, the theme (name and text size) and the width the axes were last drawn for. */
  drawn: { points: AxisRanges; params: ParamValues; look: string; width: number } | null;
}

/**
 * A grid of Plotly plots described by PlotSpecs. Redraws are spread out, one plot per call, so no
 * single main-thread task grows with the number of plots. Event scatters are painted on a canvas
 * over their Plotly axes (see pointCloud.ts).
 */
export class PlotPanel {
  private readonly elements = new Map<string, HTMLElement>();
  private readonly clouds = new Map<string, PointCloud>();
  private readonly stale = new Set<string>();
  private readonly drawnRevisions = new Map<string, unknown>();
  private plotly: PlotlyModule | null = null;
  /** Redraws in progress (an image export's may run beside the round's). */
  private drawing = 0;
  private next = 0;
  /** Plots on or near the screen. One scrolled away is redrawn only now and then (see `due`). */
  private readonly onScreen = new Set<string>();
  private readonly visibility = new IntersectionObserver(
    (changes) => {
      for (const { target, isIntersecting } of changes) {
        const id = (target as HTMLElement).dataset.plotId!;
        if (isIntersecting) this.onScreen.add(id);
        else this.onScreen.delete(id);
      }
    },
    { rootMargin: `${ON_SCREEN_MARGIN_PX}px` },
  );
  /** When each plot was last drawn (performance.now()). */
  private readonly drawnAt = new Map<string, number>();
  /** The width each plot was laid out for: its title and legend wrap to it, so a new width redraws it. */
  private readonly laidOutWidths = new Map<string, number>();
  private readonly widths = new ResizeObserver((resized) => {
    for (const { target } of resized) {
      const id = [...this.elements].find(([, element]) => element === target)?.[0];
      if (id !== undefined && this.laidOutWidths.get(id) !== (target as HTMLElement).clientWidth) this.stale.add(id);
    }
  });

  constructor(
    container: HTMLElement,
    private readonly specs: readonly PlotSpec[],
    private readonly theme: Theme,
    /** The unit on the time axes. */
    private readonly timeUnit = 's',
  ) {
    for (const spec of specs) {
      const figure = document.createElement('figure');
      figure.className = 'plot';
      const element = document.createElement('div');
      element.className = 'plot-area';
      element.dataset.testid = `plot-${spec.id}`;
      element.dataset.plotId = spec.id;
      element.setAttribute('role', 'img');
      element.setAttribute('aria-label', spec.title);
      figure.append(element);
      container.append(figure);
      this.elements.set(spec.id, element);
      this.widths.observe(element);
      this.visibility.observe(element);
      if (spec.kind === 'events') {
        const store = new PointStore(MAX_EVENT_POINTS, (values) =>
          axisRange([values], { pad: POINT_PAD, relativeSpan: POINT_RELATIVE_SPAN }),
        );
        this.clouds.set(spec.id, { store, layer: new PointLayer(element, store, theme.series[0]!), drawn: null });
      }
    }
  }

  private loading: Promise<void> | null = null;
  /**
   * Loads Plotly (once), after which the plots are drawn; resolves when it has loaded. Its parse and
   * set-up are the page's longest main-thread work (about a second here), so the page calls this
   * once the canvas shows the run, not at construction.
   */
  load(): Promise<void> {
    this.loading ??= loadPlotly().then((plotly) => {
      this.plotly = plotly;
    });
    return this.loading;
  }

  /** Adds a frame's events to the scatters that show them. */
  record(events: readonly EventRecord[]): void {
    for (const spec of this.specs) {
      if (spec.kind !== 'events') continue;
      const { store } = this.clouds.get(spec.id)!;
      for (const event of events)
        if (event.name === spec.event)
          store.push(event.values[spec.x] ?? Number.NaN, event.values[spec.y] ?? Number.NaN);
    }
  }

  /** Empties the event scatters (a new run). */
  clearPoints(): void {
    for (const cloud of this.clouds.values()) cloud.store.clear();
  }

  /** Marks every plot for redrawing. */
  invalidate(): void {
    for (const spec of this.specs) this.stale.add(spec.id);
  }

  /**
   * Whether a stale plot is due for its redraw: at once on the screen (and for its first drawing),
   * every few seconds off it. A redraw is the page's heaviest task (about 20 ms on a 2-core laptop,
   * a dropped frame each), and most of a phone's plots, and a laptop's lower ones, are out of sight.
   */
  private due(id: string, now: number): boolean {
    if (!this.stale.has(id)) return false;
    const drawn = this.drawnAt.get(id);
    return drawn === undefined || this.onScreen.has(id) || now - drawn >= OFF_SCREEN_INTERVAL_MS;
  }

  /** A stale plot is due for its redraw. */
  get pending(): boolean {
    const now = performance.now();
    return this.specs.some((spec) => this.due(spec.id, now));
  }

  /** Redraws the next plot that is due, if Plotly has loaded and no redraw is running. */
  async drawNext(data: PlotData): Promise<void> {
    if (!this.plotly || this.drawing > 0) return;
    const now = performance.now();
    for (let i = 0; i < this.specs.length; i++) {
      const spec = this.specs[this.next++ % this.specs.length]!;
      if (this.due(spec.id, now)) return this.drawNow(spec.id, data);
    }
  }

  /** Redraws the plot `id` now, whether or not it is due: an image of it must show the run as it is. */
  async drawNow(id: string, data: PlotData): Promise<void> {
    const spec = this.specs.find((candidate) => candidate.id === id);
    if (!spec || !this.plotly) return;
    this.stale.delete(id);
    this.drawnAt.set(id, performance.now());
    this.drawing++;
    try {
      await this.draw(spec, data);
    } finally {
      this.drawing--;
    }
  }

  /** Frees every plot's Plotly state; nothing is drawn after this. */
  dispose(): void {
    this.widths.disconnect();
    this.visibility.disconnect();
    this.stale.clear();
    for (const element of this.elements.values()) this.plotly?.purge(element);
    this.plotly = null;
  }

  private async draw(spec: PlotSpec, data: PlotData): Promise<void> {
    if (spec.kind === 'custom' && spec.revision) {
      const revision = spec.revision(data);
      if (this.drawnRevisions.has(spec.id) && this.drawnRevisions.get(spec.id) === revision) return;
      this.drawnRevisions.set(spec.id, revision);
    }
    if (spec.kind === 'events') return this.drawPoints(spec, data.params);
    const plotTraces = scaledStrokes(traces(spec, data, this.theme), this.theme.strokeScale);
    const overrides = spec.layout?.(data.params) ?? {};
    await this.plot(
      spec,
      plotTraces,
      layout(
        spec,
        overrides,
        this.theme,
        rangesOf(spec, plotTraces, overrides),
        plotTraces,
        this.sizeOf(spec),
        this.timeUnit,
        spec.kind === 'drift' ? startedAtZero(spec.columns, data.initial) : 'none',
      ),
    );
  }

  /** The size a plot is laid out for (its element's, as Plotly's responsive layout takes it), and remembers its width. */
  private sizeOf(spec: PlotSpec): FigureSize {
    const element = this.elements.get(spec.id)!;
    const size = {
      width: element.clientWidth || DEFAULT_FIGURE.width,
      height: element.clientHeight || DEFAULT_FIGURE.height,
    };
    this.laidOutWidths.set(spec.id, element.clientWidth);
    return size;
  }

  /** An event scatter: its axes are redrawn only when their ranges change; the new points are painted either way. */
  private async drawPoints(spec: PlotSpec & { kind: 'events' }, params: ParamValues): Promise<void> {
    const cloud = this.clouds.get(spec.id)!;
    const points = cloud.store.ranges();
    const width = this.elements.get(spec.id)!.clientWidth;
    const look = `${this.theme.name}:${this.theme.textScale}`;
    if (
      cloud.drawn?.points !== points ||
      cloud.drawn.params !== params ||
      cloud.drawn.look !== look ||
      cloud.drawn.width !== width
    ) {
      const overrides = spec.layout?.(params) ?? {};
      const around = (axis: 'x' | 'y') => axisRange([points[axis], shapeCoordinates(overrides.shapes, axis)]);
      // An empty trace makes the axes a scatter's; the points themselves are the canvas's.
      const empty = { type: 'scatter', mode: 'markers', name: spec.event, x: [], y: [], hoverinfo: 'skip' };
      const ranges = { x: around('x'), y: around('y') };
      await this.plot(
        spec,
        [empty],
        layout(spec, overrides, this.theme, ranges, [empty], this.sizeOf(spec), this.timeUnit),
      );
      cloud.drawn = { points, params, look, width };
    }
    cloud.layer.sync(plotFrame(this.elements.get(spec.id)!));
  }

  private async plot(spec: PlotSpec, plotTraces: object[], plotLayout: object): Promise<void> {
    if (!this.plotly) return;
    const element: PlottedElement = this.elements.get(spec.id)!;
    const first = element._fullLayout === undefined;
    await this.plotly.react(element, plotTraces, plotLayout, { displayModeBar: false, responsive: true });
    const cloud = this.clouds.get(spec.id);
    // A resize or a zoom lays the axes out again without a call from here: the canvas follows them.
    if (first && cloud)
      for (const event of ['plotly_afterplot', 'plotly_relayout'])
        element.on?.(event, () => cloud.layer.sync(plotFrame(element)));
  }
}

/** The x and y ranges of a plot, from every trace's coordinates, with the settings of the plot's kind. */
function rangesOf(spec: PlotSpec, plotTraces: object[], overrides: Record<string, unknown>): AxisRanges {
  const coordinates = (axis: 'x' | 'y') => [
    ...plotTraces.flatMap((trace) => {
      const values = (trace as Record<string, unknown>)[axis];
      return Array.isArray(values) || ArrayBuffer.isView(values) ? [values as ArrayLike<number>] : [];
    }),
    shapeCoordinates(overrides.shapes, axis),
  ];
  const overTime = spec.kind === 'series' || spec.kind === 'drift' || spec.kind === 'difference';
  return {
    x: axisRange(
      coordinates('x'),
      logX(spec)
        ? { log: true }
        : overTime
          ? { grow: 'up', minSpan: TIME_RESOLUTION }
          : { pad: spec.kind === 'path' ? LINE_PAD : 0 },
    ),
    y: axisRange(coordinates('y'), {
      pad: LINE_PAD,
      log: logY(spec),
      ...(spec.kind === 'drift' ? { minSpan: DRIFT_RESOLUTION } : {}),
    }),
  };
}
/** At most this many points a line trace: a plot is a few hundred pixels wide, more only cost time. */
const MAX_LINE_POINTS = 600;

function traces(spec: Exclude<PlotSpec, { kind: 'events' }>, data: PlotData, theme: Theme): object[] {
  const colours = theme.series;
  const { history } = data;
  switch (spec.kind) {
    case 'series': {
      const newest = history.length > 0 ? history.at(history.length - 1, history.index('t')) : 0;
      const rows = spec.window === undefined ? history.length : history.rowsSince(newest - spec.window);
      const line = (name: string) => {
        const column = history.index(name);
        return history.extremes('t', (row) => history.at(row, column), rows, MAX_LINE_POINTS);
      };
      const columns = spec.columnsFor?.(data.params) ?? spec.columns;
      // Past three curves the legend names the computed ones only: twice the entries would leave a
      // small plot no room (Plotly fails to scale its axes), and each closed form is dashed in its curve's group.
      const crowded = columns.length > 3;
      return columns.flatMap((name, i) => {
        const label = (spec.columnsFor ? undefined : spec.labels?.[i]) ?? name;
        const colour = colours[i % colours.length];
        const numerical = {
          type: 'scatter',
          mode: 'lines',
          name: label,
          legendgroup: name,
          ...line(name),
          line: { color: colour, width: 2.5 },
        };
        const exact = `${name}${EXACT_SUFFIX}`;
        if (history.index(exact) < 0 || columns.includes(exact)) return [numerical];
        // Drawn over the numerical curve, thinner and dashed, so that where they agree both show.
        const closedForm = {
          type: 'scatter',
          mode: 'lines',
          name: strings.plots.exact(label),
          legendgroup: name,
          showlegend: !crowded,
          ...line(exact),
          line: { color: colours[(i + columns.length) % colours.length], width: 2, dash: 'dash' },
        };
        return [numerical, closedForm];
      });
    }
    case 'path': {
      const x = history.column(spec.x, spec.points);
      const y: (number | null)[] = history.column(spec.y, spec.points);
      return [
        {
          type: 'scatter',
          mode: 'lines',
          name: `${spec.y}(${spec.x})`,
          ...(spec.angleX ? wrappedPath(x, y) : { x, y }),
          line: { color: colours[0], width: 1.5 },
        },
      ];
    }
    case 'difference':
      return spec.columns.map((name, i) => {
        const numerical = history.index(name);
        const exact = history.index(`${name}${EXACT_SUFFIX}`);
        return {
          type: 'scatter',
          mode: 'lines',
          name: `|${name} − ${name}${EXACT_SUFFIX}|`,
          ...history.extremes(
            't',
            (row) => Math.abs(history.at(row, numerical) - history.at(row, exact)),
            history.length,
            MAX_LINE_POINTS,
          ),
          line: { color: colours[i % colours.length], width: 2 },
        };
      });
    case 'custom':
      return spec.traces(data);
    case 'drift':
      return spec.columns.map((name, i) => {
        const column = history.index(name);
        const initial = data.initial.get(name) ?? Number.NaN;
        const scale = spec.absolute !== undefined || initial === 0 ? 1 : Math.abs(initial);
        return {
          type: 'scatter',
          mode: 'lines',
          name:
            spec.labels?.[i] ??
            (spec.absolute === undefined && initial === 0 ? strings.plots.driftFromZero(name) : `Δ${name}/|${name}₀|`),
          ...history.extremes(
            't',
            (row) => (history.at(row, column) - initial) / scale,
            history.length,
            MAX_LINE_POINTS,
          ),
          line: { color: colours[i % colours.length], width: 2 },
        };
      });
  }
}

/** Which of the invariants started at 0: a drift relative to 0 means nothing, so theirs is drawn absolute. */
function startedAtZero(columns: readonly string[], initial: ReadonlyMap<string, number>): 'none' | 'some' | 'all' {
  const zero = columns.filter((name) => initial.get(name) === 0).length;
  return zero === 0 ? 'none' : zero === columns.length ? 'all' : 'some';
}

/** Whether a plot's x axis is logarithmic (time, or a custom plot's variable). */
function logX(spec: PlotSpec): boolean {
  return (spec.kind === 'series' && spec.logT === true) || (spec.kind === 'custom' && spec.logX === true);
}

/** Whether a plot's y axis is logarithmic. */
function logY(spec: PlotSpec): boolean {
  return ((spec.kind === 'series' || spec.kind === 'custom') && spec.logY === true) || spec.kind === 'difference';
}

/**
 * A path whose x is an angle, wrapped into (−π, π], with a gap (null, where Plotly breaks a line)
 * wherever consecutive points wrap round, instead of a line across the whole plot.
 */
function wrappedPath(
  angles: readonly number[],
  y: readonly (number | null)[],
): { x: (number | null)[]; y: (number | null)[] } {
  const x: (number | null)[] = [];
  const out: (number | null)[] = [];
  let previous = Number.NaN;
  angles.forEach((angle, i) => {
    const wrapped = wrapAngle(angle);
    if (Math.abs(wrapped - previous) > Math.PI) {
      x.push(null);
      out.push(null);
    }
    x.push(wrapped);
    out.push(y[i] ?? null);
    previous = wrapped;
  });
  return { x, y: out };
}

/**
 * The data coordinates of a layout's shapes on one axis (those not placed on the paper): Plotly's
 * autorange took them in, so a separatrix or a fault's band stays in view as before.
 */
function shapeCoordinates(shapes: unknown, axis: 'x' | 'y'): number[] {
  if (!Array.isArray(shapes)) return [];
  const coordinates: number[] = [];
  for (const shape of shapes as Record<string, unknown>[]) {
    if (shape[`${axis}ref`] === 'paper') continue;
    if (typeof shape.path === 'string') {
      // An SVG path of "Mx,y Lx,y …": its numbers alternate x and y.
      const numbers = shape.path.match(/-?[\d.]+(?:e[-+]?\d+)?/gi)?.map(Number) ?? [];
      for (let i = axis === 'x' ? 0 : 1; i < numbers.length; i += 2) coordinates.push(numbers[i]!);
    } else for (const end of [shape[`${axis}0`], shape[`${axis}1`]]) if (typeof end === 'number') coordinates.push(end);
  }
  return coordinates;
}

/** The least height (px, before the theme's text scale) of a plot's data area that a legend above it may leave. */
const MIN_DATA_HEIGHT = 70;

/** A log axis has about this many labels at most: one a decade over twenty-five (an error from 1e8 to 1e-17) ran together. */
const LOG_TICKS = 6;

/** The room (px) a label of a log axis takes along its axis: "10⁻¹²" upright across, "1e−10" up, each with a gap. */
const LOG_LABEL_WIDTH = 48;
const LOG_LABEL_HEIGHT = 24;

/**
 * The decades between a log axis's ticks over `range` (in decades, as Plotly takes it): 1, or more
 * over a wide span, and along an axis of `length` px no more labels than stand upright side by side
 * (Plotly tilts crowded ones, and tilted they ran into the axis title).
 */
function decadesPerTick([from, to]: readonly [number, number], length: number, labelRoom: number): number {
  const labels = Math.max(2, Math.min(LOG_TICKS, Math.floor(length / labelRoom)));
  return Math.max(1, Math.ceil((to - from) / labels));
}

/** A plot's size in CSS pixels. */
interface FigureSize {
  readonly width: number;
  readonly height: number;
}
/** The size of a plot not yet on screen (a hidden part): the stylesheet's plot height and a phone's width. */
const DEFAULT_FIGURE: FigureSize = { width: 360, height: 300 };

/** Font sizes (px) of the plots' text before the theme's `textScale`. */
const TITLE_SIZE = 17;
const AXIS_TITLE_SIZE = 15;
const TICK_SIZE = 14;
const LEGEND_SIZE = 13;
/** Room above the title, and between the title, the legend and the data area (px). */
const TOP_PAD = 6;
const GAP = 4;
/** The title's left edge, as a share of the figure's width (Plotly's `title.x`). */
const TITLE_X = 0.02;
/** Line heights as multiples of the font size: Plotly's title lines and legend rows. */
const TITLE_LINE = 1.3;
const LEGEND_ROW = 1.6;
/** What a legend entry adds to its text (px): the line sample and the gap before the text (Plotly's textGap of 40), and between entries. */
const LEGEND_SAMPLE = 40;
const LEGEND_ITEM_GAP = 5;
/** Margins that hold the axis titles and tick labels, before the theme's `textScale`. */
const MARGIN = { l: 78, r: 16, b: 56 };
/** The left margin's extra room for exponent tick labels ("−0.4e−12" against "−2.5"), at the tick size. */
const EXPONENT_LABEL_ROOM = 18;
/** Measured widths are rounded up by this share: fonts differ a little between a canvas and SVG text. */
const MEASURE_SLACK = 1.08;

let measuring: CanvasRenderingContext2D | null | undefined;
/** The width (px) of `text` in the plots' font, measured on a canvas that is never shown (no layout of the page). */
function textWidth(text: string, px: number, family: string): number {
  measuring ??= document.createElement('canvas').getContext('2d');
  // Plotly draws <sub>, <b> and the like as styled text, and <br> as a new line: only the letters count.
  const letters = text.replace(/<[^>]*>/g, '');
  if (!measuring) return letters.length * px * 0.62;
  measuring.font = `${px}px ${family}`;
  return measuring.measureText(letters).width * MEASURE_SLACK;
}

/** Words wrapped into lines no wider than `width`; a word wider than the line keeps a line of its own. */
function wrapWords(text: string, width: number, px: number, family: string): string[] {
  const lines: string[] = [];
  for (const word of text.split(' ')) {
    const last = lines.at(-1);
    if (last !== undefined && textWidth(`${last} ${word}`, px, family) <= width)
      lines[lines.length - 1] = `${last} ${word}`;
    else lines.push(word);
  }
  return lines;
}

/**
 * The rows a horizontal legend of these names takes in `width`, as Plotly lays it out: one row
 * when every entry fits side by side; otherwise entries in columns as wide as the widest.
 */
function legendRows(names: readonly string[], width: number, px: number, family: string): number {
  if (names.length === 0) return 0;
  const entries = names.map((name) => LEGEND_SAMPLE + textWidth(name, px, family));
  const total = entries.reduce((sum, entry) => sum + entry + LEGEND_ITEM_GAP, 0);
  if (total < width) return 1;
  const column = Math.max(...entries) + LEGEND_ITEM_GAP;
  return Math.ceil(names.length / Math.max(1, Math.floor(width / column)));
}

/** Traces with their line widths (and marker outlines) multiplied by `scale`: presentation mode's strokes. */
function scaledStrokes(plotTraces: object[], scale: number): object[] {
  if (scale === 1) return plotTraces;
  return plotTraces.map((trace) => {
    const line = (trace as { line?: { width?: number } }).line;
    return typeof line?.width === 'number' ? { ...trace, line: { ...line, width: line.width * scale } } : trace;
  });
}

/** The names a plot's legend shows: every named trace not kept out of it. */
function legendNames(plotTraces: readonly object[]): string[] {
  return plotTraces.flatMap((trace) => {
    const { name, showlegend } = trace as { name?: unknown; showlegend?: unknown };
    return typeof name === 'string' && name !== '' && showlegend !== false ? [name] : [];
  });
}

/**
 * A plot's layout. The title and the legend share the top margin and never overlap: the title
 * wraps onto as many lines as the figure's width needs, the legend goes in rows under it, and the
 * top margin is made as tall as both, measured for this width. A view's legend placed inside the
 * data area (`layout().legend.y`) stays where it put it, and takes no room above.
 */
function layout(
  spec: PlotSpec,
  overrides: Record<string, unknown>,
  theme: Theme,
  ranges: AxisRanges,
  plotTraces: readonly object[],
  size: FigureSize,
  timeUnit: string,
  /** For a drift plot: the invariants that started at 0, whose drift is drawn absolute. */
  fromZero: 'none' | 'some' | 'all' = 'none',
): object {
  const scale = theme.textScale;
  const family = theme.font.drawing;
  const axisFont = { size: Math.round(AXIS_TITLE_SIZE * scale) };
  const titleSize = Math.round(TITLE_SIZE * scale);
  const legendSize = Math.round(LEGEND_SIZE * scale);
  // Exponent tick labels are wider: without the room they ran into the axis title (the drift plots).
  const left = MARGIN.l + (exponentTicks(spec, ranges.y) ? EXPONENT_LABEL_ROOM : 0);
  const margin = { l: Math.round(left * scale), r: MARGIN.r, b: Math.round(MARGIN.b * scale) };
  const xTitle =
    spec.kind === 'series' || spec.kind === 'drift' || spec.kind === 'difference'
      ? strings.plots.time(timeUnit)
      : spec.xLabel;
  const yTitle =
    spec.kind === 'drift'
      ? (spec.absolute ?? strings.plots.driftTitle[fromZero])
      : spec.kind === 'difference'
        ? strings.plots.absoluteDifference
        : spec.yLabel;
  // A view may retitle a plot from its parameters (layout().title.text): that is the text wrapped.
  const retitled = (overrides.title as { text?: unknown } | undefined)?.text;
  const titleText = typeof retitled === 'string' ? retitled : spec.title;
  const titleLines = wrapWords(titleText, size.width * (1 - 2 * TITLE_X), titleSize, family);
  const titleHeight = titleLines.length * titleSize * TITLE_LINE;
  const overriddenLegend = overrides.legend as Record<string, unknown> | undefined;
  const legendTop = TOP_PAD + titleHeight + GAP;
  const wanted = spec.kind === 'custom' ? spec.legend === true : plotTraces.length > 1;
  // A legend above the data area, under the title: unless the view placed it inside.
  const wantedRows =
    wanted && overriddenLegend?.y === undefined
      ? legendRows(legendNames(plotTraces), size.width - margin.l - margin.r, legendSize, family)
      : 0;
  // A legend never takes the data's room: in a figure squeezed short (a slide's column of plots)
  // the curves keep MIN_DATA_HEIGHT, and the legend goes (Plotly failed to scale axes it left no room).
  const dataHeight = size.height - Math.ceil(legendTop + wantedRows * legendSize * LEGEND_ROW + GAP) - margin.b;
  const showLegend = wanted && dataHeight >= MIN_DATA_HEIGHT * scale;
  const legendAbove = showLegend && overriddenLegend?.y === undefined;
  const rows = legendAbove ? wantedRows : 0;
  const top = Math.ceil(legendTop + rows * legendSize * LEGEND_ROW + GAP);
  const shared = {
    title: {
      font: { size: titleSize },
      x: TITLE_X,
      xanchor: 'left',
      // Plotly sets a wrapped title's first line on a 'bottom' anchor and hangs the others under
      // it: the anchor is the first line's baseline, about one font size under the top.
      y: 1 - (TOP_PAD + titleSize) / size.height,
      yref: 'container',
      yanchor: 'bottom',
    },
    // Fixed margins: automatic ones make Plotly measure its text and redraw twice.
    margin: { ...margin, t: top },
    font: { family, size: Math.round(TICK_SIZE * scale), color: theme.ink },
    // Few ticks: each is SVG text to lay out on every redraw, and a projector shows few anyway.
    xaxis: {
      title: { text: xTitle, font: axisFont },
      zeroline: false,
      nticks: 7,
      // Plotly measures every tick label on every redraw to hide one past the figure's edge (a fifth
      // of a redraw's time); the fixed margins keep them inside already.
      ticklabeloverflow: 'allow',
      range: [...ranges.x],
      ...(logX(spec)
        ? {
            type: 'log',
            dtick: decadesPerTick(ranges.x, (size.width - margin.l - margin.r) / scale, LOG_LABEL_WIDTH),
            exponentformat: 'power',
          }
        : {}),
    },
    yaxis: {
      title: { text: yTitle, font: axisFont },
      range: [...ranges.y],
      zeroline: false,
      exponentformat: 'e',
      nticks: 7,
      ticklabeloverflow: 'allow',
      ...(logY(spec)
        ? { type: 'log', dtick: decadesPerTick(ranges.y, (size.height - top - margin.b) / scale, LOG_LABEL_HEIGHT) }
        : {}),
    },
    showlegend: showLegend,
    legend: legendAbove
      ? {
          orientation: 'h',
          x: 0,
          xanchor: 'left',
          yref: 'container',
          y: 1 - legendTop / size.height,
          yanchor: 'top',
          font: { size: legendSize },
        }
      : { font: { size: legendSize } },
    paper_bgcolor: theme.background,
    plot_bgcolor: theme.plotBackground,
    uirevision: spec.id,
  };
  const merged: Record<string, unknown> = { ...shared };
  // One level deep: an axis or the legend keeps its shared settings and takes the given ones.
  for (const [key, value] of Object.entries(overrides))
    merged[key] =
      typeof value === 'object' && value !== null && typeof merged[key] === 'object'
        ? { ...(merged[key] as object), ...value }
        : value;
  return { ...merged, title: { ...(merged.title as object), text: titleLines.join('<br>') } };
}
