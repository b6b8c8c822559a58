/**
 * Issue 14: SVG drawings in, SVG frames out. The fixtures are written here, small
 * SVGs in the styles of Inkscape's and Illustrator's exports.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  compile,
  frameOf,
  loadScene,
  step,
  type Point,
  type Scene,
  type Stroke,
} from '../src/core/index.ts';
import { svgFrame } from '../src/export/svgFrame.ts';
import { importSvg, SvgError } from '../src/import/importSvg.ts';
import { SVG_LIMITS } from '../src/import/svgTree.ts';
import { brush, layer, scene, stroke } from './support/makeScene.ts';

/** Inkscape: mm page, a viewBox with an offset, layers as labelled groups, relative commands, arcs, nested transforms. */
const INKSCAPE = `<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<svg width="200mm" height="100mm" viewBox="50 20 200 100" version="1.1"
   xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"
   xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
   xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd">
  <sodipodi:namedview id="namedview1" pagecolor="#ffffff" inkscape:zoom="1"/>
  <defs id="defs1">
    <linearGradient id="stops"><stop offset="0" style="stop-color:#ff0000;stop-opacity:1"/><stop offset="1" style="stop-color:#0000ff"/></linearGradient>
    <linearGradient xlink:href="#stops" id="grad" x1="0" y1="0" x2="1" y2="0"/>
  </defs>
  <g inkscape:label="Sky" inkscape:groupmode="layer" id="layer1" transform="translate(50,20)">
    <rect style="fill:url(#grad);stroke:#000000;stroke-width:0.5" id="box" width="40" height="20" x="10" y="10"/>
    <g transform="translate(100 0) scale(2)">
      <path style="fill:none;stroke:#00ff00;stroke-width:1" d="m 0,10 h 10 v 10 h -10 z" id="square"/>
    </g>
  </g>
  <g inkscape:label="Sea" inkscape:groupmode="layer" id="layer2" style="display:none">
    <path style="fill:none;stroke:#0000ff;stroke-width:2" d="M 60,90 A 20,20 0 0 1 100,90" id="arc"/>
  </g>
  <text x="60" y="40">hello</text>
</svg>`;

/** Illustrator: internal CSS classes, data-name layers, polygons and polylines, px units. */
const ILLUSTRATOR = `<?xml version="1.0" encoding="UTF-8"?>
<svg id="Layer_1" data-name="Layer 1" xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 300">
  <defs><style>.cls-1{fill:#f7931e;stroke:#000;stroke-miterlimit:10;stroke-width:3px;}.cls-2{fill:none;stroke:#29abe2;stroke-width:6px;} .cls-3, .cls-4 { opacity: .5; } g > .x { fill: red }</style></defs>
  <g id="Flag" data-name="Flag">
    <polygon class="cls-1" points="100 50 300 50 300 150 100 150"/>
  </g>
  <g id="Strings" data-name="Strings">
    <polyline class="cls-2 cls-3" points="100 150 100 280"/>
    <line x1="300" y1="150" x2="300" y2="280" stroke="#29abe2" stroke-width="6"/>
    <image href="https://example.com/never-fetched.png" x="0" y="0" width="10" height="10"/>
    <use href="#Flag"/>
  </g>
</svg>`;

const strokesOf = (s: Scene) => s.layers.flatMap((l) => l.strokes);
const near = (p: Point, x: number, y: number) => Math.hypot(p[0] - x, p[1] - y);

