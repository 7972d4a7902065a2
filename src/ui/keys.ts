import { h } from './dom';
import type { Lab } from './lab';
import { strings } from './strings';

/** Where the reader types: every key belongs to the field. */
const TYPING = 'input, select, textarea, [contenteditable]:not([contenteditable="false"])';
/**
 * Controls that Space and Enter press or open (a button, a link, a disclosure, the stage held
 * from the keyboard): on them those keys do what the control does, never play or pause.
 */
const PRESSABLE = 'button, a[href], summary, [role="button"], [role="application"], [tabindex]:not([tabindex="-1"])';

/**
 * Space plays and pauses, → steps, r resets (a run's keys: a table has none), ? opens the list of
 * keys: except while typing in a field, and except for a key the focused control uses itself
 * (Space on a button presses it; Enter is never the page's), or that a part has already handled
 * (the stage, while it holds a body).
 */
export function bindKeys(lab: Lab): void {
  // A table is computed at once: it has no run to play, step or reset.
  const timed = lab.model.kind !== 'table';
  lab.listen(document, 'keydown', (event) => {
    const key = event as KeyboardEvent;
    const target = key.target instanceof Element ? key.target : null;
    if (key.defaultPrevented || key.ctrlKey || key.metaKey || key.altKey || target?.closest(TYPING)) return;
    if (key.key === '?') {
      const help = document.querySelector<HTMLDetailsElement>(`[data-testid="${KEYS_HELP}"]`);
      if (!help) return;
      help.open = true;
      help.querySelector('summary')!.focus();
    } else if (!timed) return;
    else if (key.key === ' ') {
      if (target?.closest(PRESSABLE)) return;
      key.preventDefault();
      lab.togglePlaying();
    } else if (key.key === 'ArrowRight') {
      key.preventDefault();
      lab.step();
    } else if (key.key === 'r' || key.key === 'R') lab.reset();
  });
}

const KEYS_HELP = 'keys-help';

/**
 * The list of keys, folded under the stage: "Keys", opened by a click or by ?. It names the keys
 * this page has: a run's (not a table's), and the stage's where the keyboard works it.
 */
export function keysHelp(page: {
  readonly timed: boolean;
  readonly stage: 'grab' | 'cursor' | null;
}): HTMLDetailsElement {
  const { keys } = strings.access;
  const list = h('dl', {});
  for (const [key, action] of [...(page.timed ? keys.run : []), ...keys.page, ...(page.stage ? keys[page.stage] : [])])
    list.append(h('dt', {}, h('kbd', { text: key })), h('dd', { text: action }));
  return h(
    'details',
    { class: 'keys-help', 'data-testid': KEYS_HELP },
    h('summary', { text: strings.access.keysTitle }),
    list,
  );
}
