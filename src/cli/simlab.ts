import { readFileSync, readlinkSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { loadAllModels } from '../models/registry';
import { runCommand, runSweepCommand } from './commands';
import { terminalProgress } from './progress';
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

/**
 * Whether the shell closed stdout (`simlab list >&-`). Node then opens /dev/null read-write in its
 * place, so writes "succeed"; a shell's `> /dev/null` opens it write-only. Linux shows both in
 * /proc; elsewhere (or `1<> /dev/null`, which looks the same) the output goes to /dev/null as asked.
 */
function stdoutClosed(): boolean {
  try {
    if (readlinkSync('/proc/self/fd/1') !== '/dev/null') return false;
    const flags = /^flags:\s*([0-7]+)$/m.exec(readFileSync('/proc/self/fdinfo/1', 'utf8'));
    const O_ACCMODE = 3;
    const O_RDWR = 2;
    return flags !== null && (parseInt(flags[1]!, 8) & O_ACCMODE) === O_RDWR;
  } catch {
    return false;
  }
}

if (stdoutClosed()) {
  process.stderr.write('simlab: write error: stdout is closed (Bad file descriptor)\n');
  process.exit(1);
}

await loadAllModels();
const io = { progress: terminalProgress(process.stderr) };
const [command, ...rest] = process.argv.slice(2);
const result =
  command === 'sweep'
    ? await runSweepCommand(rest, threadSweepPort(sweepThread), availableParallelism(), io)
    : runCommand(process.argv.slice(2), io);
if (result.stdout) process.stdout.write(result.stdout);
if (result.stderr) process.stderr.write(result.stderr.endsWith('\n') ? result.stderr : `${result.stderr}\n`);
process.exitCode = result.code;
