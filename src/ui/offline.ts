/// <reference types="vite-plugin-pwa/client" />
import { registerSW } from 'virtual:pwa-register';
import { whenIdle } from './deferred';
import { h } from './dom';
import { strings } from './strings';

/** The precache waits this long after the page settled: its first plot redraws, the gallery's thumbnails. */
const AFTER_SETTLED_MS = 2000;

/**
 * Registers the service worker that keeps the lab working with no network (vite.config.ts: it
 * precaches every file of the page), a while after `settled` resolves, when the browser is idle.
 * The page says when it has settled (a model page once Plotly has loaded, the gallery at its load
 * event), because fetching and storing the 4 MB precache competes with the page's own start:
 * registered at the load event, it held back a model page opened from the gallery by a quarter of
 * a second.
 *
 * A new version, once deployed, installs in the background and waits: code is never swapped under a
 * running lecture. A page then says so in one polite line, with a button that reloads into it (the
 * link keeps the run's settings); otherwise the new version starts when every tab of the lab has
 * been closed. An embed (a slide) shows no line and never reloads: the deck is not interrupted, and
 * takes the new version the next time it is opened.
 */
export function registerOffline(embed: boolean, settled: Promise<unknown>): void {
  // Without it (a plain-http host other than localhost, a browser that has none) the lab runs as before, only not offline.
  if (!('serviceWorker' in navigator)) return;
  // The reader's Reload: hand the waiting version control, then reload under it. Once another tab of
  // the lab has done that, this one only needs to reload.
  let requested = false;
  let takeUpdate = () => {
    requested = true;
    void update(true);
  };
  let notice: HTMLElement | null = null;
  // A new version took control of this tab. Only the tab whose reader asked reloads: a run in another
  // (a slide, a lecture) goes on in the code it has. The first version taking the page of a first
  // visit is no new version.
  let controlled = navigator.serviceWorker.controller !== null;
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    if (!controlled) controlled = true;
    else if (requested) window.location.reload();
    else takeUpdate = () => window.location.reload();
  });
  let update: (reload?: boolean) => Promise<void> = () => Promise.resolve();
  const register = () => {
    update = registerSW({
      immediate: true,
      // Workbox may report the waiting version twice (as installed elsewhere, and as waiting): one line.
      onNeedRefresh() {
        if (embed || notice) return;
        notice = updateNotice(() => takeUpdate());
        document.body.append(notice);
      },
      // Decided by the controllerchange listener above, which also knows a first visit's page.
      onNeedReload() {},
      // A browser that refuses the worker (a private window, a setting): the lab runs, only not offline.
      onRegisterError() {},
    });
  };
  // A page that failed to start still registers: the lab's other pages work offline.
  const later = () => setTimeout(() => whenIdle(register), AFTER_SETTLED_MS);
  settled.then(later, later);
}

/** The line that tells the reader a new version is ready, the button that takes it, and one that puts the line away. */
function updateNotice(reload: () => void): HTMLElement {
  const button = h('button', { type: 'button', 'data-testid': 'update-reload', text: strings.offline.reload });
  button.addEventListener('click', reload);
  const dismiss = h('button', { type: 'button', class: 'dismiss', 'aria-label': strings.offline.dismiss, text: '×' });
  const notice = h('aside', { class: 'update-notice', 'aria-label': strings.offline.noticeLabel });
  dismiss.addEventListener('click', () => notice.remove());
  const status = h('p', { role: 'status', 'data-testid': 'update-notice' });
  notice.append(status);
  // A live region speaks what changes in it, so it is on the page, empty, before its line arrives (in
  // the next frame: in a tab in the background, when the reader comes back to it).
  requestAnimationFrame(() => status.append(strings.offline.updateReady, ' ', button, dismiss));
  return notice;
}
