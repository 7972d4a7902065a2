import { readdirSync, readFileSync } from 'node:fs';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

/**
 * Every text the page's own parts show is in src/ui/strings.ts, so a translation is one file. This
 * reads each source file of the page's parts (src/ui, src/store) and lists every literal with a
 * letter in it that reaches the reader: an element's text, title, label or placeholder, a child
 * handed to h() or append(), setText(), a message given to the lab's message panel or pushed onto a
 * list of messages. What a model says (its title, parameter labels, units, notes) comes from its own
 * folder as data, and is no literal here.
 */
const FOLDERS = ['src/ui', 'src/store'];

/** Attributes and h() keys a reader sees or hears. */
const SHOWN_ATTRIBUTES = new Set([
  'text',
  'title',
  'aria-label',
  'aria-description',
  'aria-valuetext',
  'aria-roledescription',
  'placeholder',
  'alt',
  // A plot's axis titles, and the messages a parser hands back ({ errors: […] }).
  'xLabel',
  'yLabel',
  'errors',
]);
/** Properties whose assignment shows a text. */
const SHOWN_PROPERTIES = new Set(['textContent', 'innerText', 'title', 'placeholder', 'ariaLabel']);
/** Calls that put their arguments on the page (after the first, for h(), setText() and setAttribute()). */
const SHOWING_CALLS = new Map([
  ['h', 2],
  ['setText', 1],
  ['append', 0],
  ['prepend', 0],
  ['replaceChildren', 0],
  ['report', 0],
  ['addMessages', 0],
]);
/** Lists of messages the page shows (the URL parser's refusals). */
const MESSAGE_LISTS = new Set(['errors', 'messages']);

/**
 * Literals that stay where they are, each for its reason. Keyed by file and the literal as written
 * (`file: literal`), or by file alone (`*`). public/boot.js, the file:// notice, is no module of the
 * bundle and is not read here: it must run where no module can load, so it carries its own text.
 */
const ALLOWED = new Map<string, string>([
  // The catalogue itself.
  ['src/ui/strings.ts', '*'],
  // A mode's angular frequency by its symbol, ω₁, ω₂, …: mathematics, the same in every language.
  ['src/ui/modal.ts: `ω${subscript(k + 1)}`', 'symbol'],
  ['src/ui/modal.ts: `ω${subscript(k + 1)} =<br>${formatNumber(w, 4)}`', 'symbol'],
  // The key of a code example, { type: 'simlab:set', params: { name: 1 } }, for a model with no parameter.
  ["src/ui/slideApi.ts: 'name'", 'code'],
]);

interface Found {
  readonly file: string;
  readonly line: number;
  readonly text: string;
}

const hasWord = (text: string) => /\p{L}/u.test(text);

/** The literal texts an expression may evaluate to, through conditionals, concatenation and `??`. */
function literalTexts(node: ts.Expression): ts.Node[] {
  if (ts.isParenthesizedExpression(node) || ts.isAsExpression(node)) return literalTexts(node.expression);
  if (ts.isConditionalExpression(node)) return [...literalTexts(node.whenTrue), ...literalTexts(node.whenFalse)];
  if (ts.isBinaryExpression(node) && node.operatorToken.kind === ts.SyntaxKind.PlusToken)
    return [...literalTexts(node.left), ...literalTexts(node.right)];
  if (
    ts.isBinaryExpression(node) &&
    [ts.SyntaxKind.QuestionQuestionToken, ts.SyntaxKind.BarBarToken].includes(node.operatorToken.kind)
  )
    return literalTexts(node.right);
  if (ts.isArrayLiteralExpression(node)) return node.elements.flatMap((element) => literalTexts(element));
  if (ts.isStringLiteral(node) || ts.isNoSubstitutionTemplateLiteral(node)) return hasWord(node.text) ? [node] : [];
  if (ts.isTemplateExpression(node))
    return [node.head, ...node.templateSpans.map((span) => span.literal)].some((part) => hasWord(part.text))
      ? [node]
      : [];
  return [];
}

const calleeName = (call: ts.CallExpression) =>
  ts.isIdentifier(call.expression)
    ? call.expression.text
    : ts.isPropertyAccessExpression(call.expression)
      ? call.expression.name.text
      : '';

/** The names that stand for the catalogue or a part of it in `source`: `strings`, and `const text = strings.sweep`. */
function catalogueNames(source: ts.SourceFile): Set<string> {
  const names = new Set(['strings']);
  const visit = (node: ts.Node): void => {
    if (ts.isVariableDeclaration(node) && ts.isIdentifier(node.name) && node.initializer)
      if (rootName(node.initializer) === 'strings') names.add(node.name.text);
    ts.forEachChild(node, visit);
  };
  visit(source);
  return names;
}

