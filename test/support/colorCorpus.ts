/**
 * Colour strings to test the scene validator's colour rule against the canvas parsers
 * that draw them (@napi-rs/canvas in Node, Chromium in the browser): the cases of
 * issue 15 and a grid of function × separator × component spellings around them.
 * Generated, so it covers combinations no one would type by hand.
 */
export const ISSUE_15_COLORS = [
  'hsl(120, 50, 50)',
  'rgb(1%,2,3)',
  'rgb(+5,.5,5.)',
  'rgb(5.,5,5)',
  'rgb(none, 0, 0)',
];

const NAMES = ['rgb', 'rgba', 'hsl', 'hsla', 'RGB', 'Hsl'];
/** Spellings of one component. */
const PARTS = [
  '0',
  '5',
  '255',
  '300',
  '-5',
  '+5',
  '.5',
  '5.',
  '5.0',
  '1e1',
  '5e-1',
  '1E1',
  '50%',
  '1%',
  '+5%',
  '.5%',
  '5.%',
  'none',
  '1deg',
  '0.5turn',
  '2rad',
  '100grad',
  'x',
  '',
];
const ALPHAS = ['', '0.5', '.5', '50%', '1', '0', '2', '-1', 'none', '5.'];

function* generate(): Generator<string> {
  yield* ISSUE_15_COLORS;
  yield* [
    '#abc',
    '#abcd',
    '#aabbcc',
    '#aabbccdd',
    '#ab',
    '#abcde',
    '#aabbccd',
    '#ggg',
    'abc',
    '#',
    'red',
    'RED',
    ' red ',
    'Red',
    'transparent',
    'currentcolor',
    'rebeccapurple',
    'grey',
    'darkgrey',
    'reds',
    'inherit',
    'initial',
    'none',
    '',
    ' ',
    'rgb',
    'rgb()',
    'rgb(,,)',
    'rgb( 1 , 2 , 3 )',
    'rgb(1 ,2,3)',
    'rgb(1, 2, 3)',
    'rgb( 1,2,3 )',
    'rgb(1,2,3,)',
    'rgb(1,,2,3)',
    'rgb(1 2 3/0.5)',
    'rgb(1 2 3 /0.5)',
    'rgb(1 2 3/ 0.5)',
    'rgb(1,2,3 / .5)',
    'rgb(1 2, 3)',
    'rgb(1 2 3 4)',
    'rgb(1 2)',
    'rgb(1 2 3 / 4 / 5)',
    'rgb(1 2 3 /)',
    'rgb(1\t2\t3)',
    'rgb(1\n2\n3)',
    'rgb (1,2,3)',
    'rgb(1,2,3))',
    'rgb((1,2,3)',
    'rgb(1,2,3);',
    'rgb(1,2,3) ',
    ' rgb(1,2,3)',
    'hsl(120deg,50%,50%)',
    'hsl(120DEG,50%,50%)',
    'hsl(1turn, 50%, 50%)',
    'hsl(120, 50%, 50)',
    'hsl(120 50 50)',
    'hsl(none 50% 50%)',
    'hsl(120, none, 50%)',
    'hsl(120 50% 50% / 50%)',
    'color(srgb 1 0 0)',
    'lab(50% 40 59)',
    'oklch(0.5 0.1 120)',
    'hwb(120 10% 10%)',
    'rgb(calc(1) 2 3)',
    'rgb(var(--x))',
    'rgb(1e500,2,3)',
    'rgb(1e,2,3)',
    'rgb(1e+1,2,3)',
    'rgb(0x10,2,3)',
    'rgb(１,2,3)',
    '#ａｂｃ',
    'rgb(1,2,3)\u0000',
    'red\u0000',
    '\u00a0red',
    'rgb(1,2,3) /* c */',
  ];
  for (const name of NAMES) {
    for (const p of PARTS) {
      // One component varied, the others plain: legacy and modern syntax.
      const plain = name.toLowerCase().startsWith('h') ? ['120', '50%', '50%'] : ['1', '2', '3'];
      for (let i = 0; i < 3; i++) {
        const args = plain.slice();
        args[i] = p;
        yield `${name}(${args.join(',')})`;
        yield `${name}(${args.join(' ')})`;
      }
    }
    for (const a of ALPHAS) {
      const plain = name.toLowerCase().startsWith('h') ? ['120', '50%', '50%'] : ['1', '2', '3'];
      yield `${name}(${[...plain, a].join(', ')})`;
      yield `${name}(${plain.join(' ')} / ${a})`;
    }
    // All-number and all-percentage triples, mixed.
    for (const triple of [
      ['1%', '2%', '3%'],
      ['1', '2', '3%'],
      ['50', '50', '50'],
      ['120', '50%', '50'],
      ['120', '50', '50%'],
      ['none', 'none', 'none'],
    ]) {
      yield `${name}(${triple.join(',')})`;
      yield `${name}(${triple.join(' ')})`;
      yield `${name}(${triple.join(', ')}, 0.5)`;
      yield `${name}(${triple.join(' ')} / 0.5)`;
    }
  }
}

/** The corpus, without repeats, in a stable order. */
export const COLOR_CORPUS: readonly string[] = [...new Set(generate())];

/**
 * Strings a canvas takes that the validator refuses on purpose (see isCssColor.ts):
 * wide-gamut and calc() colours, comments, and `currentcolor`, which depends on the page.
 */
export const REFUSED_ON_PURPOSE: ReadonlySet<string> = new Set([
  'currentcolor',
  'color(srgb 1 0 0)',
  'lab(50% 40 59)',
  'oklch(0.5 0.1 120)',
  'hwb(120 10% 10%)',
  'rgb(calc(1) 2 3)',
  'rgb(1,2,3) /* c */',
]);

/**
 * Whether a canvas context takes `css` as a fill colour: it ignores what it cannot
 * parse, so the fillStyle stays what it was. Two different prior colours, so a colour
 * equal to one of them still shows as taken. (Its body runs in the browser too: it
 * uses nothing from outside.)
 */
export function canvasTakes(ctx: { fillStyle: unknown }, css: string): boolean {
  return ['#010203', '#040506'].some((before) => {
    ctx.fillStyle = before;
    ctx.fillStyle = css;
    return String(ctx.fillStyle) !== before;
  });
}
