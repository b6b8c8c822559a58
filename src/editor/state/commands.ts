/**
 * The editor's commands: each a function that changes a draft of the document
 * (immer), so every edit is undoable by the history. Commands find objects by id
 * and do nothing when the id is gone (a stale UI event must not throw).
 */
import type { Draft } from 'immer';
import {
  defaultBrush,
  defaultLayer,
  defaultStroke,
  type CustomParticle,
  type EnergyBrush,
  type FadedParameter,
  type Layer,
  type MaterialSettings,
  type Point,
  type Range,
  type Scene,
  type StaticForce,
  type Stroke,
  type Tint,
} from '../../core/index.ts';

type D = Draft<Scene>;

/** Every id the scene's layers, strokes, brushes, forces and particles use. */
function usedIds(doc: D | Scene): Set<string> {
  const used = new Set<string>();
  for (const l of doc.layers) {
    used.add(l.id);
    for (const s of l.strokes) used.add(s.id);
    for (const b of l.brushes) used.add(b.id);
    for (const f of l.forces ?? []) used.add(f.id);
  }
  for (const p of doc.particles) used.add(p.id);
  return used;
}

/** A fresh id with the prefix, not used by any object of the kind in the scene. */
export function freshId(doc: Scene, prefix: 'l' | 's' | 'b' | 'p' | 'f'): string {
  const used = usedIds(doc);
  let n = 1;
  while (used.has(`${prefix}${n}`)) n++;
  return `${prefix}${n}`;
}

export function findLayer(doc: D | Scene, id: string): Draft<Layer> | undefined {
  return (doc.layers as Draft<Layer>[]).find((l) => l.id === id);
}

export function findStroke(doc: D | Scene, id: string): Draft<Stroke> | undefined {
  for (const l of doc.layers as Draft<Layer>[])
    for (const s of l.strokes) if (s.id === id) return s;
  return undefined;
}

export function findBrush(
  doc: D | Scene,
  id: string,
): { layer: Draft<Layer>; brush: Draft<EnergyBrush> } | undefined {
  for (const l of doc.layers as Draft<Layer>[])
    for (const b of l.brushes) if (b.id === id) return { layer: l, brush: b };
  return undefined;
}

export const addLayer =
  (id: string, name: string) =>
  (d: D): void => {
    d.layers.push(defaultLayer(id, name));
  };

export const removeLayer =
  (id: string) =>
  (d: D): void => {
    const i = d.layers.findIndex((l) => l.id === id);
    if (i >= 0) d.layers.splice(i, 1);
  };

/** Empties a layer of its strokes and brushes, keeping its settings. */
export const clearLayer =
  (id: string) =>
  (d: D): void => {
    const l = findLayer(d, id);
    // Assign only what changes, so clearing an empty layer adds no undo step.
    if (l && l.strokes.length > 0) l.strokes = [];
    if (l && l.brushes.length > 0) l.brushes = [];
    if (l && (l.forces?.length ?? 0) > 0) l.forces = [];
  };

export const setLayer =
  <
    K extends
      | 'name'
      | 'visible'
      | 'running'
      | 'stretch'
      | 'rigidity'
      | 'elasticity'
      | 'flutter'
      | 'swing'
      | 'fold',
  >(
    id: string,
    key: K,
    value: Layer[K],
  ) =>
  (d: D): void => {
    const l = findLayer(d, id);
    if (l) (l as Layer)[key] = value;
  };

/**
 * A layer's material, and with a recipe (null for Custom) its stretch, rigidity,
 * elastic pull, flutter, swing and fold, in one edit.
 */
export const setMaterial =
  (id: string, material: string, settings: MaterialSettings | null) =>
  (d: D): void => {
    const l = findLayer(d, id);
    if (!l) return;
    l.material = material;
    if (!settings) return;
    l.stretch = settings.stretch;
    l.rigidity = settings.rigidity;
    l.elasticity = settings.elasticity;
    l.flutter = settings.flutter;
    l.swing = settings.swing;
    l.fold = settings.fold;
  };

export const moveLayer =
  (id: string, toIndex: number) =>
  (d: D): void => {
    const from = d.layers.findIndex((l) => l.id === id);
    if (from < 0) return;
    const [l] = d.layers.splice(from, 1);
    d.layers.splice(Math.max(0, Math.min(d.layers.length, toIndex)), 0, l);
  };

export const addStroke =
  (layerId: string, stroke: Stroke) =>
  (d: D): void => {
    findLayer(d, layerId)?.strokes.push(stroke);
  };