describe('SVG import, Inkscape-style', () => {
  const { scene, warnings } = importSvg(INKSCAPE);

  it('makes a scene of the drawing’s own size in px, with one layer per top-level group, named from its label', () => {
    // 200 × 100 mm at 96 px to the inch.
    expect(scene.width).toBe(Math.round((200 * 96) / 25.4));
    expect(scene.height).toBe(Math.round((100 * 96) / 25.4));
    expect(scene.layers.map((l) => l.name)).toEqual(['Sky', 'Sea']);
    // Inkscape's hidden layer stays a layer, hidden.
    expect(scene.layers.map((l) => l.visible)).toEqual([true, false]);
    expect(loadScene(JSON.parse(JSON.stringify(scene))).ok).toBe(true);
  });

  it('applies the viewBox offset, group transforms and nested ones, and relative commands', () => {
    const k = scene.width / 200; // px per viewBox unit
    const [box, square] = scene.layers[0].strokes;
    // The rect at (10, 10) in a group translated by (50, 20), the viewBox starting at (50, 20).
    expect(near(box.points[0], 10 * k, 10 * k)).toBeLessThan(0.05);
    expect(box.closed).toBe(true);
    // The square: 10 units at (0, 10), scaled by 2 and moved by (100, 0), then the layer's (50, 20).
    const xs = square.points.map((p) => p[0] / k);
    const ys = square.points.map((p) => p[1] / k);
    expect(Math.min(...xs)).toBeCloseTo(100, 1);
    expect(Math.max(...xs)).toBeCloseTo(120, 1);
    expect(Math.min(...ys)).toBeCloseTo(20, 1);
    expect(Math.max(...ys)).toBeCloseTo(40, 1);
    expect(square.closed).toBe(true);
    expect(square.fill).toBeNull();
    // Widths scale with the transforms.
    expect(square.width).toBeCloseTo(2 * k, 1);
    expect(box.width).toBeCloseTo(0.5 * k, 1);
  });

  it('flattens arcs into points every 6 px or less, all on the arc', () => {
    const arc = scene.layers[1].strokes[0];
    const k = scene.width / 200;
    // Centre (80, 90) − viewBox origin (50, 20), radius 20, in scene px.
    const [cx, cy, r] = [30 * k, 70 * k, 20 * k];
    for (const p of arc.points) expect(Math.abs(near(p, cx, cy) - r)).toBeLessThan(0.05);
    for (let i = 1; i < arc.points.length; i++)
      expect(near(arc.points[i], ...(arc.points[i - 1] as [number, number]))).toBeLessThanOrEqual(
        6.01,
      );
    expect(near(arc.points[0], 10 * k, 70 * k)).toBeLessThan(0.05);
    expect(near(arc.points.at(-1)!, 50 * k, 70 * k)).toBeLessThan(0.05);
  });

  it('fills with a gradient’s first stop (through its href) and says so, and says text is skipped', () => {
    expect(scene.layers[0].strokes[0].fill).toBe('#ff0000');
    expect(warnings).toContain('1 × gradient: filled with its first stop’s colour');
    expect(warnings.some((w) => w.startsWith('1 × text: skipped'))).toBe(true);
  });

  it('makes every stroke dynamic and unconstrained, ready to anchor', () => {
    for (const s of strokesOf(scene)) {
      expect(s.dynamic).toBe(true);
      expect(s.anchors).toEqual([]);
      expect(s.rigid).toEqual([]);
    }
  });
});

describe('SVG import, Illustrator-style', () => {
  const { scene, warnings } = importSvg(ILLUSTRATOR, { width: 800 });

  it('fits the viewBox to the asked size, aspect kept, and names layers from data-name', () => {
    expect([scene.width, scene.height]).toEqual([800, 600]);
    expect(scene.layers.map((l) => l.name)).toEqual(['Flag', 'Strings']);
    const flag = scene.layers[0].strokes[0];
    expect(near(flag.points[0], 200, 100)).toBeLessThan(0.01);
  });

  it('reads the <style> classes: fill and stroke together make one stroke with a fill', () => {
    const flag = scene.layers[0].strokes[0];
    expect(flag).toMatchObject({ closed: true, fill: '#f7931e', color: '#000' });
    expect(flag.width).toBeCloseTo(6, 5); // 3 px at twice the size
    const [left, right] = scene.layers[1].strokes;
    expect(left).toMatchObject({ closed: false, fill: null, color: '#29abe2', opacity: 0.5 });
    expect(left.width).toBeCloseTo(12, 5);
    expect(right).toMatchObject({ closed: false, color: '#29abe2', opacity: 1 });
  });

  it('lists images, clones and unsupported selectors, one warning per kind, and fetches nothing', () => {
    expect(warnings).toEqual(
      expect.arrayContaining([
        '1 × image: skipped (lasso a raster texture in the editor instead)',
        '1 × use: skipped (unlink clones to animate them)',
        '1 × CSS selector: g > .x',
      ]),
    );
  });
});

