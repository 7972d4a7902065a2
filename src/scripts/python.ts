import { HELPERS, type SymbolContext, neededLets, printExpression } from './expressions';
import { type ScriptPlan, formatValue } from './plan';
import type { ScriptLet } from './spec';

/**
 * The Python generator: scipy's solve_ivp (DOP853) with the run's tolerances, an event loop that
 * restarts the integration at each jump and time event, and the samples printed as CSV in the
 * columns of `simlab run --format csv`; events go to stderr.
 */

const INDENT = '    ';

/** Names in Python: every known symbol as itself, a vector's element 0-based. */
function pythonContext(known: ReadonlySet<string>, vectors: ReadonlySet<string>): SymbolContext {
  return {
    symbol: (name) => (known.has(name) ? name : undefined),
    element: (name, position) => (vectors.has(name) ? `${name}[${position - 1}]` : undefined),
  };
}

export function pythonScript(plan: ScriptPlan): string {
  const { system, request, slots } = plan;
  const { model, solver } = request;
  const modes = system.modes ?? [];
  const lets = system.let ?? [];
  const events = system.events ?? [];
  const constantNames = new Set<string>();
  const vectors = new Set<string>();
  const constantLines = system.constants.map((constant) => {
    const context = pythonContext(constantNames, vectors);
    const value =
      typeof constant.value === 'string'
        ? printExpression(constant.value, 'python', context)
        : formatValue(constant.value, 'python');
    constantNames.add(constant.name);
    if (plan.vectors.has(constant.name)) vectors.add(constant.name);
    return `${constant.name} = ${value}${constant.note ? `  # ${constant.note}` : ''}`;
  });
  const constantContext = pythonContext(constantNames, vectors);
  const blocks = new Set(slots.filter((slot) => slot.block).map((slot) => slot.name));
  const inner = new Set([
    ...constantNames,
    't',
    ...slots.map((s) => s.name),
    ...modes.map((m) => m.name),
    ...lets.map((l) => l.name),
  ]);
  const innerVectors = new Set([...vectors, ...blocks]);
  const print = (expression: string, names: ReadonlySet<string> = inner) =>
    printExpression(expression, 'python', pythonContext(names, innerVectors));

  const unpack = unpackState(plan);
  const unpackModes =
    modes.length === 0
      ? []
      : [modes.length === 1 ? `${modes[0]!.name} = modes[0]` : `${modes.map((m) => m.name).join(', ')} = modes`];
  /** The lets the expressions need, each printed once its own symbols are known. */
  const letLines = (all: readonly ScriptLet[], names: Set<string>, uses: readonly string[]) =>
    neededLets(all, uses).map((entry) => {
      const line = `${entry.name} = ${print(entry.expr, names)}`;
      names.add(entry.name);
      return line;
    });
  const body = (lines: readonly string[]) => lines.map((line) => INDENT + line).join('\n');
  const rates = system.state.map((variable) => print(variable.rate));
  const returnRates = plan.slots.some((slot) => slot.block)
    ? `return np.hstack((\n${INDENT}${INDENT}${rates.join(`,\n${INDENT}${INDENT}`)},\n${INDENT}))`
    : `return [\n${INDENT}${INDENT}${rates.join(`,\n${INDENT}${INDENT}`)},\n${INDENT}]`;

  const exact = system.exact;
  const observeNames = new Set([...inner, ...(exact?.names ?? [])]);
  const exactLines = exact ? [`${exact.names.join(', ')} = expm(exact_matrix * t) @ exact_initial`] : [];

  const eventFunctions = events.map((event, i) => {
    const parked = event.when
      ? [
          `if not (${Object.entries(event.when)
            .map(([mode, value]) => `${mode} == ${value}`)
            .join(' and ')}):`,
          `${INDENT}return ${event.direction === 1 ? '-1.0' : '1.0'}  # parked: not this event's mode`,
        ]
      : [];
    const lines = [
      ...unpack,
      ...unpackModes,
      ...parked,
      ...letLines(lets, new Set(inner), [event.value]),
      `return ${print(event.value)}`,
    ];
    return `def event_${i}(t, state, modes):  # ${event.name}\n${body(lines)}`;
  });
  const jumpFunctions = events.flatMap((event, i) => {
    const jump = event.jump;
    if (!jump) return [];
    const names = new Set(inner);
    const lines = [
      ...unpack,
      ...unpackModes,
      ...letLines(jump.let ?? [], names, Object.values(jump.state ?? {})),
      'new = np.array(state, dtype=float)',
      ...Object.entries(jump.state ?? {}).map(([name, expression]) => {
        const slot = slots.find((s) => s.name === name);
        if (!slot) throw new Error(`${model.id}'s jump sets '${name}', which is not a state variable`);
        const place = slot.block ? `${slot.offset}:${slot.offset + slot.size}` : String(slot.offset);
        return `new[${place}] = ${printExpression(expression, 'python', pythonContext(names, innerVectors))}`;
      }),
      'modes = list(modes)',
      ...Object.entries(jump.modes ?? {}).map(([name, value]) => `modes[${modeIndex(plan, name)}] = ${value}`),
      'return new, modes',
    ];
    return [`def jump_${i}(t, state, modes):  # ${event.name}\n${body(lines)}`];
  });
  const eventTable = events.map(
    (event, i) => `    ('${event.name}', event_${i}, ${event.direction}, ${event.jump ? `jump_${i}` : 'None'}),`,
  );
  const timeTable = plan.timeEvents.map(
    (event) =>
      `    ('${event.name}', ${event.time}, (${Object.entries(event.modes)
        .map(([name, value]) => `(${modeIndex(plan, name)}, ${value})`)
        .join(', ')},)),`,
  );
  const initial = system.state.map((variable) => printExpression(variable.initial, 'python', constantContext));
  const initialState = slots.some((slot) => slot.block)
    ? `np.hstack((${initial.join(', ')}))`
    : `np.array([${initial.join(', ')}], dtype=float)`;
  const stateColumns = plan.printsState ? '*values, ' : '';

  // In the docstring a text parameter's backslashes stay themselves and no """ ends it early.
  const docstringCommand = request.command.replaceAll('\\', '\\\\').replaceAll('"""', '\\"\\"\\"');
  return `#!/usr/bin/env python3
"""${model.title} (${model.id}), as SimLab runs it.

Reproduces: ${docstringCommand}
Prints CSV on stdout in the columns of \`simlab run --format csv\`, and each event on stderr.
${plan.solverNote}
h_step is the size of this script's own solver step across each sample.${system.note ? `\n${system.note}` : ''}
"""
import sys

import numpy as np
from scipy.integrate import solve_ivp${exact ? '\nfrom scipy.linalg import expm' : ''}

# Parameters and the values derived from them
${constantLines.join('\n')}

# Run settings
t_end, every = ${request.tEnd}, ${request.every}
rtol, atol = ${solver.rtol}, ${solver.atol}
max_step = ${system.maxStep ?? 'np.inf'}
${plan.helpers.map((name) => `\n${HELPERS[name]!.python}\n`).join('')}${
    exact
      ? `
# The exact solution of the linear part: x(t) = expm(A t) x0, x = (${exact.names.join(', ')})
exact_matrix = np.array([
${exact.matrix.map((row) => `    [${row.map((entry) => printExpression(entry, 'python', constantContext)).join(', ')}],`).join('\n')}
])
exact_initial = np.array([${exact.initial.map((entry) => printExpression(entry, 'python', constantContext)).join(', ')}])
`
      : ''
  }

def rhs(t, state, modes):
${body([
  ...unpack,
  ...unpackModes,
  ...letLines(
    lets,
    new Set(inner),
    system.state.map((s) => s.rate),
  ),
  returnRates,
])}


def observe(t, state, modes):
${body([...unpack, ...unpackModes, ...letLines(lets, new Set(inner), system.observables), ...exactLines, `return [${system.observables.map((o) => print(o, observeNames)).join(', ')}]`])}

${[...eventFunctions, ...jumpFunctions].map((f) => `\n${f}\n`).join('')}
# (name, value function, direction, jump or None): a jump stops the integration, changes the state, and it restarts.
EVENTS = ${list(eventTable)}
# (name, time, (mode index, new value)...): the integration stops there, the modes switch, it restarts.
TIME_EVENTS = ${list(timeTable)}
HEADER = '${plan.columns.join(',')}'


def sample_times():
    times, k = [], 0
    while k * every <= t_end:
        times.append(k * every)
        k += 1
    if times[-1] < t_end:
        times.append(t_end)
    return times


def located(function, direction, terminal, modes):
    event = lambda t, y: function(t, y, modes)
    event.direction = direction
    event.terminal = terminal
    return event


def simulate():
    state = ${initialState}
    modes = [${plan.initialModes.join(', ')}]
    pending = []
    for name, time, switches in TIME_EVENTS:
        if time <= 0:
            for index, value in switches:
                modes[index] = value
        else:
            pending.append((time, name, switches))
    times, k, t, rows = sample_times(), 0, 0.0, []
    while True:
        stop = min([time for time, _, _ in pending] + [t_end])
        events = [located(f, d, jump is not None, modes) for _, f, d, jump in EVENTS]
        current = list(modes)
        sol = solve_ivp(lambda t, y: rhs(t, y, current), (t, stop), state, method='${plan.integrator}', rtol=rtol, atol=atol,
                        max_step=max_step, events=events or None, dense_output=True)
        if sol.status < 0:
            sys.exit(f'solve_ivp failed after t = {sol.t[-1]}: {sol.message}')
        reached = sol.t[-1]
        # A sample at a switch or a jump belongs to the next segment, which starts from the new modes or state.
        while k < len(times) and (times[k] < reached or times[k] == reached == t_end):
            values = sol.sol(times[k])
            step = min(max(int(np.searchsorted(sol.t, times[k])), 1), len(sol.t) - 1)
            rows.append([times[k], ${stateColumns}*observe(times[k], values, current), sol.t[step] - sol.t[step - 1]])
            k += 1
        for (name, _, _, _), hits in zip(EVENTS, sol.t_events or []):
            for hit in hits[hits > t]:  # a zero at the segment's start is the last segment's event
                print(f'event {name} t={float(hit)!r}', file=sys.stderr)
        state, t = sol.y[:, -1], reached
        if sol.status == 1:  # a jump event ended the segment
            for (name, _, _, jump), hits in zip(EVENTS, sol.t_events):
                if jump is not None and len(hits) > 0 and hits[-1] == reached:
                    state, modes = jump(t, state, modes)
                    break
        elif pending and reached == min(time for time, _, _ in pending):
            due = [entry for entry in pending if entry[0] == reached]
            pending = [entry for entry in pending if entry[0] != reached]
            for time, name, switches in due:
                print(f'event {name} t={float(time)!r}', file=sys.stderr)
                for index, value in switches:
                    modes[index] = value
        else:
            return rows


print(HEADER)
for row in simulate():
    print(','.join(repr(float(value)) for value in row))
`;
}

/** A Python list of the lines, one a line, or [] when there are none. */
function list(lines: readonly string[]): string {
  return lines.length === 0 ? '[]' : `[\n${lines.join('\n')}\n]`;
}

/** The lines that name the state's parts inside a function: a tuple for scalars, slices for blocks. */
function unpackState(plan: ScriptPlan): string[] {
  if (!plan.slots.some((slot) => slot.block))
    return [`${plan.slots.map((s) => s.name).join(', ')}${plan.slots.length === 1 ? ',' : ''} = state`];
  return plan.slots.map((slot) =>
    slot.block
      ? `${slot.name} = state[${slot.offset}:${slot.offset + slot.size}]`
      : `${slot.name} = state[${slot.offset}]`,
  );
}

export function modeIndex(plan: ScriptPlan, name: string): number {
  const index = (plan.system.modes ?? []).findIndex((mode) => mode.name === name);
  if (index < 0) throw new Error(`${plan.request.model.id}'s script switches '${name}', which is not a mode`);
  return index;
}
