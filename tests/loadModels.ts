import { loadAllModels } from '../src/models/registry';

/** Vitest's setup: every model's code loaded (ModelInfo.load), as the command line loads it. */
await loadAllModels();
