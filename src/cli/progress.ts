/** Where a progress line is drawn: a terminal's stderr. The text carries its own carriage returns. */
export type ProgressSink = (text: string) => void;

/** A sink on `stream` when it is a terminal; none when it is a file or a pipe, where a redrawn line is noise. */
export function terminalProgress(stream: {
  readonly isTTY?: boolean;
  write(text: string): unknown;
}): ProgressSink | undefined {
  return stream.isTTY === true ? (text) => void stream.write(text) : undefined;
}

/** A run shorter than this shows no progress: it would flash and vanish. */
const SHOW_AFTER_MS = 2000;
/** The line is redrawn at most this often. */
const REDRAW_MS = 200;
const BAR_WIDTH = 20;

/** One line on the terminal, redrawn in place with `\r`: a bar, the share done and what the caller adds. */
export class ProgressLine {
  private readonly started: number;
  private drawnAt = Number.NEGATIVE_INFINITY;
  private width = 0;

  constructor(
    private readonly sink: ProgressSink | undefined,
    private readonly now: () => number,
  ) {
    this.started = now();
  }

  /** `fraction` of the work is done; `detail` follows the bar (the rate, the time left). */
  update(fraction: number, detail: string): void {
    if (!this.sink) return;
    const now = this.now();
    if (now - this.started < SHOW_AFTER_MS || now - this.drawnAt < REDRAW_MS) return;
    this.drawnAt = now;
    const share = Math.min(1, Math.max(0, fraction));
    const filled = Math.round(share * BAR_WIDTH);
    const line = `simlab: [${'#'.repeat(filled)}${'.'.repeat(BAR_WIDTH - filled)}] ${(share * 100).toFixed(0).padStart(3)}%  ${detail}`;
    this.sink(`\r${line.padEnd(this.width)}`);
    this.width = line.length;
  }

  /** Wipes the line, so what comes next on stderr starts clean. */
  clear(): void {
    if (this.width > 0) this.sink?.(`\r${' '.repeat(this.width)}\r`);
    this.width = 0;
  }
}

/** A wall time as a person reads it: seconds, minutes, hours, days or years. */
export function formatDuration(seconds: number): string {
  if (!Number.isFinite(seconds)) return 'forever';
  if (seconds < 120) return `${seconds < 10 ? seconds.toFixed(1) : Math.round(seconds)} s`;
  if (seconds < 7200) return `${Math.round(seconds / 60)} min`;
  if (seconds < 172800) return `${Math.round(seconds / 3600)} h`;
  if (seconds < 2 * 31557600) return `${Math.round(seconds / 86400)} days`;
  return `${Number((seconds / 31557600).toPrecision(2))} years`;
}
