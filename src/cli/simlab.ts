import { availableParallelism } from 'node:os';
import { runCommand, runSweepCommand } from './commands';
import { threadSweepPort } from './threadSweepPort';

/** `npm run --silent simlab -- <command> ...`: the headless runner. */
const [command, ...rest] = process.argv.slice(2);
const result =
  command === 'sweep'
    ? await runSweepCommand(rest, threadSweepPort(new URL('./sweepThread.ts', import.meta.url)), availableParallelism())
    : runCommand(process.argv.slice(2));
if (result.stdout) process.stdout.write(result.stdout);
if (result.stderr) process.stderr.write(result.stderr.endsWith('\n') ? result.stderr : `${result.stderr}\n`);
process.exitCode = result.code;
