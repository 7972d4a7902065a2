import type { LabState } from '../store/urlState';
import { h } from './dom';
import type { Lab } from './lab';
import type { ModelView } from './modelView';
import { Stage } from './stage';

export interface StagePanel {
  /** The canvas in its frame. */
  readonly stage: HTMLElement;
  /** What goes under the transport: the view's tools and the model's warnings. */
  readonly notices: HTMLElement[];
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
  if (view.pointer) {
    const pointer = view.pointer.bind(view);
    const send = (phase: 'down' | 'move' | 'up', event: PointerEvent) => {
      const rect = canvas.getBoundingClientRect();
      const x = stage.worldX(event.clientX - rect.left);
      const y = stage.worldY(event.clientY - rect.top);
      const used = pointer({ phase, x, y, unitsPerPixel: 1 / stage.pixelsPerUnit });
      canvas.style.cursor = used ? 'crosshair' : 'default';
      return used;
    };
    lab.listen(canvas, 'pointerdown', (event) => {
      const pointerEvent = event as PointerEvent;
      if (send('down', pointerEvent)) canvas.setPointerCapture(pointerEvent.pointerId);
    });
    lab.listen(canvas, 'pointermove', (event) => send('move', event as PointerEvent));
    lab.listen(canvas, 'pointerup', (event) => send('up', event as PointerEvent));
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

  // Redraw when there is something new to show: a frame, or a resized (cleared) canvas.
  let drawnFrame: unknown = null;
  let drawnVersion = -1;
  lab.on('tick', () => {
    const latest = lab.latest;
    if (!latest || (latest === drawnFrame && stage.version === drawnVersion)) return;
    drawnFrame = latest;
    drawnVersion = stage.version;
    view.draw({
      stage,
      t: latest.t,
      state: latest.state,
      observables: latest.observables,
      companion: lab.companion(),
      params: lab.params,
      history: lab.history,
    });
  });
  return {
    stage: frame,
    notices: [tools, warning].filter((element): element is HTMLElement => element !== null),
  };
}
