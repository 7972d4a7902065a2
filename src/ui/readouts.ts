import { shownUnit } from '../core/model';
import type { DriftReading, Frame } from '../engine/protocol';
import { formatNumber, h } from './dom';
import type { Lab } from './lab';
import { strings } from './strings';

const READOUT_INTERVAL_MS = 100;

/**
 * Calls `update` with the newest frame a few times a second while the run plays, and at once when
 * it is paused or has stopped, or first moves past t = 0. Readouts are built once and only their
 * text changes: DOM writes every frame would force a layout of the whole page each time Plotly measures it.
 */
export function onReadoutTick(lab: Lab, update: (frame: Frame) => void): void {
  let dirty = false;
  let last = 0;
  /** A frame past t = 0 of this run has been shown (until then the run's start is shown as it comes). */
  let shownMoving = false;
  lab.on('frame', () => (dirty = true));
  lab.on('restart', () => (shownMoving = false));
  lab.on('tick', (now) => {
    const latest = lab.latest;
    if (!dirty || !latest) return;
    const firstMove = !shownMoving && latest.t > 0;
    if (!firstMove && now - last <= READOUT_INTERVAL_MS && latest.status === 'running' && lab.playing) return;
    shownMoving ||= latest.t > 0;
    last = now;
    dirty = false;
    update(latest);
  });
}

export function setText(element: HTMLElement, text: string): void {
  if (element.textContent !== text) element.textContent = text;
}

/**
 * Below this fraction of the invariant's scale (the largest |I| seen in the run), I0 counts as 0:
 * a relative drift would divide by it or by round-off (a pendulum started at rest, E0 = 0, then driven).
 */
const NEAR_ZERO = 1e-6;

/** Whether the engine's drift is relative: it divides by |I0| unless I0 is 0 or too small to divide by (InvariantTracker). */
const engineDivides = (initial: number) => initial !== 0 && Number.isFinite(1 / initial);

/** An invariant's drift as the readout shows it: relative, or absolute (I − I0, in the invariant's unit). */
export interface ShownDrift {
  readonly absolute: boolean;
  readonly current: number;
  readonly largest: number;
}

/**
 * The drift to show from the engine's reading: absolute where the model says so (a temperature in
 * °C) or where I0 is 0 or near it against `scale`, the largest |I| seen in the run; else relative.
 */
export function shownDrift(entry: DriftReading, scale: number, alwaysAbsolute: boolean): ShownDrift {
  const initial = Math.abs(entry.initial);
  const absolute = alwaysAbsolute || initial <= NEAR_ZERO * scale;
  // The engine's figures made absolute where it divided, so that the readout shows I − I0 itself.
  const factor = absolute && engineDivides(entry.initial) ? initial : 1;
  return { absolute, current: entry.current * factor, largest: entry.largest * factor };
}

/** The "Now" block: the observables with their labels and units, the invariants' drift and the solver's counters. */
export function readoutsPanel(lab: Lab): HTMLElement {
  const { model } = lab;
  const text = strings.controls;
  const observableList = h('dl', { class: 'drift', 'data-testid': 'observables' });
  const driftList = h('dl', { class: 'drift', 'data-testid': 'drift' });
  const statsLine = h('p', { class: 'stats', 'data-testid': 'stats' });
  const observableRows = model.observableNames.map((name) => {
    const term = h('dt', { 'data-testid': `observable-label-${name}` });
    const cell = h('dd', { 'data-testid': `observable-${name}` });
    observableList.append(term, cell);
    return { name, term, cell };
  });
  // The observables' names for the parameters on show (an analogy renames them).
  let info = model.observableInfo;
  const driftRows = model.invariants.map((invariant) => {
    const term = h('dt', { 'data-testid': `drift-label-${invariant.observable}` });
    const value = h('span');
    const note = h('small');
    const cell = h('dd', { 'data-testid': `drift-${invariant.observable}` }, value, note);
    driftList.append(term, cell);
    const index = model.observableNames.indexOf(invariant.observable);
    // The largest |I| seen in this run: what "near 0" is measured against.
    return {
      name: invariant.observable,
      alwaysAbsolute: invariant.drift === 'absolute',
      index,
      term,
      value,
      note,
      cell,
      scale: 0,
    };
  });
  lab.watch((state, previous) => {
    if (previous && previous.params === state.params) return;
    info = model.observableInfoFor?.(state.params) ?? model.observableInfo;
    for (const row of observableRows) {
      const { label, unit } = info[row.name]!;
      setText(row.term, text.observableLabel(label, shownUnit(unit)));
    }
  });
  lab.on('restart', () => {
    for (const row of driftRows) row.scale = 0;
  });
  onReadoutTick(lab, (frame) => {
    observableRows.forEach((row, i) => setText(row.cell, formatNumber(frame.observables[i]!, 5)));
    frame.drift.forEach((entry, i) => {
      const row = driftRows[i];
      if (!row) return;
      const { symbol, unit } = info[row.name]!;
      row.scale = Math.max(row.scale, Math.abs(entry.initial), Math.abs(frame.observables[row.index]!));
      const drift = shownDrift(entry, row.scale, row.alwaysAbsolute);
      setText(
        row.term,
        drift.absolute
          ? text.absoluteDrift(symbol, shownUnit(unit), formatNumber(entry.initial, 3))
          : text.relativeDrift(symbol),
      );
      setText(row.value, formatNumber(drift.current, 3));
      setText(row.note, entry.conserved ? text.largestDrift(formatNumber(drift.largest, 2)) : text.notConserved);
      row.cell.classList.toggle('muted', !entry.conserved);
    });
    setText(
      statsLine,
      Object.entries(frame.stats)
        .map(([name, value]) => `${value} ${name}`)
        .join(' · '),
    );
  });
  return h(
    'section',
    { class: 'readouts' },
    h('h2', { text: text.now }),
    observableList,
    model.invariants.length > 0 ? h('h2', { text: text.invariants }) : null,
    driftList,
    statsLine,
  );
}
