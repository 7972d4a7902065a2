import { pageSampling, samplesTo } from '../engine/sampling';
import { type ExportFiles, type ExportRecipe, commandLine, endTimeOf } from '../engine/exportRecipe';
import type { ExportAnswer, ExportRequest } from '../engine/export.worker';
import { copyText, h } from './dom';
import type { Lab } from './lab';
import { plotImage } from './plotImage';
import { showQrDialog } from './qr';
import { strings } from './strings';

const text = strings.exporting;

/** Runs exports in a worker of their own, one at a time, so the page's run and its frames go on meanwhile. */
class ExportWorker {
  private worker: Worker | null = null;
  private request = 0;
  private readonly waiting = new Map<
    number,
    { resolve(files: ExportFiles): void; reject(error: Error): void; progress(t: number): void }
  >();

  run(recipe: ExportRecipe, progress: (t: number) => void): Promise<ExportFiles> {
    const worker = (this.worker ??= this.start());
    const request = ++this.request;
    return new Promise((resolve, reject) => {
      this.waiting.set(request, { resolve, reject, progress });
      worker.postMessage({ request, recipe } satisfies ExportRequest);
    });
  }

  /** Ends every export under way, each failing with `reason`; the next one starts a fresh worker. */
  stop(reason: Error): void {
    this.worker?.terminate();
    this.worker = null;
    for (const pending of this.waiting.values()) pending.reject(reason);
    this.waiting.clear();
  }

  private start(): Worker {
    const worker = new Worker(new URL('../engine/export.worker.ts', import.meta.url), { type: 'module' });
    worker.onmessage = (event: MessageEvent<ExportAnswer>) => {
      const answer = event.data;
      const pending = this.waiting.get(answer.request);
      if (!pending) return;
      if (answer.kind === 'progress') return pending.progress(answer.t);
      this.waiting.delete(answer.request);
      if (answer.kind === 'done') pending.resolve({ csv: answer.csv, json: answer.json });
      else pending.reject(new Error(answer.message));
    };
    worker.onerror = (event) => {
      // A worker that cannot run fails every export it holds.
      event.preventDefault();
      this.stop(new Error(event.message || 'the export worker failed'));
    };
    return worker;
  }
}

/** Saves `blob` as a download named `file`. */
function download(blob: Blob, file: string): void {
  const url = URL.createObjectURL(blob);
  const link = h('a', { href: url, download: file, hidden: true });
  document.body.append(link);
  link.click();
  link.remove();
  // The download has taken the blob once the click is handled; the URL is freed after.
  setTimeout(() => URL.revokeObjectURL(url), 0);
}

const errorText = (error: unknown) => (error instanceof Error ? error.message : String(error));

/**
 * The most rows a page exports: the CSV and the JSON of a run are made whole in memory, and past
 * about this many (100–300 MB of text) a tab runs out of it. The command line streams longer runs.
 */
export const EXPORT_MAX_ROWS = 1_000_000;

/** Thrown to end an export the reader cancelled. */
class Cancelled extends Error {}

/**
 * The page's "Export and share" menu, for the top bar's toolbar: the run's CSV and JSON from t = 0
 * to now (made again in a worker by the command line's own code, so they are byte for byte what
 * the copied command prints), the command line, a PNG of the canvas, PNG and SVG of each plot,
 * the link and its QR code. A run changed by painting says that its link does not reproduce it.
 */
