/* global document, window, URL */
import Reveal from 'reveal.js';
import 'reveal.js/reveal.css';
import 'reveal.js/theme/white.css';
import './deck.css';

/**
 * Drives the deck's labs from its slide events: the lab on the current slide plays, every other
 * one pauses; a fragment with data-set sets parameters as it appears, and data-unset as it goes.
 * Every message is plain data (JSON.parse of the attributes, never evaluated), sent to the lab's
 * own origin only, and only the labs' own answers are read.
 */
const frames = new Map(
  [...document.querySelectorAll('iframe[data-lab]')].map((frame) => [
    frame.dataset.lab,
    { frame, origin: new URL(frame.src, window.location.href).origin, ready: false },
  ]),
);

function send(name, message) {
  const lab = frames.get(name);
  if (lab?.ready) lab.frame.contentWindow.postMessage(message, lab.origin);
}

/** Plays the labs on the current slide and pauses the others. */
function followSlide() {
  const current = Reveal.getCurrentSlide();
  for (const [name, lab] of frames) send(name, { type: current?.contains(lab.frame) ? 'simlab:play' : 'simlab:pause' });
}

function applyFragment(fragment, attribute) {
  const params = fragment.dataset[attribute];
  if (fragment.dataset.lab && params) send(fragment.dataset.lab, { type: 'simlab:set', params: JSON.parse(params) });
}

window.addEventListener('message', (event) => {
  const entry = [...frames].find(([, lab]) => lab.frame.contentWindow === event.source);
  if (!entry || event.origin !== entry[1].origin) return;
  const [name, lab] = entry;
  const message = event.data;
  if (message?.type === 'simlab:ready') {
    lab.ready = true;
    followSlide();
  } else if (message?.type === 'simlab:event' && message.name === 'contact') {
    const log = document.querySelector(`[data-log="${name}"]`);
    if (log) log.textContent = `Contact at t = ${message.t.toFixed(3)} s`;
  }
});

Reveal.on('slidechanged', followSlide);
Reveal.on('fragmentshown', (event) => applyFragment(event.fragment, 'set'));
Reveal.on('fragmenthidden', (event) => applyFragment(event.fragment, 'unset'));
void Reveal.initialize({ hash: true, width: 1280, height: 720, margin: 0.04 });
