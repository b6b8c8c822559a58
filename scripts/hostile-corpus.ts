/**
 * Issue 15's counts: every file of the hostile corpus (test/support/hostileCorpus.ts)
 * through the loader, a few steps and a drawn frame, as a table per class: files
 * tried, refused with a JSON path (or line and column), refused without one,
 * accepted (with warnings), the slowest accepted step and the largest memory seen.
 *
 *   node --expose-gc --import tsx scripts/hostile-corpus.ts [--steps N] [--light] [--list]
 *
 * --light skips the heavy files (megabytes each); --list prints each file's outcome.
 */
import { hostileCorpus } from '../test/support/hostileCorpus.ts';
import { tryHostileFile, type HostileOutcome } from '../test/support/tryHostileFile.ts';

const args = process.argv.slice(2);
const steps = Number(args[args.indexOf('--steps') + 1]) || 3;
const light = args.includes('--light');
const list = args.includes('--list');

interface Row {
  tried: number;
  located: number;
  unlocated: number;
  accepted: number;
  warned: number;
  slowestStep: number;
  slowestName: string;
  memory: number;
  memoryName: string;
}
const rows = new Map<string, Row>();
let peakRss = 0;
const started = performance.now();
for (const f of hostileCorpus()) {
  if (light && f.heavy) continue;
  const o: HostileOutcome = await tryHostileFile(f, steps);
  peakRss = Math.max(peakRss, process.memoryUsage().rss);
  let row = rows.get(o.kind);
  if (!row) {
    row = {
      tried: 0,
      located: 0,
      unlocated: 0,
      accepted: 0,
      warned: 0,
      slowestStep: 0,
      slowestName: '',
      memory: 0,
      memoryName: '',
    };
    rows.set(o.kind, row);
  }
  row.tried++;
  if (o.accepted) {
    row.accepted++;
    if (o.warnings.length > 0) row.warned++;
    if (o.stepMs > row.slowestStep) [row.slowestStep, row.slowestName] = [o.stepMs, o.name];
  } else if (o.located) row.located++;
  else row.unlocated++;
  if (o.memoryBytes > row.memory) [row.memory, row.memoryName] = [o.memoryBytes, o.name];
  if (list) {
    const what = o.accepted
      ? `accepted, step ${o.stepMs.toFixed(1)} ms${o.warnings.length ? `, warns: ${o.warnings[0]}` : ''}`
      : `refused${o.located ? '' : ' WITHOUT A PATH'}: ${o.messages[0]}`;
    console.log(
      `${o.kind} | ${o.name} | ${(o.memoryBytes / 2 ** 20).toFixed(0)} MB | ${what.slice(0, 240)}`,
    );
  }
}

const mb = (b: number) => `${(b / 2 ** 20).toFixed(0)} MB`;
const table = [
  [
    'class',
    'tried',
    'refused with a path',
    'refused, no path',
    'accepted (warned)',
    'slowest accepted step',
    'largest memory',
  ],
];
const total = { tried: 0, located: 0, unlocated: 0, accepted: 0, warned: 0 };
let slowest = { ms: 0, name: '' };
let largest = { bytes: 0, name: '' };
for (const [kind, r] of rows) {
  table.push([
    kind,
    String(r.tried),
    String(r.located),
    String(r.unlocated),
    `${r.accepted} (${r.warned})`,
    r.accepted ? `${r.slowestStep.toFixed(1)} ms` : '–',
    mb(r.memory),
  ]);
  for (const k of ['tried', 'located', 'unlocated', 'accepted', 'warned'] as const)
    total[k] += r[k];
  if (r.slowestStep > slowest.ms)
    slowest = { ms: r.slowestStep, name: `${kind}: ${r.slowestName}` };
  if (r.memory > largest.bytes) largest = { bytes: r.memory, name: `${kind}: ${r.memoryName}` };
}
table.push([
  'all',
  String(total.tried),
  String(total.located),
  String(total.unlocated),
  `${total.accepted} (${total.warned})`,
  `${slowest.ms.toFixed(1)} ms`,
  mb(largest.bytes),
]);
const widths = table[0].map((_, c) => Math.max(...table.map((r) => r[c].length)));
for (const [i, r] of table.entries()) {
  console.log(
    r.map((cell, c) => (c === 0 ? cell.padEnd(widths[c]) : cell.padStart(widths[c]))).join('  '),
  );
  if (i === 0) console.log(widths.map((w) => '-'.repeat(w)).join('  '));
}
console.log(
  `\nslowest accepted step: ${slowest.ms.toFixed(1)} ms (${slowest.name}), ${steps} step(s) each`,
);
console.log(
  `largest memory of one file: ${mb(largest.bytes)} (${largest.name}); peak RSS ${mb(peakRss)}`,
);
console.log(`${total.tried} files in ${((performance.now() - started) / 1000).toFixed(0)} s`);