describe('SVG import of hostile and broken files', () => {
  const refused = (text: string) => {
    try {
      importSvg(text);
    } catch (e) {
      expect(e).toBeInstanceOf(SvgError);
      return (e as Error).message;
    }
    throw new Error('imported');
  };

  it('refuses entity declarations (a billion laughs) before expanding anything', () => {
    const bomb = `<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">]><svg xmlns="http://www.w3.org/2000/svg"><text>&b;</text></svg>`;
    expect(refused(bomb)).toMatch(/entities/);
  });

  it('refuses files past the size, element and depth limits, with the limit in words', () => {
    expect(refused('<svg>' + ' '.repeat(SVG_LIMITS.maxChars) + '</svg>')).toMatch(/at most 16 MB/);
    const many = '<svg>' + '<path d="M0 0L1 1"/>'.repeat(SVG_LIMITS.maxElements + 1) + '</svg>';
    expect(refused(many)).toMatch(/more than 200,000 elements/);
    const deep = '<svg>' + '<g>'.repeat(100_000) + '</g>'.repeat(100_000) + '</svg>';
    expect(refused(deep)).toMatch(/nest more than 256 deep/);
  });

  it('says what is wrong with a file that is not SVG or not XML', () => {
    expect(refused('')).toMatch(/root element/);
    expect(refused('<html><body/></html>')).toMatch(/root element is <html>/);
    expect(refused('<svg><path d="M0 0"')).toMatch(/not well-formed XML/);
    expect(refused('{"format": "energy-brushes-scene"}')).toMatch(/no elements|not well-formed/);
  });

  it('keeps going past paths it cannot read, and shapes that draw nothing', () => {
    const r = importSvg(
      `<svg viewBox="0 0 100 100"><path d="M 10 10 L q q q" stroke="#000"/><rect width="0" height="5"/><path d="M0 0L50 50" fill="none"/><path d="M0 0L50 50" stroke="#123456"/></svg>`,
    );
    expect(strokesOf(r.scene)).toHaveLength(1);
    expect(r.warnings).toContain('1 × invisible shape: skipped (no fill and no stroke)');
  });
});

