/**
 * A reasonable check that a string is a CSS colour a Canvas 2D context accepts: hex
 * (#rgb, #rgba, #rrggbb, #rrggbbaa), rgb()/rgba()/hsl()/hsla() in comma or space
 * syntax, or a named colour. Not a full CSS parser (no color(), lab(), calc(), var()):
 * its job is to catch typos and garbage before they reach the renderer, which would
 * silently ignore them.
 */
export function isCssColor(text: string): boolean {
  if (text.length > 100) return false; // the longest real colour is far shorter
  const s = text.trim().toLowerCase();
  if (s.startsWith('#')) return HEX.test(s);
  const f = FUNCTION.exec(s);
  if (f) return functionArgsOk(f[1] as 'rgb' | 'hsl', f[3]);
  return NAMED_COLORS.has(s);
}

const HEX = /^#(?:[0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})$/;
const FUNCTION = /^(rgb|hsl)(a?)\(([^()]*)\)$/;
const NUMBER = '[+-]?(?:\\d+\\.?\\d*|\\.\\d+)(?:e[+-]?\\d+)?';
const NUM_OR_PERCENT = new RegExp(`^(?:${NUMBER}%?|none)$`);
const HUE = new RegExp(`^(?:${NUMBER}(?:deg|rad|grad|turn)?|none)$`);

/** Three components and an optional alpha, either `a, b, c[, alpha]` or `a b c[ / alpha]`. */
function functionArgsOk(kind: 'rgb' | 'hsl', args: string): boolean {
  let parts: string[];
  if (args.includes(',')) {
    parts = args.split(',').map((p) => p.trim());
    if (parts.length !== 3 && parts.length !== 4) return false;
  } else {
    const [main, alpha, ...rest] = args.split('/');
    if (rest.length > 0) return false;
    parts = main.trim().split(/\s+/);
    if (parts.length !== 3) return false;
    if (alpha !== undefined) parts.push(alpha.trim());
  }
  return parts.every((p, i) => (kind === 'hsl' && i === 0 ? HUE : NUM_OR_PERCENT).test(p));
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
