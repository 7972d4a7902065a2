import './engine/startWorkerEarly';
import 'katex/dist/katex.min.css';
import './ui/style.css';
import { discardPreparedWorker } from './engine/preparedWorker';
import { findEntry, findModel, loadedModel } from './models/registry';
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
const unavailable = (title: string, error: unknown) => {
  discardPreparedWorker();
  const reason = error instanceof Error ? error.message : String(error);
  root.replaceChildren(h('p', { role: 'alert', text: strings.pageUnavailable(title, reason) }));
};

/**
 * Mounts the page the link names, a model's or the gallery; resolves once it has started (the
 * offline precache waits for that). An async function, not top-level await: a chunk loaded later
 * (a model's code) may then share this one's modules instead of the bundler splitting them out.
 */
async function start(): Promise<unknown> {
  const loaded = new Promise((resolve) => window.addEventListener('load', resolve, { once: true }));
  // A model whose code loads apart (ModelInfo.load) has it before its values are read from the link.
  // Its worker, started ahead (startWorkerEarly), loads the same code meanwhile, and the view's code
  // is fetched alongside (the page asks for it again once built, and finds it loaded).
  const named = query.getAll('model');
  if (named.length === 1 && findModel(named[0]!)?.load)
    try {
      // A view that fails to load is reported when the page asks for it.
      findEntry(named[0]!)
        ?.loadView()
        .catch(() => undefined);
      await loadedModel(named[0]!);
    } catch (error) {
      unavailable(findModel(named[0]!)!.title, error);
      return loaded;
    }
  const { state, errors } = parseQuery(window.location.search, findModel);
  const entry = state?.modelId ? findEntry(state.modelId) : undefined;
  if (!state || !entry) {
    discardPreparedWorker();
    mountGallery(root, [...errors, ...presentation.errors], presentation);
    return loaded;
  }
  document.title = strings.page.windowTitle(entry.model.title);
  return mountModelPage(root, {
    entry,
    state,
    errors: [...errors, ...presentation.errors],
    embed: query.get('embed') === '1',
    show: query.getAll('show').length === 1 ? query.get('show') : null,
    presentation,
  }).then(
    (page) => page.plotsLoaded,
    (error: unknown) => unavailable(entry.model.title, error),
  );
}

registerOffline(query.get('embed') === '1', start());
