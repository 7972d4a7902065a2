/** The fastest of `repetitions` runs, in milliseconds: the least disturbed by the machine's noise. */
export function best(repetitions: number, run: () => void): number {
  let fastest = Number.POSITIVE_INFINITY;
  for (let i = 0; i < repetitions; i++) {
    const start = performance.now();
    run();
    fastest = Math.min(fastest, performance.now() - start);
  }
  return fastest;
}