export const removeStroke =
  (id: string) =>
  (d: D): void => {
    for (const l of d.layers) {
      const i = l.strokes.findIndex((s) => s.id === id);
      if (i >= 0) l.strokes.splice(i, 1);
    }
  };

export function newStroke(id: string, points: Point[], style: Partial<Stroke>): Stroke {
  return { ...defaultStroke(id, points), ...style };
}

export const addBrush =
  (layerId: string, brush: EnergyBrush) =>
  (d: D): void => {
    findLayer(d, layerId)?.brushes.push(brush);
  };

export function newBrush(
  id: string,
  particle: string,
  path: [number, number][],
  settings: Partial<EnergyBrush> = {},
): EnergyBrush {
  return { ...defaultBrush(id, path, particle), ...settings };
}

export const removeBrush =
  (id: string) =>
  (d: D): void => {
    for (const l of d.layers) {
      const i = l.brushes.findIndex((b) => b.id === id);
      if (i >= 0) l.brushes.splice(i, 1);
    }
  };

/** Moves a whole brush path by (dx, dy): dragging it by its handle. */
export const translateBrush =
  (id: string, dx: number, dy: number) =>
  (d: D): void => {
    const found = findBrush(d, id);
    if (!found) return;
    for (const p of found.brush.path) {
      p[0] += dx;
      p[1] += dy;
    }
  };

export type BrushNumber = 'interval' | 'speed' | 'strength' | 'size';

export const setBrush =
  <K extends BrushNumber | 'clockwise' | 'particle' | 'gust'>(
    id: string,
    key: K,
    value: EnergyBrush[K],
  ) =>
  (d: D): void => {
    const found = findBrush(d, id);
    if (found) (found.brush as EnergyBrush)[key] = value;
  };

/** A brush's colour change (null: its particle's, if any). */
export const setBrushTint =
  (id: string, tint: Tint | null) =>
  (d: D): void => {
    const found = findBrush(d, id);
    if (found) found.brush.tint = tint;
  };

export const setRandomness =
  (id: string, key: BrushNumber, value: number) =>
  (d: D): void => {
    const found = findBrush(d, id);
    if (found) found.brush.randomness[key] = value;
  };

export const setFade =
  (id: string, key: FadedParameter, end: 'in' | 'out', value: number) =>
  (d: D): void => {
    const found = findBrush(d, id);
    if (!found) return;
    const current = found.brush.fade[key];
    if ((current?.[end] ?? 0) === value) return; // no step for no change
    const fade = (found.brush.fade[key] ??= { in: 0, out: 0 });
    fade[end] = value;
  };

export const setStroke =
  <K extends 'color' | 'width' | 'opacity' | 'dynamic' | 'rigidBody' | 'fill'>(
    id: string,
    key: K,
    value: Stroke[K],
  ) =>
  (d: D): void => {
    const s = findStroke(d, id);
    if (s) (s as Stroke)[key] = value;
  };

const clamp01 = (v: number) => Math.min(1, Math.max(0, v));

/** A range ordered and clamped to 0..1, the only ranges a scene file may hold. */
export function normalizeRange([a, b]: Range): Range {
  return [clamp01(Math.min(a, b)), clamp01(Math.max(a, b))];
}

/** Union of ranges (clamped to 0..1), merged where they overlap or touch. */
export function addRange(ranges: readonly Range[], r: Range): Range[] {
  const all = [...ranges, r].map(normalizeRange).sort((x, y) => x[0] - y[0]);
  const out: Range[] = [];
  for (const [a, b] of all) {
    const last = out.at(-1);
    if (last && a <= last[1] + 1e-9) last[1] = Math.max(last[1], b);
    else out.push([a, b]);
  }
  return out;
}

/** Ranges with r cut out of them. */
export function subtractRange(ranges: readonly Range[], r: Range): Range[] {
  const [lo, hi] = normalizeRange(r);
  const out: Range[] = [];
  for (const [a, b] of ranges) {
    if (b < lo || a > hi) out.push([a, b]);
    else {
      if (a < lo) out.push([a, lo]);
      if (b > hi) out.push([hi, b]);
    }
  }
  return out;
}