describe('SVG frames out', () => {
  /** Lines of one width, a filled loop and a line of varying width, on two layers. */
  function drawing(): Scene {
    const wave: Point[] = Array.from({ length: 40 }, (_, i) => [
      100 + i * 10,
      300 + 40 * Math.sin(i / 4),
    ]);
    const loop: Point[] = Array.from({ length: 30 }, (_, i) => [
      600 + 80 * Math.cos((2 * Math.PI * i) / 30),
      200 + 50 * Math.sin((2 * Math.PI * i) / 30),
    ]);
    const pressed: Point[] = Array.from({ length: 20 }, (_, i) => [
      100 + i * 15,
      500,
      0.2 + i / 25,
    ]);
    return scene({
      background: '#fafaf9',
      layers: [
        layer({
          id: 'water',
          name: 'Water & sky',
          strokes: [
            stroke({ id: 'wave', points: wave, color: '#0284c7', width: 4 }),
            stroke({
              id: 'cloud',
              points: loop,
              closed: true,
              fill: '#fde68a',
              color: '#92400e',
              width: 2,
              opacity: 0.8,
            }),
          ],
          brushes: [
            brush({
              path: [
                [100, 250],
                [500, 350],
              ],
            }),
          ],
        }),
        layer({
          id: 'ink',
          name: 'Ink',
          strokes: [stroke({ id: 'pressed', points: pressed, width: 8 })],
        }),
      ],
    });
  }

  /** Largest distance from a point of `a` to the polyline `b` (closed: with its closing segment). */
  function reach(
    a: ArrayLike<number>,
    n: number,
    b: ArrayLike<number>,
    m: number,
    closed: boolean,
  ): number {
    let worst = 0;
    for (let i = 0; i < n; i++) {
      const [px, py] = [a[2 * i], a[2 * i + 1]];
      let best = Infinity;
      const segs = closed ? m : m - 1;
      for (let j = 0; j < segs; j++) {
        const k = (j + 1) % m;
        const [ax, ay, bx, by] = [b[2 * j], b[2 * j + 1], b[2 * k], b[2 * k + 1]];
        const l2 = (bx - ax) ** 2 + (by - ay) ** 2;
        const t =
          l2 > 0
            ? Math.max(0, Math.min(1, ((px - ax) * (bx - ax) + (py - ay) * (by - ay)) / l2))
            : 0;
        best = Math.min(best, Math.hypot(px - ax - t * (bx - ax), py - ay - t * (by - ay)));
      }
      worst = Math.max(worst, best);
    }
    return worst;
  }

  it('writes layers as labelled groups and a path per stroke, which a round trip brings back within 0.5 px', () => {
    const doc = drawing();
    const world = compile(doc);
    for (let t = 0; t < 90; t++) step(world); // a frame the brush has moved
    const frame = frameOf(world);
    const { svg } = svgFrame(frame);
    expect(svg).toContain('inkscape:label="Water &amp; sky"');
    const back = importSvg(svg);
    expect([back.scene.width, back.scene.height]).toEqual([doc.width, doc.height]);
    expect(back.scene.background).toBe('#fafaf9');
    expect(back.scene.layers.map((l) => l.name)).toEqual(['Water & sky', 'Ink']);
    const [[wave, cloud], [pressed]] = back.scene.layers.map((l) => l.strokes);
    const views = frame.layers.map((l) => l.strokes);
    const xyOf = (s: Stroke) => s.points.flatMap((p) => [p[0], p[1]]);
    for (const [imported, view] of [
      [wave, views[0][0]],
      [cloud, views[0][1]],
    ] as const) {
      const xy = xyOf(imported);
      expect(reach(xy, xy.length / 2, view.xy, view.count, view.closed)).toBeLessThan(0.5);
      expect(reach(view.xy, view.count, xy, xy.length / 2, view.closed)).toBeLessThan(0.5);
      expect(imported.closed).toBe(view.closed);
      expect(imported.color).toBe(view.color);
      expect(imported.width).toBeCloseTo(view.width[0], 2);
      expect(imported.opacity).toBeCloseTo(view.opacity, 3);
    }
    expect(cloud.fill).toBe('#fde68a');
    // A line of varying width goes out as its filled ink outline: a shape round the line.
    expect(pressed.closed).toBe(true);
    expect(pressed.fill).toBe('#1d4ed8');
    const pv = views[1][0];
    const outline = xyOf(pressed);
    expect(reach(pv.xy, pv.count, outline, outline.length / 2, true)).toBeLessThan(
      pv.width[pv.count - 1],
    );
  });

  it('skips hidden layers and counts textures it cannot carry', () => {
    const doc = drawing();
    doc.layers[1].visible = false;
    const { svg, skipped } = svgFrame(frameOf(compile(doc)));
    expect(svg).not.toContain('Ink');
    expect(skipped.textures).toBe(0);
  });
});

