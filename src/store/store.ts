/** A minimal observable store for the page's slow state (model, parameters, playback, solver). */
export class Store<State extends object> {
  private readonly listeners = new Set<(state: State, previous: State) => void>();
  constructor(private state: State) {}

  get(): State {
    return this.state;
  }

  set(patch: Partial<State>): void {
    const previous = this.state;
    this.state = { ...previous, ...patch };
    for (const listener of this.listeners) listener(this.state, previous);
  }

  subscribe(listener: (state: State, previous: State) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }
}
