/**
 * Hostile and heavy scene files, generated (issue 15 item 8: no binaries in the
 * repository): each class is a list of files as a hostile user, a corrupt disk or a
 * typo would make them, built from the bundled examples and a seeded PRNG so every
 * run tries the same bytes. test/hostileCorpus.test.ts sends each through the loader,
 * one step and one drawn frame; scripts/hostile-corpus.ts prints the counts.
 */
import { readFileSync } from 'node:fs';

export interface HostileFile {
  /** The class it belongs to (one of CLASS_NAMES). */
  kind: string;
  /** What it is, for a failure message. */
  name: string;
  /** The file's text, made when asked (the heavy ones are megabytes). */
  text: () => string;
  /** Heavy files: the unit test runs one of each class, the script all. */
  heavy?: boolean;
}

type Json = Record<string, unknown>;

const EXAMPLE_NAMES = ['water', 'smoke', 'flag', 'fire', 'hair', 'torch', 'cloth', 'banner'];
const exampleText = (name: string) =>
  readFileSync(new URL(`../../examples/${name}.json`, import.meta.url), 'utf8');
const example = (name: string): Json => JSON.parse(exampleText(name)) as Json;

/** mulberry32: seeded, so a failure replays. */
function rng(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function randomBytes(n: number, seed: number): Uint8Array {
  const r = rng(seed);
  const out = new Uint8Array(n);
  for (let i = 0; i < n; i++) out[i] = Math.floor(r() * 256);
  return out;
}

const base64 = (bytes: Uint8Array) => Buffer.from(bytes).toString('base64');
const dataUrl = (bytes: Uint8Array, mime = 'png') => `data:image/${mime};base64,${base64(bytes)}`;
const u32be = (n: number) => [(n >>> 24) & 255, (n >>> 16) & 255, (n >>> 8) & 255, n & 255];
const ascii = (s: string) => [...s].map((c) => c.charCodeAt(0));

/**
 * A PNG that claims width×height in its header: signature, IHDR, a small IDAT of
 * zeros (deflate-stored, whatever the claim), IEND. What a decompression bomb looks
 * like to a header reader; CRCs are zeros (decoders that check them refuse it too).
 */
export function pngClaiming(width: number, height: number): Uint8Array {
  const chunk = (type: string, data: number[]) => [
    ...u32be(data.length),
    ...ascii(type),
    ...data,
    0,
    0,
    0,
    0,
  ];
  const ihdr = [...u32be(width), ...u32be(height), 8, 6, 0, 0, 0];
  // zlib header, one stored block of 64 zero bytes, adler32 of zeros (1).
  const idat = [0x78, 0x01, 1, 64, 0, 0xbf, 0xff, ...new Array<number>(64).fill(0), 0, 0x40, 0, 1];
  return new Uint8Array([
    0x89,
    ...ascii('PNG\r\n\x1a\n'),
    ...chunk('IHDR', ihdr),
    ...chunk('IDAT', idat),
    ...chunk('IEND', []),
  ]);
}

/** A GIF header claiming width×height (a logical screen and one image descriptor). */
function gifClaiming(width: number, height: number): Uint8Array {
  const le = (n: number) => [n & 255, (n >>> 8) & 255];
  return new Uint8Array([
    ...ascii('GIF89a'),
    ...le(width),
    ...le(height),
    0,
    0,
    0,
    0x2c,
    0,
    0,
    0,
    0,
    ...le(width),
    ...le(height),
    0,
    2,
    2,
    0x44,
    0x01,
    0,
    0x3b,
  ]);
}

/** A JPEG's SOI and a baseline SOF0 claiming width×height. */
function jpegClaiming(width: number, height: number): Uint8Array {
  const be = (n: number) => [(n >>> 8) & 255, n & 255];
  return new Uint8Array([
    0xff,
    0xd8,
    0xff,
    0xc0,
    0,
    17,
    8,
    ...be(height),
    ...be(width),
    3,
    1,
    0x22,
    0,
    2,
    0x11,
    1,
    3,
    0x11,
    1,
    0xff,
    0xd9,
  ]);
}

/** A scene of one layer whose stroke 0 is textured with `image` (a data URL). */
function texturedScene(images: string[]): Json {
  const doc = example('water');
  const layer = (doc.layers as Json[])[0];
  const strokes = layer.strokes as Json[];
  images.forEach((image, i) => {
    strokes[i % strokes.length].texture = { image, x: 0, y: 0, width: 256, height: 256 };
  });
  return doc;
}

const file = (kind: string, name: string, text: () => string, heavy = false): HostileFile => ({
  kind,
  name,
  text,
  heavy,
});
const json = (kind: string, name: string, doc: () => unknown, heavy = false) =>
  file(kind, name, () => JSON.stringify(doc()), heavy);

/** Every value's path in a document, depth first: [path, parent, key]. */
function* walk(v: unknown, path: (string | number)[] = []): Generator<[(string | number)[]]> {
  if (v === null || typeof v !== 'object') return;
  const entries: [string | number, unknown][] = Array.isArray(v)
    ? v.map((x, i) => [i, x])
    : Object.entries(v);
  for (const [k, x] of entries) {
    yield [[...path, k]];
    yield* walk(x, [...path, k]);
  }
}

function setAt(doc: unknown, path: (string | number)[], value: unknown): void {
  let o = doc as Record<string | number, unknown>;
  for (const k of path.slice(0, -1)) o = o[k] as Record<string | number, unknown>;
  o[path[path.length - 1]] = value;
}

/** The paths of the water example worth mutating: one stroke, one point, one brush, the top. */
function samplePaths(doc: Json, r: () => number, n: number): (string | number)[][] {
  const all = [...walk(doc)].map(([p]) => p);
  // Every top-level and layer-level field, then a seeded sample of the rest.
  const shallow = all.filter((p) => p.length <= 3);
  const deep = all.filter((p) => p.length > 3);
  const picked = deep.filter(() => r() < n / deep.length);
  return [...shallow, ...picked];
}

function* truncated(): Generator<HostileFile> {
  for (const name of ['water', 'smoke', 'torch']) {
    const text = exampleText(name);
    for (let k = 0; k < 20; k++) {
      const at = Math.floor((text.length * (k + 0.5)) / 20);
      yield file('truncated JSON', `${name} cut at ${at}`, () => text.slice(0, at));
    }
  }
}

function* notJson(): Generator<HostileFile> {
  const water = exampleText('water');
  const utf16 = () => '\ufeff' + [...water].map((c) => c + '\u0000').join('');
  const items: [string, () => string][] = [
    ['empty', () => ''],
    ['spaces', () => '   \n\t '],
    ['null', () => 'null'],
    ['array', () => '[]'],
    ['string', () => '"scene"'],
    ['number', () => '42'],
    ['NaN', () => 'NaN'],
    ['UTF-16 as bytes', utf16],
    ['ANSI escapes', () => '\u001b[2J\u001b[1;31m{"format": 1'],
    ['NUL bytes', () => '{"format"\u0000: "energy-brushes-scene"}'],
    ['C1 and bidi', () => '{"x": "\u0085\u202e"'],
    ['single quotes', () => water.replace(/"/g, "'")],
    ['trailing comma', () => water.replace(/\n}\s*$/, ',\n}')],
    ['comments', () => '// scene\n' + water],
    ['BOM then text', () => '\ufeff' + water],
    ['two documents', () => water + water],
    ['HTML', () => '<!doctype html><script>alert(1)</script>'],
    ['a Lottie file', () => '{"v":"5.7.4","fr":60,"layers":[]}'],
    ['a trace', () => '{"frames":[]}'],
  ];
  for (let seed = 1; seed <= 10; seed++) {
    items.push([
      `random bytes ${seed}`,
      () => Buffer.from(randomBytes(4096, seed)).toString('latin1'),
    ]);
  }
  for (const [name, text] of items) yield file('not JSON or not a scene', name, text);
}

function* wrongTypes(): Generator<HostileFile> {
  const doc = example('water');
  const r = rng(7);
  const values: unknown[] = [null, 'x', -1, true, [], {}, [[1, 2]]];
  for (const path of samplePaths(doc, r, 40)) {
    const value = values[Math.floor(r() * values.length)];
    yield json('wrong types', `${path.join('.')} = ${JSON.stringify(value)}`, () => {
      const d = example('water');
      setAt(d, path, value);
      return d;
    });
  }
}

function* extremeNumbers(): Generator<HostileFile> {
  const doc = example('smoke');
  const numeric = [...walk(doc)]
    .map(([p]) => p)
    .filter((p) => {
      let o: unknown = doc;
      for (const k of p) o = (o as Record<string | number, unknown>)[k];
      return typeof o === 'number';
    });
  const r = rng(11);
  const picked = numeric.filter((p) => p.length <= 4 || r() < 0.05);
  const values = ['1e308', '-1e308', '1e-320', '-0', '9007199254740993', '1000001', '1e999'];
  for (const path of picked) {
    const v = values[Math.floor(r() * values.length)];
    // Written as text, so 1e999 reaches JSON.parse as written (it parses as Infinity).
    yield file('extreme numbers', `${path.join('.')} = ${v}`, () => {
      const d = example('smoke');
      setAt(d, path, '__NUMBER__');
      return JSON.stringify(d).replace('"__NUMBER__"', v);
    });
  }
}

function* deepNesting(): Generator<HostileFile> {
  for (const depth of [10, 63, 64, 65, 1_000, 100_000]) {
    yield file('deep nesting', `an unknown field ${depth} deep`, () => {
      const water = exampleText('water').replace(/^\{/, '');
      return `{"extra": ${'['.repeat(depth)}${']'.repeat(depth)},${water}`;
    });
    yield file('deep nesting', `objects ${depth} deep`, () => {
      const water = exampleText('water').replace(/^\{/, '');
      return `{"extra": ${'{"a":'.repeat(depth)}0${'}'.repeat(depth)},${water}`;
    });
  }
}

function* hugeArrays(): Generator<HostileFile> {
  const points = (n: number) => Array.from({ length: n }, (_, i) => [i % 800, 300 + (i % 7)]);
  const withLayer = (over: (l: Json) => void) => () => {
    const d = example('water');
    over((d.layers as Json[])[0]);
    return d;
  };
  yield json(
    'huge arrays',
    '20,001 points',
    withLayer((l) => ((l.strokes as Json[])[0].points = points(20_001))),
  );
  yield json(
    'huge arrays',
    '10,001 strokes',
    withLayer((l) => {
      const s = (l.strokes as Json[])[0];
      l.strokes = Array.from({ length: 10_001 }, (_, i) => ({ ...s, id: `s${i}` }));
    }),
  );
  yield json(
    'huge arrays',
    '1,001 brushes',
    withLayer((l) => {
      const b = (l.brushes as Json[])[0];
      l.brushes = Array.from({ length: 1_001 }, (_, i) => ({ ...b, id: `b${i}` }));
    }),
  );
  yield json('huge arrays', '65 layers', () => {
    const d = example('water');
    const l = (d.layers as Json[])[0];
    d.layers = Array.from({ length: 65 }, (_, i) => ({
      ...l,
      id: `l${i}`,
      strokes: [],
      brushes: [],
    }));
    return d;
  });
  yield json(
    'huge arrays',
    '100,001 motion points',
    withLayer((l) => {
      l.motion = { points: Array.from({ length: 100_001 }, (_, i) => [i, 0, 0]), speed: 1 };
    }),
  );
  yield json(
    'huge arrays',
    '10,000,000 numbers in an unknown field',
    () => {
      const d = example('water');
      d.extra = new Array(10_000_000).fill(0);
      return d;
    },
    true,
  );
  yield json(
    'huge arrays',
    '1,001 anchor ranges',
    withLayer((l) => {
      (l.strokes as Json[])[0].anchors = Array.from({ length: 1001 }, () => [0, 0.1]);
    }),
  );
  yield json('huge arrays', 'a field of 10,000 numbers for resolution 2', () => {
    const d = example('water');
    d.particles = [
      {
        id: 'p',
        name: 'p',
        color: '#f00',
        resolution: 2,
        keyframes: [{ lifetime: 1, field: new Array(10_000).fill(0) }],
      },
    ];
    return d;
  });
}

function* markup(): Generator<HostileFile> {
  const names = [
    '<script>alert(1)</script>',
    '<img src=x onerror=alert(1)>',
    '\u001b[2J\u001b[1;31mred',
    '\u0000\u0007\u0085',
    '\u202egnp.exe',
    'x'.repeat(1000),
    'x'.repeat(1001),
    '__proto__',
    'constructor',
    '',
  ];
  for (const [i, n] of names.entries()) {
    for (const where of ['layer name', 'stroke id', 'brush particle', 'key']) {
      yield json('markup and control characters in names', `${where} #${i}`, () => {
        const d = example('water');
        const l = (d.layers as Json[])[0];
        if (where === 'layer name') l.name = n;
        else if (where === 'stroke id') (l.strokes as Json[])[0].id = n;
        else if (where === 'brush particle') (l.brushes as Json[])[0].particle = n;
        else (l as Json)[n] = n;
        return d;
      });
    }
  }
}

function* brokenImages(): Generator<HostileFile> {
  const items: [string, () => string][] = [
    ['not an image', () => dataUrl(new TextEncoder().encode('hello, world'))],
    ['empty payload', () => 'data:image/png;base64,'],
    ['truncated PNG', () => dataUrl(pngClaiming(64, 64).slice(0, 20))],
    ['PNG signature only', () => dataUrl(pngClaiming(64, 64).slice(0, 8))],
    ['a JPEG called PNG', () => dataUrl(jpegClaiming(64, 64))],
    ['zero by zero', () => dataUrl(pngClaiming(0, 0))],
    ['not base64', () => 'data:image/png;base64,@@@@'],
    ['SVG', () => 'data:image/svg+xml;base64,' + base64(new TextEncoder().encode('<svg/>'))],
    ['a URL, not data', () => 'https://example.com/a.png'],
    ['random bytes, 1 MiB', () => dataUrl(randomBytes(1 << 20, 3))],
    ['random bytes, 12 MiB', () => dataUrl(randomBytes(12 << 20, 4))],
  ];
  for (const [name, image] of items) {
    yield json('broken images', name, () => texturedScene([image()]), name.includes('12 MiB'));
  }
}

/** Image bombs (issue 15 item 1): small files whose headers claim huge images. */
export const IMAGE_BOMBS: readonly [string, () => string][] = [
  ['PNG 30000×30000', () => dataUrl(pngClaiming(30_000, 30_000))],
  ['PNG 100000×2000', () => dataUrl(pngClaiming(100_000, 2_000))],
  ['PNG 10000×10000', () => dataUrl(pngClaiming(10_000, 10_000))],
  ['PNG 20000×10', () => dataUrl(pngClaiming(20_000, 10))],
  ['GIF 65535×65535', () => dataUrl(gifClaiming(65_535, 65_535), 'gif')],
  ['JPEG 60000×60000', () => dataUrl(jpegClaiming(60_000, 60_000), 'jpeg')],
];

function* imageBombs(): Generator<HostileFile> {
  for (const [name, image] of IMAGE_BOMBS)
    yield json('image bombs', name, () => texturedScene([image()]));
  // Five distinct 4096×4096 images: each within its limit, together over the scene's.
  yield json('image bombs', 'five distinct 4096×4096 PNGs', () =>
    texturedScene([1, 2, 3, 4, 5].map((k) => dataUrl(pngClaiming(4096, 4096 - k)))),
  );
}

function* badColors(): Generator<HostileFile> {
  const colors = [
    'hsl(120, 50, 50)',
    'rgb(1%,2,3)',
    'rgb(+5,.5,5.)',
    'rgb(5.,5,5)',
    'rgb(none, 0, 0)',
    'url(x)',
    'red; background: blue',
    'expression(alert(1))',
    'currentcolor',
    'color(display-p3 1 0 0)',
  ];
  for (const c of colors) {
    yield json('colours the canvas ignores', `background ${c}`, () => ({
      ...example('water'),
      background: c,
    }));
    yield json('colours the canvas ignores', `stroke colour ${c}`, () => {
      const d = example('water');
      ((d.layers as Json[])[0].strokes as Json[])[1].color = c;
      return d;
    });
  }
}

function* mutated(): Generator<HostileFile> {
  const r = rng(2016);
  for (let k = 0; k < 120; k++) {
    const name = EXAMPLE_NAMES[k % EXAMPLE_NAMES.length];
    const seed = Math.floor(r() * 1e9);
    yield json('mutated examples', `${name} #${k}`, () => {
      const d = example(name);
      const m = rng(seed);
      const paths = [...walk(d)].map(([p]) => p);
      for (let j = 0; j < 3; j++) {
        const p = paths[Math.floor(m() * paths.length)];
        const choice = m();
        try {
          if (choice < 0.3) setAt(d, p, undefined);
          else if (choice < 0.6) setAt(d, p, m() < 0.5 ? -m() * 1e4 : m() * 1e4);
          else if (choice < 0.8) setAt(d, p, 'x');
          else setAt(d, p, null);
        } catch {
          // A path under a value an earlier mutation removed.
        }
      }
      return d;
    });
  }
}

function* giantStrokes(): Generator<HostileFile> {
  for (const k of [10, 100, 1000, 10_000]) {
    yield json('giant strokes (typos)', `water, one y ×${k}`, () => {
      const d = example('water');
      const p = ((d.layers as Json[])[0].strokes as Json[])[3].points as number[][];
      p[5][1] *= k;
      return d;
    });
  }
  yield json(
    'giant strokes (typos)',
    'one stroke of 200,000 samples',
    () => {
      const d = example('water');
      const l = (d.layers as Json[])[0];
      // A zigzag 1,199,994 px long over the canvas: 199,999 samples + 1.
      const pts = Array.from({ length: 1_501 }, (_, i) => [i % 2 === 0 ? 0 : 800, 300 + (i % 3)]);
      l.strokes = [{ id: 'long', points: pts, color: '#00f', width: 2 }];
      return d;
    },
    true,
  );
}

/** Layers full of brushes, `speed` slow (parked: their particles live long). */
function brushScene(layers: number, brushes: number, over: Json, strokes = 20): Json {
  return {
    format: 'energy-brushes-scene',
    version: 1,
    width: 800,
    height: 600,
    layers: Array.from({ length: layers }, (_, l) => ({
      id: `l${l}`,
      strokes: Array.from({ length: strokes }, (_, s) => ({
        id: `s${l}_${s}`,
        points: [
          [20 + s * 38, 100],
          [20 + s * 38, 500],
        ],
        anchors: [[0, 0.05]],
      })),
      brushes: Array.from({ length: brushes }, (_, b) => ({
        id: `b${l}_${b}`,
        particle: 'smoke',
        path: [
          [0, 300 + (b % 5)],
          [800, 300 - (b % 5)],
        ],
        ...over,
      })),
    })),
  };
}

function* heavyBrushes(): Generator<HostileFile> {
  yield json(
    'parked brushes',
    '64 layers × 1000 brushes, speed 0.001',
    () => brushScene(64, 1000, { speed: 0.001, interval: 1, size: 60 }, 2),
    true,
  );
  yield json(
    'parked brushes',
    '1 layer × 1000 brushes, speed 0.001',
    () => brushScene(1, 1000, { speed: 0.001, interval: 1, size: 60 }),
    true,
  );
  yield json('parked brushes', '4 layers × 100 brushes, speed 0.01', () =>
    brushScene(4, 100, { speed: 0.01, interval: 1, size: 60 }),
  );
  yield json(
    'brushes at their caps',
    '1000 brushes of size 4096, interval 1, speed 1000',
    () => brushScene(1, 1000, { speed: 1000, interval: 1, size: 4096, strength: 1000 }),
    true,
  );
  yield json(
    'brushes at their caps',
    '64 layers × 1000 brushes at their caps',
    () => brushScene(64, 1000, { speed: 1000, interval: 1, size: 4096, strength: 1000 }, 2),
    true,
  );
  yield json('brushes at their caps', '10 brushes of size 4096', () =>
    brushScene(1, 10, { speed: 3, interval: 1, size: 4096, strength: 1000 }),
  );
}

function* manyStrokes(): Generator<HostileFile> {
  const strokesScene = (layers: number, perLayer: number, len: number, fill: string | null) => ({
    format: 'energy-brushes-scene',
    version: 1,
    width: 800,
    height: 600,
    layers: Array.from({ length: layers }, (_, l) => ({
      id: `l${l}`,
      strokes: Array.from({ length: perLayer }, (_, s) => {
        const x = (s * 7.3) % 780;
        const y = (s * 13.7) % 580;
        return {
          id: `s${l}_${s}`,
          points: fill
            ? Array.from({ length: 24 }, (_, k) => [
                x + len * Math.cos((k / 24) * 2 * Math.PI),
                y + len * Math.sin((k / 24) * 2 * Math.PI),
              ])
            : [
                [x, y],
                [x + len, y + len / 2],
              ],
          closed: fill !== null,
          fill,
        };
      }),
      brushes: [
        {
          id: `b${l}`,
          particle: 'swirl',
          path: [
            [0, 300],
            [800, 300],
          ],
          size: 200,
          interval: 2,
        },
      ],
    })),
  });
  yield json('many strokes', '10,000 short strokes', () => strokesScene(1, 10_000, 60, null), true);
  yield json(
    'many strokes',
    '20 layers × 10,000 strokes (over the sample budget)',
    () => strokesScene(20, 10_000, 60, null),
    true,
  );
  yield json('many strokes', '1,000 strokes', () => strokesScene(1, 1_000, 60, null));
  yield json(
    'meshes',
    '100 filled circles of radius 300 (meshes)',
    () => strokesScene(1, 100, 300, '#8cf'),
    true,
  );
  yield json(
    'meshes',
    '1,000 filled circles of radius 150 (meshes)',
    () => strokesScene(1, 1_000, 150, '#8cf'),
    true,
  );
  yield json('meshes', '10 filled circles of radius 100', () => strokesScene(1, 10, 100, '#8cf'));
}

function* customParticles(): Generator<HostileFile> {
  // 2,000,000 field numbers: 244 key-frames of 64×64 (8,192 numbers each), over 4 particles.
  const field = (k: number) =>
    Array.from({ length: 2 * 64 * 64 }, (_, i) => Math.sin(i * 0.01 + k));
  yield json(
    'custom particles at the limits',
    '4 particles, 61 key-frames of 64×64 each',
    () => {
      const d = brushScene(1, 50, { particle: 'p0', speed: 2, interval: 1, size: 300 });
      d.particles = Array.from({ length: 4 }, (_, p) => ({
        id: `p${p}`,
        name: `P${p}`,
        color: '#f0f',
        resolution: 64,
        keyframes: Array.from({ length: 61 }, (_, k) => ({ lifetime: 1, field: field(k) })),
      }));
      return d;
    },
    true,
  );
  yield json(
    'custom particles at the limits',
    'over the field-number limit',
    () => {
      const d = example('water');
      d.particles = Array.from({ length: 4 }, (_, p) => ({
        id: `p${p}`,
        resolution: 64,
        keyframes: Array.from({ length: 62 }, (_, k) => ({ lifetime: 1, field: field(k) })),
      }));
      return d;
    },
    true,
  );
  yield json('custom particles at the limits', 'one 64×64 particle, 1e6 in every cell', () => {
    const d = brushScene(1, 5, { particle: 'p', speed: 2, interval: 1, size: 300 });
    d.particles = [
      { id: 'p', resolution: 64, keyframes: [{ lifetime: 5, field: new Array(8192).fill(1e6) }] },
    ];
    return d;
  });
}

function* longWinds(): Generator<HostileFile> {
  const windScene = (forces: number, points: number, size: number) => {
    const d = brushScene(1, 0, {}, 200);
    (d.layers as Json[])[0].forces = Array.from({ length: forces }, (_, f) => ({
      id: `w${f}`,
      kind: 'wind',
      size,
      strength: 5,
      path: Array.from({ length: points }, (_, i) => [
        (i * 800) / points,
        300 + 200 * Math.sin(i / 50 + f),
      ]),
    }));
    return d;
  };
  yield json(
    'steady winds with long paths',
    '100 winds × 10,000 points',
    () => windScene(100, 10_000, 80),
    true,
  );
  yield json(
    'steady winds with long paths',
    '100 winds × 10,000 points, reach 8192',
    () => windScene(100, 10_000, 8192),
    true,
  );
  yield json('steady winds with long paths', '10 winds × 1,000 points', () =>
    windScene(10, 1_000, 80),
  );
}

/** The classes, in the order the script prints them. */
const CLASSES: (() => Generator<HostileFile>)[] = [
  truncated,
  notJson,
  wrongTypes,
  extremeNumbers,
  deepNesting,
  hugeArrays,
  markup,
  brokenImages,
  imageBombs,
  badColors,
  mutated,
  giantStrokes,
  heavyBrushes,
  manyStrokes,
  customParticles,
  longWinds,
];

/** Every file of the corpus, class by class. */
export function* hostileCorpus(): Generator<HostileFile> {
  for (const c of CLASSES) yield* c();
}