export function exportPanel(lab: Lab, drawPlotNow: (id: string) => Promise<void>): HTMLElement {
  const { model } = lab;
  const worker = new ExportWorker();
  lab.own(() => worker.stop(new Error('the page was closed')));

  const note = h('p', { class: 'export-note', 'data-testid': 'export-note' });
  const status = h('p', { class: 'export-status', role: 'status', 'data-testid': 'export-status' });
  const fallback = h('textarea', {
    class: 'export-fallback',
    'data-testid': 'copy-fallback',
    readonly: true,
    rows: 3,
    hidden: true,
    'aria-label': strings.exporting.menu,
  });
  const button = (testid: string, label: string) => h('button', { type: 'button', 'data-testid': testid, text: label });
  const csvButton = button('export-csv', text.csv);
  const jsonButton = button('export-json', text.json);
  const commandButton = button('copy-command', text.copyCommand);
  const pngButton = button('export-png', text.canvasPng);
  const plotSelect = h('select', { 'data-testid': 'export-plot', 'aria-label': text.plot });
  const plotPngButton = button('export-plot-png', text.plotPng);
  const plotSvgButton = button('export-plot-svg', text.plotSvg);
  const linkButton = button('copy-link', text.copyLink);
  const qrButton = button('show-qr', text.qr);
  const cancelButton = h('button', { type: 'button', 'data-testid': 'export-cancel', text: text.cancel, hidden: true });

  const group = (title: string, ...children: HTMLElement[]) =>
    h('div', { class: 'export-group', role: 'group', 'aria-label': title }, h('span', { text: title }), ...children);
  const panel = h(
    'div',
    { class: 'export-panel' },
    group(text.data, csvButton, jsonButton, cancelButton, commandButton),
    group(text.images, pngButton, plotSelect, plotPngButton, plotSvgButton),
    group(text.share, linkButton, qrButton),
    note,
    status,
    fallback,
  );
  const summary = h('summary', { 'data-testid': 'export-menu', text: text.menu });
  const menu = h('details', { class: 'export-menu' }, summary, panel);

  const say = (message: string) => {
    status.textContent = message;
  };

  /** The painting the current run has had, each action with its time once the worker has told it. */
  const painting = () => lab.interactionLog();
  const showNote = () => {
    const count = painting().length;
    note.textContent = count > 0 ? text.painted(count) : text.reproducible;
    note.classList.toggle('warn', count > 0);
  };
  lab.on('restart', showNote);
  lab.on('frame', () => {
    // Only a change of the painting's count changes the note: most frames leave it be.
    if (menu.open && note.classList.contains('warn') !== painting().length > 0) showNote();
  });

  /** A frame, once: the times of the latest pointer actions arrive with it. */
  const nextFrame = () =>
    new Promise<void>((resolve) => {
      const off = lab.on('frame', () => {
        off();
        resolve();
      });
    });

  /** The run from t = 0 to the page's time now, and its painting; null before the first frame. */
  const recipe = async (): Promise<(ExportRecipe & { readonly endText: string }) | null> => {
    if (painting().some((entry) => entry.t === null)) await nextFrame();
    const latest = lab.latest;
    if (!latest) return null;
    const end = endTimeOf(latest.t);
    const interactions = painting().flatMap((entry) =>
      entry.t === null ? [] : [{ t: entry.t, action: entry.action }],
    );
    return {
      modelId: model.id,
      params: lab.params,
      solver: lab.solver,
      tEnd: end.value,
      ...pageSampling(model, lab.params),
      interactions,
      endText: end.text,
    };
  };

  let cached: { key: string; files: ExportFiles } | null = null;
  let busy = false;
  const exportData = async (format: 'csv' | 'json') => {
    if (busy) return;
    const wanted = await recipe();
    if (!wanted) return say(text.noRun);
    const { endText, ...run } = wanted;
    // A table's rows are fixed by its parameters; a run's by its end time and sampling.
    const rows = model.kind === 'table' ? 0 : samplesTo(run.tEnd, { every: run.every, perDecade: run.perDecade ?? 0 });
    if (rows > EXPORT_MAX_ROWS) return say(text.tooLong(rows, endText, run.every, EXPORT_MAX_ROWS));
    const key = JSON.stringify(run);
    busy = true;
    csvButton.disabled = jsonButton.disabled = true;
    cancelButton.hidden = false;
    try {
      say(text.preparing(format.toUpperCase(), '0', endText));
      const files =
        cached?.key === key
          ? cached.files
          : await worker.run(run, (t) =>
              say(text.preparing(format.toUpperCase(), String(Number(t.toPrecision(4))), endText)),
            );
      cached = { key, files };
      // A table is the same whatever the page's time, which it does not have.
      const file = model.kind === 'table' ? `${model.id}.${format}` : `${model.id}-t${endText}.${format}`;
      download(new Blob([files[format]], { type: format === 'csv' ? 'text/csv' : 'application/json' }), file);
      say(text.saved(file));
    } catch (error) {
      say(
        error instanceof Cancelled
          ? text.cancelled(format.toUpperCase())
          : text.failed(format.toUpperCase(), errorText(error)),
      );
    } finally {
      busy = false;
      csvButton.disabled = jsonButton.disabled = false;
      cancelButton.hidden = true;
    }
  };

  /** Copies `value` to the clipboard, and says so; where the browser refuses, it is shown selected for Ctrl+C instead. */
  const copy = async (value: string, what: string, done = text.copied(what)) =>
    say((await copyText(value, fallback)) ? done : text.clipboardRefused(what.toLowerCase()));

  const link = () => window.location.href;

  lab.listen(cancelButton, 'click', () => worker.stop(new Cancelled()));
  lab.listen(csvButton, 'click', () => void exportData('csv'));
  lab.listen(jsonButton, 'click', () => void exportData('json'));
  lab.listen(commandButton, 'click', () => {
    void recipe().then((wanted) => {
      if (!wanted) return say(text.noRun);
      const painted = (wanted.interactions?.length ?? 0) > 0;
      return copy(commandLine(model, wanted), text.copyCommand, painted ? text.commandWithoutPainting : undefined);
    });
  });
  lab.listen(linkButton, 'click', () => void copy(link(), 'Link'));
  lab.listen(qrButton, 'click', () => {
    menu.open = false;
    showQrDialog(link(), text.qrTitle, text.close).then(
      (dialog) => lab.own(() => dialog.close()),
      (error: unknown) => say(text.imageFailed(errorText(error))),
    );
  });

  const time = () => endTimeOf(lab.latest?.t ?? 0).text;
  lab.listen(pngButton, 'click', () => {
    const canvas = document.querySelector<HTMLCanvasElement>('[data-testid="stage"]');
    if (!canvas) return say(text.imageFailed(text.noCanvas));
    const file = `${model.id}-t${time()}.png`;
    canvas.toBlob(
      (blob) => (blob ? (download(blob, file), say(text.saved(file))) : say(text.imageFailed(text.noImage))),
      'image/png',
    );
  });

  /** The plots on the page now, by their test id, titled as their elements are labelled. */
  const plots = () => [...document.querySelectorAll<HTMLElement>('.plot-area[data-testid^="plot-"]')];
  const fillPlots = () => {
    const chosen = plotSelect.value;
    plotSelect.replaceChildren(
      ...plots().map((element) =>
        h('option', {
          value: element.dataset.testid!,
          text: element.getAttribute('aria-label') ?? element.dataset.testid!,
        }),
      ),
    );
    if (chosen) plotSelect.value = chosen;
    const none = plotSelect.options.length === 0;
    plotSelect.disabled = plotPngButton.disabled = plotSvgButton.disabled = none;
  };
  const exportPlot = async (format: 'png' | 'svg') => {
    const element = plots().find((candidate) => candidate.dataset.testid === plotSelect.value);
    if (!element) return say(text.imageFailed(text.choosePlot));
    const file = `${model.id}-${element.dataset.testid!.slice('plot-'.length)}-t${time()}.${format}`;
    try {
      // A plot off the screen may be a few seconds behind the run: the image is of the run now.
      await drawPlotNow(element.dataset.testid!.slice('plot-'.length));
      download(await plotImage(element, format), file);
      say(text.saved(file));
    } catch (error) {
      say(text.imageFailed(errorText(error)));
    }
  };
  lab.listen(plotPngButton, 'click', () => void exportPlot('png'));
  lab.listen(plotSvgButton, 'click', () => void exportPlot('svg'));

  lab.listen(menu, 'toggle', () => {
    if (!menu.open) return;
    showNote();
    fillPlots();
  });
  // A click outside the open menu or Escape closes it, as any menu does.
  lab.listen(document, 'pointerdown', (event) => {
    if (menu.open && !menu.contains(event.target as Node)) menu.open = false;
  });
  lab.listen(menu, 'keydown', (event) => {
    if ((event as KeyboardEvent).key !== 'Escape' || !menu.open) return;
    menu.open = false;
    summary.focus();
  });
  showNote();
  return menu;
}
