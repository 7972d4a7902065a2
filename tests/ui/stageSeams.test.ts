import { describe, expect, it } from 'vitest';
import { observableNamesOf } from '../../src/core/model';
import { modelDefaults } from '../../src/core/params';
import { entries } from '../../src/models/registry';
import type { ViewContext } from '../../src/ui/modelView';
import { lightTheme } from '../../src/ui/theme';

/** The defaults' start, as the page shows it before the first step: the state and the observables. */
function startOf(entry: (typeof entries)[number]) {
  const { model } = entry;
  const params = modelDefaults(model);
  const observables = new Float64Array(observableNamesOf(model, params).length);
  if (model.kind === 'ode') {
    const system = model.create(params);
    const state = system.initialState();
    system.observe(
      0,
      state,
      observables,
      Int32Array.from(system.modes ?? [], (mode) => mode.initial),
    );
    return { params, state, observables };
  }
  if (model.kind === 'table') {
    observables.set(model.table(params)[0]!.subarray(1));
    return { params, state: new Float64Array(0), observables };
  }
  const system = model.create(params);
  system.observe(0, observables);
  return { params, state: system.state, observables };
}

async function viewOf(entry: (typeof entries)[number]) {
  const params = modelDefaults(entry.model);
  const context: ViewContext = {
    theme: lightTheme,
    params: () => params,
    solver: () => (entry.model.kind === 'ode' ? entry.model.solverDefaults : null),
    interact: () => undefined,
    invalidatePlots: () => undefined,
    onDispose: () => undefined,
  };
  return (await entry.loadView())(context);
}

/** A hit area of a finger's width at a typical stage scale. */
const UNITS_PER_PIXEL = 0.005;

describe('the stage seams of every view', () => {
  for (const entry of entries)
    it(`${entry.model.id}: every body a pointer drags can be held from the keyboard, and the stage can be described`, async () => {
      const view = await viewOf(entry);
      const { params, state, observables } = startOf(entry);
      if (view.grab) {
        const handles = view.handles?.({ state, params, unitsPerPixel: UNITS_PER_PIXEL }) ?? [];
        expect(handles.length, 'a view that grabs gives the keyboard its handles').toBeGreaterThan(0);
        for (const handle of handles) {
          const grab = view.grab({ ...handle, unitsPerPixel: UNITS_PER_PIXEL, state, params });
          expect(grab, `${handle.label} is taken at its handle`).not.toBeNull();
          for (const value of Object.values(grab!.move(handle.x, handle.y))) expect(Number.isFinite(value)).toBe(true);
        }
      }
      const observable = (name: string) => observables[entry.model.observableNames.indexOf(name)] ?? Number.NaN;
      const sentence = view.describe?.({ t: 0, state, observables, params, observable });
      if (sentence !== undefined) {
        expect(sentence.length).toBeGreaterThan(0);
        expect(sentence).not.toMatch(/NaN|undefined|Infinity/);
      }
    });
});
