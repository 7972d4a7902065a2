import type { ParamValues } from '../core/model';
import type { LabState } from '../store/urlState';
import { tidyValue } from './controls';
import { formatNumber, h } from './dom';
import { keysHelp } from './keys';
import type { Lab } from './lab';
import type { DrawInput, Grab, ModelView } from './modelView';
import { firstFrame } from './firstFrame';
import { Stage, type WorldRect } from './stage';
import { stageDescription } from './stageDescription';
import { strings } from './strings';
import { canvasLine } from './theme';

export interface StagePanel {
  /** The canvas in its frame. */
  readonly stage: HTMLElement;
  /** What goes under the transport: the view's tools, the model's warnings and the list of keys. */
  readonly notices: HTMLElement[];
}

/** The pointer id of a body held from the keyboard: no real pointer has a negative one. */
const KEYBOARD = -1;
/** One arrow key press moves the keyboard's pointer by this share of the world's smaller side. */
const KEY_STEP = 1 / 50;
/** With Shift held, a press moves a tenth as far. */
const FINE_STEP = 0.1;
/** The ring drawn where the keyboard points, in CSS pixels. */
const MARK_RADIUS = 16;
/** Arrow keys as world directions (y up). */
const ARROWS: Readonly<Record<string, readonly [number, number]>> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};

/** Where the keyboard points on the stage, in world coordinates, and which body it holds. */
interface KeyboardPoint {
  x: number;
  y: number;
  handle: number;
  label: string;
}

/** A body being dragged: the values it would start from, and whether the run played before. */
interface Drag {
  grab: Grab;
  readonly pointerId: number;
  readonly resume: boolean;
  values: ParamValues;
  /** What the canvas shows meanwhile: the run's start from those values. */
  preview: DrawInput | null;
  /** Held from the keyboard: where its pointer is. */
  keyboard: KeyboardPoint | null;
}

/** Visitors who ask their system for reduced motion find the run paused, whatever the link says. */
function prefersReducedMotion(): boolean {
  return window.matchMedia('(prefers-reduced-motion: reduce)').matches;
}

/**
 * The canvas the view draws on each new frame, the pointer and the keyboard sent to the view (a
 * body to drag, a brush), a description of the stage for screen readers, warnings, and the keys.
 */
