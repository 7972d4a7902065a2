// `npm run lint` (with `prettier --check .`). Formatting is Prettier's alone: the configs below
// carry no stylistic rules, so the two never disagree.
import js from '@eslint/js';
import { defineConfig, globalIgnores } from 'eslint/config';
import noUnsanitized from 'eslint-plugin-no-unsanitized';
import globals from 'globals';
import tseslint from 'typescript-eslint';

export default defineConfig([
  globalIgnores(['dist/', 'dist-cli/', 'dist-bench/', 'test-results/', 'playwright-report/', 'coverage/']),
  js.configs.recommended,
  tseslint.configs.recommendedTypeChecked,
  {
    languageOptions: {
      parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname },
    },
  },
  { files: ['**/*.js', '**/*.mjs'], extends: [tseslint.configs.disableTypeChecked] },
  // The page and its workers run in the browser; everything else runs in Node.
  { files: ['src/**', 'public/**'], languageOptions: { globals: globals.browser } },
  {
    files: ['src/cli/**', 'src/**/*.test.ts', 'scripts/**', 'bench/**', 'tests/**', '*.config.*'],
    languageOptions: { globals: globals.node },
  },
  // The page benches run in Node, but the functions they hand to Playwright run in the page.
  {
    files: ['bench/frames.mjs', 'bench/soak.mjs'],
    languageOptions: { globals: { ...globals.node, ...globals.browser } },
  },
  // Tableau coefficients are kept digit for digit as published, so they can be checked against the
  // source; the parser rounds each to the nearest double, which is the value meant.
  // The same for the bench's and the tests' reference values, and for fdlibm's constants in libm.ts.
  {
    files: ['src/solvers/**', 'src/core/libm.ts', 'tests/solvers/**', 'bench/**'],
    rules: { 'no-loss-of-precision': 'off' },
  },
  // The numbers of a run must be the same bits in every engine (the page's export equals `simlab
  // run`'s output): ECMAScript leaves Math's transcendental functions and `**` to each engine's
  // rounding, so the numerics take them from src/core/libm.ts. Views and tests may use Math.
  {
    files: ['src/core/**', 'src/engine/**', 'src/solvers/**', 'src/pde/**', 'src/models/**'],
    ignores: ['src/models/*/view.ts', 'src/**/*.test.ts'],
    rules: {
      'no-restricted-properties': [
        'error',
        ...['sin', 'cos', 'tan', 'exp', 'expm1', 'log', 'log1p', 'log2', 'log10', 'atan', 'atan2', 'asin', 'acos']
          .concat(['hypot', 'pow', 'cbrt', 'sinh', 'cosh', 'tanh'])
          .map((property) => ({
            object: 'Math',
            property,
            message: `Math.${property} rounds differently in each engine: use ${property} from src/core/libm.ts (add it there if missing).`,
          })),
      ],
      'no-restricted-syntax': [
        'error',
        {
          selector: "BinaryExpression[operator='**'], AssignmentExpression[operator='**=']",
          message: '`**` rounds differently in each engine: multiply, or use pow from src/core/libm.ts.',
        },
      ],
    },
  },
  // tsc's noUnusedLocals and noUnusedParameters already refuse unused names (`_` marks a deliberate one).
  { rules: { '@typescript-eslint/no-unused-vars': 'off' } },
  {
    files: ['src/**'],
    plugins: { 'no-unsanitized': noUnsanitized },
    rules: {
      // HTML is written only from KaTeX's renderer (its output escapes the TeX it is given). A view's
      // notes are markup too, but the page rebuilds them element by element (explainPanel.ts).
      'no-unsanitized/method': ['error', { escape: { methods: ['katex.renderToString'] } }],
      'no-unsanitized/property': 'error',
    },
  },
]);
