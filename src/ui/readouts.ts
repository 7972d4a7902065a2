import type { Frame } from '../engine/protocol';
import { formatNumber, h } from './dom';
import type { Lab } from './lab';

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

/** The "Now" block: the observables, the invariants' drift and the solver's counters. */
export function readoutsPanel(lab: Lab): HTMLElement {
  const { model } = lab;
  const observableList = h('dl', { class: 'drift', 'data-testid': 'observables' });
  const driftList = h('dl', { class: 'drift', 'data-testid': 'drift' });
  const statsLine = h('p', { class: 'stats', 'data-testid': 'stats' });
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
  onReadoutTick(lab, (frame) => {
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
  });
  return h(
    'section',
    { class: 'readouts' },
    h('h2', { text: 'Now' }),
    observableList,
    model.invariants.length > 0 ? h('h2', { text: 'Invariants' }) : null,
    driftList,
    statsLine,
  );
}
