/** Characters a POSIX shell passes through unquoted, in a word that is not a keyword. */
const SAFE_WORD = /^[A-Za-z0-9_./:=,+@%-]+$/;

/** One word for a POSIX shell (bash, zsh, sh): as it is when nothing in it is special, else in single quotes. */
export function shellQuote(word: string): string {
  if (SAFE_WORD.test(word)) return word;
  return `'${word.replaceAll("'", `'\\''`)}'`;
}
