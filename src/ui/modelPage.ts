import katex from 'katex';
import type { Interaction, ParamGroup, ParamValue, ParamValues, SolverSettings } from '../core/model';
import { applyPreset, sameParams } from '../core/params';
import { solverSpecs } from '../core/solverSettings';
import type { Frame } from '../engine/protocol';
import type { EventRecord } from '../core/model';
import { SimClient } from '../engine/simClient';
import type { ModelEntry } from '../models/registry';
import { Store } from '../store/store';
import { type LabState, toQuery } from '../store/urlState';
import { ParamControl } from './controls';
import { formatNumber, h } from './dom';
import { PlotPanel } from './plots';
import { SampleHistory } from './sampleHistory';
import { Stage } from './stage';

/** Wall time the worker may spend on one frame; the rest of the 16.7 ms frame is the page's. */
const FRAME_BUDGET_MS = 10;
/** One plot is redrawn at a time, this often, so the plots refresh a few times a second. */
const PLOT_INTERVAL_MS = 120;
const HISTORY_ROWS = 20000;
const READOUT_INTERVAL_MS = 100;
const MAX_EVENTS = 50000;
/** Simulated seconds per second; Infinity runs as fast as the worker can. */
const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 5000, Number.POSITIVE_INFINITY];

/** Runs `work` in a task of its own once the browser is idle (Safari has no requestIdleCallback). */
function whenIdle(work: () => void): void {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(work, { timeout: 250 });
  else setTimeout(work, 0);
}

export interface ModelPageOptions {
  readonly entry: ModelEntry;
  readonly state: LabState;
  readonly errors: readonly string[];
  readonly embed: boolean;
}

