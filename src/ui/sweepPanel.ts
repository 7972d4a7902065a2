import type { ParamSpec, ParamValue, ParamValues } from '../core/model';
import {
  SWEEP_STATS,
  type SweepJob,
  type SweepOutcome,
  type SweepStat,
  samplesInWindow,
  sweepQuantities,
  sweepValues,
} from '../engine/sweep';
import { SweepPool, browserSweepWorker } from '../engine/sweepPool';
import { ParamControl } from './controls';
import { formatNumber, h } from './dom';
import type { Lab } from './lab';
import type { PlotSpec } from './plots';
import type { Theme } from './theme';
import { strings } from './strings';

/** A model's settings for the sweep panel: what it varies and measures by default, and what it adds to the result. */
export interface SweepHook<P = ParamValues> {
  /** The parameter varied by default. */
  readonly parameter: string;
  /** Its default range; the parameter's own range where not given. */
  readonly from?: number;
  readonly to?: number;
  readonly count?: number;
  /** The observable measured by default. */
  readonly observable: string;
  /** The statistic taken of it by default (the mean where not given): `max` draws a resonance curve. */
  readonly stat?: SweepStat;
  /** Default run length (s); the model's command-line default where not given. */
  readonly tEnd?: number;
  /**
   * Sample spacing of the runs (s); the model's default where not given. A max or min is taken
   * over the samples, so it needs them fine enough to catch the peak: a sine sampled at
   * Ω·every = 0.3 loses at most 1.1 % of its amplitude.
   */
  readonly every?: number;
  /** The legend's name for the points, from the parameters the sweep ran with. */
  label?(params: P): string;
  /** Traces drawn with the points: a critical value, a theory curve. */
  traces?(sweep: SweepRun<P>, theme: Theme): object[];
  /** Layout settings merged over the result plot's (an axis range, where the legend sits). */
  layout?(sweep: SweepRun<P> | null, theme: Theme): Record<string, unknown>;
}

/** A sweep started from the panel: its settings, and the pool's outcomes as they arrive. */
export interface SweepRun<P = ParamValues> {
  readonly parameter: string;
  readonly observable: string;
  readonly stat: SweepStat;
  /** The values of the parameter, one run each. */
  readonly values: readonly number[];
  /** The parameters the runs share (the page's when the sweep started). */
  readonly params: P;
  /** By value (undefined: still running). */
  outcomes: readonly (SweepOutcome | undefined)[];
}

export interface SweepPanel {
  readonly element: HTMLElement;
  /** The result plot, for the page's plot grid. */
  readonly plot: PlotSpec;
}

const cores = typeof navigator !== 'undefined' ? Math.max(1, navigator.hardwareConcurrency || 1) : 1;

/** How a statistic of an observable is named on the plot: r∞ for the long-time average, max x1 for the largest value. */
export function statLabel(stat: SweepStat, observable: string): string {
  return stat === 'mean' ? `${observable}∞` : `${stat} ${observable}`;
}

/**
 * Runs the page's settings at evenly spaced values of one parameter across a pool of workers and
 * plots a statistic of an observable over the second half of each run against it: the long-time
 * average (with its fluctuation as error bars), the rms, the largest or the smallest value.
 */
