/** Text made safe inside HTML, as content or a double-quoted attribute (a reaction holds `<=>`, a formula `&`). */
export function escapeHtml(text: string): string {
  return text.replaceAll('&', '&amp;').replaceAll('<', '&lt;').replaceAll('>', '&gt;').replaceAll('"', '&quot;');
}

/** Creates an element with attributes and children; attributes starting with "data-" or "aria-" are set verbatim. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attributes: Record<string, string | number | boolean | undefined> = {},
  ...children: (Node | string | null | undefined)[]
): HTMLElementTagNameMap[K] {
  const element = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (value === undefined || value === false) continue;
    if (name === 'class') element.className = String(value);
    else if (name === 'text') element.textContent = String(value);
    else element.setAttribute(name, value === true ? '' : String(value));
  }
  for (const child of children) if (child !== null && child !== undefined) element.append(child);
  return element;
}

export function formatNumber(value: number, digits = 4): string {
  if (!Number.isFinite(value)) return String(value);
  if (value === 0) return '0';
  const magnitude = Math.abs(value);
  return magnitude >= 1e-3 && magnitude < 1e5
    ? String(Number(value.toPrecision(digits)))
    : value.toExponential(digits - 1);
}

/**
 * Copies `text` to the clipboard and says whether it could. Where the browser refuses (no clipboard
 * API outside a secure context, a permission denied), `fallback` shows the text selected for Ctrl+C,
 * so the reader still gets it; it hides again after a copy that worked.
 */
export async function copyText(text: string, fallback: HTMLTextAreaElement): Promise<boolean> {
  fallback.value = text;
  try {
    if (!navigator.clipboard) throw new Error('no clipboard');
    await navigator.clipboard.writeText(text);
    fallback.hidden = true;
    return true;
  } catch {
    fallback.hidden = false;
    fallback.focus();
    fallback.select();
    return false;
  }
}