/** A model's page: canvas, transport, controls, plots and equations, driven by the worker. */
export async function mountModelPage(root: HTMLElement, options: ModelPageOptions): Promise<void> {
  const { model } = options.entry;
  const view = await options.entry.loadView();
  const store = new Store<LabState>(options.state);
  const analysisOf = () => model.analysis?.(store.get().params) ?? {};

  // --- layout -------------------------------------------------------------------------------
  const alert = h('div', { role: 'alert', 'data-testid': 'error', class: 'alert', hidden: true });
  const alertText = h('div', { class: 'messages' });
  const dismiss = h('button', { class: 'dismiss', 'aria-label': 'Dismiss message', text: '×' });
  alert.append(alertText, dismiss);
  dismiss.addEventListener('click', () => (alert.hidden = true));
  const showErrors = (messages: readonly string[]) => {
    alertText.replaceChildren(...messages.map((message) => h('p', { text: message })));
    alert.hidden = messages.length === 0;
  };
  const showError = (message: string) => showErrors([message]);

  const canvas = h('canvas', { 'data-testid': 'stage', 'aria-label': `${model.title} animation` });
  const playButton = h('button', { 'data-testid': 'play', class: 'primary', 'aria-pressed': 'false', title: 'Play or pause (space)' });
  const stepButton = h('button', { 'data-testid': 'step', text: 'Step ▸', title: 'Advance one frame (→)' });
  const resetButton = h('button', { 'data-testid': 'reset', text: 'Reset', title: 'Start again from t = 0 (r)' });
  const speedSelect = h('select', { 'data-testid': 'speed', 'aria-label': 'Speed (simulated seconds per second)' });
  const simTime = h('output', { 'data-testid': 'sim-time', text: '0.000' });
  const clockStatus = h('span', { 'data-testid': 'clock-status', class: 'clock' });
  const status = h('div', { 'data-testid': 'status', role: 'status', class: 'status' });
  const warning = h('div', { 'data-testid': 'warning', class: 'warning', hidden: true });
  const toolContext = {
    interact: (action: Interaction) => {
      client.interact(action);
      // Paused, nothing asks for frames: ask for one at the same time to show the paint.
      if (!store.get().playing && latest) client.requestFrame(latest.t, FRAME_BUDGET_MS);
    },
    invalidatePlots: () => (plotsDirty = true),
    params: () => store.get().params,
    solver: () => store.get().solver,
  };
  const tools = view.tools?.(toolContext) ?? null;
  const transport = h(
    'div',
    { class: 'transport' },
    playButton,
    stepButton,
    resetButton,
    h('label', { class: 'speed' }, 'Speed ', speedSelect),
    h('span', { class: 'time' }, 't = ', simTime, ' s'),
    clockStatus,
  );

  const presetSelect = h('select', { 'data-testid': 'preset', 'aria-label': 'Preset' }, h('option', { value: '', text: 'Choose a preset…' }));
  for (const preset of model.presets) presetSelect.append(h('option', { value: preset.name, text: preset.label }));

  const sink = {
    change: (name: string, value: ParamValue) => setParam(name, value),
    reject: (message: string) => showError(message),
  };
  const controls = new Map<string, ParamControl>();
  const groupTitles: Record<ParamGroup, string> = { physical: 'Parameters', initial: 'Initial conditions', numerics: 'Numerics', boundary: 'Boundaries' };
  const groups = new Map<ParamGroup, HTMLFieldSetElement>();
  for (const spec of model.params) {
    const control = new ParamControl(spec, store.get().params[spec.name] ?? spec.default, sink);
    controls.set(spec.name, control);
    const group = spec.group ?? 'physical';
    if (!groups.has(group)) groups.set(group, h('fieldset', { class: 'group' }, h('legend', { text: groupTitles[group] })));
    groups.get(group)!.append(control.element);
  }
  const showRelevant = (params: ParamValues) => {
    for (const spec of model.params) controls.get(spec.name)!.element.hidden = spec.relevantWhen ? !spec.relevantWhen(params) : false;
  };

  const solverSink = {
    change: (name: string, value: ParamValue) => setSolver({ ...store.get().solver!, [name]: value } as SolverSettings),
    reject: (message: string) => showError(message),
  };
  const initialSolver = store.get().solver;
  const solverControls = initialSolver
    ? solverSpecs.map((spec) => [spec.name, new ParamControl(spec, initialSolver[spec.name as keyof SolverSettings], solverSink, 'solver')] as const)
    : [];
  const solverGroup = initialSolver ? h('fieldset', { class: 'group solver' }, h('legend', { text: 'Solver' }), ...solverControls.map(([, control]) => control.element)) : null;
  const driftList = h('dl', { class: 'drift', 'data-testid': 'drift' });
  const observableList = h('dl', { class: 'drift', 'data-testid': 'observables' });
  const statsLine = h('p', { class: 'stats', 'data-testid': 'stats' });

  const plotsSection = h('section', { class: 'plots', 'aria-label': 'Plots' });
  const plots = new PlotPanel(plotsSection, view.plots);
  const equations = h('div', { class: 'equations' });
  for (const tex of view.equations) equations.insertAdjacentHTML('beforeend', katex.renderToString(tex, { displayMode: true, throwOnError: false }));
  const notes = h('div', { class: 'notes', 'data-testid': 'notes' });

  root.replaceChildren(
    h(
      'header',
      { class: 'topbar' },
      h('a', { href: './', class: 'brand', text: 'SimLab' }),
      h('span', { class: 'crumb', text: `Chapter ${model.chapter} · ${model.chapterTitle}` }),
      h('h1', { text: model.title }),
      h('a', { class: 'share', href: '#', 'data-testid': 'share', text: 'Link to this run' }),
    ),
    alert,
    h(
      'main',
      { class: 'model-page' },
      h('section', { class: 'stage-panel' }, h('div', { class: 'stage' }, canvas), transport, tools, warning, status),
      h(
        'aside',
        { class: 'controls', 'aria-label': 'Controls' },
        h('label', { class: 'preset' }, 'Preset ', presetSelect),
        ...groups.values(),
        solverGroup,
        h('section', { class: 'readouts' }, h('h2', { text: 'Now' }), observableList, model.invariants.length > 0 ? h('h2', { text: 'Invariants' }) : null, driftList, statsLine),
      ),
      plotsSection,
      h('section', { class: 'explain' }, h('h2', { text: 'Equations' }), equations, notes),
    ),
  );
  if (options.embed) document.body.classList.add('embed');
  showErrors(options.errors);

  const stage = new Stage(canvas, view.world(store.get().params));
  if (view.pointer) {
    const send = (phase: 'down' | 'move' | 'up', event: PointerEvent) => {
      const rect = canvas.getBoundingClientRect();
      const x = stage.worldX(event.clientX - rect.left);
      const y = stage.worldY(event.clientY - rect.top);
      const used = view.pointer!({ phase, x, y, unitsPerPixel: 1 / stage.pixelsPerUnit }, toolContext);
      canvas.style.cursor = used ? 'crosshair' : 'default';
      return used;
    };
    canvas.addEventListener('pointerdown', (event) => {
      if (send('down', event)) canvas.setPointerCapture(event.pointerId);
    });
    canvas.addEventListener('pointermove', (event) => send('move', event));
    canvas.addEventListener('pointerup', (event) => send('up', event));
  }

  // --- simulation -----------------------------------------------------------------------------
  let history = new SampleHistory(model.stateNames, 1);
  let companionStart = 0;
  let events: EventRecord[] = [];
  let initial = new Map<string, number>();
  let latest: Frame | null = null;
  let clock = 0;
  let plotsDirty = true;
  let readoutsDirty = true;
  let companion: Float64Array | null = null;
  /** Simulated time that frames actually advanced in the current pace window. */
  let pacedSim = 0;

  const client = new SimClient({
    loaded(columns, companions) {
      const companionColumns = companions.flatMap((companion) => companion.columns);
      history = new SampleHistory([...columns, ...companionColumns], HISTORY_ROWS);
      companionStart = columns.length;
      companion = companionColumns.length > 0 ? new Float64Array(companionColumns.length) : null;
    },
    frame(frame) {
      if (initial.size === 0 && frame.samples.length > 0)
        history.columns.forEach((name, i) => initial.set(name, frame.samples[i]!));
      if (latest) pacedSim += Math.max(0, frame.t - latest.t);
      latest = frame;
      history.push(frame.samples, frame.sampleWidth);
      if (frame.events.length > 0) {
        events.push(...frame.events);
        if (events.length > MAX_EVENTS) events = events.slice(-MAX_EVENTS);
      }
      // The clock slows rather than the physics degrading: a frame cut short by its budget sets it back.
      if (frame.cutShort) clock = frame.t;
      if (frame.status !== 'running') {
        setPlaying(false);
        status.textContent = `Paused: ${frame.message ?? frame.status}`;
        status.classList.add('warn');
      }
      readoutsDirty = true;
      plotsDirty = true;
    },
    error(message) {
      setPlaying(false);
      showError(message);
    },
  });

  const restart = () => {
    const state = store.get();
    initial = new Map();
    events = [];
    latest = null;
    clock = 0;
    simTime.textContent = (0).toFixed(3);
    status.textContent = '';
    status.classList.remove('warn');
    stage.setWorld(view.world(state.params));
    notes.innerHTML = view.notes ? view.notes(state.params, analysisOf()) : '';
    const warnings = model.warnings?.(state.params, state.solver) ?? [];
    warning.replaceChildren(...warnings.map((text) => h('p', { text })));
    warning.hidden = warnings.length === 0;
    client.load(model.id, state.params, state.solver, model.displayEvery?.(state.params) ?? model.defaults.every);
    client.requestFrame(0, FRAME_BUDGET_MS);
    plotsDirty = true;
  };

  const setParam = (name: string, value: ParamValue) => {
    const params = { ...store.get().params, [name]: value };
    const conflict = model.checkParams?.(params);
    if (conflict) {
      controls.get(name)?.show(store.get().params[name]!);
      showError(conflict);
      return;
    }
    alert.hidden = true;
    presetSelect.value = '';
    store.set({ params });
    restart();
  };
  const setSolver = (solver: SolverSettings) => {
    alert.hidden = true;
    store.set({ solver });
    restart();
  };
  const setPlaying = (playing: boolean) => {
    if (playing && latest && latest.status !== 'running') return;
    store.set({ playing });
  };

  presetSelect.addEventListener('change', () => {
    const preset = model.presets.find((p) => p.name === presetSelect.value);
    if (!preset) return;
    const params = applyPreset(model.params, preset);
    for (const [name, control] of controls) control.show(params[name]!);
    alert.hidden = true;
    store.set({ params });
    restart();
  });

  const speedValue = (speed: number) => (speed === Number.POSITIVE_INFINITY ? 'max' : String(speed));
  for (const value of [...new Set([...SPEEDS, store.get().speed])].sort((a, b) => a - b))
    speedSelect.append(h('option', { value: speedValue(value), text: value === Number.POSITIVE_INFINITY ? 'max' : `${value}×` }));
  speedSelect.value = speedValue(store.get().speed);
  speedSelect.addEventListener('change', () => store.set({ speed: speedSelect.value === 'max' ? Number.POSITIVE_INFINITY : Number(speedSelect.value) }));

  const step = () => {
    setPlaying(false);
    if (!latest || latest.status !== 'running') return;
    const speed = store.get().speed;
    clock = latest.t + (Number.isFinite(speed) ? speed / 60 : model.defaults.every);
    client.requestFrame(clock, FRAME_BUDGET_MS);
  };
  const reset = () => {
    for (const [name, control] of controls) control.show(store.get().params[name]!);
    restart();
  };
  playButton.addEventListener('click', () => setPlaying(!store.get().playing));
  stepButton.addEventListener('click', step);
  resetButton.addEventListener('click', reset);
  document.addEventListener('keydown', (event) => {
    const target = event.target as HTMLElement | null;
    if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA')) return;
    if (event.key === ' ') {
      event.preventDefault();
      setPlaying(!store.get().playing);
    } else if (event.key === 'ArrowRight') {
      event.preventDefault();
      step();
    } else if (event.key === 'r' || event.key === 'R') {
      if (event.ctrlKey || event.metaKey) return;
      reset();
    }
  });

  const share = root.querySelector<HTMLAnchorElement>('[data-testid="share"]')!;
  const renderStore = (state: LabState, previous?: LabState) => {
    playButton.textContent = state.playing ? '❚❚ Pause' : '▶ Play';
    playButton.setAttribute('aria-pressed', String(state.playing));
    const query = toQuery(state, model, options.embed ? { embed: '1' } : {});
    window.history.replaceState(null, '', query);
    share.href = query;
    if (previous && !sameParams(previous.params, state.params)) plotsDirty = true;
    for (const [name, control] of solverControls) if (name === 'dt') control.element.classList.toggle('inactive', state.solver?.method !== 'rk4');
    showRelevant(state.params);
  };
  store.subscribe(renderStore);
  renderStore(store.get());

  // Readouts are built once and then only their text changes, a few times a second: DOM writes
  // every frame would force a layout of the whole page each time Plotly measures it.
  const observableCells = model.observableNames.map((name) => {
    const cell = h('dd', { 'data-testid': `observable-${name}` });
    observableList.append(h('dt', { text: name }), cell);
    return cell;
  });
  const driftCells = model.invariants.map((invariant) => {
    const value = h('span');
    const note = h('small');
    const cell = h('dd', { 'data-testid': `drift-${invariant.observable}` }, value, note);
    driftList.append(h('dt', { text: `Δ${invariant.observable}/|${invariant.observable}₀|` }), cell);
    return { cell, value, note };
  });
  const setText = (element: HTMLElement, text: string) => {
    if (element.textContent !== text) element.textContent = text;
  };
  function updateReadouts(frame: Frame): void {
    setText(simTime, frame.t.toFixed(3));
    observableCells.forEach((cell, i) => setText(cell, formatNumber(frame.observables[i]!, 5)));
    frame.drift.forEach((entry, i) => {
      const cells = driftCells[i];
      if (!cells) return;
      setText(cells.value, formatNumber(entry.current, 3));
      setText(cells.note, entry.conserved ? ` (max ${formatNumber(entry.largest, 2)})` : ' (not conserved here)');
      cells.cell.classList.toggle('muted', !entry.conserved);
    });
    setText(
      statsLine,
      Object.entries(frame.stats)
        .map(([name, value]) => `${value} ${name}`)
        .join(' · '),
    );
  }

  // --- frame loop ---------------------------------------------------------------------------------
  let lastTick = performance.now();
  let lastPlot = 0;
  let drawnFrame: Frame | null = null;
  let drawnVersion = -1;
  let plotScheduled = false;
  let lastReadout = 0;
  let paceWindowStart = performance.now();
  const tick = (now: number) => {
    const elapsed = Math.min(0.1, (now - lastTick) / 1000);
    lastTick = now;
    const state = store.get();
    const running = state.playing && latest !== null && latest.status === 'running';
    if (running) {
      clock += state.speed * elapsed;
      client.requestFrame(clock, FRAME_BUDGET_MS);
    }
    if (now - paceWindowStart > 1000) {
      const pace = pacedSim / (state.speed * ((now - paceWindowStart) / 1000));
      clockStatus.textContent = running && Number.isFinite(state.speed) && pace < 0.9 ? `slowed: the physics keeps up with ${Math.round(100 * pace)}% of the chosen speed` : '';
      paceWindowStart = now;
      pacedSim = 0;
    }
    // Redraw when there is something new to show: a frame, or a resized (cleared) canvas.
    if (latest && (latest !== drawnFrame || stage.version !== drawnVersion)) {
      drawnFrame = latest;
      drawnVersion = stage.version;
      if (companion && history.length > 0) for (let i = 0; i < companion.length; i++) companion[i] = history.at(history.length - 1, companionStart + i);
      view.draw({ stage, t: latest.t, state: latest.state, observables: latest.observables, companion, params: state.params, history });
    }
    if (readoutsDirty && latest && (now - lastReadout > READOUT_INTERVAL_MS || latest.status !== 'running' || !state.playing)) {
      lastReadout = now;
      readoutsDirty = false;
      updateReadouts(latest);
    }
    if (plotsDirty && !plots.pending) {
      plotsDirty = false;
      plots.invalidate();
    }
    if (plots.pending && !plotScheduled && now - lastPlot > PLOT_INTERVAL_MS) {
      lastPlot = now;
      plotScheduled = true;
      // A plot redraw is the page's heaviest work: run it in its own task, when the frame is done.
      whenIdle(() => {
        plotScheduled = false;
        void plots.drawNext({ history, events, initial, state: latest?.state ?? null, params: store.get().params });
      });
    }
    requestAnimationFrame(tick);
  };

  // Start once Plotly is parsed, so that its one long task falls before the run, not during it.
  await plots
    .createAll({ history, events, initial, state: null, params: store.get().params })
    .catch(() => showError('the plots could not load; the simulation runs without them'));
  restart();
  requestAnimationFrame(tick);
}
