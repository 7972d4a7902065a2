import { availableParallelism } from 'node:os';
import { runCommand, runSweepCommand } from './commands';
import { threadSweepPort } from './threadSweepPort';

/** `npm run --silent simlab -- <command> ...`: the headless runner, built to dist-cli/ by scripts/simlab.mjs. */

// The sweep thread sits beside this file: both built (.mjs), or both sources run by tsx (.ts).
const sweepThread = new URL(`./sweepThread${import.meta.url.slice(import.meta.url.lastIndexOf('.'))}`, import.meta.url);
// The reader went away (`simlab … | head -1`): stop at once and quietly, as a Unix tool that gets
// SIGPIPE does, with its status (128 + 13), instead of a stack trace.
process.stdout.on('error', (error: NodeJS.ErrnoException) => {
  if (error.code === 'EPIPE') process.exit(141);
  process.stderr.write(`simlab: the output could not be written: ${error.message}\n`);
  process.exit(1);
});

const [command, ...rest] = process.argv.slice(2);
const result =
  command === 'sweep'
    ? await runSweepCommand(rest, threadSweepPort(sweepThread), availableParallelism())
    : runCommand(process.argv.slice(2));
if (result.stdout) process.stdout.write(result.stdout);
if (result.stderr) process.stderr.write(result.stderr.endsWith('\n') ? result.stderr : `${result.stderr}\n`);
process.exitCode = result.code;
