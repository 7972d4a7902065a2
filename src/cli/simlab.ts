import { runCommand } from './commands';

/** `npm run --silent simlab -- <command> ...`: the headless runner. */
const result = runCommand(process.argv.slice(2));
if (result.stdout) process.stdout.write(result.stdout);
if (result.stderr) process.stderr.write(result.stderr.endsWith('\n') ? result.stderr : `${result.stderr}\n`);
process.exitCode = result.code;
