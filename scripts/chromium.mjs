// Where the browser tests find Chromium: CHROMIUM_PATH when it is set, else the first of the usual
// names on PATH. Serving the site needs no browser; only `npm test` and `npx playwright test` do.
import { accessSync, constants, statSync } from 'node:fs';
import { delimiter, join } from 'node:path';

const NAMES = ['chromium', 'chromium-browser', 'google-chrome', 'google-chrome-stable'];

/**
 * Chromium's flags for every headless use here (tests, bench, screenshots): as root it needs
 * --no-sandbox, and the rest keep it off the network, which is closed on these machines.
 */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/** Debian's package, the one the tests are run against. */
export const INSTALL_COMMAND = 'apt-get update && apt-get install -y chromium';

/** The Chromium to test with, or null. A CHROMIUM_PATH that is not an executable file is an error, never skipped. */
export function findChromium(env = process.env) {
  if (env.CHROMIUM_PATH) {
    if (!isExecutable(env.CHROMIUM_PATH))
      throw new Error(
        `CHROMIUM_PATH=${env.CHROMIUM_PATH} is not an executable file: point it at Chromium, or unset it to search PATH`,
      );
    return env.CHROMIUM_PATH;
  }
  const dirs = (env.PATH ?? '').split(delimiter).filter(Boolean);
  for (const name of NAMES) {
    for (const dir of dirs) if (isExecutable(join(dir, name))) return join(dir, name);
  }
  return null;
}

/** What to tell a user who has no Chromium and cannot have it installed for them. */
export function missingChromiumMessage() {
  return `Chromium was not found (CHROMIUM_PATH is unset; none of ${NAMES.join(', ')} is on PATH). The browser tests need it:
  sudo ${INSTALL_COMMAND.replace('&& ', '&& sudo ')}
(or set CHROMIUM_PATH to a Chromium or Chrome executable)`;
}

function isExecutable(path) {
  try {
    accessSync(path, constants.X_OK);
    return statSync(path).isFile();
  } catch {
    return false;
  }
}
