import { shownUnit } from '../core/model';
import type { Frame } from '../engine/protocol';
import { formatNumber, h } from './dom';
import type { Lab } from './lab';
import { strings } from './strings';

const READOUT_INTERVAL_MS = 100;

/**
 * Calls `update` with the newest frame a few times a second while the run plays, and at once when
 * it is paused or has stopped. Readouts are built once and only their text changes: DOM writes every
 * frame would force a layout of the whole page each time Plotly measures it.
 */
export function onReadoutTick(lab: Lab, update: (frame: Frame) => void): void {
  let dirty = false;
  let last = 0;
  lab.on('frame', () => (dirty = true));
  lab.on('tick', (now) => {
    const latest = lab.latest;
    if (!dirty || !latest) return;
    if (now - last <= READOUT_INTERVAL_MS && latest.status === 'running' && lab.playing) return;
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
 * a relative drift would divide by round-off (a plate starting at 0 °C whose mean rises to 24 °C).
 */
const NEAR_ZERO = 1e-6;

/** Whether the engine's drift is relative: it divides by |I0| unless I0 is 0 or too small to divide by (InvariantTracker). */
const engineDivides = (initial: number) => initial !== 0 && Number.isFinite(1 / initial);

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
    return { name: invariant.observable, index, term, value, note, cell, scale: 0 };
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
      const initial = Math.abs(entry.initial);
      row.scale = Math.max(row.scale, initial, Math.abs(frame.observables[row.index]!));
      const absolute = initial <= NEAR_ZERO * row.scale;
      // The engine's figures made absolute where it divided, so that a near-0 I0 shows I − I0 itself.
      const factor = absolute && engineDivides(entry.initial) ? initial : 1;
      setText(
        row.term,
        absolute
          ? text.absoluteDrift(symbol, shownUnit(unit), formatNumber(entry.initial, 3))
          : text.relativeDrift(symbol),
      );
      setText(row.value, formatNumber(entry.current * factor, 3));
      setText(
        row.note,
        entry.conserved ? text.largestDrift(formatNumber(entry.largest * factor, 2)) : text.notConserved,
      );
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
