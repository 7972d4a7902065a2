import { toQuery } from '../store/urlState';
import { copyText, escapeHtml, h } from './dom';
import type { Lab } from './lab';
import { startTimeSpec } from './startTime';
import { strings } from './strings';

/** The iframe's size: a 16:9 slide's content area, which `embed=1` is laid out to fit. */
export const EMBED_WIDTH = 960;
export const EMBED_HEIGHT = 540;
/** How long a confirmation stays. */
const CONFIRMATION_MS = 4000;

/** The iframe element that embeds `url`, as text for a slide's HTML. */
export function embedSnippet(url: string, title: string): string {
  return (
    `<iframe src="${escapeHtml(url)}" width="${EMBED_WIDTH}" height="${EMBED_HEIGHT}" ` +
    `title="${escapeHtml(title)}" style="border: 0" allow="fullscreen" allowfullscreen></iframe>`
  );
}

/**
 * The link of an embed of the lab as it is now: its state and the link's own keys (origin=,
 * show=), embed=1, and, paused past t = 0, the time as t=, so the slide opens at this moment. A
 * time beyond what t= may give is left out, and `startOmitted` says so.
 */
export function embedLink(lab: Lab, page: string): { url: string; startOmitted: boolean } {
  const extras: Record<string, string> = { ...lab.linkExtras, embed: '1' };
  const t = lab.latest?.t ?? 0;
  const limit = startTimeSpec(lab.model).max!;
  const paused = !lab.playing && t > 0;
  // String(t) is the shortest text that reads back as the same number: the slide opens at this very state.
  if (paused && t <= limit) extras.t = String(t);
  return { url: `${page}${toQuery(lab.store.get(), lab.model, extras)}`, startOmitted: paused && t > limit };
}

/** The "copy embed code" button, its confirmation and its fallback field, for the page's toolbar. */
export function copyEmbedButton(lab: Lab): HTMLElement {
  const button = h('button', {
    type: 'button',
    'data-testid': 'copy-embed',
    text: strings.slides.copyEmbed,
    title: strings.slides.copyEmbedTitle(EMBED_WIDTH, EMBED_HEIGHT),
  });
  const status = h('span', { role: 'status', class: 'copy-status', 'data-testid': 'copy-embed-status' });
  const field = h('textarea', {
    class: 'copy-field',
    readonly: true,
    rows: 3,
    hidden: true,
    'aria-label': strings.slides.embedCodeLabel,
    'data-testid': 'embed-code',
  });
  let clear: ReturnType<typeof setTimeout> | undefined;
  lab.listen(button, 'click', () => {
    const page = `${window.location.origin}${window.location.pathname}`;
    const { url, startOmitted } = embedLink(lab, page);
    const copied = startOmitted
      ? strings.slides.embedCopiedFromStart(startTimeSpec(lab.model).max!)
      : strings.slides.embedCopied;
    clearTimeout(clear);
    void copyText(embedSnippet(url, `${strings.brand}: ${lab.model.title}`), field).then((done) => {
      status.textContent = done ? copied : strings.slides.copyRefused;
      // The hint of the fallback stays as long as its field.
      if (done) clear = setTimeout(() => (status.textContent = ''), CONFIRMATION_MS);
    });
  });
  lab.own(() => clearTimeout(clear));
  return h('span', { class: 'copy-embed' }, button, status, field);
}
