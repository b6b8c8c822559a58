import { useStore } from 'zustand';
import type { EditorStore } from '../state/editorStore.ts';
import { setMotion, setMotionSpeed } from '../state/commands.ts';
import { Section } from '../controls/Section.tsx';
import { Slider } from '../controls/Slider.tsx';
import { dragKey, endDrag } from '../controls/dragKey.ts';

/**
 * The Motion tool's options (paper, Figure 18): the active layer's recorded path,
 * its speed, and clearing it. Recording is done on the canvas by dragging.
 */
export function MotionToolbar({ store }: { store: EditorStore }) {
  const layer = useStore(store, (s) => s.doc.layers.find((l) => l.id === s.activeLayerId) ?? null);
  const motion = layer?.motion ?? null;
  const frames = motion ? motion.points[motion.points.length - 1][0] : 0;
  return (
    <div className="context-body">
      <Section title={layer ? `Layer · ${layer.name}` : 'Layer'}>
        <p className="hint">
          {motion
            ? `A path of ${motion.points.length} points recorded over ${Math.round(frames)} frames, played in ${Math.round(frames / motion.speed)} at this speed; it loops. Drag again to record anew.`
            : 'Drag on the canvas to record a path for the whole layer, with the timing of your drag.'}
        </p>
      </Section>
      <Section title="Motion">
        <Slider
          label="Speed"
          title="Plays the recorded path faster or slower"
          min={0.1}
          max={4}
          step={0.1}
          value={motion?.speed ?? 1}
          disabled={!motion}
          onChange={(v, committing) => {
            if (!layer) return;
            store
              .getState()
              .edit(
                'Change motion speed',
                setMotionSpeed(layer.id, v),
                dragKey(`motion:${layer.id}`),
              );
            if (committing) endDrag();
          }}
        />
        <button
          type="button"
          disabled={!motion}
          onClick={() => layer && store.getState().edit('Clear motion', setMotion(layer.id, null))}
        >
          Clear motion
        </button>
      </Section>
    </div>
  );
}