/** The identifier a property chain (`strings.slides.badOrigin`) starts from. */
const rootName = (node: ts.Expression): string | null =>
  ts.isPropertyAccessExpression(node) ? rootName(node.expression) : ts.isIdentifier(node) ? node.text : null;

/** Every literal of the source `text` of `file` that reaches the reader. */
function shownLiterals(file: string, text = readFileSync(file, 'utf8')): Found[] {
  const source = ts.createSourceFile(file, text, ts.ScriptTarget.ES2022, true);
  const catalogue = catalogueNames(source);
  const found: Found[] = [];
  const add = (expression: ts.Expression) => {
    for (const literal of literalTexts(expression))
      found.push({
        file,
        line: source.getLineAndCharacterOfPosition(literal.getStart()).line + 1,
        text: literal.getText(),
      });
  };
  const visit = (node: ts.Node): void => {
    // { text: '…', title: '…', 'aria-label': '…' }: the attributes of h() and of specs a part shows.
    if (ts.isPropertyAssignment(node) && (ts.isIdentifier(node.name) || ts.isStringLiteral(node.name)))
      if (SHOWN_ATTRIBUTES.has(node.name.text)) add(node.initializer);
    // element.textContent = '…'
    if (
      ts.isBinaryExpression(node) &&
      node.operatorToken.kind === ts.SyntaxKind.EqualsToken &&
      ts.isPropertyAccessExpression(node.left) &&
      SHOWN_PROPERTIES.has(node.left.name.text)
    )
      add(node.right);
    if (ts.isCallExpression(node)) {
      const name = calleeName(node);
      const first = SHOWING_CALLS.get(name);
      if (first !== undefined) for (const argument of node.arguments.slice(first)) add(argument);
      // strings.exporting.imageFailed('the page has no canvas'): words handed to a catalogue's text.
      const root = rootName(node.expression);
      if (root !== null && catalogue.has(root) && ts.isPropertyAccessExpression(node.expression))
        for (const argument of node.arguments) add(argument);
      // element.setAttribute('aria-label', '…')
      const [attribute, value] = node.arguments;
      if (name === 'setAttribute' && attribute && value && ts.isStringLiteral(attribute))
        if (SHOWN_ATTRIBUTES.has(attribute.text)) add(value);
      // errors.push('…'): the URL parser's messages, shown on the page.
      if (
        name === 'push' &&
        ts.isPropertyAccessExpression(node.expression) &&
        ts.isIdentifier(node.expression.expression) &&
        MESSAGE_LISTS.has(node.expression.expression.text)
      )
        for (const argument of node.arguments) add(argument);
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  return found;
}

const sourceFiles = (folder: string): string[] =>
  readdirSync(folder, { withFileTypes: true, recursive: true })
    .filter((entry) => entry.isFile() && entry.name.endsWith('.ts') && !entry.name.endsWith('.test.ts'))
    .map((entry) => `${entry.parentPath}/${entry.name}`.replaceAll('\\', '/'))
    .sort();

const allowed = ({ file, text }: Found) => ALLOWED.get(file) === '*' || ALLOWED.has(`${file}: ${text}`);

describe('the string catalogue', () => {
  it('holds every text the page parts show: none is written as a literal outside src/ui/strings.ts', () => {
    const outside = FOLDERS.flatMap(sourceFiles)
      .flatMap((file) => shownLiterals(file))
      .filter((found) => !allowed(found))
      .map(({ file, line, text }) => `${file}:${line} ${text}`);
    expect(outside).toEqual([]);
  });

  it('finds a shown literal wherever it is written (the scanner itself)', () => {
    // A file the scanner reads as it reads the page's: each way of showing a text, once.
    const probe = `
      h('button', { text: 'Play', title: \`Go \${x}\` }, 'child');
      element.textContent = ready ? 'Ready' : '';
      element.setAttribute('aria-label', 'Speed');
      setText(status, 'Stopped: ' + reason);
      lab.report([\`the run failed\`]);
      errors.push(\`\${key} is wrong\`);
      const text = strings.exporting;
      say(text.imageFailed('no canvas'));
      return { errors: ['refused'], xLabel: 'time' };
      h('span', { 'data-testid': 'sim-time', class: 'time' }, '0.000', '×');
    `;
    expect(shownLiterals('probe.ts', probe).map(({ text }) => text)).toEqual([
      "'child'",
      "'Play'",
      '`Go ${x}`',
      "'Ready'",
      "'Speed'",
      "'Stopped: '",
      '`the run failed`',
      '`${key} is wrong`',
      "'no canvas'",
      "'refused'",
      "'time'",
    ]);
  });
});