describe('SVG import over random drawings (property)', () => {
  const num = fc.double({ min: -500, max: 1500, noNaN: true, noDefaultInfinity: true });
  const pos = fc.double({ min: 0, max: 400, noNaN: true, noDefaultInfinity: true });
  const colour = fc.constantFrom(
    '#f00',
    'red',
    'none',
    'rgb(0,128,255)',
    'url(#nope)',
    'currentColor',
    'bogus',
  );
  const transform = fc.oneof(
    fc.constant(''),
    fc.tuple(num, num).map(([x, y]) => `translate(${x} ${y})`),
    fc
      .tuple(fc.double({ min: -360, max: 360, noNaN: true }), num, num)
      .map(([a, x, y]) => `rotate(${a} ${x} ${y})`),
    fc
      .tuple(
        fc.double({ min: -4, max: 4, noNaN: true }),
        fc.double({ min: -4, max: 4, noNaN: true }),
      )
      .map(([a, b]) => `scale(${a} ${b})`),
    fc.tuple(num, num, num, num, num, num).map((m) => `matrix(${m.join(' ')})`),
  );
  const shape = fc.oneof(
    fc
      .tuple(num, num, pos, pos)
      .map(([x, y, w, h]) => `<rect x="${x}" y="${y}" width="${w}" height="${h}" rx="${w / 5}"/>`),
    fc.tuple(num, num, pos).map(([x, y, r]) => `<circle cx="${x}" cy="${y}" r="${r}"/>`),
    fc
      .tuple(num, num, pos, pos)
      .map(([x, y, a, b]) => `<ellipse cx="${x}" cy="${y}" rx="${a}" ry="${b}"/>`),
    fc
      .array(num, { minLength: 0, maxLength: 12 })
      .map((n) => `<polyline points="${n.join(' ')}"/>`),
    fc.array(num, { minLength: 0, maxLength: 12 }).map((n) => `<polygon points="${n.join(',')}"/>`),
    fc
      .array(
        fc.tuple(
          fc.constantFrom('M', 'l', 'c', 'q', 's', 't', 'a', 'H', 'v', 'z'),
          fc.array(num, { minLength: 7, maxLength: 7 }),
        ),
        { maxLength: 8 },
      )
      .map(
        (segs) =>
          `<path d="M0 0 ${segs.map(([c, n]) => `${c}${c === 'a' ? `${Math.abs(n[0])} ${Math.abs(n[1])} ${n[2]} 1 0 ${n[5]} ${n[6]}` : c === 'z' ? '' : n.slice(0, { M: 2, l: 2, c: 6, q: 4, s: 4, t: 2, H: 1, v: 1 }[c]).join(' ')}`).join(' ')}"/>`,
      ),
  );
  const element = fc
    .tuple(shape, colour, colour, fc.double({ min: 0, max: 20, noNaN: true }), transform)
    .map(([s, fill, stroke, w, t]) =>
      s.replace(
        /\/>$/,
        ` fill="${fill}" stroke="${stroke}" stroke-width="${w}" transform="${t}"/>`,
      ),
    );
  const svg = fc
    .tuple(
      fc.array(fc.tuple(transform, fc.array(element, { maxLength: 5 })), { maxLength: 4 }),
      fc.array(element, { maxLength: 3 }),
    )
    .map(
      ([groups, loose]) =>
        `<svg xmlns="http://www.w3.org/2000/svg" viewBox="-50 -50 700 500">${loose.join('')}${groups
          .map(([t, els], i) => `<g id="g${i}" transform="${t}">${els.join('')}</g>`)
          .join('')}</svg>`,
    );

  it('imports every drawing into a scene the loader accepts, with finite points', () => {
    let strokes = 0;
    fc.assert(
      fc.property(svg, (text) => {
        const { scene } = importSvg(text);
        const r = loadScene(JSON.parse(JSON.stringify(scene)));
        if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
        for (const s of strokesOf(scene))
          for (const p of s.points) expect(p.every(Number.isFinite)).toBe(true);
        strokes += strokesOf(scene).length;
      }),
      // A fixed seed: the same drawings every run, so the count below is a fact, not luck.
      { numRuns: 150, seed: 14 },
    );
    // The drawings are not all empty: the property is about real strokes.
    expect(strokes).toBeGreaterThan(40);
  });
});