/** Brushing constraints over a stroke: add or erase an arc-length range of anchor or rigidity. */
export const paintConstraint =
  (strokeId: string, kind: 'anchors' | 'rigid' | 'erase', range: Range) =>
  (d: D): void => {
    const s = findStroke(d, strokeId);
    if (!s) return;
    // Assign only ranges that change, so brushing over what is already there adds no undo step.
    const same = (a: readonly Range[], b: readonly Range[]) =>
      JSON.stringify(a) === JSON.stringify(b);
    if (kind === 'erase') {
      const anchors = subtractRange(s.anchors, range);
      const rigid = subtractRange(s.rigid, range);
      if (!same(anchors, s.anchors)) s.anchors = anchors;
      if (!same(rigid, s.rigid)) s.rigid = rigid;
    } else {
      const next = addRange(s[kind], range);
      if (!same(next, s[kind])) s[kind] = next;
    }
  };

export const setMotion =
  (layerId: string, points: [number, number, number][] | null, speed = 1) =>
  (d: D): void => {
    const l = findLayer(d, layerId);
    if (l) l.motion = points && points.length > 0 ? { points, speed } : null;
  };

export const setMotionSpeed =
  (layerId: string, speed: number) =>
  (d: D): void => {
    const l = findLayer(d, layerId);
    if (l?.motion) l.motion.speed = speed;
  };

/** Fills a stroke (closing it, as a filled stroke is drawn) or takes its fill away. */
export const setStrokeFill =
  (id: string, fill: string | null) =>
  (d: D): void => {
    const s = findStroke(d, id);
    if (!s) return;
    s.fill = fill;
    if (fill !== null) s.closed = true;
  };

/** Moves a stroke's points, and its texture's placement with them, by (dx, dy). */
export const translateStroke =
  (id: string, dx: number, dy: number) =>
  (d: D): void => {
    const s = findStroke(d, id);
    if (!s) return;
    for (const p of s.points) {
      p[0] = Math.round((p[0] + dx) * 100) / 100;
      p[1] = Math.round((p[1] + dy) * 100) / 100;
    }
    if (s.texture) {
      s.texture.x += dx;
      s.texture.y += dy;
    }
  };

export function findForce(
  doc: D | Scene,
  id: string,
): { layer: Draft<Layer>; force: Draft<StaticForce> } | undefined {
  for (const l of doc.layers as Draft<Layer>[])
    for (const f of l.forces ?? []) if (f.id === id) return { layer: l, force: f };
  return undefined;
}

export const addForce =
  (layerId: string, force: StaticForce) =>
  (d: D): void => {
    const l = findLayer(d, layerId);
    if (l) (l.forces ??= []).push(force);
  };

export const removeForce =
  (id: string) =>
  (d: D): void => {
    for (const l of d.layers) {
      const i = (l.forces ?? []).findIndex((f) => f.id === id);
      if (i >= 0) l.forces!.splice(i, 1);
    }
  };

export const setForce =
  <K extends 'strength' | 'size' | 'direction'>(id: string, key: K, value: StaticForce[K]) =>
  (d: D): void => {
    const found = findForce(d, id);
    if (found) (found.force as StaticForce)[key] = value;
  };

/** Moves a force's path or point by (dx, dy): dragging it by its handle. */
export const translateForce =
  (id: string, dx: number, dy: number) =>
  (d: D): void => {
    const found = findForce(d, id);
    if (!found) return;
    for (const p of found.force.path) {
      p[0] += dx;
      p[1] += dy;
    }
  };

/** Adds a custom particle, or replaces the one with its id (the designer's Save and live edits). */
export const saveParticle =
  (particle: CustomParticle) =>
  (d: D): void => {
    const i = d.particles.findIndex((p) => p.id === particle.id);
    if (i < 0) d.particles.push(particle);
    else d.particles[i] = particle;
  };

/** Adds particles read from a particle file, as one command; their ids must be free. */
export const addParticles =
  (particles: CustomParticle[]) =>
  (d: D): void => {
    for (const p of particles) if (!d.particles.some((q) => q.id === p.id)) d.particles.push(p);
  };

/**
 * Adds imported layers (an SVG drawing's) after the document's own, as one edit.
 * Ids the document already uses are renamed (`id-2`, …), layers' and strokes' alike.
 */
export const addImportedLayers =
  (layers: Layer[]) =>
  (d: D): void => {
    const taken = usedIds(d);
    const fresh = (id: string) => {
      let out = id;
      for (let k = 2; taken.has(out); k++) out = `${id}-${k}`;
      taken.add(out);
      return out;
    };
    for (const l of layers) {
      d.layers.push({
        ...l,
        id: fresh(l.id),
        strokes: l.strokes.map((s) => ({ ...s, id: fresh(s.id) })),
      });
    }
  };
