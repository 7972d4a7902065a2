import { HELPERS, type SymbolContext, printExpression } from './expressions';
import { type ScriptPlan, formatValue } from './plan';
import { modeIndex } from './python';
import type { ScriptLet } from './spec';

/**
 * The MATLAB/GNU Octave generator: ode45 with the run's tolerances and its Events option, restarted
 * at each jump and time event. Octave runs a script's functions only once defined, and MATLAB wants
 * them at its end, so every function here is an anonymous one: the state is y(k), the lets are
 * written out where they are used, and the constants are captured when each function is made.
 */

interface OctaveNames {
  readonly constants: ReadonlySet<string>;
  readonly vectors: ReadonlySet<string>;
  readonly plan: ScriptPlan;
  /** Lets known here, by name, and their printed text (already in parentheses). */
  readonly lets: Map<string, string>;
  readonly exact?: readonly string[];
  /** False for the constants and the initial values, which the state does not shadow. */
  readonly state: boolean;
}

function octaveContext(names: OctaveNames): SymbolContext {
  const { constants, vectors, plan, lets, exact } = names;
  const slot = (name: string) => (names.state ? plan.slots.find((s) => s.name === name) : undefined);
  return {
    symbol(name) {
      if (lets.has(name)) return lets.get(name);
      const state = slot(name);
      if (state)
        return state.size === 1 && !state.block
          ? `y(${state.offset + 1})`
          : `y(${state.offset + 1}:${state.offset + state.size})`;
      const mode = (plan.system.modes ?? []).findIndex((m) => m.name === name);
      if (mode >= 0) return `modes(${mode + 1})`;
      const component = exact?.indexOf(name) ?? -1;
      if (component >= 0) return `pick(exact(t), ${component + 1})`;
      if (name === 't' || constants.has(name)) return name;
      return undefined;
    },
    element(name, position) {
      const state = slot(name);
      if (state?.block) return `y(${state.offset + position})`;
      return vectors.has(name) ? `${name}(${position})` : undefined;
    },
  };
}

