import type { Lab } from './lab';

/** Space plays and pauses, → steps, r resets, except while typing in a field. */
export function bindKeys(lab: Lab): void {
  lab.listen(document, 'keydown', (event) => {
    const key = event as KeyboardEvent;
    const target = key.target as HTMLElement | null;
    if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA')) return;
    if (key.key === ' ') {
      key.preventDefault();
      lab.togglePlaying();
    } else if (key.key === 'ArrowRight') {
      key.preventDefault();
      lab.step();
    } else if ((key.key === 'r' || key.key === 'R') && !key.ctrlKey && !key.metaKey) lab.reset();
  });
}
