import 'katex/dist/katex.min.css';
import './ui/style.css';
import { findEntry, findModel } from './models/registry';
import { parseQuery } from './store/urlState';
import { mountGallery } from './ui/gallery';
import { mountModelPage } from './ui/modelPage';
import { applyTheme, lightTheme } from './ui/theme';

const root = document.getElementById('app')!;
const theme = lightTheme;
applyTheme(document.documentElement, theme);
const { state, errors } = parseQuery(window.location.search, findModel);
const entry = state?.modelId ? findEntry(state.modelId) : undefined;
if (state && entry) {
  document.title = `${entry.model.title} · SimLab`;
  void mountModelPage(root, {
    entry,
    state,
    errors,
    embed: new URLSearchParams(window.location.search).get('embed') === '1',
    theme,
  });
} else {
  mountGallery(root, errors);
}
