import { entries } from '../models/registry';
import { h } from './dom';

/** The front page: the models that exist, by chapter, each a link to its page. */
export function mountGallery(root: HTMLElement, errors: readonly string[]): void {
  const chapters = new Map<string, { title: string; links: HTMLElement[] }>();
  for (const { model } of entries) {
    const chapter = chapters.get(model.chapter) ?? { title: model.chapterTitle, links: [] };
    chapter.links.push(
      h(
        'li',
        {},
        h(
          'a',
          { href: `?model=${encodeURIComponent(model.id)}`, class: 'card', 'data-testid': `model-${model.id}` },
          h('strong', { text: model.title }),
          h('span', { text: model.summary }),
        ),
      ),
    );
    chapters.set(model.chapter, chapter);
  }
  const alert = h('div', {
    role: 'alert',
    'data-testid': 'error',
    class: 'alert',
    hidden: errors.length === 0,
    text: errors.join(' · '),
  });
  root.replaceChildren(
    h(
      'header',
      { class: 'topbar' },
      h('a', { href: './', class: 'brand', text: 'SimLab' }),
      h('h1', { text: 'Dynamics of engineering systems, live' }),
    ),
    alert,
    h(
      'main',
      { class: 'gallery' },
      h('p', {
        class: 'lede',
        text: 'Pick a model, drag the sliders, watch. Every model is held to closed-form solutions and conserved quantities.',
      }),
      ...[...chapters].map(([chapter, { title, links }]) =>
        h(
          'section',
          { class: 'chapter' },
          h('h2', { text: `Chapter ${chapter}: ${title}` }),
          h('ul', { class: 'cards' }, ...links),
        ),
      ),
    ),
  );
}
