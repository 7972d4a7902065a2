import { describe, expect, it } from 'vitest';
import { findModel } from '../../src/models/registry';
import { pulleyChaos } from '../../src/models/pulley-chaos/model';
import { Store } from '../../src/store/store';
import { initialLabState, parseQuery, toQuery } from '../../src/store/urlState';

describe('URL state', () => {
  it('reads the example link of the issue', () => {
    const { state, errors } = parseQuery('?model=pulley-chaos&x1=1.6&x2=-0.4&omega=1', findModel);
    expect(errors).toEqual([]);
    expect(state).toMatchObject({ modelId: 'pulley-chaos', params: { x1: 1.6, x2: -0.4, omega: 1, v1: 0, v2: 0 } });
  });

  it('round-trips every setting through the query string', () => {
    const state = {
      ...initialLabState(pulleyChaos),
      params: { omega: 2.5, x1: 0.1, x2: -3.25, v1: 1e-3, v2: -9.5 },
      speed: 5,
      playing: false,
    };
    const query = toQuery({ ...state, solver: { method: 'rk4', rtol: 1e-7, atol: 1e-9, dt: 0.002 } }, pulleyChaos);
    const parsed = parseQuery(query, findModel);
    expect(parsed.errors).toEqual([]);
    expect(parsed.state).toEqual({ ...state, solver: { method: 'rk4', rtol: 1e-7, atol: 1e-9, dt: 0.002 } });
  });

  it('writes the solver keys as links have always had them: ode.method, ode.rtol, ode.atol, ode.dt', () => {
    const state = {
      ...initialLabState(pulleyChaos),
      solver: { method: 'dop853' as const, rtol: 1e-11, atol: 1e-12, dt: 0.001 },
    };
    const query = new URLSearchParams(toQuery(state, pulleyChaos));
    expect([...query].filter(([key]) => key.startsWith('ode.'))).toEqual([
      ['ode.method', 'dop853'],
      ['ode.rtol', '1e-11'],
      ['ode.atol', '1e-12'],
      ['ode.dt', '0.001'],
    ]);
  });

  it('names the parameter, the value and the range of a bad value, and uses the default', () => {
    const { state, errors } = parseQuery('?model=pulley-chaos&omega=12&x1=abc&ode.method=euler&speed=0', findModel);
    expect(state!.solver).not.toBeNull();
    expect(state!.params.omega).toBe(1);
    expect(state!.params.x1).toBe(1.6);
    expect(state!.solver!.method).toBe('dop853');
    expect(errors).toEqual([
      'omega=12 is not allowed: omega must be a number from 0.1 to 5 rad/s',
      'x1=abc is not allowed: x1 must be a number from -4 to 4 c',
      'ode.method=euler is not allowed: ode.method must be one of rk4, dopri5, dop853, vern7, vern9, rodas5p, radau9, auto',
      'speed=0 is not allowed: speed must be a number from 0.01 to 1000000 ×',
    ]);
  });

  it('takes the Verner pairs as methods', () => {
    for (const method of ['vern7', 'vern9']) {
      const { state, errors } = parseQuery(`?model=pulley-chaos&ode.method=${method}&ode.rtol=1e-12`, findModel);
      expect(errors).toEqual([]);
      expect(state!.solver).toMatchObject({ method, rtol: 1e-12 });
    }
  });

  it('reports unknown models and parameters', () => {
    expect(parseQuery('?model=warp-drive', findModel)).toEqual({
      state: null,
      errors: ["unknown model 'warp-drive': pick one from the gallery"],
    });
    expect(parseQuery('?model=pulley-chaos&mass=3', findModel).errors[0]).toMatch(/unknown parameter 'mass'/);
  });

  it('falls back to the defaults when parameters conflict', () => {
    const { state, errors } = parseQuery('?model=parabola-ball&x0=2&a=5', findModel);
    expect(errors[0]).toMatch(/not above the floor/);
    expect(state!.params.x0).toBe(0.3);
  });

  it('reads decimal and scientific notation only: hex, binary, octal, Infinity and blanks are refused', () => {
    const { state, errors } = parseQuery(
      '?model=pulley-chaos&omega=0x2&x1=0b1&x2=0o1&v1=Infinity&v2=&ode.rtol=1e-7&ode.atol=.5e-9',
      findModel,
    );
    expect(errors).toEqual([
      'omega=0x2 is not allowed: omega must be a number from 0.1 to 5 rad/s, written in decimal or scientific notation',
      'x1=0b1 is not allowed: x1 must be a number from -4 to 4 c, written in decimal or scientific notation',
      'x2=0o1 is not allowed: x2 must be a number from -4 to 4 c, written in decimal or scientific notation',
      'v1=Infinity is not allowed: v1 must be a number from -10 to 10 c/s',
      'v2= is not allowed: v2 must be a number from -10 to 10 c/s',
    ]);
    expect(state!.params).toEqual(initialLabState(pulleyChaos).params);
    expect(state!.solver).toMatchObject({ rtol: 1e-7, atol: 5e-10 });
  });

  it('refuses a key given twice, naming both values, and keeps the default', () => {
    const { state, errors } = parseQuery('?model=pulley-chaos&omega=2&x1=1&omega=3&speed=2&speed=4', findModel);
    expect(errors).toEqual([
      "omega is given 2 times ('2', '3'): give it once; the default is used",
      "speed is given 2 times ('2', '4'): give it once; the default is used",
    ]);
    expect(state!.params).toMatchObject({ omega: 1, x1: 1 });
    expect(state!.speed).toBe(initialLabState(pulleyChaos).speed);
  });

  it('refuses a repeated model, naming both, and shows the gallery', () => {
    expect(parseQuery('?model=pulley-chaos&model=kuramoto', findModel)).toEqual({
      state: null,
      errors: ["model is given 2 times ('pulley-chaos', 'kuramoto'): give it once"],
    });
  });

  it('cuts a huge value or key short in its message', () => {
    const huge = '9'.repeat(100_000);
    const { errors } = parseQuery(`?model=pulley-chaos&omega=${huge}&${huge}=1`, findModel);
    expect(errors).toHaveLength(2);
    for (const error of errors) {
      expect(error).toContain(`${'9'.repeat(40)}… (100000 characters)`);
      expect(error.length).toBeLessThan(300);
    }
    expect(parseQuery(`?model=${huge}`, findModel).errors[0]!.length).toBeLessThan(300);
  });

  it('starts from a preset, with the link’s own values over it', () => {
    const { state, errors } = parseQuery('?model=pendulum&preset=resonance&A=0.3', findModel);
    expect(errors).toEqual([]);
    expect(state!.params).toMatchObject({ alpha: 0.2, Omega: 3.1, theta0: 0, A: 0.3 });
    // What the preset leaves alone keeps its default.
    expect(state!.params.L).toBe(parseQuery('?model=pendulum', findModel).state!.params.L);
  });

  it('refuses an unknown preset, naming the ones there are, and keeps the defaults', () => {
    const { state, errors } = parseQuery('?model=pendulum&preset=wild&theta0=1', findModel);
    expect(errors).toEqual([
      expect.stringMatching(/^unknown preset 'wild' for pendulum \(ignored\): presets are small-swing, large-swing, /),
    ]);
    expect(state!.params.theta0).toBe(1);
    expect(parseQuery('?model=pendulum&preset=damped&preset=wild', findModel).errors).toEqual([
      expect.stringContaining("preset is given 2 times ('damped', 'wild')"),
    ]);
  });

  it('opens with the model’s opening preset when the link names no parameter and no preset', () => {
    const building = findModel('building')!;
    const opening = building.presets.find((preset) => preset.name === building.defaults.opening)!;
    expect(parseQuery('?model=building&speed=1', findModel).state!.params).toMatchObject(opening.values);
    // A link that names any parameter, or another preset, is taken as it is.
    expect(parseQuery('?model=building&zeta=0', findModel).state!.params.ground).toBe('none');
    expect(parseQuery('?model=building&preset=roof-pulled', findModel).state!.params).toMatchObject({
      ground: 'none',
      x1_0: 0.05,
    });
  });

  it('shows the gallery without a model', () => {
    expect(parseQuery('', findModel)).toEqual({ state: null, errors: [] });
  });
});

describe('store', () => {
  it('notifies subscribers with the new and previous state', () => {
    const store = new Store({ a: 1, b: 2 });
    const seen: [number, number][] = [];
    const unsubscribe = store.subscribe((state, previous) => seen.push([state.a, previous.a]));
    store.set({ a: 5 });
    unsubscribe();
    store.set({ a: 7 });
    expect(seen).toEqual([[5, 1]]);
    expect(store.get()).toEqual({ a: 7, b: 2 });
  });
});