export function stagePanel(lab: Lab, view: ModelView): StagePanel {
  const { model, theme } = lab;
  const description = stageDescription(lab, view);
  const keysHint = h('p', { id: `${model.id}-stage-keys`, class: 'visually-hidden' });
  const canvas = h('canvas', {
    'data-testid': 'stage',
    'aria-label': strings.access.stageName(model.title),
    'aria-describedby': description.element.id,
  });
  const warning = h('div', { 'data-testid': 'warning', class: 'warning', hidden: true });
  const motionNote = h('p', { class: 'motion-note', 'data-testid': 'motion-note', hidden: true });
  const tools = view.tools?.() ?? null;
  // An embed hides the top bar and its heading: this one stays for screen readers (see style.css).
  const embedTitle = h('h1', { class: 'embed-title', text: model.title });
  const frame = h('div', { class: 'stage' }, embedTitle, canvas, description.element, keysHint);

  let world: WorldRect = view.world(lab.params);
  const stage = new Stage(canvas, world);
  lab.own(() => stage.dispose());

  /** The pointer in world coordinates. */
  const worldPoint = (event: PointerEvent) => {
    const rect = canvas.getBoundingClientRect();
    return { x: stage.worldX(event.clientX - rect.left), y: stage.worldY(event.clientY - rect.top) };
  };
  const pointer = view.pointer?.bind(view) ?? null;
  const sendPointer = (phase: 'down' | 'move' | 'up', at: { x: number; y: number }) => {
    if (!pointer) return false;
    const used = pointer({ phase, ...at, unitsPerPixel: 1 / stage.pixelsPerUnit });
    canvas.style.cursor = used ? 'crosshair' : 'default';
    return used;
  };

  let drag: Drag | null = null;
  /** The state a run from `params` starts in, drawn at t = 0 with no trail. */
  const previewOf = (params: ParamValues): DrawInput | null =>
    model.kind === 'ode' ? firstFrame(model, stage, params, lab.history.columns) : null;
  /** The state on screen (a held body's start, or the run's latest) and the parameters it is drawn with. */
  const shown = () => ({
    state: drag?.preview?.state ?? lab.latest?.state ?? null,
    params: { ...lab.params, ...drag?.values },
  });
  /** A body is taken hold of at a world point: the run pauses until it is let go. */
  const startDrag = (grab: Grab, pointerId: number, keyboard: KeyboardPoint | null) => {
    drag = { grab, pointerId, resume: lab.playing, values: {}, preview: null, keyboard };
    lab.setPlaying(false);
  };
  /** The grabbed body's new values, in range, kept only if the model accepts them with the others. */
  const dragTo = (current: Drag, x: number, y: number) => {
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
    if (ended.keyboard) description.announce(commit ? null : strings.access.putBack);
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
      if (drag?.keyboard) endDrag(false);
      releaseCursor();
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
        startDrag(grab, pointerEvent.pointerId, null);
        canvas.setPointerCapture(pointerEvent.pointerId);
        canvas.style.cursor = 'grabbing';
        return;
      }
      if (sendPointer('down', worldPoint(pointerEvent))) canvas.setPointerCapture(pointerEvent.pointerId);
    });
    lab.listen(canvas, 'pointermove', (event) => {
      const pointerEvent = event as PointerEvent;
      if (drag) {
        if (pointerEvent.pointerId === drag.pointerId) {
          const { x, y } = worldPoint(pointerEvent);
          dragTo(drag, x, y);
        }
        return;
      }
      // The keyboard's cursor holds the view's press: a mouse passing over must not paint or pull.
      if (cursorPressed) return;
      if (sendPointer('move', worldPoint(pointerEvent))) return;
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
          const { x, y } = worldPoint(pointerEvent);
          dragTo(drag, x, y);
          endDrag(true);
          canvas.style.cursor = 'grab';
        }
        return;
      }
      if (!cursorPressed) sendPointer('up', worldPoint(pointerEvent));
    });
    // The browser took the pointer (a system gesture, a lost capture): the drag is dropped, not applied.
    lab.listen(canvas, 'pointercancel', () => endDrag(false));
  }

  // The keyboard does what the pointer does: it holds a body at its handle and moves it by steps,
  // or moves a cursor, presses there and drags. The canvas then takes the focus, and the keys while it has it.
  const handles = view.handles?.bind(view) ?? null;
  const keyboardMode = view.grab && handles ? 'grab' : pointer ? 'cursor' : null;
  /** The cursor of a view that takes clicks (the heat plate's brush), in world coordinates. */
  const cursor = { x: 0, y: 0 };
  const centreCursor = () => {
    cursor.x = (world.xMin + world.xMax) / 2;
    cursor.y = (world.yMin + world.yMax) / 2;
  };
  centreCursor();
  /** The cursor is pressed on the stage, from Space or Enter until the next (or Escape, or the focus leaving). */
  let cursorPressed = false;
  const releaseCursor = () => {
    if (!cursorPressed) return;
    cursorPressed = false;
    sendPointer('up', cursor);
    description.announce(strings.access.letGo);
    drawnFrame = null;
  };
  const keyStep = (fine: boolean) =>
    KEY_STEP * Math.min(world.xMax - world.xMin, world.yMax - world.yMin) * (fine ? FINE_STEP : 1);
  /** "θ(0) = 0.62 rad, ω(0) = 0 rad/s": the values a held body would start from, as the controls name them. */
  const heldValues = (values: ParamValues) => {
    const labels = view.paramLabels?.(lab.params) ?? {};
    return Object.entries(values)
      .map(([name, value]) => {
        const spec = model.params.find((candidate) => candidate.name === name);
        const { label = spec?.label ?? name, unit = spec?.unit ?? '' } = labels[name] ?? {};
        return `${label} = ${typeof value === 'number' ? formatNumber(value, 4) : value}${unit ? ` ${unit}` : ''}`;
      })
      .join(', ');
  };
  /** Takes hold of handle `index` (counted round) from the keyboard; the values moved so far are kept. */
  const holdHandle = (index: number) => {
    const { state, params } = shown();
    if (!state || !handles || !view.grab) return;
    const unitsPerPixel = 1 / stage.pixelsPerUnit;
    const all = handles({ state, params, unitsPerPixel });
    if (all.length === 0) return;
    const handle = ((index % all.length) + all.length) % all.length;
    const { x, y, label } = all[handle]!;
    const grab = view.grab({ x, y, unitsPerPixel, state, params });
    if (!grab) return;
    const keyboard = { x, y, handle, label };
    if (drag) {
      drag.grab = grab;
      drag.keyboard = keyboard;
    } else startDrag(grab, KEYBOARD, keyboard);
    description.announce(strings.access.holding(label, heldValues(drag!.values)), true);
    drawnFrame = null;
  };
  const onStageKey = (key: KeyboardEvent) => {
    if (key.ctrlKey || key.metaKey || key.altKey) return;
    const arrow = ARROWS[key.key];
    const press = key.key === 'Enter' || key.key === ' ';
    const held = drag?.keyboard ?? null;
    if (keyboardMode === 'grab') {
      if (!drag) {
        if (!press) return;
        holdHandle(0);
      } else if (!held) return;
      else if (arrow) {
        const step = keyStep(key.shiftKey);
        held.x += arrow[0] * step;
        held.y += arrow[1] * step;
        dragTo(drag, held.x, held.y);
        description.announce(strings.access.holding(held.label, heldValues(drag.values)), true);
        drawnFrame = null;
      } else if (key.key === 'Tab') holdHandle(held.handle + (key.shiftKey ? -1 : 1));
      else if (press) endDrag(true);
      else if (key.key === 'Escape') endDrag(false);
      // While a body is held, every key is the stage's: none plays, steps or resets under it.
      key.preventDefault();
      return;
    }
    const at = () => [formatNumber(cursor.x, 3), formatNumber(cursor.y, 3)] as const;
    if (arrow) {
      const step = keyStep(key.shiftKey);
      cursor.x = Math.min(world.xMax, Math.max(world.xMin, cursor.x + arrow[0] * step));
      cursor.y = Math.min(world.yMax, Math.max(world.yMin, cursor.y + arrow[1] * step));
      if (cursorPressed) sendPointer('move', cursor);
      // While pressed, the running description waits: it would talk over where the cursor is.
      description.announce(
        cursorPressed ? strings.access.draggedTo(...at()) : strings.access.cursorAt(...at()),
        cursorPressed,
      );
    } else if (cursorPressed && (press || key.key === 'Escape')) releaseCursor();
    else if (press) {
      // Pressed and held, as a finger is: the arrow keys then paint a stroke or drag what it took.
      cursorPressed = sendPointer('down', cursor);
      description.announce(
        cursorPressed ? strings.access.pressedAt(...at()) : strings.access.nothingAt(...at()),
        cursorPressed,
      );
    } else if (!cursorPressed) return;
    // While pressed, every key is the stage's, as while a body is held.
    key.preventDefault();
    drawnFrame = null;
  };
  if (keyboardMode) {
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'application');
    canvas.dataset.keyboard = keyboardMode;
    // For the browser tests: how far one arrow key moves, in world units.
    canvas.dataset.keyStep = String(keyStep(false));
    keysHint.textContent = keyboardMode === 'grab' ? strings.access.stageKeysGrab : strings.access.stageKeysCursor;
    canvas.setAttribute('aria-describedby', `${keysHint.id} ${description.element.id}`);
    lab.listen(canvas, 'keydown', (event) => onStageKey(event as KeyboardEvent));
    lab.listen(canvas, 'focus', () => (drawnFrame = null));
    // Focus gone elsewhere (a click on a control): a body held from the keyboard is put back.
    lab.listen(canvas, 'blur', () => {
      if (drag?.keyboard) endDrag(false);
      releaseCursor();
      drawnFrame = null;
    });
  } else canvas.setAttribute('role', 'img');

  /** A ring where the keyboard points, while the canvas has the focus: the held body, the next one, or the cursor. */
  const markKeyboard = () => {
    if (!keyboardMode || document.activeElement !== canvas) return;
    let point: { x: number; y: number } | null = drag?.keyboard ?? (keyboardMode === 'cursor' ? cursor : null);
    if (!point && !drag && handles) {
      const { state, params } = shown();
      point = state ? (handles({ state, params, unitsPerPixel: 1 / stage.pixelsPerUnit })[0] ?? null) : null;
    }
    if (!point) return;
    const context = stage.context;
    context.save();
    context.beginPath();
    context.arc(stage.screenX(point.x), stage.screenY(point.y), MARK_RADIUS, 0, 2 * Math.PI);
    context.lineWidth = canvasLine(theme, 6);
    context.strokeStyle = theme.background;
    context.stroke();
    context.lineWidth = canvasLine(theme, 2.5);
    // Dashed where the keyboard points, solid while its cursor is pressed.
    if (!cursorPressed) context.setLineDash([5, 4]);
    context.strokeStyle = theme.ink;
    context.stroke();
    context.restore();
  };

  const showWarnings = (state: LabState) => {
    const warnings = model.warnings?.(state.params, state.solver) ?? [];
    warning.replaceChildren(...warnings.map((text) => h('p', { text })));
    warning.hidden = warnings.length === 0;
  };
  // Shown at once, not when the run starts (after the plots exist): a warning is about the settings.
  showWarnings(lab.store.get());
  lab.on('restart', (state) => {
    world = view.world(state.params);
    stage.setWorld(world);
    canvas.dataset.keyStep = String(keyStep(false));
    if (keyboardMode === 'cursor') {
      releaseCursor();
      centreCursor();
    }
    showWarnings(state);
  });

  // Before the first run starts: a page that asks for reduced motion waits for Play, and says so.
  if (lab.playing && prefersReducedMotion()) {
    lab.store.set({ playing: false });
    motionNote.textContent = strings.access.reducedMotion;
    motionNote.hidden = false;
    lab.watch((state) => {
      if (state.playing) motionNote.hidden = true;
    });
  }

  // Redraw when there is something new to show: a frame, a dragged body, or a resized (cleared) canvas.
  let drawnFrame: unknown = null;
  let drawnVersion = -1;
  // Something drawn changed outside the run (a new theme): the paused canvas redraws too.
  lab.on('invalidate', () => (drawnFrame = null));
  lab.on('tick', () => {
    const next = drag?.preview ?? lab.latest;
    if (!next || (next === drawnFrame && stage.version === drawnVersion)) return;
    drawnFrame = next;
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
    markKeyboard();
  });
  return {
    stage: frame,
    notices: [tools, warning, motionNote, keysHelp({ timed: model.kind !== 'table', stage: keyboardMode })].filter(
      (element): element is HTMLElement => element !== null,
    ),
  };
}
