import type { ParamValues } from '../core/model';
import type { LabState } from '../store/urlState';
import { tidyValue } from './controls';
import { h } from './dom';
import type { Lab } from './lab';
import type { DrawInput, Grab, ModelView } from './modelView';
import { SampleHistory } from './sampleHistory';
import { Stage } from './stage';

export interface StagePanel {
  /** The canvas in its frame. */
  readonly stage: HTMLElement;
  /** What goes under the transport: the view's tools and the model's warnings. */
  readonly notices: HTMLElement[];
}

/** A body being dragged: the values it would start from, and whether the run played before. */
interface Drag {
  readonly grab: Grab;
  readonly pointerId: number;
  readonly resume: boolean;
  values: ParamValues;
  /** What the canvas shows meanwhile: the run's start from those values. */
  preview: DrawInput | null;
}

/** The canvas the view draws on each new frame, the pointer sent to the view, and warnings. */
export function stagePanel(lab: Lab, view: ModelView): StagePanel {
  const { model } = lab;
  const canvas = h('canvas', { 'data-testid': 'stage', 'aria-label': `${model.title} animation` });
  const warning = h('div', { 'data-testid': 'warning', class: 'warning', hidden: true });
  const tools = view.tools?.() ?? null;
  const frame = h('div', { class: 'stage' }, canvas);

  const stage = new Stage(canvas, view.world(lab.params));
  lab.own(() => stage.dispose());

  /** The pointer in world coordinates. */
  const worldPoint = (event: PointerEvent) => {
    const rect = canvas.getBoundingClientRect();
    return { x: stage.worldX(event.clientX - rect.left), y: stage.worldY(event.clientY - rect.top) };
  };
  const pointer = view.pointer?.bind(view) ?? null;
  const sendPointer = (phase: 'down' | 'move' | 'up', event: PointerEvent) => {
    if (!pointer) return false;
    const used = pointer({ phase, ...worldPoint(event), unitsPerPixel: 1 / stage.pixelsPerUnit });
    canvas.style.cursor = used ? 'crosshair' : 'default';
    return used;
  };

  let drag: Drag | null = null;
  /** The state a run from `params` starts in, drawn at t = 0 with no trail. */
  const previewOf = (params: ParamValues): DrawInput | null => {
    if (model.kind !== 'ode') return null;
    const system = model.create(params);
    const state = system.initialState();
    const observables = new Float64Array(model.observableNames.length);
    system.observe(
      0,
      state,
      observables,
      Int32Array.from(system.modes ?? [], (mode) => mode.initial),
    );
    const history = new SampleHistory(lab.history.columns, 1);
    return { stage, t: 0, state, observables, companion: null, params, history };
  };
  /** The grabbed body's new values, in range, kept only if the model accepts them with the others. */
  const dragTo = (current: Drag, event: PointerEvent) => {
    const { x, y } = worldPoint(event);
    const values: ParamValues = { ...current.values };
    for (const [name, value] of Object.entries(current.grab.move(x, y))) {
      const spec = model.params.find((candidate) => candidate.name === name);
      if (spec && typeof value === 'number' && Number.isFinite(value)) values[name] = tidyValue(spec, value);
    }
    const params = { ...lab.params, ...values };
    if (model.checkParams?.(params)) return;
    current.values = values;
    current.preview = previewOf(params);
  };
  const endDrag = (commit: boolean) => {
    const ended = drag;
    if (!ended) return;
    drag = null;
    if (canvas.hasPointerCapture(ended.pointerId)) canvas.releasePointerCapture(ended.pointerId);
    if (commit && Object.keys(ended.values).length > 0) lab.setParams(ended.values);
    if (ended.resume) lab.setPlaying(true);
    drawnFrame = null;
  };

  if (view.grab || pointer) {
    // The page must not scroll or zoom under a finger that drags a body or paints.
    canvas.style.touchAction = 'none';
    lab.listen(canvas, 'pointerdown', (event) => {
      const pointerEvent = event as PointerEvent;
      const latest = lab.latest;
      const grab =
        latest && view.grab
          ? view.grab({
              ...worldPoint(pointerEvent),
              unitsPerPixel: 1 / stage.pixelsPerUnit,
              state: latest.state,
              params: lab.params,
            })
          : null;
      if (grab) {
        pointerEvent.preventDefault();
        drag = { grab, pointerId: pointerEvent.pointerId, resume: lab.playing, values: {}, preview: null };
        lab.setPlaying(false);
        canvas.setPointerCapture(pointerEvent.pointerId);
        canvas.style.cursor = 'grabbing';
        return;
      }
      if (sendPointer('down', pointerEvent)) canvas.setPointerCapture(pointerEvent.pointerId);
    });
    lab.listen(canvas, 'pointermove', (event) => {
      const pointerEvent = event as PointerEvent;
      if (drag) {
        if (pointerEvent.pointerId === drag.pointerId) dragTo(drag, pointerEvent);
        return;
      }
      if (sendPointer('move', pointerEvent)) return;
      if (view.grab && lab.latest) {
        const over = view.grab({
          ...worldPoint(pointerEvent),
          unitsPerPixel: 1 / stage.pixelsPerUnit,
          state: lab.latest.state,
          params: lab.params,
        });
        canvas.style.cursor = over ? 'grab' : 'default';
      }
    });
    lab.listen(canvas, 'pointerup', (event) => {
      const pointerEvent = event as PointerEvent;
      if (drag) {
        if (pointerEvent.pointerId === drag.pointerId) {
          dragTo(drag, pointerEvent);
          endDrag(true);
          canvas.style.cursor = 'grab';
        }
        return;
      }
      sendPointer('up', pointerEvent);
    });
    // The browser took the pointer (a system gesture, a lost capture): the drag is dropped, not applied.
    lab.listen(canvas, 'pointercancel', () => endDrag(false));
  }

  const showWarnings = (state: LabState) => {
    const warnings = model.warnings?.(state.params, state.solver) ?? [];
    warning.replaceChildren(...warnings.map((text) => h('p', { text })));
    warning.hidden = warnings.length === 0;
  };
  // Shown at once, not when the run starts (after the plots exist): a warning is about the settings.
  showWarnings(lab.store.get());
  lab.on('restart', (state) => {
    stage.setWorld(view.world(state.params));
    showWarnings(state);
  });

  // Redraw when there is something new to show: a frame, a dragged body, or a resized (cleared) canvas.
  let drawnFrame: unknown = null;
  let drawnVersion = -1;
  // Something drawn changed outside the run (a new theme): the paused canvas redraws too.
  lab.on('invalidate', () => (drawnFrame = null));
  lab.on('tick', () => {
    const shown = drag?.preview ?? lab.latest;
    if (!shown || (shown === drawnFrame && stage.version === drawnVersion)) return;
    drawnFrame = shown;
    drawnVersion = stage.version;
    if (drag?.preview) view.draw(drag.preview);
    else {
      const latest = lab.latest!;
      view.draw({
        stage,
        t: latest.t,
        state: latest.state,
        observables: latest.observables,
        companion: lab.companion(),
        params: lab.params,
        history: lab.history,
      });
    }
  });
  return {
    stage: frame,
    notices: [tools, warning].filter((element): element is HTMLElement => element !== null),
  };
}
