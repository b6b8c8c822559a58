import { useEffect, useRef, useState } from 'react';
import { useStore } from 'zustand';
import { frameOf, step, type StaticForce } from '../../core/index.ts';
import { draw } from '../../render/index.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { toParticle } from './designDraft.ts';
import type { Designer } from './designer.ts';
import {
  keyframeIndexAt,
  PREVIEW_FRAMES,
  PREVIEW_HEIGHT,
  PREVIEW_WIDTH,
  previewForces,
  previewScene,
  startPreview,
} from './previewScene.ts';

const NO_FORCES: StaticForce[] = [];

/** The active layer's static forces (a stable empty list when it has none). */
export function useLayerForces(store: EditorStore): readonly StaticForce[] {
  return useStore(
    store,
    (s) => s.doc.layers.find((l) => l.id === s.activeLayerId)?.forces ?? NO_FORCES,
  );
}

/**
 * The design acting on a test stroke, looping, with the static forces chosen for the
 * preview (drawn as the main canvas draws them); it restarts whenever the design or
 * the forces change.
 */
export function ParticlePreview({ designer, store }: { designer: Designer; store: EditorStore }) {
  const ref = useRef<HTMLCanvasElement>(null);
  const draft = useStore(designer.state, (s) => s.draft);
  const settings = useStore(designer.state, (s) => s.previewForces);
  const layerForces = useLayerForces(store);
  const [status, setStatus] = useState('');

  useEffect(() => {
    const canvas = ref.current;
    const ctx = canvas?.getContext('2d');
    if (!canvas || !ctx) return;
    const particle = toParticle(draft, 'preview-particle');
    const scene = previewScene(particle, previewForces(settings, layerForces).forces);
    const lifetimes = draft.keyframes.map((k) => k.lifetime);
    let { world, start } = startPreview(scene);
    let last: number | null = null;
    let raf = 0;
    const dpr = window.devicePixelRatio || 1;
    canvas.width = PREVIEW_WIDTH * dpr;
    canvas.height = PREVIEW_HEIGHT * dpr;

    const frame = (now: number) => {
      raf = requestAnimationFrame(frame);
      // The scene's 60 fps, whatever the display's rate; at most a few steps after a stall.
      const steps = last === null ? 1 : Math.min(4, Math.floor((now - last) / (1000 / 60)));
      if (steps === 0) return;
      last = last === null ? now : last + steps * (1000 / 60);
      for (let i = 0; i < steps; i++) {
        if (world.frame - start >= PREVIEW_FRAMES) ({ world, start } = startPreview(scene));
        step(world);
      }
      const f = frameOf(world);
      draw(ctx, f, { scale: dpr, showParticles: true, showBrushes: true });
      // Changes a few times a run, so React renders seldom.
      setStatus(
        f.layers[0].particles.length > 0
          ? `Key-frame ${keyframeIndexAt(lifetimes, world.frame - start) + 1} of ${lifetimes.length}`
          : 'Restarting…',
      );
    };
    raf = requestAnimationFrame(frame);
    return () => cancelAnimationFrame(raf);
  }, [draft, settings, layerForces]);

  return (
    <figure className="preview">
      <canvas
        ref={ref}
        className="preview-canvas"
        role="img"
        aria-label="Particle preview: one particle crossing a test stroke"
        style={{ aspectRatio: `${PREVIEW_WIDTH} / ${PREVIEW_HEIGHT}` }}
      />
      <figcaption className="preview-status" aria-live="off">
        {status}
      </figcaption>
    </figure>
  );
}
