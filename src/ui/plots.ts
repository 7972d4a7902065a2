import type { EventRecord, ParamValues } from '../core/model';
import type { SampleHistory } from './sampleHistory';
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
        readonly labels?: readonly string[];
        readonly yLabel: string;
        readonly window?: number;
        readonly logY?: boolean;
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
    /** Relative drift (I − I0)/|I0| of observables against t. */
    | {
        readonly kind: 'drift';
        readonly id: string;
        readonly title: string;
        readonly columns: readonly string[];
        readonly labels?: readonly string[];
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
      }
  );

type PlotlyModule = typeof import('plotly.js-basic-dist-min').default;

/** Poincaré maps keep this many points; older ones are dropped first. */
const MAX_EVENT_POINTS = 20000;

let plotlyPromise: Promise<PlotlyModule> | null = null;
/** Plotly is large: it loads after the first paint, on first use. */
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
 * A grid of Plotly plots described by PlotSpecs. Redraws are spread out, one plot per call, so no
 * single main-thread task grows with the number of plots.
 */
export class PlotPanel {
  private readonly elements = new Map<string, HTMLElement>();
  private readonly stale = new Set<string>();
  private readonly drawnRevisions = new Map<string, unknown>();
  private plotly: PlotlyModule | null = null;
  private drawing = false;
  private next = 0;

  constructor(
    container: HTMLElement,
    private readonly specs: readonly PlotSpec[],
    private readonly theme: Theme,
  ) {
    for (const spec of specs) {
      const figure = document.createElement('figure');
      figure.className = 'plot';
      const element = document.createElement('div');
      element.className = 'plot-area';
      element.dataset.testid = `plot-${spec.id}`;
      element.setAttribute('aria-label', spec.title);
      figure.append(element);
      container.append(figure);
      this.elements.set(spec.id, element);
    }
    this.ready = loadPlotly().then((plotly) => {
      this.plotly = plotly;
    });
  }

  /** Resolves once Plotly has loaded (its parse is the page's one long task: better before the run). */
  readonly ready: Promise<void>;

  /** Marks every plot for redrawing. */
  invalidate(): void {
    for (const spec of this.specs) this.stale.add(spec.id);
  }

  get pending(): boolean {
    return this.stale.size > 0;
  }

  /** Redraws the next stale plot, if Plotly has loaded and no redraw is running. */
  async drawNext(data: PlotData): Promise<void> {
    if (!this.plotly || this.drawing || this.stale.size === 0) return;
    let spec = this.specs[this.next % this.specs.length]!;
    for (let i = 0; i < this.specs.length && !this.stale.has(spec.id); i++)
      spec = this.specs[++this.next % this.specs.length]!;
    this.next++;
    this.stale.delete(spec.id);
    this.drawing = true;
    try {
      await this.draw(spec, data);
    } finally {
      this.drawing = false;
    }
  }

