import { timeUnitOf } from '../core/model';
import { initialLabState } from '../store/urlState';
import { h } from './dom';
import type { Lab } from './lab';
import { onReadoutTick, setText } from './readouts';
import { strings } from './strings';

/** Simulated seconds per second; Infinity runs as fast as the worker can. */
const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 5000, Number.POSITIVE_INFINITY];
/** Below this share of the chosen speed, the page says the clock has slowed. */
const SLOWED_PACE = 0.9;

const text = strings.transport;

/** The link's `speed=` value: a number, or `max`. */
const speedValue = (speed: number) => (speed === Number.POSITIVE_INFINITY ? 'max' : String(speed));

/**
 * Play, step, reset, speed, the simulated time, whether the clock keeps up, what the worker is
 * doing when the reader should know (restoring a run, a frame that takes long), and, once the run
 * cannot go on, that it stopped and why: Play is then disabled, never "Pause" over a dead run.
 */
export function transportPanel(lab: Lab): HTMLElement {
  const playButton = h('button', {
    'data-testid': 'play',
    class: 'primary',
    'aria-pressed': 'false',
    title: text.playTitle,
  });
  const stepButton = h('button', { 'data-testid': 'step', text: text.step, title: text.stepTitle });
  const resetButton = h('button', { 'data-testid': 'reset', text: text.reset, title: text.resetTitle });
  const speedSelect = h('select', { 'data-testid': 'speed', 'aria-label': text.speedLabel });
  // Plain text, not an <output> (a live region): a clock read out ten times a second drowns a screen reader.
  const simTime = h('span', { 'data-testid': 'sim-time', text: '0.000' });
  const clockStatus = h('span', { 'data-testid': 'clock-status', class: 'clock' });
  const workerStatus = h('span', { 'data-testid': 'worker-status', class: 'clock' });
  const status = h('div', { 'data-testid': 'status', role: 'status', class: 'status' });

  // The link's speed and the model's own (which "Reset all" goes back to) are always offered.
  const offered = new Set([...SPEEDS, lab.store.get().speed, initialLabState(lab.model).speed]);
  for (const value of [...offered].sort((a, b) => a - b))
    speedSelect.append(
      h('option', {
        value: speedValue(value),
        text: value === Number.POSITIVE_INFINITY ? text.fastest : text.speedOption(value),
      }),
    );
  speedSelect.value = speedValue(lab.store.get().speed);
  lab.listen(speedSelect, 'change', () =>
    lab.setSpeed(speedSelect.value === 'max' ? Number.POSITIVE_INFINITY : Number(speedSelect.value)),
  );
  lab.listen(playButton, 'click', () => lab.togglePlaying());
  lab.listen(stepButton, 'click', () => lab.step());
  lab.listen(resetButton, 'click', () => lab.reset());
  lab.on('reset', (state) => (speedSelect.value = speedValue(state.speed)));

  const showPlaying = (playing: boolean) => {
    const stopped = lab.stopReason;
    playButton.textContent = playing ? text.pause : text.play;
    playButton.setAttribute('aria-pressed', String(playing));
    playButton.disabled = stopped !== null;
    playButton.title = stopped === null ? text.playTitle : text.stoppedTitle;
  };
  lab.watch((state) => showPlaying(state.playing));
  lab.on('restart', () => {
    setText(simTime, (0).toFixed(3));
    setText(status, '');
    status.classList.remove('warn');
    showPlaying(lab.playing);
  });
  lab.on('stopped', (reason) => {
    setText(status, text.stopped(reason));
    status.classList.add('warn');
    showPlaying(lab.playing);
  });
  lab.on('tick', () => setText(workerStatus, lab.workerCondition() ?? ''));
  onReadoutTick(lab, (frame) => setText(simTime, frame.t.toFixed(3)));
  lab.on('pace', (pace) => setText(clockStatus, pace < SLOWED_PACE ? text.slowed(Math.round(100 * pace)) : ''));

  return h(
    'div',
    { class: 'transport' },
    playButton,
    stepButton,
    resetButton,
    h('label', { class: 'speed' }, text.speed, ' ', speedSelect),
    h('span', { class: 'time' }, text.timeBefore, simTime, text.timeAfter(timeUnitOf(lab.model))),
    clockStatus,
    workerStatus,
    status,
  );
}
