import { describe, expect, it } from 'vitest';
import { type ObservableInfo, type ParamValues, observableNamesOf } from '../../src/core/model';
import { modelDefaults, presetParams } from '../../src/core/params';
import { entries } from '../../src/models/registry';

const models = entries.map(({ model }) => model);

/** Every set of parameters a model's observables may be named for: the defaults, each preset, each choice. */
function parameterSets(model: (typeof models)[number]): ParamValues[] {
  const sets = [modelDefaults(model), ...model.presets.map((preset) => presetParams(model, preset))];
  for (const spec of model.params)
    for (const choice of spec.choices ?? []) sets.push({ ...modelDefaults(model), [spec.name]: choice });
  return sets;
}

function expectNamed(names: readonly string[], info: Readonly<Record<string, ObservableInfo>>): void {
  expect(Object.keys(info).sort()).toEqual([...names].sort());
  for (const name of names) {
    const { label, symbol, unit } = info[name]!;
    // A label is words for the reader, not the column's name; a unit is given, '1' where dimensionless.
    expect(label.trim(), `${name}'s label`).not.toBe('');
    expect(label, `${name}'s label`).not.toBe(name);
    expect(symbol.trim(), `${name}'s symbol`).not.toBe('');
    expect(unit.trim(), `${name}'s unit ('1' for dimensionless)`).not.toBe('');
    expect(unit, `${name}'s unit`).toBe(unit.trim());
  }
}

describe('every observable of every model has a label, a symbol and a unit', () => {
  it.each(models)('$id', (model) => {
    expectNamed(model.observableNames, model.observableInfo);
    for (const params of parameterSets(model))
      if (model.observableInfoFor) expectNamed(observableNamesOf(model, params), model.observableInfoFor(params));
  });

  it('the electrical analogies rename the drive and the coordinate, with their units', () => {
    const msd = models.find((model) => model.id === 'msd')!;
    const series = msd.observableInfoFor!({ ...modelDefaults(msd), analogy: 'series-rlc' });
    expect(series.F!.unit).toBe('V');
    expect(series.z_exact!.unit).toBe('C');
    expect(msd.observableInfo.F!.unit).toBe('N');
  });

  it('the readouts the issue named are labelled in words with their units', () => {
    const info = (id: string, name: string) => models.find((model) => model.id === id)!.observableInfo[name]!;
    expect(info('power-grid', 'delta12')).toMatchObject({ symbol: 'δ₁₂', unit: 'rad' });
    expect(info('kuramoto', 'psi')).toMatchObject({ symbol: 'ψ', unit: 'rad' });
    expect(info('heat-plate', 'T_center')).toMatchObject({ unit: '°C' });
    expect(info('pulley-chaos', 'H').label).toContain('energy');
  });
});
