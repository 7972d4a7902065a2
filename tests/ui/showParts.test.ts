import { describe, expect, it } from 'vitest';
import { entries } from '../../src/models/registry';
import { PART_NAMES, type PartCatalogue, hasSidePanel, parseShowParts } from '../../src/ui/showParts';

const pulley: PartCatalogue = {
  model: 'pulley-chaos',
  params: ['omega', 'x1', 'x2'],
  plots: ['poincare', 'path'],
  sweep: false,
  solver: true,
  timed: true,
};
const kuramoto: PartCatalogue = {
  model: 'kuramoto',
  params: ['K', 'N'],
  plots: ['order'],
  sweep: true,
  solver: false,
  timed: true,
};
const table: PartCatalogue = {
  model: 'finite-difference',
  params: ['f', 'x0'],
  plots: ['errors', 'slopes'],
  sweep: false,
  solver: false,
  timed: false,
};

describe('parseShowParts', () => {
  it('gives a table (no clock) no transport and no readouts, and embeds its canvas with its plots', () => {
    const page = parseShowParts(null, false, table);
    expect(page.selection).toMatchObject({ canvas: true, transport: false, readouts: false, explain: true });
    const embed = parseShowParts(null, true, table);
    expect(embed.selection).toMatchObject({ canvas: true, transport: false, readouts: false });
    expect([...embed.selection.plots]).toEqual(['errors']);
    const asked = parseShowParts('canvas,transport', false, table);
    expect(asked.errors).toEqual([expect.stringContaining("'transport'")]);
    expect(asked.selection.transport).toBe(false);
  });

  it('shows every part without show=, and only the canvas and transport in an embed', () => {
    const page = parseShowParts(null, false, kuramoto);
    expect(page.errors).toEqual([]);
    expect(page.selection).toMatchObject({ canvas: true, transport: true, readouts: true, explain: true, sweep: true });
    expect([...page.selection.controls]).toEqual(['K', 'N']);
    expect([...page.selection.plots]).toEqual(['order']);
    // The kuramoto model has no solver panel: asking for none is not an error, and none shows.
    expect(page.selection.solver).toBe(false);

    const embed = parseShowParts(null, true, pulley);
    expect(embed.errors).toEqual([]);
    expect(embed.selection).toMatchObject({ canvas: true, transport: true, readouts: false, explain: false });
    expect(embed.selection.controls.size + embed.selection.plots.size).toBe(0);
    expect(hasSidePanel(embed.selection)).toBe(false);
  });

  it('chooses single controls and plots, in any order, with blanks and repeats', () => {
    const { selection, errors } = parseShowParts(' plot:poincare , canvas,control:omega,canvas', true, pulley);
    expect(errors).toEqual([]);
    expect(selection).toMatchObject({ canvas: true, transport: false, presets: false, readouts: false });
    expect([...selection.controls]).toEqual(['omega']);
    expect([...selection.plots]).toEqual(['poincare']);
    expect(hasSidePanel(selection)).toBe(true);
  });

  it('takes whole groups: controls bring the presets, plots every plot', () => {
    const { selection, errors } = parseShowParts('controls,plots,solver', false, pulley);
    expect(errors).toEqual([]);
    expect(selection).toMatchObject({ presets: true, solver: true, canvas: false });
    expect([...selection.controls]).toEqual(pulley.params);
    expect([...selection.plots]).toEqual(pulley.plots);
  });

  it('refuses an unknown part with one message naming it and listing the allowed ones, and keeps the rest', () => {
    const { selection, errors } = parseShowParts('canvas,graphs', true, pulley);
    expect(selection.canvas).toBe(true);
    expect(errors).toHaveLength(1);
    expect(errors[0]).toContain("'graphs'");
    for (const part of [
      'canvas',
      'transport',
      'controls',
      'readouts',
      'plots',
      'explain',
      'control:<parameter>',
      'plot:<plot id>',
    ])
      expect(errors[0]).toContain(part);
    // The pulley has no sweep: it is not offered.
    expect(errors[0]).not.toContain('sweep');
  });

  it('names the model and its parameters or plots when a control or plot does not exist', () => {
    const control = parseShowParts('canvas,control:omgea', true, pulley).errors;
    expect(control).toEqual([expect.stringContaining("no parameter 'omgea'")]);
    expect(control[0]).toContain('omega, x1, x2');
    const plot = parseShowParts('plot:poincaré', true, pulley).errors;
    expect(plot[0]).toContain("no plot 'poincaré'");
    expect(plot[0]).toContain('poincare, path');
    expect(parseShowParts('sweep', true, pulley).errors[0]).toContain('pulley-chaos has no sweep');
    expect(parseShowParts('solver', true, kuramoto).errors[0]).toContain("unknown part 'solver'");
  });

  it('falls back to the defaults, and says so, when nothing named exists or show= is empty', () => {
    for (const raw of ['', ',', 'stage']) {
      const { selection, errors } = parseShowParts(raw, true, pulley);
      expect(selection).toMatchObject({ canvas: true, transport: true, readouts: false });
      expect(errors.length).toBeGreaterThan(0);
      expect(errors.join(' ')).toMatch(/show=/);
    }
  });

  it('cuts a very long part name in its message', () => {
    const { errors } = parseShowParts('x'.repeat(5000), true, pulley);
    expect(errors[0]!.length).toBeLessThan(400);
    expect(errors[0]).toContain('5000 characters');
  });

  it('offers every plain part on every model of the registry that has it', () => {
    for (const { model } of entries) {
      const catalogue: PartCatalogue = {
        model: model.id,
        params: model.params.map((spec) => spec.name),
        plots: [],
        sweep: true,
        solver: model.kind === 'ode',
        timed: model.kind !== 'table',
      };
      const { selection, errors } = parseShowParts(PART_NAMES.join(','), false, catalogue);
      // In the order show= names them: PART_NAMES's.
      const absent = PART_NAMES.filter(
        (part) =>
          (part === 'solver' && model.kind !== 'ode') ||
          (model.kind === 'table' && ['transport', 'readouts'].includes(part)),
      ).map((part) => `'${part}'`);
      expect(errors, model.id).toEqual(absent.map((part): unknown => expect.stringContaining(part)));
      expect(selection.controls.size, model.id).toBe(model.params.length);
    }
  });
});
