import type { Language } from './expressions';
import { octaveScript } from './octave';
import { type ScriptRequest, planScript } from './plan';
import { pythonScript } from './python';

export type { Language } from './expressions';
export type { ScriptRequest } from './plan';

export const LANGUAGES: readonly Language[] = ['python', 'octave'];

/** The script in `language` that reproduces the request's run (throws if the model has no script description). */
export function generateScript(request: ScriptRequest, language: Language): string {
  const plan = planScript(request, language);
  return language === 'python' ? pythonScript(plan) : octaveScript(plan);
}
export { runCommandLine } from './command';
