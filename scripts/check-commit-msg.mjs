// The commit-msg hook (simple-git-hooks, package.json): a subject that fits a log
// line, and a blank line before the body. Git passes the message file's path.
import { readFileSync } from 'node:fs';

const MAX_SUBJECT = 72;
const file = process.argv[2];
if (!file) process.exit(0);
const lines = readFileSync(file, 'utf8')
  .split('\n')
  .filter((l) => !l.startsWith('#'));
const subject = lines[0] ?? '';
const problems = [];
if (subject.trim() === '') problems.push('the subject is empty');
if (subject.length > MAX_SUBJECT && !subject.startsWith('Merge ')) {
  problems.push(`the subject is ${subject.length} characters; keep it to ${MAX_SUBJECT}`);
}
if (lines.length > 1 && lines[1].trim() !== '') {
  problems.push('the second line must be blank: the body starts on the third');
}
if (problems.length > 0) {
  console.error(`commit message: ${problems.join('; ')}.`);
  console.error('The details belong in the body (docs/ARCHITECTURE.md §6).');
  process.exit(1);
}
