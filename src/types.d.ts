declare module 'plotly.js-basic-dist-min' {
  /** The few Plotly calls the lab makes; the library ships no types for its minified bundle. */
  interface PlotlyStatic {
    react(element: HTMLElement, data: object[], layout: object, config?: object): Promise<unknown>;
    purge(element: HTMLElement): void;
    Plots: { resize(element: HTMLElement): void };
  }
  const Plotly: PlotlyStatic;
  export default Plotly;
}
