import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

/**
 * The project must stand alone: a clone has nothing beside it, so no tracked file may point at a
 * path outside the repository, and every relative link in its Markdown must reach a tracked file.
 */

const root = normalize(join(dirname(fileURLToPath(import.meta.url)), '..', '..'));

// Spelt in pieces so that this file does not match its own patterns.
const outsideMentions: readonly { what: string; pattern: RegExp }[] = [
  { what: 'the sibling shared folder', pattern: new RegExp(String.raw`\.\./` + 'shared') },
  { what: 'the model catalogue outside the repo', pattern: new RegExp('MODELS' + String.raw`\.md`) },
  { what: 'the design notes outside the repo', pattern: new RegExp('DESIGN' + String.raw`\.md`) },
  {
    what: 'an absolute path of the build machine',
    pattern: new RegExp(String.raw`(?<![\w.~-])/` + 'work' + String.raw`(/|\b)`),
  },
];

/** Each mention of a path outside the repository, as "line: what". */
export function mentionsOutside(text: string): string[] {
  const found: string[] = [];
  text.split('\n').forEach((line, index) => {
    for (const { what, pattern } of outsideMentions) if (pattern.test(line)) found.push(`${index + 1}: ${what}`);
  });
  return found;
}

/** The targets of inline links and images, and of reference definitions, outside code. */
export function markdownLinkTargets(markdown: string): string[] {
  const prose = markdown.replace(/^(```|~~~)[^\n]*\n[\s\S]*?^\1[^\n]*$/gm, '').replace(/`[^`\n]*`/g, '');
  const targets: string[] = [];
  for (const match of prose.matchAll(/!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\)/g)) targets.push(match[1]!);
  for (const match of prose.matchAll(/^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s.*)?$/gm)) targets.push(match[1]!);
  return targets;
}

const isExternal = (target: string) => /^[a-z][a-z0-9+.-]*:/i.test(target) || target.startsWith('//');

/** The tracked file a relative link from `from` names, or null for external links and anchors. */
export function linkedPath(from: string, target: string): string | null {
  if (isExternal(target) || target.startsWith('#')) return null;
  const path = decodeURIComponent(target.replace(/[?#].*$/, ''));
  return normalize(path.startsWith('/') ? path.slice(1) : join(dirname(from), path)).replace(/\/$/, '');
}

function trackedFiles(): string[] {
  return execFileSync('git', ['ls-files', '-z'], { cwd: root, encoding: 'utf8' })
    .split('\0')
    .filter((file) => file !== '' && existsSync(join(root, file)));
}

/** Binary files (images) hold no paths to check: a NUL byte in the first block gives them away. */
function readText(file: string): string | null {
  const bytes = readFileSync(join(root, file));
  return bytes.subarray(0, 8000).includes(0) ? null : bytes.toString('utf8');
}

describe('the project stands alone', () => {
  const files = trackedFiles();

  it('finds the tracked files', () => {
    expect(files).toContain('README.md');
    expect(files).toContain('package.json');
  });

  it('no tracked text file mentions a path outside the repository', () => {
    const offenders = files.flatMap((file) => {
      const text = readText(file);
      return text === null ? [] : mentionsOutside(text).map((mention) => `${file}:${mention}`);
    });
    expect(offenders).toEqual([]);
  });

  it('every relative link in the Markdown reaches a tracked file or folder', () => {
    const tracked = new Set(files);
    const folders = new Set(
      files.flatMap((file) =>
        file
          .split('/')
          .slice(0, -1)
          .map((_, i, parts) => parts.slice(0, i + 1).join('/')),
      ),
    );
    const broken = files
      .filter((file) => file.endsWith('.md'))
      .flatMap((file) =>
        markdownLinkTargets(readFileSync(join(root, file), 'utf8')).flatMap((target) => {
          const path = linkedPath(file, target);
          if (path === null) return [];
          return tracked.has(path) || folders.has(path) ? [] : [`${file} → ${target}`];
        }),
      );
    expect(broken).toEqual([]);
  });

  it('has checks that can fail', () => {
    const shared = ['..', 'shared', 'NOTES.md'].join('/');
    expect(mentionsOutside(`see ${shared}`)).toEqual(['1: the sibling shared folder']);
    expect(mentionsOutside(`\n${'MODELS'}.md`)).toEqual(['2: the model catalogue outside the repo']);
    expect(mentionsOutside(`from ${'DESIGN'}.md`)).toHaveLength(1);
    expect(mentionsOutside(`cd /${'work'}/main`)).toHaveLength(1);
    expect(mentionsOutside('https://example.org/work/ and src/work/x.ts')).toEqual([]);
    const markdown = [
      '[model](src/models/kuramoto/README.md#facts) ![shot](../docs/a.png "title")',
      '`[not](a-link.md)`',
      '```',
      '[also not](inside-a-fence.md)',
      '```',
      '[ref]: docs/architecture.md',
      '[site](https://example.org) [here](#tests)',
    ].join('\n');
    expect(markdownLinkTargets(markdown)).toEqual([
      'src/models/kuramoto/README.md#facts',
      '../docs/a.png',
      'https://example.org',
      '#tests',
      'docs/architecture.md',
    ]);
    expect(linkedPath('README.md', 'src/models/kuramoto/README.md#facts')).toBe('src/models/kuramoto/README.md');
    expect(linkedPath('src/models/kuramoto/README.md', '../../../docs/architecture.md')).toBe('docs/architecture.md');
    // A link that climbs out of the repository can never name a tracked file.
    expect(linkedPath('src/models/kuramoto/README.md', ['..', '..', '..', '..', 'shared', 'x.md'].join('/'))).toBe(
      ['..', 'shared', 'x.md'].join('/'),
    );
    expect(linkedPath('README.md', 'https://example.org')).toBeNull();
    expect(linkedPath('README.md', '#tests')).toBeNull();
  });
});
