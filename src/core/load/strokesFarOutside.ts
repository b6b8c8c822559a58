import type { Scene } from '../format/scene.ts';
import type { SceneError } from '../format/sceneError.ts';
import { printable } from '../format/printable.ts';

/**
 * Warnings for strokes drawn far outside the canvas: a point more than the canvas's
 * own width beyond its left or right edge, or its own height beyond the top or
 * bottom (outside [−W, 2W] × [−H, 2H]). Such a point is almost always a typo (one
 * coordinate ×1000 in a hand-edited file makes a stroke of 70,000 samples reaching
 * y = 440,000 on a 600-px canvas), and it costs samples along all of its length. Each
 * warning names the stroke and its farthest point. Drawn points only: a layer's
 * motion script may carry strokes in from off-canvas on purpose.
 */
export function strokesFarOutside(scene: Scene): SceneError[] {
  const { width: w, height: h } = scene;
  const warnings: SceneError[] = [];
  scene.layers.forEach((layer, li) => {
    layer.strokes.forEach((stroke, si) => {
      // How far beyond the allowed band, in canvas sizes; 0 inside it.
      let worst = 0;
      let at = -1;
      stroke.points.forEach(([x, y], pi) => {
        const out = Math.max((-w - x) / w, (x - 2 * w) / w, (-h - y) / h, (y - 2 * h) / h);
        if (out > worst) {
          worst = out;
          at = pi;
        }
      });
      if (at < 0) return;
      const [x, y] = stroke.points[at];
      const id = printable(JSON.stringify(stroke.id.slice(0, 80)));
      warnings.push({
        path: `layers[${li}].strokes[${si}].points[${at}]`,
        message: `stroke ${id} reaches (${round(x)}, ${round(y)}), far outside the ${w}×${h} canvas (beyond an edge by more than the canvas's own size): a typo? A stroke costs samples all along its length`,
      });
    });
  });
  return warnings;
}

function round(v: number): number {
  return Math.round(v * 10) / 10;
}
