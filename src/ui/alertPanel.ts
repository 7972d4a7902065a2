import { h } from './dom';
import type { Lab } from './lab';
import { strings } from './strings';

/** The lab's messages for the reader (a refused value, a failed worker), dismissable. */
export function alertPanel(lab: Lab): HTMLElement {
  const alert = h('div', { role: 'alert', 'data-testid': 'error', class: 'alert', hidden: true });
  const text = h('div', { class: 'messages' });
  const dismiss = h('button', { class: 'dismiss', 'aria-label': strings.dismissMessage, text: '×' });
  alert.append(text, dismiss);
  lab.listen(dismiss, 'click', () => (alert.hidden = true));
  lab.on('messages', (messages) => {
    if (messages.length > 0) text.replaceChildren(...messages.map((message) => h('p', { text: message })));
    alert.hidden = messages.length === 0;
  });
  return alert;
}
