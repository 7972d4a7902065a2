#!/usr/bin/env node
// `npm run simlab` and `npx simlab`: the command line as built JavaScript (run by tsx it is about
// three times slower). The bundle in dist-cli/ is rebuilt when a source it was built from is newer
// than the build; when it is up to date this costs one stat per source, a few milliseconds.
import { mkdirSync, readFileSync, renameSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = dirname(dirname(fileURLToPath(import.meta.url)));
const outdir = join(root, 'dist-cli');
const metafile = join(outdir, 'meta.json');
/** Besides the sources esbuild read: this script (the build options) and the lockfile (esbuild's version). */
const buildInputs = ['scripts/simlab.mjs', 'package-lock.json'];

if (!upToDate()) await build();
await import(pathToFileURL(join(outdir, 'simlab.mjs')).href);

function upToDate() {
  try {
    const { builtAt, inputs } = JSON.parse(readFileSync(metafile, 'utf8'));
    return [...inputs, ...buildInputs].every((input) => statSync(join(root, input)).mtimeMs < builtAt);
  } catch {
    return false;
  }
}

async function build() {
  const builtAt = Date.now();
  const { build } = await import('esbuild');
  const result = await build({
    absWorkingDir: root,
    entryPoints: ['src/cli/simlab.ts', 'src/cli/sweepThread.ts'],
    outdir,
    outExtension: { '.js': '.mjs' },
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    metafile: true,
    write: false,
    logLevel: 'warning',
  });
  mkdirSync(outdir, { recursive: true });
  // Written aside and renamed, so a simlab started during a rebuild never reads half a file.
  const writeWhole = (path, contents) => {
    writeFileSync(`${path}.${process.pid}`, contents);
    renameSync(`${path}.${process.pid}`, path);
  };
  for (const file of result.outputFiles) writeWhole(file.path, file.contents);
  writeWhole(metafile, JSON.stringify({ builtAt, inputs: Object.keys(result.metafile.inputs) }));
}
