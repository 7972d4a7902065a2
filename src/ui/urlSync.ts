import { toQuery } from '../store/urlState';
import type { Lab } from './lab';

/** Keeps the address bar and the share link on the lab's state, so a reload or a copied link restores the run. */
export function syncUrl(lab: Lab, share: HTMLAnchorElement): void {
  lab.watch((state) => {
    const query = toQuery(state, lab.model, lab.linkExtras);
    window.history.replaceState(null, '', query);
    share.href = query;
  });
}