export function octaveScript(plan: ScriptPlan): string {
  const { system, request, slots } = plan;
  const { model, solver } = request;
  const events = system.events ?? [];
  const constants = new Set<string>();
  const vectors = new Set<string>();
  const constantLines = system.constants.map((constant) => {
    const value =
      typeof constant.value === 'string'
        ? printExpression(
            constant.value,
            'octave',
            octaveContext({ constants, vectors, plan, lets: new Map(), state: false }),
          )
        : formatValue(constant.value, 'octave');
    constants.add(constant.name);
    if (plan.vectors.has(constant.name)) vectors.add(constant.name);
    return `${constant.name} = ${value};${constant.note ? `  % ${constant.note}` : ''}`;
  });
  /** A printer with the lets written out in place (each in parentheses). */
  const printer = (extraLets: readonly ScriptLet[] = [], exact?: readonly string[]) => {
    const lets = new Map<string, string>();
    const names: OctaveNames = { constants, vectors, plan, lets, state: true, ...(exact ? { exact } : {}) };
    const context = octaveContext(names);
    for (const entry of [...(system.let ?? []), ...extraLets])
      lets.set(entry.name, `(${printExpression(entry.expr, 'octave', context)})`);
    return (expression: string) => printExpression(expression, 'octave', context);
  };
  const print = printer();
  const constantsOnly = (expression: string) =>
    printExpression(expression, 'octave', octaveContext({ constants, vectors, plan, lets: new Map(), state: false }));
  const column = (items: readonly string[]) => `[ ...\n  ${items.join('; ...\n  ')} ...\n]`;

  const exact = system.exact;
  const printObservable = printer([], exact?.names);
  const parkedValue = (event: (typeof events)[number]) => {
    const value = print(event.value);
    if (!event.when) return value;
    const active = Object.entries(event.when)
      .map(([mode, v]) => `(modes(${modeIndex(plan, mode) + 1}) == ${v})`)
      .join(' .* ');
    // Out of its mode the value is parked where it cannot cross in its direction.
    return `${active} .* (${value}) + (1 - ${active}) .* ${event.direction === 1 ? -1 : 1}`;
  };
  const jumps = events.map((event) => {
    if (!event.jump) return '[]';
    const printJump = printer(event.jump.let ?? []);
    const parts = slots.map((slot) => {
      const expression = event.jump!.state?.[slot.name];
      return expression !== undefined
        ? printJump(expression)
        : slot.block
          ? `y(${slot.offset + 1}:${slot.offset + slot.size})`
          : `y(${slot.offset + 1})`;
    });
    for (const name of Object.keys(event.jump.state ?? {}))
      if (!slots.some((s) => s.name === name))
        throw new Error(`${model.id}'s jump sets '${name}', which is not a state variable`);
    return `@(t, y, modes) ${column(parts)}`;
  });
  const switches = (entries: Readonly<Record<string, number>> | undefined) => {
    const pairs = Object.entries(entries ?? {}).map(([name, value]) => `${modeIndex(plan, name) + 1}, ${value}`);
    return pairs.length === 0 ? 'zeros(0, 2)' : `[${pairs.join('; ')}]`;
  };
  const stateOrder = slots.map((slot) => (slot.block ? `${slot.name} (${slot.size})` : slot.name)).join('; ');
  const stateColumns = plan.printsState ? "values', " : '';
  const eventSetup =
    events.length > 0
      ? `events = @(t, y, modes) deal( ...
  ${column(events.map(parkedValue))}, ...
  [${events.map((e) => (e.jump ? 1 : 0)).join('; ')}], [${events.map((e) => e.direction).join('; ')}]);
event_names = {${events.map((e) => `'${e.name}'`).join(', ')}};
% What each event does: a new state (or [] to record it only), then (mode, new value) rows.
jumps = {${jumps.join(', ')}};
jump_modes = {${events.map((e) => switches(e.jump?.modes)).join(', ')}};
`
      : '';

  return `% ${model.title} (${model.id}), as SimLab runs it, for MATLAB or GNU Octave.
%
% Reproduces: ${request.command}
% Run: octave --no-gui --quiet ${model.id}.m > ${model.id}.csv
% Prints CSV on stdout in the columns of simlab run --format csv, and each event on stderr.
% ${plan.solverNote}
% h_step is NaN: ode45 does not say which of its steps gives an output time.${system.note ? `\n% ${system.note}` : ''}

% Parameters and the values derived from them
${constantLines.join('\n')}

% Run settings
t_end = ${request.tEnd};
every = ${request.every};
rtol = ${solver.rtol};
atol = ${solver.atol};
max_step = ${system.maxStep ?? 'Inf'};
pick = @(v, k) v(k);
${plan.helpers.map((name) => `${HELPERS[name]!.octave}\n`).join('')}${
    exact
      ? `% The exact solution of the linear part: x(t) = expm(A t) x0, x = (${exact.names.join(', ')})
exact_matrix = [ ...
${exact.matrix.map((row) => `  ${row.map(constantsOnly).join(', ')}`).join('; ...\n')} ...
];
exact_initial = [${exact.initial.map(constantsOnly).join('; ')}];
exact = @(t) expm(exact_matrix * t) * exact_initial;
`
      : ''
  }
% The state y = [${stateOrder}]
rhs = @(t, y, modes) ${column(system.state.map((s) => print(s.rate)))};
observe = @(t, y, modes) ${column(system.observables.map(printObservable))};
${eventSetup}
y = ${column(system.state.map((s) => constantsOnly(s.initial)))};
modes = [${plan.initialModes.join(', ')}];
% Time events: the integration stops there, the modes switch, and it restarts.
pending = [${plan.timeEvents.map((e) => e.time).join(', ')}];
pending_names = {${plan.timeEvents.map((e) => `'${e.name}'`).join(', ')}};
pending_modes = {${plan.timeEvents.map((e) => switches(e.modes)).join(', ')}};
for j = find(pending <= 0)
  modes(pending_modes{j}(:, 1)) = pending_modes{j}(:, 2);
end
pending_modes = pending_modes(pending > 0);
pending_names = pending_names(pending > 0);
pending = pending(pending > 0);

times = [];
count = 0;
while count * every <= t_end
  times(end + 1) = count * every;
  count = count + 1;
end
if times(end) < t_end
  times(end + 1) = t_end;
end
rows = zeros(numel(times), ${plan.columns.length});
row = 1;
t = 0;
while true
  stop = min([pending, t_end]);
  due = times(row:end);
  due = due(due <= stop);
  current = modes;
  t_start = t;
  opts = odeset('RelTol', rtol, 'AbsTol', atol, 'MaxStep', max_step);${
    events.length > 0 ? `\n  opts = odeset(opts, 'Events', @(t, y) events(t, y, current));` : ''
  }
  [tt, yy, te, ye, ie] = ode45(@(t, y) rhs(t, y, current), unique([t, due, stop]), y, opts);
  reached = tt(end);
  [found, where] = ismember(due, tt);
  for j = find(found)
    values = yy(where(j), :)';
    rows(row, :) = [due(j), ${stateColumns}observe(due(j), values, current)', NaN];
    row = row + 1;
  end
  y = yy(end, :)';
  t = reached;
  jumped = false;${
    events.length > 0
      ? `
  for j = find(te(:)' > t_start)  % a zero at the segment's start is the last segment's event
    fprintf(2, 'event %s t=%.17g\\n', event_names{ie(j)}, te(j));
  end
  if ~isempty(ie) && te(end) == reached && ~isempty(jumps{ie(end)})
    y = jumps{ie(end)}(t, y, modes);
    modes(jump_modes{ie(end)}(:, 1)) = jump_modes{ie(end)}(:, 2);
    jumped = true;
  end`
      : ''
  }
  if jumped
    continue
  elseif ~isempty(pending) && reached == min(pending)
    for j = find(pending == reached)
      fprintf(2, 'event %s t=%.17g\\n', pending_names{j}, reached);
      modes(pending_modes{j}(:, 1)) = pending_modes{j}(:, 2);
    end
    keep = pending ~= reached;
    pending = pending(keep);
    pending_names = pending_names(keep);
    pending_modes = pending_modes(keep);
  else
    break
  end
end

printf('%s\\n', '${plan.columns.join(',')}');
printf([repmat('%.17g,', 1, ${plan.columns.length - 1}), '%.17g\\n'], rows(1:row - 1, :)');
`;
}
