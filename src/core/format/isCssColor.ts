/**
 * Whether a string is a CSS colour that the canvases which draw scenes (Chromium's and
 * @napi-rs/canvas's, which agree on every string of test/support/colorCorpus.ts) take:
 * hex (#rgb, #rgba, #rrggbb, #rrggbbaa), a named colour, or rgb()/rgba()/hsl()/hsla()
 * in the grammar of CSS Color 4. A canvas ignores a colour it does not parse (the
 * stroke takes the previous stroke's colour), so this accepts no string a canvas
 * would ignore: `hsl(120, 50, 50)` (the comma syntax wants percentages), `rgb(1%,2,3)`
 * (numbers and percentages mixed), `5.` (not a CSS number), `none` between commas.
 *
 * Stricter than the canvases on purpose: no color(), lab(), hwb(), calc(), comments or
 * `currentcolor` (the last depends on the page it is drawn in). Its job is to catch
 * typos and garbage before they reach the renderer.
 */
export function isCssColor(text: string): boolean {
  if (text.length > 100) return false; // the longest real colour is far shorter
  const s = trimCss(text).toLowerCase();
  if (s.startsWith('#')) return HEX.test(s);
  const f = FUNCTION.exec(s);
  if (f) return functionArgsOk(f[1] as 'rgb' | 'hsl', f[3]);
  return NAMED_COLORS.has(s);
}

const HEX = /^#(?:[0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})$/;
const FUNCTION = /^(rgb|hsl)(a?)\(([^()]*)\)$/;
/** A CSS <number>: digits with an optional fraction (`.5`, `5.0`, never `5.`), an exponent. */
const NUMBER = '[+-]?(?:\\d+(?:\\.\\d+)?|\\.\\d+)(?:e[+-]?\\d+)?';
const NUM = new RegExp(`^${NUMBER}$`);
const PERCENT = new RegExp(`^${NUMBER}%$`);
const ANGLE = new RegExp(`^${NUMBER}(?:deg|rad|grad|turn)?$`);
/** CSS whitespace: space, tab, line feed, carriage return, form feed (not U+00A0). */
const SPACE = /[ \t\n\r\f]+/;

function trimCss(text: string): string {
  return text.replace(/^[ \t\n\r\f]+|[ \t\n\r\f]+$/g, '');
}

const isNum = (p: string) => NUM.test(p);
const isPercent = (p: string) => PERCENT.test(p);
const isNumOrPercent = (p: string) => isNum(p) || isPercent(p);

/**
 * The comma (legacy) syntax `a, b, c[, alpha]`: rgb's three all numbers or all
 * percentages, hsl's a hue and two percentages, no `none`. The space (modern) syntax
 * `a b c[ / alpha]`: each a number, a percentage or `none` (a hue an angle), mixed freely.
 */
function functionArgsOk(kind: 'rgb' | 'hsl', args: string): boolean {
  if (args.includes(',')) {
    const parts = args.split(',').map(trimCss);
    if (parts.length !== 3 && parts.length !== 4) return false;
    const [a, b, c, alpha] = parts;
    if (alpha !== undefined && !isNumOrPercent(alpha)) return false;
    if (kind === 'hsl') return ANGLE.test(a) && isPercent(b) && isPercent(c);
    return [a, b, c].every(isNum) || [a, b, c].every(isPercent);
  }
  const [main, alpha, ...rest] = args.split('/');
  if (rest.length > 0) return false;
  const parts = trimCss(main).split(SPACE);
  if (parts.length !== 3) return false;
  if (alpha !== undefined) parts.push(trimCss(alpha));
  return parts.every(
    (p, i) => p === 'none' || (kind === 'hsl' && i === 0 ? ANGLE.test(p) : isNumOrPercent(p)),
  );
}

/** CSS Color Module Level 4 named colours, plus `transparent`. */
const NAMED_COLORS: ReadonlySet<string> = new Set(
  (
    'aliceblue antiquewhite aqua aquamarine azure beige bisque black blanchedalmond blue ' +
    'blueviolet brown burlywood cadetblue chartreuse chocolate coral cornflowerblue cornsilk ' +
    'crimson cyan darkblue darkcyan darkgoldenrod darkgray darkgreen darkgrey darkkhaki ' +
    'darkmagenta darkolivegreen darkorange darkorchid darkred darksalmon darkseagreen ' +
    'darkslateblue darkslategray darkslategrey darkturquoise darkviolet deeppink deepskyblue ' +
    'dimgray dimgrey dodgerblue firebrick floralwhite forestgreen fuchsia gainsboro ghostwhite ' +
    'gold goldenrod gray green greenyellow grey honeydew hotpink indianred indigo ivory khaki ' +
    'lavender lavenderblush lawngreen lemonchiffon lightblue lightcoral lightcyan ' +
    'lightgoldenrodyellow lightgray lightgreen lightgrey lightpink lightsalmon lightseagreen ' +
    'lightskyblue lightslategray lightslategrey lightsteelblue lightyellow lime limegreen linen ' +
    'magenta maroon mediumaquamarine mediumblue mediumorchid mediumpurple mediumseagreen ' +
    'mediumslateblue mediumspringgreen mediumturquoise mediumvioletred midnightblue mintcream ' +
    'mistyrose moccasin navajowhite navy oldlace olive olivedrab orange orangered orchid ' +
    'palegoldenrod palegreen paleturquoise palevioletred papayawhip peachpuff peru pink plum ' +
    'powderblue purple rebeccapurple red rosybrown royalblue saddlebrown salmon sandybrown ' +
    'seagreen seashell sienna silver skyblue slateblue slategray slategrey snow springgreen ' +
    'steelblue tan teal thistle tomato turquoise violet wheat white whitesmoke yellow ' +
    'yellowgreen transparent'
  ).split(' '),
);
