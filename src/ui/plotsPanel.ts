import { timeUnitOf } from '../core/model';
import { afterRunShown, whenIdle } from './deferred';
import { h } from './dom';
import type { Lab } from './lab';
import { type PlotData, PlotPanel, type PlotSpec } from './plots';
import { strings } from './strings';

/** One plot is redrawn at a time, this often, so the plots refresh a few times a second. */
const PLOT_INTERVAL_MS = 120;

export interface PlotsPanel {
  readonly element: HTMLElement;
  /** Resolves once Plotly has loaded: from then on the plots are drawn, the stale ones first; rejects if it cannot load. */
  readonly ready: Promise<void>;
  /** Redraws the plot `id` with the run as it is now (before an image of it is made). */
  readonly drawNow: (id: string) => Promise<void>;
}

/** The grid of plots, redrawn one at a time in idle tasks whenever the run, the parameters or a view's state changed. */
export function plotsPanel(lab: Lab, specs: readonly PlotSpec[]): PlotsPanel {
  const element = h('section', { class: 'plots', 'aria-label': strings.page.plots });
  const plots = new PlotPanel(element, specs, lab.theme, timeUnitOf(lab.model));
  lab.own(() => plots.dispose());
  const data = (): PlotData => ({
    history: lab.history,
    events: lab.events,
    initial: lab.initial,
    state: lab.latest?.state ?? null,
    params: lab.params,
  });

  let dirty = true;
  let lastPlot = 0;
  let scheduled = false;
  // Plotly loads once the reader has seen the run move (see deferred.ts), and not at all for no plot (a slide's canvas).
  const ready =
    specs.length === 0
      ? Promise.resolve()
      : new Promise<void>((resolve, reject) => afterRunShown(lab, () => void plots.load().then(resolve, reject)));
  const invalidate = () => (dirty = true);
  lab.on('frame', (frame) => {
    plots.record(frame.events);
    // The rows the plots draw from, for a browser test to wait on where there is no clock (a table).
    element.dataset.samples = String(lab.history.length);
    invalidate();
  });
  lab.on('restart', () => {
    plots.clearPoints();
    invalidate();
  });
  lab.on('invalidate', invalidate);
  lab.on('tick', (now) => {
    if (dirty && !plots.pending) {
      dirty = false;
      plots.invalidate();
    }
    if (!plots.pending || scheduled || now - lastPlot <= PLOT_INTERVAL_MS) return;
    lastPlot = now;
    scheduled = true;
    // A plot redraw is the page's heaviest work: run it in its own task, when the frame is done.
    whenIdle(() => {
      scheduled = false;
      void plots.drawNext(data());
    });
  });
  return { element, ready, drawNow: (id) => plots.drawNow(id, data()) };
}
