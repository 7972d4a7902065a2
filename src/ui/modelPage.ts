import { specsFor } from '../core/params';
import type { ModelEntry } from '../models/registry';
import type { LabState } from '../store/urlState';
import { alertPanel } from './alertPanel';
import { codePanel } from './codePanel';
import { controlsPanel } from './controlsPanel';
import { h } from './dom';
import { copyEmbedButton } from './embedCode';
import { explainPanel } from './explainPanel';
import { exportPanel } from './exportPanel';
import { bindKeys } from './keys';
import { Lab } from './lab';
import type { ViewContext, ViewFactory } from './modelView';
import { closedFormPlots } from './plots';
import { plotsPanel } from './plotsPanel';
import { readoutsPanel } from './readouts';
import { resetAllButton } from './resetAll';
import { slideApi } from './slideApi';
import { solverPanel } from './solverPanel';
import { stagePanel } from './stagePanel';
import { startTime } from './startTime';
import { strings } from './strings';
import { sweepPanel } from './sweepPanel';
import { fullscreenButton, type Presentation, presentButton, themeButton } from './presentation';
import { applyShowParts, parseShowParts } from './showParts';
import { transportPanel } from './transport';
import { syncUrl } from './urlSync';

export interface ModelPageOptions {
  readonly entry: ModelEntry;
  readonly state: LabState;
  readonly errors: readonly string[];
  readonly embed: boolean;
  /** The link's `show=` (null: not given): which parts of the page show (see showParts.ts). */
  readonly show: string | null;
  /** The page's theme and presentation mode. */
  readonly presentation: Presentation;
}

export interface ModelPage {
  /** The page's lab: its `dispose()` ends it all. */
  readonly lab: Lab;
  /** Settles once Plotly has loaded (or could not), after the run has been seen moving. */
  readonly plotsLoaded: Promise<void>;
}

/**
 * A model's page: one lab, and the panels that show and drive it (stage, transport, controls,
 * readouts, plots, equations), laid out by the stylesheet.
 */
export async function mountModelPage(root: HTMLElement, options: ModelPageOptions): Promise<ModelPage> {
  const { entry, presentation } = options;
  const { theme } = presentation;
  const { model } = entry;
  // The lab first: its worker starts (fetches, compiles, sets up) while the view's code loads.
  const lab = new Lab(entry, options.state, theme, {
    ...(options.embed ? { embed: '1' } : {}),
    ...(options.show !== null ? { show: options.show } : {}),
    ...presentation.linkKeys,
  });
  let createView: ViewFactory;
  try {
    createView = await entry.loadView();
  } catch (error) {
    lab.dispose();
    throw error;
  }
  const context: ViewContext = {
    theme,
    params: () => lab.params,
    solver: () => lab.solver,
    interact: (action) => lab.interact(action),
    invalidatePlots: () => lab.invalidatePlots(),
    onDispose: (teardown) => lab.own(teardown),
  };
  const view = createView(context);

  const alert = alertPanel(lab);
  const { stage, notices } = stagePanel(lab, view);
  const viewPlots = [...view.plots, ...closedFormPlots(model)];
  const { selection, errors: partErrors } = parseShowParts(options.show, options.embed, {
    model: model.id,
    params: specsFor(model, lab.params).map((spec) => spec.name),
    plots: viewPlots.map((spec) => spec.id),
    sweep: view.sweep !== undefined,
    solver: model.kind === 'ode',
    timed: model.kind !== 'table',
  });
  const sweep = view.sweep && selection.sweep ? sweepPanel(lab, view.sweep) : null;
  const plots = plotsPanel(lab, [
    ...viewPlots.filter((spec) => selection.plots.has(spec.id)),
    ...(sweep ? [sweep.plot] : []),
  ]);
  const share = h('a', { class: 'share', href: '#', 'data-testid': 'share', text: strings.shareLink });
  // The page's own buttons (share, export, present, fullscreen, theme), each part adding its own.
  const actions = h('div', { class: 'page-actions', role: 'toolbar', 'aria-label': strings.page.toolbar }, share);
  actions.append(exportPanel(lab, plots.drawNow));
  actions.append(copyEmbedButton(lab));
  const own = (teardown: () => void) => lab.own(teardown);
  // A new theme or mode: the plots and the canvas redraw in it.
  own(presentation.onChange(() => lab.invalidatePlots()));

  const transport = transportPanel(lab);
  const [presets, ...groups] = controlsPanel(
    lab,
    view,
    (name) => selection.allControls || selection.controls.has(name),
  );
  const solver = solverPanel(lab);
  const readouts = readoutsPanel(lab);
  const controls = h(
    'aside',
    { class: 'controls', 'aria-label': strings.page.controls },
    resetAllButton(lab),
    presets,
    ...groups,
    solver,
    readouts,
  );
  const explain = explainPanel(lab, view);
  const page = h(
    'main',
    { class: 'model-page' },
    h('section', { class: 'stage-panel' }, stage, transport, ...notices, sweep?.element),
    controls,
    plots.element,
    explain,
  );
  applyShowParts(
    { page, stage: [stage, ...notices], transport, controls, presets: presets!, solver, readouts, explain },
    selection,
  );
  actions.append(
    presentButton(presentation, own),
    fullscreenButton(page, own, (message) => lab.report([message])),
    themeButton(presentation, own),
  );
  root.replaceChildren(
    h(
      'header',
      { class: 'topbar' },
      h('a', { href: './', class: 'brand', text: strings.brand }),
      h('span', { class: 'crumb', text: strings.page.crumb(model.chapter, model.chapterTitle) }),
      h('h1', { text: model.title }),
      actions,
    ),
    alert,
    // A landmark of its own, so that a screen reader's list of regions holds all of the page.
    h('aside', {
      class: 'try-this page-try',
      'data-testid': 'try-this',
      'aria-label': strings.presentation.tryThis,
      text: model.tryThis,
      hidden: !model.tryThis,
    }),
    page,
  );
  // The code tab sits with the equations it prints.
  explain.append(codePanel(lab));
  document.body.classList.toggle('embed', options.embed);
  lab.own(() => document.body.classList.remove('embed'));
  lab.report([...options.errors, ...partErrors]);
  // Slides: the deck API (origin= stays in the link, so before syncUrl) and the start time t=, after the page's messages.
  const query = new URLSearchParams(window.location.search);
  slideApi(lab, query);
  startTime(lab, query);
  syncUrl(lab, share);
  bindKeys(lab);

  // The run and the canvas start at once; each plot joins once Plotly has loaded, one per idle task.
  lab.start();
  const plotsLoaded = plots.ready.catch(() => lab.report([strings.plotsUnavailable]));
  return { lab, plotsLoaded };
}
