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
      ? `event_values = @(t, y, modes) ${column(events.map(parkedValue))};
% ode45's Events: the values, whether each stops the integration (a jump), and its direction.
events = @(t, y, modes) deal(event_values(t, y, modes), [${events.map((e) => (e.jump ? 1 : 0)).join('; ')}], [${events.map((e) => e.direction).join('; ')}]);
event_names = {${events.map((e) => `'${e.name}'`).join(', ')}};
% What each event does: a new state (or [] to record it only), then (mode, new value) rows.
jumps = {${jumps.join(', ')}};
jump_modes = {${events.map((e) => switches(e.jump?.modes)).join(', ')}};
`
      : '';

  // A text parameter may hold line breaks (a network): each line of the command stays a comment.
  const commented = request.command.replaceAll('\n', '\n%   ');
  return `% ${model.title} (${model.id}), as SimLab runs it, for MATLAB or GNU Octave.
%
% Reproduces: ${commented}
% Run: octave --no-gui --quiet ${model.id}.m > ${model.id}.csv
% Prints CSV on stdout in the columns of simlab run --format csv, and each event on stderr.
% ${plan.solverNote}
% h_step is NaN: ${plan.integrator} does not say which of its steps gives an output time.${system.note ? `\n% ${system.note}` : ''}

% Parameters and the values derived from them
${constantLines.join('\n')}

% Run settings
t_end = ${request.tEnd};
every = ${request.every};
rtol = ${solver.rtol};
atol = ${solver.atol};
max_step = ${system.maxStep ?? 'Inf'};
pick = @(v, k) v(k);
% ode45 warns at each terminal event that it stopped early: that is what the events ask of it.
warning('off', 'integrate_adaptive:unexpected_termination');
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
  plain = odeset('RelTol', rtol, 'AbsTol', atol, 'MaxStep', max_step);
  opts = plain;${events.length > 0 ? `\n  opts = odeset(opts, 'Events', @(t, y) events(t, y, current));` : ''}
  y_start = y;
  reached = stop;
  fired = 0;${
    events.length > 0
      ? `
  % Octave's ode45 looks at the events only at its outputs: given the sample times, it would miss a
  % contact shorter than their spacing. Given the segment's ends alone, its outputs are its own steps.
  [tt, yy, te, ye, ie] = ${plan.integrator}(@(t, y) rhs(t, y, current), [t, stop], y, opts);
  reached = tt(end);
  % The first jump after the segment's start. ode45 stops there, except on its first step, where
  % (MATLAB's rule, which Octave keeps) it only records it: both cases end the segment here.
  first = find(te(:)' > t_start & ~cellfun(@isempty, jumps(ie(:)')), 1);
  if ~isempty(first)
    fired = ie(first);
    % Octave's ode45 puts an event on the straight line across its step (MATLAB's finds the root):
    % the secant method on short integrations from the last output before it puts it on the solution.
    back = find(tt < te(first), 1, 'last');
    while true
      t_before = tt(back);
      y_before = yy(back, :)';
      s0 = t_before;
      g0 = pick(event_values(s0, y_before, current), fired);
      s1 = te(first);
      for iteration = 1:50
        [~, path] = ${plan.integrator}(@(t, y) rhs(t, y, current), [t_before, (t_before + s1) / 2, s1], y_before, plain);
        g1 = pick(event_values(s1, path(end, :)', current), fired);
        if g1 == 0 || g1 == g0 || (iteration > 1 && abs(s1 - s0) <= 1e-15 * max(1, abs(s1)))
          break
        end
        s2 = s1 - g1 * (s1 - s0) / (g1 - g0);
        s0 = s1;
        g0 = g1;
        s1 = s2;
      end
      if s1 > t_before || back == 1
        break
      end
      back = back - 1;
    end
    reached = max(s1, t_before);
  end
  % The events recorded up to the jump (a zero at the segment's start is the last segment's event).
  recorded = find(te(:)' > t_start);
  if fired > 0
    recorded = recorded(recorded <= first);
  end
  for j = recorded
    fprintf(2, 'event %s t=%.17g\\n', event_names{ie(j)}, te(j) + (fired > 0 && j == first) * (reached - te(j)));
  end`
      : ''
  }
  % The samples, and the state where the segment ends, on the solution from its start (three times or
  % more: given two, ode45 returns its own steps, the last of which may overshoot).
  [sample_times, path] = ${plan.integrator}(@(t, y) rhs(t, y, current), unique([t_start, (t_start + reached) / 2, due(due <= reached), reached]), y_start, plain);
  y = path(end, :)';
  % A sample at a switch or a jump belongs to the next segment, which starts from the new modes or state.
  for j = find(due < reached | (due == reached & reached == t_end))
    values = path(find(sample_times == due(j), 1), :)';
    rows(row, :) = [due(j), ${stateColumns}observe(due(j), values, current)', NaN];
    row = row + 1;
  end
  t = reached;
  jumped = fired > 0;
  if jumped
    y = jumps{fired}(t, y, modes);
    modes(jump_modes{fired}(:, 1)) = jump_modes{fired}(:, 2);
  end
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
