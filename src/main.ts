import 'katex/dist/katex.min.css';
import './ui/style.css';
import { findEntry, findModel } from './models/registry';
import { parseQuery } from './store/urlState';
import { h } from './ui/dom';
import { mountGallery } from './ui/gallery';
import { mountModelPage } from './ui/modelPage';
import { registerOffline } from './ui/offline';
import { strings } from './ui/strings';
import { Presentation } from './ui/presentation';

const root = document.getElementById('app')!;
const query = new URLSearchParams(window.location.search);
// The theme first, so that the first paint is already in it.
const presentation = new Presentation(document.documentElement, query);
const { state, errors } = parseQuery(window.location.search, findModel);
const entry = state?.modelId ? findEntry(state.modelId) : undefined;
/** When the page has started: the offline precache waits for it. */
let settled: Promise<unknown> = new Promise((resolve) => window.addEventListener('load', resolve, { once: true }));
if (state && entry) {
  document.title = strings.page.windowTitle(entry.model.title);
  settled = mountModelPage(root, {
    entry,
    state,
    errors: [...errors, ...presentation.errors],
    embed: query.get('embed') === '1',
    show: query.getAll('show').length === 1 ? query.get('show') : null,
    presentation,
  }).then(
    (page) => page.plotsLoaded,
    (error: unknown) => {
      const reason = error instanceof Error ? error.message : String(error);
      root.replaceChildren(h('p', { role: 'alert', text: strings.pageUnavailable(entry.model.title, reason) }));
    },
  );
} else {
  mountGallery(root, [...errors, ...presentation.errors], presentation);
}
registerOffline(query.get('embed') === '1', settled);