  /**
   * Creates every plot, empty, one task each: creating a Plotly plot costs several times what
   * redrawing it does, so the page does it before the run starts.
   */
  async createAll(data: PlotData): Promise<void> {
    await this.ready;
    for (const spec of this.specs) {
      await this.draw(spec, data);
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
  }

  /** Frees every plot's Plotly state; nothing is drawn after this. */
  dispose(): void {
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
    if (!this.plotly) return;
    await this.plotly.react(
      this.elements.get(spec.id)!,
      traces(spec, data, this.theme),
      layout(spec, data.params, this.theme),
      { displayModeBar: false, responsive: true },
    );
  }
}

/** At most this many points a line trace: a plot is a few hundred pixels wide, more only cost time. */
const MAX_LINE_POINTS = 600;

function traces(spec: PlotSpec, data: PlotData, theme: Theme): object[] {
  const colours = theme.series;
  const { history } = data;
  switch (spec.kind) {
    case 'series': {
      const newest = history.length > 0 ? history.at(history.length - 1, history.index('t')) : 0;
      const rows = spec.window === undefined ? history.length : history.rowsSince(newest - spec.window);
      const t = history.column('t', rows, MAX_LINE_POINTS);
      return spec.columns.map((name, i) => ({
        type: 'scatter',
        mode: 'lines',
        name: spec.labels?.[i] ?? name,
        x: t,
        y: history.column(name, rows, MAX_LINE_POINTS),
        line: { color: colours[i % colours.length], width: 2.5 },
      }));
    }
    case 'path':
      return [
        {
          type: 'scatter',
          mode: 'lines',
          name: `${spec.y}(${spec.x})`,
          x: history.column(spec.x, spec.points),
          y: history.column(spec.y, spec.points),
          line: { color: colours[0], width: 1.5 },
        },
      ];
    case 'events': {
      const points = data.events.filter((event) => event.name === spec.event).slice(-MAX_EVENT_POINTS);
      return [
        {
          type: 'scatter',
          mode: 'markers',
          name: spec.event,
          x: points.map((event) => event.values[spec.x]),
          y: points.map((event) => event.values[spec.y]),
          marker: { color: colours[0], size: 4 },
        },
      ];
    }
    case 'custom':
      return spec.traces(data);
    case 'drift': {
      const t = history.column('t', history.length, MAX_LINE_POINTS);
      return spec.columns.map((name, i) => {
        const initial = data.initial.get(name) ?? Number.NaN;
        const scale = initial === 0 ? 1 : Math.abs(initial);
        return {
          type: 'scatter',
          mode: 'lines',
          name: spec.labels?.[i] ?? `Δ${name}/|${name}₀|`,
          x: t,
          y: history.column(name, history.length, MAX_LINE_POINTS).map((value) => (value - initial) / scale),
          line: { color: colours[i % colours.length], width: 2 },
        };
      });
    }
  }
}

function layout(spec: PlotSpec, params: ParamValues, theme: Theme): object {
  const axisFont = { size: 15 };
  const xTitle = spec.kind === 'series' || spec.kind === 'drift' ? 't (s)' : spec.xLabel;
  const yTitle = spec.kind === 'series' ? spec.yLabel : spec.kind === 'drift' ? 'relative drift' : spec.yLabel;
  const shared = {
    title: { text: spec.title, font: { size: 17 }, x: 0.02, xanchor: 'left' },
    // Fixed margins: automatic ones make Plotly measure its text and redraw twice.
    margin: { l: 78, r: 16, t: 44, b: 56 },
    font: { family: theme.font.drawing, size: 14, color: theme.ink },
    // Few ticks: each is SVG text to lay out on every redraw, and a projector shows few anyway.
    xaxis: { title: { text: xTitle, font: axisFont }, zeroline: false, nticks: 7 },
    yaxis: {
      title: { text: yTitle, font: axisFont },
      zeroline: false,
      exponentformat: 'e',
      nticks: 7,
      ...(spec.kind === 'series' && spec.logY ? { type: 'log', dtick: 1 } : {}),
    },
    showlegend:
      spec.kind === 'custom'
        ? spec.legend === true
        : (spec.kind === 'series' || spec.kind === 'drift') && spec.columns.length > 1,
    legend: { orientation: 'h', x: 1, xanchor: 'right', y: 1, yanchor: 'bottom', font: { size: 13 } },
    paper_bgcolor: theme.background,
    plot_bgcolor: theme.plotBackground,
    uirevision: spec.id,
  };
  if (!spec.layout) return shared;
  const overrides = spec.layout(params);
  const merged: Record<string, unknown> = { ...shared };
  // One level deep: an axis or the legend keeps its shared settings and takes the given ones.
  for (const [key, value] of Object.entries(overrides))
    merged[key] =
      typeof value === 'object' && value !== null && typeof merged[key] === 'object'
        ? { ...(merged[key] as object), ...value }
        : value;
  return merged;
}
