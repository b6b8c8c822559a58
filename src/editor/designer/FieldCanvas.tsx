import { useEffect, useRef } from 'react';
import { depositSegment, eraseSegment } from '../../core/index.ts';
import { commitRaw } from './designDraft.ts';
import type { Designer } from './designer.ts';
import { drawDesignField, toLocal, type FieldView } from './drawDesignField.ts';

/**
 * The velocity-field canvas (paper, Figure 16a): sketching a stroke deposits its
 * direction into the active key-frame's grid, live; letting go makes the field
 * divergence-free (one change of the design). Esc or a lost pointer drops the stroke.
 */
export function FieldCanvas({ designer }: { designer: Designer }) {
  const ref = useRef<HTMLCanvasElement>(null);

  useEffect(() => {
    const canvas = ref.current;
    const ctx = canvas?.getContext('2d');
    if (!canvas || !ctx) return;
    const view: FieldView = { size: 0, dpr: 1 };
    let stroke: { pointerId: number; raw: Float64Array; trail: [number, number][] } | null = null;
    let hover: [number, number] | null = null;
    let raf = 0;

    const redraw = () => {
      cancelAnimationFrame(raf);
      raf = requestAnimationFrame(() => {
        if (view.size === 0) return;
        const s = designer.state.getState();
        const k = s.draft.keyframes[s.draft.active];
        const erasing = s.mode === 'erase';
        drawDesignField(ctx, view, {
          // While sketching the raw field grows live; after, the chosen view.
          field: stroke ? stroke.raw : s.showRaw ? k.raw : k.projected,
          n: s.draft.resolution,
          color: s.draft.color,
          trail: stroke?.trail ?? null,
          strokes: k.strokes,
          erasing,
          brush: hover ? { x: hover[0], y: hover[1], radius: s.radius } : null,
        });
      });
    };

    const resize = () => {
      const size = canvas.clientWidth;
      const dpr = window.devicePixelRatio || 1;
      view.size = size;
      view.dpr = dpr;
      canvas.width = Math.max(1, Math.round(size * dpr));
      canvas.height = Math.max(1, Math.round(size * dpr));
      canvas.dataset.size = String(size);
      redraw();
    };
    const observer = new ResizeObserver(resize);
    observer.observe(canvas);

    const local = (e: PointerEvent): [number, number] => {
      const rect = canvas.getBoundingClientRect();
      return toLocal(view, e.clientX - rect.left, e.clientY - rect.top);
    };

    const paint = (to: [number, number]) => {
      if (!stroke) return;
      const s = designer.state.getState();
      const [ax, ay] = stroke.trail[stroke.trail.length - 1];
      const n = s.draft.resolution;
      if (s.mode === 'erase') eraseSegment(stroke.raw, n, ax, ay, to[0], to[1], s.radius);
      else depositSegment(stroke.raw, n, ax, ay, to[0], to[1], s.radius);
      stroke.trail.push(to);
    };

    const down = (e: PointerEvent) => {
      if (e.button !== 0 || stroke) return;
      e.preventDefault();
      canvas.focus({ preventScroll: true });
      const s = designer.state.getState();
      const p = local(e);
      // A copy: the stroke becomes part of the design only when it is finished.
      stroke = {
        pointerId: e.pointerId,
        raw: s.draft.keyframes[s.draft.active].raw.slice(),
        trail: [p],
      };
      if (s.mode === 'erase')
        eraseSegment(stroke.raw, s.draft.resolution, p[0], p[1], p[0], p[1], s.radius);
      try {
        canvas.setPointerCapture(e.pointerId);
      } catch {
        // A synthetic or finished pointer: nothing to capture.
      }
      hover = p;
      redraw();
    };
    const move = (e: PointerEvent) => {
      const p = local(e);
      hover = p;
      if (stroke && e.pointerId === stroke.pointerId) {
        const events = e.getCoalescedEvents?.() ?? [];
        for (const ev of events.length > 0 ? events : [e]) paint(local(ev));
      }
      redraw();
    };
    const up = (e: PointerEvent) => {
      if (!stroke || e.pointerId !== stroke.pointerId) return;
      paint(local(e));
      const { raw, trail } = stroke;
      const { mode, radius } = designer.state.getState();
      const erasing = mode === 'erase';
      stroke = null;
      designer.update(
        commitRaw(designer.draft, raw, { points: trail, erase: erasing, radius }),
        erasing ? 'Erase in particle' : 'Sketch particle',
      );
      redraw();
    };
    const cancel = () => {
      stroke = null;
      redraw();
    };
    const leave = () => {
      hover = null;
      redraw();
    };
    // Capture taken away without a pointerup (the element hidden, a system gesture).
    const lost = (e: PointerEvent) => {
      if (stroke?.pointerId === e.pointerId) cancel();
    };
    const key = (e: KeyboardEvent) => {
      if (e.key === 'Escape' && stroke) cancel();
    };

    canvas.addEventListener('pointerdown', down);
    canvas.addEventListener('pointermove', move);
    canvas.addEventListener('pointerup', up);
    canvas.addEventListener('pointercancel', cancel);
    canvas.addEventListener('lostpointercapture', lost);
    canvas.addEventListener('pointerleave', leave);
    canvas.addEventListener('keydown', key);
    const unsubscribe = designer.state.subscribe(redraw);
    return () => {
      cancelAnimationFrame(raf);
      observer.disconnect();
      unsubscribe();
      canvas.removeEventListener('pointerdown', down);
      canvas.removeEventListener('pointermove', move);
      canvas.removeEventListener('pointerup', up);
      canvas.removeEventListener('pointercancel', cancel);
      canvas.removeEventListener('lostpointercapture', lost);
      canvas.removeEventListener('pointerleave', leave);
      canvas.removeEventListener('keydown', key);
    };
  }, [designer]);

  return (
    <canvas
      ref={ref}
      className="field-canvas"
      tabIndex={-1}
      role="application"
      aria-label="Velocity field canvas"
      aria-roledescription="velocity field canvas"
      aria-describedby="field-canvas-help"
    />
  );
}
