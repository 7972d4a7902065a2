import { timeUnitOf } from '../core/model';
import { wrapAngle } from '../core/angles';
import { formatNumber, h } from './dom';
import type { Lab } from './lab';
import type { ModelView } from './modelView';
import { setText } from './readouts';
import { strings } from './strings';

/** How often a playing run's description may change: a screen reader needs time to say it. */
const DESCRIPTION_INTERVAL_MS = 1000;
/** The values a description names when the view has no sentence of its own. */
const FALLBACK_VALUES = 6;

/** An angle from the downward vertical (a pendulum's θ) as a reader says it: "57.3° right of straight down". */
export function fromStraightDown(theta: number): string {
  const degrees = (wrapAngle(theta) * 180) / Math.PI;
  return strings.access.fromStraightDown(formatNumber(Math.abs(degrees), 3), degrees < 0);
}

/** `name = value` for the first few values, in order. */
function namedValues(names: readonly string[], values: Float64Array): string {
  return names
    .slice(0, Math.min(FALLBACK_VALUES, values.length))
    .map((name, i) => `${name} = ${formatNumber(values[i]!, 3)}`)
    .join(', ');
}

export interface StageDescription {
  readonly element: HTMLElement;
  /**
   * Says `text` at once (null: nothing new). With `hold`, the running description waits until the
   * next `announce` without it (a body held from the keyboard says its values instead).
   */
  announce(text: string | null, hold?: boolean): void;
}

/**
 * A visually hidden, polite live region that says what the stage shows: the time, the view's
 * sentence (or the state's values by name: the observables when the state is a field or too long
 * to read), and how many of each event the run has had. It changes at most once a second,
 * besides what a key press on the stage says through `announce`.
 */
export function stageDescription(lab: Lab, view: ModelView): StageDescription {
  const { model } = lab;
  const element = h('p', {
    id: `${model.id}-stage-description`,
    class: 'visually-hidden',
    'aria-live': 'polite',
    'aria-atomic': 'true',
    'data-testid': 'stage-description',
  });
  const observableIndex = new Map(model.observableNames.map((name, i) => [name, i]));
  const counts = new Map<string, number>();
  lab.on('restart', () => counts.clear());
  lab.on('frame', (frame) => {
    for (const { name } of frame.events) counts.set(name, (counts.get(name) ?? 0) + 1);
  });
  let held = false;
  let dirty = false;
  let last = Number.NEGATIVE_INFINITY;
  lab.on('frame', () => (dirty = true));
  // At most once a second, paused or not: a polite region that changes faster is cut off
  // mid-sentence. A change waits for its turn, so the text is never more than a second old.
  lab.on('tick', (now) => {
    const frame = lab.latest;
    if (!dirty || held || !frame || now - last < DESCRIPTION_INTERVAL_MS) return;
    last = now;
    dirty = false;
    const { state, observables, t } = frame;
    const params = lab.params;
    const observable = (name: string) => observables[observableIndex.get(name) ?? -1] ?? Number.NaN;
    const stateNames = model.stateNamesFor?.(params) ?? model.stateNames;
    const body =
      view.describe?.({ t, state, observables, params, observable }) ??
      (stateNames.length === state.length && state.length <= FALLBACK_VALUES
        ? namedValues(stateNames, state)
        : namedValues(model.observableNames, observables));
    // A table has no time to name.
    setText(
      element,
      strings.access.description(model.kind === 'table' ? null : formatNumber(t, 4), timeUnitOf(model), body, [
        ...counts,
      ]),
    );
  });
  return {
    element,
    announce(text, hold = false) {
      held = hold;
      if (text === null) return;
      setText(element, text);
      last = performance.now();
      dirty = true;
    },
  };
}
