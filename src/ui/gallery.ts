import { modelDefaults } from '../core/params';
import { type ModelEntry, entries } from '../models/registry';
import { h } from './dom';
import { firstFrame } from './firstFrame';
import { type Presentation, presentButton, themeButton } from './presentation';
import { Stage } from './stage';
import { strings } from './strings';

/**
 * Draws a model's first frame, from its defaults, on a card's small canvas: its view loads when the
 * card first scrolls into view, and redraws when the canvas is resized or the theme changes.
 */
function drawThumbnail(entry: ModelEntry, canvas: HTMLCanvasElement, presentation: Presentation): void {
  const { model } = entry;
  void Promise.all([entry.loadView(), model.load?.()]).then(([createView]) => {
    const params = modelDefaults(model);
    const view = createView({
      theme: presentation.theme,
      params: () => params,
      solver: () => (model.kind === 'ode' ? model.solverDefaults : null),
      interact: () => {},
      invalidatePlots: () => {},
      onDispose: () => {},
    });
    const stage = new Stage(canvas, view.world(params));
    const frame = firstFrame(model, stage, params);
    let drawn = -1;
    const draw = (force: boolean) => {
      if (!force && drawn === stage.version) return;
      drawn = stage.version;
      view.draw(frame);
    };
    draw(true);
    // The stage clears its canvas when resized (its own observer runs first): draw again after it.
    new ResizeObserver(() => draw(false)).observe(canvas);
    presentation.onChange(() => draw(true));
    canvas.dataset.drawn = 'true';
  });
}

/** The front page: the models that exist, by chapter, each a card with its first frame and what to try. */
export function mountGallery(root: HTMLElement, errors: readonly string[], presentation: Presentation): void {
  const chapters = new Map<string, { title: string; links: HTMLElement[] }>();
  const thumbnails = new Map<Element, ModelEntry>();
  for (const entry of entries) {
    const { model } = entry;
    const chapter = chapters.get(model.chapter) ?? { title: model.chapterTitle, links: [] };
    const canvas = h('canvas', { class: 'thumbnail', 'aria-hidden': 'true', 'data-testid': `thumbnail-${model.id}` });
    thumbnails.set(canvas, entry);
    chapter.links.push(
      h(
        'li',
        {},
        h(
          'a',
          { href: `?model=${encodeURIComponent(model.id)}`, class: 'card', 'data-testid': `model-${model.id}` },
          canvas,
          h('strong', { text: model.title }),
          h('span', { text: model.summary }),
          model.tryThis ? h('span', { class: 'try-this', text: model.tryThis }) : null,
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
  const none = () => {};
  root.replaceChildren(
    h(
      'header',
      { class: 'topbar' },
      h('a', { href: './', class: 'brand', text: strings.brand }),
      h('h1', { text: strings.presentation.galleryTitle }),
      h(
        'div',
        { class: 'page-actions', role: 'toolbar', 'aria-label': strings.page.toolbar },
        presentButton(presentation, none),
        themeButton(presentation, none),
      ),
    ),
    alert,
    h(
      'main',
      { class: 'gallery' },
      h('p', { class: 'lede', text: strings.presentation.galleryLede }),
      ...[...chapters].map(([chapter, { title, links }]) =>
        h(
          'section',
          { class: 'chapter' },
          h('h2', { text: strings.presentation.chapter(chapter, title) }),
          h('ul', { class: 'cards' }, ...links),
        ),
      ),
    ),
  );
  // Each view is its own chunk: a card's loads when it comes near the screen, not all at once.
  const observer = new IntersectionObserver(
    (seen) => {
      for (const { target, isIntersecting } of seen) {
        if (!isIntersecting) continue;
        observer.unobserve(target);
        drawThumbnail(thumbnails.get(target)!, target as HTMLCanvasElement, presentation);
      }
    },
    { rootMargin: '200px' },
  );
  for (const canvas of thumbnails.keys()) observer.observe(canvas);
}