export function sweepPanel(lab: Lab, hook: SweepHook): SweepPanel {
  const { model } = lab;
  const varied = model.params.filter((spec) => spec.kind === 'number' || spec.kind === 'integer');
  const status = h('p', { class: 'sweep-status', 'data-testid': 'sweep-status', role: 'status' });
  const error = h('p', { class: 'sweep-error', role: 'alert', 'data-testid': 'sweep-error', hidden: true });
  const progress = h('progress', { 'data-testid': 'sweep-progress', max: 1, value: 0 });
  const start = h('button', { 'data-testid': 'sweep-run', text: strings.sweep.run });
  const summary = h('summary');
  const controlsBox = h('div', { class: 'sweep-controls' });
  const showError = (message: string) => {
    error.textContent = message;
    error.hidden = false;
  };
  const sink = {
    change: (name: string, value: ParamValue) => {
      settings[name] = value;
      error.hidden = true;
      if (name === 'parameter' || name === 'observable' || name === 'stat') layOut();
    },
    reject: showError,
  };

  const parameterSpec = (): ParamSpec => varied.find((spec) => spec.name === settings.parameter) ?? varied[0]!;
  const rangeSpecs = (spec: ParamSpec): ParamSpec[] => {
    const isDefault = spec.name === hook.parameter;
    const range = { unit: spec.unit, kind: spec.kind, min: spec.min, max: spec.max, scale: spec.scale } as const;
    return [
      {
        name: `${spec.name}_min`,
        label: strings.sweep.from(spec.name),
        default: (isDefault ? hook.from : undefined) ?? spec.min ?? 0,
        ...range,
      },
      {
        name: `${spec.name}_max`,
        label: strings.sweep.upTo(spec.name),
        default: (isDefault ? hook.to : undefined) ?? spec.max ?? 1,
        ...range,
      },
    ];
  };
  const fixedSpecs: ParamSpec[] = [
    {
      name: 'parameter',
      label: strings.sweep.vary,
      unit: '',
      kind: 'choice',
      choices: varied.map((spec) => spec.name),
      default: hook.parameter,
    },
    {
      name: 'stat',
      label: strings.sweep.statistic,
      unit: '',
      kind: 'choice',
      choices: SWEEP_STATS,
      default: hook.stat ?? 'mean',
    },
    {
      name: 'observable',
      label: strings.sweep.of,
      unit: '',
      kind: 'choice',
      choices: sweepQuantities(model),
      default: hook.observable,
    },
    {
      name: 'count',
      label: strings.sweep.values,
      unit: '',
      kind: 'integer',
      min: 2,
      max: 200,
      default: hook.count ?? 20,
    },
    {
      name: 't_end',
      label: strings.sweep.runLength,
      unit: 's',
      kind: 'number',
      min: 1,
      max: 10000,
      default: hook.tEnd ?? model.defaults.tEnd,
    },
    { name: 'workers', label: strings.sweep.workers, unit: '', kind: 'integer', min: 1, max: cores, default: cores },
  ];
  const settings: ParamValues = {};
  const chosenStat = () => settings.stat as SweepStat;
  for (const spec of fixedSpecs) settings[spec.name] = spec.default;
  const rangeOf = (spec: ParamSpec) => rangeSpecs(spec).map((range) => (settings[range.name] ??= range.default));

  /** The controls for the chosen parameter's range sit after the choice of parameter. */
  function layOut(): void {
    const specs = [fixedSpecs[0]!, ...rangeSpecs(parameterSpec()), ...fixedSpecs.slice(1)];
    rangeOf(parameterSpec());
    controlsBox.replaceChildren(
      ...specs.map((spec) => new ParamControl(spec, settings[spec.name]!, sink, 'sweep').element),
    );
    summary.textContent = strings.sweep.summary(
      statLabel(chosenStat(), String(settings.observable)),
      parameterSpec().name,
    );
  }
  layOut();

  let result: SweepRun | null = null;
  /** Counts sweeps started, so the plot redraws for a new sweep even at the same progress. */
  let revision = 0;
  let pool: SweepPool | null = null;
  lab.own(() => pool?.cancel());

  const finish = (text: string) => {
    pool?.cancel();
    pool = null;
    start.textContent = strings.sweep.run;
    status.textContent = text;
  };
  lab.listen(start, 'click', () => {
    if (pool) return finish(strings.sweep.cancelled);
    const spec = parameterSpec();
    const [from, to] = rangeOf(spec).map(Number) as [number, number];
    if (!(to > from)) return showError(strings.sweep.emptyRange(spec.name));
    const count = Number(settings.count);
    const tEnd = Number(settings.t_end);
    const workers = Number(settings.workers);
    const observable = String(settings.observable);
    const stat = chosenStat();
    const every = hook.every ?? model.defaults.every;
    const samples = samplesInWindow(tEnd / 2, tEnd, every);
    if (samples < 2) return showError(strings.sweep.tooFewSamples(stat, tEnd, every, samples));
    const params = lab.params;
    const values = sweepValues(spec.kind, from, to, count);
    const jobs: SweepJob[] = values.map((value) => ({
      modelId: model.id,
      params: { ...params, [spec.name]: value },
      solver: lab.solver,
      tEnd,
      from: tEnd / 2,
      every,
      observable,
    }));
    revision++;
    const run: SweepRun = { parameter: spec.name, observable, stat, values, params, outcomes: [] };
    result = run;
    const started = performance.now();
    const running = new SweepPool(workers, browserSweepWorker);
    pool = running;
    start.textContent = strings.sweep.cancel;
    progress.value = 0;
    error.hidden = true;
    status.textContent = strings.sweep.progress(0, count);
    lab.invalidatePlots();
    running
      .run(jobs, ({ done, total, outcomes }) => {
        run.outcomes = outcomes;
        progress.value = done / total;
        status.textContent = strings.sweep.progress(done, total);
        reportTrouble(run);
        lab.invalidatePlots();
      })
      .then(() => {
        if (pool !== running) return;
        const seconds = (performance.now() - started) / 1000;
        finish(strings.sweep.finished(count, tEnd, workers, seconds));
        status.dataset.seconds = String(seconds);
        reportTrouble(run);
      })
      .catch((failure: unknown) => {
        if (pool !== running) return;
        finish('');
        showError(strings.sweep.failed(failure instanceof Error ? failure.message : String(failure)));
      });
  });

  /**
   * A run that failed or halted says which and why, as the outcomes arrive, instead of leaving a
   * gap: the failures first, then the halts (the plot marks both).
   */
  function reportTrouble(run: SweepRun): void {
    const parts = (['failed', 'halted'] as const).flatMap((kind) => {
      const indices = run.outcomes.flatMap((outcome, i) => (outcome?.status === kind ? [i] : []));
      if (indices.length === 0) return [];
      const i = indices[0]!;
      return [
        strings.sweep.trouble(
          indices.length,
          run.values.length,
          kind,
          run.parameter,
          formatNumber(run.values[i]!, 4),
          run.outcomes[i]!.message,
        ),
      ];
    });
    if (parts.length > 0) showError(parts.join(' '));
  }

  const element = h(
    'details',
    { class: 'tools sweep', 'data-testid': 'sweep' },
    summary,
    h('p', {
      class: 'hint',
      text: strings.sweep.hint,
    }),
    controlsBox,
    h('div', { class: 'sweep-actions' }, start, progress, status),
    error,
  );

  /** The statistic the plot shows: the finished sweep's, or the one chosen for the next. */
  const shownLabel = () =>
    result ? statLabel(result.stat, result.observable) : statLabel(chosenStat(), String(settings.observable));
  const axisName = (name: string) => {
    const spec = varied.find((candidate) => candidate.name === name);
    return spec?.unit ? `${name} (${spec.unit})` : name;
  };
  const plot: PlotSpec = {
    kind: 'custom',
    get title() {
      return strings.sweep.title(shownLabel(), result?.parameter ?? parameterSpec().name);
    },
    get xLabel() {
      return axisName(result?.parameter ?? parameterSpec().name);
    },
    get yLabel() {
      return shownLabel();
    },
    id: 'sweep',
    legend: true,
    revision: () =>
      result
        ? `${revision}:${result.outcomes.filter((outcome) => outcome !== undefined).length}`
        : `none:${summary.textContent}`,
    layout: () => {
      const [from, to] = result ? [result.values[0]!, result.values.at(-1)!] : rangeOf(parameterSpec()).map(Number);
      // A run without a value has no point: a dashed line and a ✕ at its value mark it, its message on hover.
      const missing = result ? withoutValue(result) : [];
      return {
        xaxis: { range: [from, to! + (to! - from!) * 0.03] },
        // Before a sweep the plot holds only its hint: no value axis (its span round a placeholder was round-off).
        ...(result ? {} : { yaxis: { range: [0, 1], showticklabels: false } }),
        shapes: missing.map(([value]) => ({
          type: 'line',
          xref: 'x',
          yref: 'paper',
          x0: value,
          x1: value,
          y0: 0,
          y1: 1,
          line: { color: lab.theme.danger, width: 1, dash: 'dot' },
        })),
        annotations: missing.map(([value, outcome]) => ({
          xref: 'x',
          yref: 'paper',
          x: value,
          y: 1,
          yanchor: 'bottom',
          text: '✕',
          showarrow: false,
          font: { color: lab.theme.danger, size: 14 },
          hovertext: `${outcome.status}: ${outcome.message ?? strings.sweep.noSample}`,
        })),
        ...hook.layout?.(result, lab.theme),
      };
    },
    traces: () => {
      if (!result) {
        const [from, to] = rangeOf(parameterSpec()).map(Number) as [number, number];
        return [
          {
            type: 'scatter',
            mode: 'text',
            x: [(from + to) / 2],
            y: [0.5],
            text: [strings.sweep.emptyPlot],
            textfont: { size: 16, color: lab.theme.muted },
            hoverinfo: 'skip',
            showlegend: false,
          },
        ];
      }
      const { stat } = result;
      const finished = arrived(result).filter(([, outcome]) => hasValue(outcome, stat));
      const completed = finished.filter(([, outcome]) => outcome.status === 'completed');
      // A halted run's average covers the samples before it stopped: drawn hollow, apart from the rest.
      const partial = finished.filter(([, outcome]) => outcome.status !== 'completed');
      const accent = lab.theme.accent;
      // The spread is about the mean: error bars belong to the mean alone.
      const points = (shown: readonly (readonly [number, SweepOutcome])[]) => ({
        x: shown.map(([value]) => value),
        y: shown.map(([, outcome]) => outcome[stat]),
        ...(stat === 'mean'
          ? {
              error_y: {
                type: 'data',
                array: shown.map(([, outcome]) => outcome.spread),
                visible: true,
                color: accent,
              },
            }
          : {}),
      });
      return [
        {
          type: 'scatter',
          mode: 'markers',
          name: hook.label?.(result.params) ?? statLabel(stat, result.observable),
          ...points(completed),
          marker: { color: accent, size: 8 },
        },
        ...(partial.length > 0
          ? [
              {
                type: 'scatter',
                mode: 'markers',
                name: strings.sweep.haltedEarly,
                ...points(partial),
                text: partial.map(([, outcome]) => outcome.message ?? ''),
                marker: { color: accent, size: 9, symbol: 'circle-open', line: { width: 2 } },
              },
            ]
          : []),
        ...(hook.traces?.(result, lab.theme) ?? []),
      ];
    },
  };
  return { element, plot };
}

/** The outcomes that have arrived, each with its value of the parameter. */
function arrived(run: SweepRun): (readonly [number, SweepOutcome])[] {
  return run.values
    .map((value, i) => [value, run.outcomes[i]] as const)
    .filter((pair): pair is readonly [number, SweepOutcome] => pair[1] !== undefined);
}

/** Whether the run gives a point: it did not fail, and its window has a sample. */
function hasValue(outcome: SweepOutcome, stat: SweepStat): boolean {
  return outcome.status !== 'failed' && outcome.samples > 0 && Number.isFinite(outcome[stat]);
}

/** The runs that give no point: they failed, or halted before the average had a sample. */
function withoutValue(run: SweepRun): (readonly [number, SweepOutcome])[] {
  return arrived(run).filter(([, outcome]) => !hasValue(outcome, run.stat));
}
