import { h } from './dom';

/** Pixels a module of the code is drawn with before the stylesheet scales it to the dialog (pixelated). */
const MODULE_PIXELS = 8;
/** The quiet zone around the code, in modules: scanners need four. */
const QUIET_ZONE = 4;

/**
 * Shows `link` as a QR code in a modal dialog, large enough to scan across a lecture room: black
 * on white whatever the theme, since that is what a phone's camera reads best. The encoder is
 * loaded on first use. Closed by its button, Escape or a click beside it; removed when closed.
 */
export async function showQrDialog(link: string, title: string, closeLabel: string): Promise<HTMLDialogElement> {
  const { default: QRCode } = await import('qrcode');
  const canvas = h('canvas', { 'data-testid': 'qr-code', role: 'img', 'aria-label': link });
  await QRCode.toCanvas(canvas, link, {
    errorCorrectionLevel: 'M',
    margin: QUIET_ZONE,
    scale: MODULE_PIXELS,
    color: { dark: '#000000', light: '#ffffff' },
  });
  // The encoder sets the canvas's CSS size to its pixels; the stylesheet sizes it to the screen instead.
  canvas.style.removeProperty('width');
  canvas.style.removeProperty('height');
  const close = h('button', { type: 'button', 'data-testid': 'qr-close', text: closeLabel });
  const dialog = h(
    'dialog',
    { class: 'qr-dialog', 'data-testid': 'qr-dialog', 'aria-label': title },
    h('h2', { text: title }),
    canvas,
    h('p', { class: 'qr-link', text: link }),
    close,
  );
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('click', (event) => {
    if (event.target === dialog) dialog.close();
  });
  dialog.addEventListener('close', () => dialog.remove());
  document.body.append(dialog);
  dialog.showModal();
  close.focus();
  return dialog;
}
