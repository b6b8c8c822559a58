import { useEffect, useRef } from 'react';
import { useStore } from 'zustand';
import { SCENE_LIMITS } from '../../core/index.ts';
import {
  ArrowDownIcon,
  ArrowUpIcon,
  DuplicateIcon,
  PlusIcon,
  TrashIcon,
} from '../controls/Icons.tsx';
import {
  addKeyframe,
  duplicateKeyframe,
  moveKeyframe,
  removeKeyframe,
  setLifetime,
  type DraftKeyframe,
} from './designDraft.ts';
import type { Designer } from './designer.ts';
import { drawDesignField } from './drawDesignField.ts';

/**
 * The key-frames of a time-varying particle (paper, Figure 16b: "multiple layers of
 * velocity fields"): played in order, each for its lifetime in frames, repeating.
 * One is active: the field canvas sketches into it.
 */
export function KeyframeList({ designer }: { designer: Designer }) {
  const draft = useStore(designer.state, (s) => s.draft);
  const { keyframes, active } = draft;
  const total = keyframes.reduce((s, k) => s + k.lifetime, 0);
  const change = (label: string, next: typeof draft) => designer.update(next, label);

  return (
    <div className="keyframes">
      <ol className="keyframe-list" aria-label="Key-frames">
        {keyframes.map((k, i) => (
          <li key={k.key} className={i === active ? 'keyframe active' : 'keyframe'}>
            <button
              type="button"
              className="keyframe-pick"
              aria-pressed={i === active}
              aria-label={`Key-frame ${i + 1}`}
              title="Sketch into this key-frame"
              onClick={() => designer.update({ ...draft, active: i }, 'Select key-frame')}
            >
              <Thumbnail keyframe={k} n={draft.resolution} />
              <span className="keyframe-name">Key-frame {i + 1}</span>
            </button>
            <label className="keyframe-lifetime">
              <input
                type="number"
                min={SCENE_LIMITS.minLifetime}
                max={999}
                step={1}
                value={k.lifetime}
                aria-label={`Lifetime of key-frame ${i + 1}, frames`}
                onChange={(e) => {
                  const v = Math.round(e.currentTarget.valueAsNumber);
                  if (!Number.isFinite(v)) return;
                  const lifetime = Math.max(SCENE_LIMITS.minLifetime, Math.min(999, v));
                  designer.update(
                    setLifetime(draft, i, lifetime),
                    'Change lifetime in',
                    `lifetime:${k.key}`,
                  );
                }}
              />
              <span aria-hidden="true">f</span>
            </label>
          </li>
        ))}
      </ol>
      <div className="keyframe-actions" role="group" aria-label="Key-frame actions">
        <button
          type="button"
          className="icon-button"
          aria-label="Add key-frame"
          title="Add an empty key-frame after this one"
          onClick={() => change('Add key-frame to', addKeyframe(draft))}
        >
          <PlusIcon />
        </button>
        <button
          type="button"
          className="icon-button"
          aria-label="Duplicate key-frame"
          title="Copy this key-frame"
          onClick={() => change('Duplicate key-frame of', duplicateKeyframe(draft))}
        >
          <DuplicateIcon />
        </button>
        <button
          type="button"
          className="icon-button"
          aria-label="Move key-frame up"
          title="Play this key-frame earlier"
          disabled={active === 0}
          onClick={() => change('Reorder key-frames of', moveKeyframe(draft, -1))}
        >
          <ArrowUpIcon />
        </button>
        <button
          type="button"
          className="icon-button"
          aria-label="Move key-frame down"
          title="Play this key-frame later"
          disabled={active === keyframes.length - 1}
          onClick={() => change('Reorder key-frames of', moveKeyframe(draft, 1))}
        >
          <ArrowDownIcon />
        </button>
        <button
          type="button"
          className="icon-button"
          aria-label="Remove key-frame"
          title="Remove this key-frame"
          disabled={keyframes.length <= 1}
          onClick={() => change('Remove key-frame from', removeKeyframe(draft))}
        >
          <TrashIcon />
        </button>
        <span className="keyframe-total">
          {keyframes.length === 1 ? 'Steady field' : `Cycle of ${total} frames`}
        </span>
      </div>
    </div>
  );
}

/** A small picture of a key-frame's projected field. */
function Thumbnail({ keyframe, n }: { keyframe: DraftKeyframe; n: number }) {
  const ref = useRef<HTMLCanvasElement>(null);
  useEffect(() => {
    const c = ref.current;
    const ctx = c?.getContext('2d');
    if (!c || !ctx) return;
    const size = 40;
    const dpr = window.devicePixelRatio || 1;
    c.width = size * dpr;
    c.height = size * dpr;
    // Every other node: a thumbnail at full density would be a grey blur.
    const coarse = Math.ceil(n / 2);
    const field = new Float64Array(2 * coarse * coarse);
    for (let j = 0; j < coarse; j++)
      for (let i = 0; i < coarse; i++) {
        const src =
          2 *
          (Math.min(n - 1, Math.round((j * (n - 1)) / (coarse - 1))) * n +
            Math.min(n - 1, Math.round((i * (n - 1)) / (coarse - 1))));
        field[2 * (j * coarse + i)] = keyframe.projected[src];
        field[2 * (j * coarse + i) + 1] = keyframe.projected[src + 1];
      }
    drawDesignField(
      ctx,
      { size, dpr, compact: true },
      { field, n: coarse, color: '#000', trail: null, erasing: false, brush: null },
    );
  }, [keyframe, n]);
  return <canvas ref={ref} className="keyframe-thumb" aria-hidden="true" />;
}
