import type { CrossingEvent, OdeModel, ParamValues } from '../../src/core/model';

/** A small model for engine tests: the harmonic oscillator x'' = −x with a given set of events. */
export function oscillatorModel(events: (p: ParamValues) => CrossingEvent[], extra: Partial<OdeModel> = {}): OdeModel {
  return {
    kind: 'ode',
    id: 'test-oscillator',
    title: 'test oscillator',
    chapter: 'T',
    chapterTitle: 'tests',
    summary: '',
    params: [{ name: 'x0', label: 'x0', unit: '', kind: 'number', min: -10, max: 10, default: 1 }],
    presets: [],
    stateNames: ['x', 'v'],
    observableNames: ['E'],
    observableInfo: { E: { label: 'energy E', symbol: 'E', unit: 'J' } },
    invariants: [{ observable: 'E' }],
    eventNames: [],
    defaults: { tEnd: 10, every: 0.1 },
    solverDefaults: { method: 'dopri5', rtol: 1e-10, atol: 1e-12, dt: 0.01 },
    create: (p) => ({
      initialState: () => Float64Array.of(Number(p.x0), 0),
      derivative(_t, y, dydt) {
        dydt[0] = y[1]!;
        dydt[1] = -y[0]!;
      },
      observe(_t, y, out) {
        out[0] = 0.5 * (y[0]! ** 2 + y[1]! ** 2);
      },
      events: events(p),
    }),
    ...extra,
  };
}

export function crossing(
  name: string,
  direction: -1 | 0 | 1,
  value: (t: number, y: Float64Array) => number,
  action: CrossingEvent['action'] = 'record',
): CrossingEvent {
  return { name, direction, action, valueNames: ['x', 'v'], value, values: (_t, y, out) => out.set(y) };
}
