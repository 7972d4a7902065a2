import { afterRunShown } from './deferred';
import { h } from './dom';
import type { Lab } from './lab';
import type { ModelView } from './modelView';
import { strings } from './strings';

/** The markup a view's notes may use (a table for a matrix); any other element is dropped and its text kept. */
const NOTE_TAGS = new Set([
  'h3',
  'p',
  'ul',
  'li',
  'b',
  'i',
  'sub',
  'sup',
  'br',
  'table',
  'caption',
  'thead',
  'tbody',
  'tr',
  'th',
  'td',
]);
const NOTE_ATTRIBUTES = new Set(['data-testid', 'scope', 'title', 'class']);

type Katex = typeof import('katex').default;

/**
 * The model's equations (KaTeX) and the view's notes, rewritten for each run's parameters. They are
 * below the stage, so they are written (and KaTeX loads) once the reader has seen the run move.
 */
export function explainPanel(lab: Lab, view: ModelView): HTMLElement {
  let katex: Katex | null = null;
  const equations = h('div', { class: 'equations', 'data-testid': 'equations' });
  let shownEquations: readonly string[] = [];
  const writeEquations = (katex: Katex) => {
    const texts = typeof view.equations === 'function' ? view.equations(lab.params) : view.equations;
    if (texts.length === shownEquations.length && texts.every((tex, i) => tex === shownEquations[i])) return;
    shownEquations = texts;
    equations.replaceChildren();
    // KaTeX's output is markup built from the view's own TeX, never from what a reader typed.
    for (const tex of texts)
      equations.insertAdjacentHTML('beforeend', katex.renderToString(tex, { displayMode: true, throwOnError: false }));
  };
  const notes = h('div', { class: 'notes', 'data-testid': 'notes' });
  const write = () => {
    if (!katex) return;
    writeEquations(katex);
    if (view.notes) notes.replaceChildren(...noteNodes(view.notes(lab.params, lab.analysis())));
  };
  afterRunShown(lab, () => {
    void import('katex').then(
      (module) => {
        katex = module.default;
        write();
      },
      () => lab.report([strings.equationsUnavailable]),
    );
  });
  lab.on('restart', write);
  return h('section', { class: 'explain' }, h('h2', { text: strings.equations }), equations, notes);
}

/**
 * The notes' markup rebuilt element by element from an inert parse (where no script runs and
 * nothing loads), keeping only the tags and attributes above and every text as text: a value
 * interpolated into the notes can never become markup that acts.
 */
function noteNodes(markup: string): Node[] {
  const copy = (node: Node): Node[] => {
    if (node.nodeType === Node.TEXT_NODE) return [document.createTextNode(node.textContent ?? '')];
    if (node.nodeType !== Node.ELEMENT_NODE) return [];
    const source = node as Element;
    const children = [...source.childNodes].flatMap(copy);
    const tag = source.tagName.toLowerCase();
    if (!NOTE_TAGS.has(tag)) return children;
    const element = document.createElement(tag);
    for (const { name, value } of source.attributes) if (NOTE_ATTRIBUTES.has(name)) element.setAttribute(name, value);
    element.append(...children);
    return [element];
  };
  return [...new DOMParser().parseFromString(markup, 'text/html').body.childNodes].flatMap(copy);
}
