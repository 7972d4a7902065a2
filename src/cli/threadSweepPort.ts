import { Worker } from 'node:worker_threads';
import type { FromSweepWorker } from '../engine/sweep';
import type { SweepPort } from '../engine/sweepPool';

/**
 * Worker threads running `script` as ports of the shared sweep pool. A TypeScript script (the
 * command line runs under tsx) is loaded through tsx's API from a small bootstrap module, since a
 * worker thread does not inherit tsx's loader; a bundled one (the bench) is run as it is.
 */
export function threadSweepPort(script: URL): () => SweepPort {
  const entry = script.pathname.endsWith('.ts') ? typeScriptBootstrap(script) : script;
  return () => {
    const worker = new Worker(entry);
    return {
      post: (message) => worker.postMessage(message),
      listen(answer, failure) {
        worker.on('message', (message: FromSweepWorker) => answer(message));
        worker.on('error', (error) => failure(`a sweep thread failed: ${error.message}`));
      },
      terminate: () => void worker.terminate(),
    };
  };
}

function typeScriptBootstrap(script: URL): URL {
  const api = import.meta.resolve('tsx/esm/api');
  const code = `import { tsImport } from ${JSON.stringify(api)}; await tsImport(${JSON.stringify(script.href)}, ${JSON.stringify(script.href)});`;
  return new URL(`data:text/javascript,${encodeURIComponent(code)}`);
}
