/**
 * The last `capacity` samples of a run, as a ring buffer of rows. Plots read columns from it a few
 * times a second; the canvas reads recent rows for trails.
 */
export class SampleHistory {
  private data: Float64Array;
  private start = 0;
  length = 0;

  constructor(
    readonly columns: readonly string[],
    readonly capacity: number,
  ) {
    this.data = new Float64Array(columns.length * capacity);
  }

  get width(): number {
    return this.columns.length;
  }

  push(samples: Float64Array, sampleWidth: number): void {
    if (sampleWidth !== this.width) return;
    const rows = samples.length / sampleWidth;
    // Each row takes the slot after the newest, so a frame's rows fill consecutive slots up to the
    // ring's end: one copy a stretch, not a view a row (a frame at speed max brings thousands).
    for (let r = 0; r < rows;) {
      const slot = (this.start + this.length) % this.capacity;
      const stretch = Math.min(rows - r, this.capacity - slot);
      this.data.set(samples.subarray(r * sampleWidth, (r + stretch) * sampleWidth), slot * sampleWidth);
      // The first rows of the stretch lengthen the history; once it is full, each drops the oldest.
      const added = Math.min(stretch, this.capacity - this.length);
      this.length += added;
      this.start = (this.start + stretch - added) % this.capacity;
      r += stretch;
    }
  }

  index(name: string): number {
    return this.columns.indexOf(name);
  }

  /** Value of column `column` in the i-th oldest row kept. */
  at(i: number, column: number): number {
    return this.data[((this.start + i) % this.capacity) * this.width + column]!;
  }

  /**
   * The newest `last` rows of one column (all kept rows by default), oldest first, thinned to at
   * most `points` values by taking every k-th row (always keeping the newest).
   */
  column(name: string, last = this.length, points = Number.POSITIVE_INFINITY): number[] {
    const column = this.index(name);
    if (column < 0) return [];
    const count = Math.min(last, this.length);
    const stride = Math.max(1, Math.ceil(count / points));
    const out: number[] = [];
    for (let i = (count - 1) % stride; i < count; i += stride) out.push(this.at(this.length - count + i, column));
    return out;
  }

  /**
   * A line through the newest `last` rows: column `x` against `value(row)` (row in `at`'s
   * numbering), thinned to at most about `points` points by keeping, of each run of rows, the
   * lowest and the highest value in their order, and the newest row. A spike narrower than the
   * thinning (a step size collapsing at a contact) stays on the plot; every k-th row would skip it.
   */
  extremes(
    x: string,
    value: (row: number) => number,
    last = this.length,
    points = Number.POSITIVE_INFINITY,
  ): { x: number[]; y: number[] } {
    const xColumn = this.index(x);
    const count = Math.min(last, this.length);
    const first = this.length - count;
    const line = { x: [] as number[], y: [] as number[] };
    if (xColumn < 0 || count === 0) return line;
    const add = (row: number, y: number) => {
      line.x.push(this.at(row, xColumn));
      line.y.push(y);
    };
    const bucket = count <= points ? 1 : Math.ceil(count / Math.max(1, Math.floor(points / 2)));
    for (let start = first; start < this.length; start += bucket) {
      const end = Math.min(this.length, start + bucket);
      let low = start;
      let high = start;
      let lowValue = value(start);
      let highValue = lowValue;
      for (let row = start + 1; row < end; row++) {
        const v = value(row);
        // NaN never wins a comparison: a bucket keeps its finite extremes.
        if (v < lowValue || Number.isNaN(lowValue)) [low, lowValue] = [row, v];
        if (v > highValue || Number.isNaN(highValue)) [high, highValue] = [row, v];
      }
      if (low === high) add(low, lowValue);
      else if (low < high) {
        add(low, lowValue);
        add(high, highValue);
      } else {
        add(high, highValue);
        add(low, lowValue);
      }
    }
    const newest = this.length - 1;
    if (line.x[line.x.length - 1] !== this.at(newest, xColumn)) add(newest, value(newest));
    return line;
  }

  /** How many of the newest rows have t ≥ `time` (the rows of a time window). */
  rowsSince(time: number): number {
    const t = this.index('t');
    let lo = 0;
    let hi = this.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (this.at(mid, t) < time) lo = mid + 1;
      else hi = mid;
    }
    return this.length - lo;
  }
}
