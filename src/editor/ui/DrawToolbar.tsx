import { STROKE_RANGES } from '../state/sliderRanges.ts';
import { useRef, useState, type ChangeEvent } from 'react';
import { useStore } from 'zustand';
import { checkTextureImage, SCENE_LIMITS } from '../../core/index.ts';
import { ANCHOR_COLOR, RIGID_COLOR } from '../../render/index.ts';
import type { Stroke } from '../../core/index.ts';
import { findStroke, removeStroke, setStroke, setStrokeFill } from '../state/commands.ts';
import type { DrawMode, DrawStyle, EditorStore } from '../state/editorStore.ts';
import { withKeys } from '../keys/bindings.ts';
import { toolAction } from '../tools/editorTools.ts';
import { dragKey, endDrag } from '../controls/dragKey.ts';
import { Section } from '../controls/Section.tsx';
import { Slider, percent } from '../controls/Slider.tsx';
import { ToggleButton } from '../controls/ToggleButton.tsx';
import { placeTexture } from '../state/textureDraft.ts';

/** The fill colour offered before the user picks one. */
const FIRST_FILL = '#93c5fd';

/** What the style controls edit: the style of new strokes, or the selected stroke. */
interface StyleTarget {
  style: DrawStyle;
  /** `committing`: the end of a drag (or a single change), closing its undo step. */
  set(patch: Partial<DrawStyle>, committing?: boolean): void;
}

/**
 * The Draw tool's contextual toolbar (Figure 10): what the pointer does and how
 * new strokes look; in Select mode with a stroke selected, that stroke's look.
 */
export function DrawToolbar({ store }: { store: EditorStore }) {
  const mode = useStore(store, (s) => s.drawMode);
  const newStyle = useStore(store, (s) => s.drawStyle);
  const selected = useStore(store, (s) =>
    s.drawMode === 'select' && s.selectedStrokeId !== null
      ? (findStroke(s.doc, s.selectedStrokeId) ?? null)
      : null,
  );
  const target: StyleTarget = selected
    ? strokeTarget(store, selected)
    : {
        style: newStyle,
        set: (patch) =>
          store.getState().set({ drawStyle: { ...store.getState().drawStyle, ...patch } }),
      };
  const style = target.style;
  // The fill colour is remembered while Fill is off, so turning it on again brings it back.
  const [fillColor, setFillColor] = useState(style.fill ?? FIRST_FILL);
  const file = useRef<HTMLInputElement>(null);

  const setMode = (drawMode: DrawMode) => store.getState().set({ drawMode });
  const setStyle = target.set;
  const styleTitle = selected ? 'Selected stroke' : 'New strokes';

  const onTexture = (e: ChangeEvent<HTMLInputElement>) => {
    const picked = e.currentTarget.files?.[0];
    // Let the same file be picked again later.
    e.currentTarget.value = '';
    if (!picked) return;
    loadTexture(picked).then(
      ({ url, width, height }) => {
        placeTexture(url, width, height, store.getState().doc);
        store.getState().set({ drawMode: 'texture' });
      },
      (err: unknown) =>
        store
          .getState()
          .notify(
            'error',
            `Could not load the texture "${picked.name}": ${err instanceof Error ? err.message : String(err)}`,
          ),
    );
  };

  return (
    <div className="context-body">
      <Section title="Tool" className="types stacked">
        <div className="segmented">
          <ToggleButton
            pressed={mode === 'brush'}
            title="Draw strokes"
            onClick={() => setMode('brush')}
          >
            Brush
          </ToggleButton>
          <ToggleButton
            pressed={mode === 'select'}
            title={withKeys(
              'Select a stroke to move it (drag) or change its look; Delete removes it',
              toolAction('draw', 'select'),
            )}
            onClick={() => setMode('select')}
          >
            Select
          </ToggleButton>
        </div>
        <button
          type="button"
          className={mode === 'texture' ? 'active' : undefined}
          title="Load an image, place it, then lasso a region of it with the brush"
          onClick={() => file.current?.click()}
        >
          Load texture
        </button>
        <input
          ref={file}
          type="file"
          accept="image/png,image/jpeg,image/webp,image/gif"
          hidden
          tabIndex={-1}
          aria-hidden="true"
          onChange={onTexture}
        />
      </Section>

      <Section title="Constraints" className="types stacked">
        <div className="segmented">
          <ToggleButton
            pressed={mode === 'anchor'}
            title="Brush over strokes to anchor them (red)"
            onClick={() => setMode('anchor')}
          >
            <span className="dot" style={{ background: ANCHOR_COLOR }} aria-hidden="true" />
            Anchor
          </ToggleButton>
          <ToggleButton
            pressed={mode === 'rigidity'}
            title="Brush over strokes to make those parts rigid (green): they keep their drawn shape, moved and turned as one piece, as firmly as the layer’s Rigidity says. On a filled shape, paint its edge: the part of the shape nearest the paint holds"
            onClick={() => setMode('rigidity')}
          >
            <span className="dot" style={{ background: RIGID_COLOR }} aria-hidden="true" />
            Rigidity
          </ToggleButton>
          <ToggleButton
            pressed={mode === 'erase'}
            label="Erase constraint"
            title="Brush over strokes to remove their constraints"
            onClick={() => setMode('erase')}
          >
            {/* Under the "Constraints" caption, "Erase" says it; the name says it in full. */}
            <span className="dot hollow" aria-hidden="true" />
            Erase
          </ToggleButton>
        </div>
      </Section>

      {selected && (
        <Section title="Selection">
          <button
            type="button"
            title="Delete the selected stroke (Delete)"
            onClick={() => store.getState().edit('Delete stroke', removeStroke(selected.id))}
          >
            Delete stroke
          </button>
        </Section>
      )}

      <Section title={styleTitle}>
        <div className="segmented">
          <ToggleButton
            pressed={!style.dynamic}
            title="Static strokes are not moved by energy brushes"
            onClick={() => setStyle({ dynamic: false }, true)}
          >
            Static
          </ToggleButton>
          <ToggleButton
            pressed={style.dynamic}
            title="Dynamic strokes are moved by the energy brushes of their layer"
            onClick={() => setStyle({ dynamic: true }, true)}
          >
            Dynamic
          </ToggleButton>
        </div>
        <label
          className="check"
          title={
            (selected ? "Keeps this stroke's" : "Keeps new strokes'") +
            ' drawn shape exactly: the flow moves and turns it as a whole, like a leaf on water; an anchor pins it'
          }
        >
          <input
            type="checkbox"
            checked={style.rigidBody}
            onChange={(e) => setStyle({ rigidBody: e.currentTarget.checked }, true)}
          />
          Rigid body
        </label>
        <div className="segmented">
          <ToggleButton
            pressed={style.fill !== null}
            title={
              selected
                ? 'Close the stroke and fill it with the fill colour'
                : 'Close new strokes and fill them with the fill colour'
            }
            onClick={() => setStyle({ fill: style.fill === null ? fillColor : null }, true)}
          >
            Fill
          </ToggleButton>
          <label className="swatch" title="Fill colour">
            <input
              type="color"
              aria-label="Fill colour"
              value={style.fill ?? fillColor}
              onChange={(e) => {
                const fill = e.currentTarget.value;
                setFillColor(fill);
                if (style.fill !== null) setStyle({ fill });
              }}
              onBlur={endDrag}
            />
          </label>
        </div>
      </Section>

      <Section title="Style" className="rows">
        <label
          className="colour-field"
          title={selected ? 'Colour of the selected stroke' : 'Colour of new strokes'}
        >
          <span>Colour</span>
          <span className="swatch">
            <input
              type="color"
              value={style.color}
              onChange={(e) => setStyle({ color: e.currentTarget.value })}
              onBlur={endDrag}
            />
          </span>
        </label>
        <Slider
          label="Thickness"
          {...STROKE_RANGES.width}
          value={style.width}
          format={(v) => `${v.toFixed(1)} px`}
          onChange={(width, c) => setStyle({ width }, c)}
        />
        <Slider
          label="Opacity"
          {...STROKE_RANGES.opacity}
          value={style.opacity}
          format={percent}
          onChange={(opacity, c) => setStyle({ opacity }, c)}
        />
      </Section>
      {/* What a drag on the canvas does now, in words: the bar has room for a line. */}
      <p className="hint draw-hint" aria-live="polite">
        {MODE_HINTS[mode]}
      </p>
    </div>
  );
}

/** The style controls acting on a stroke: each change an edit, each drag one undo step. */
function strokeTarget(store: EditorStore, stroke: Stroke): StyleTarget {
  const id = stroke.id;
  return {
    style: {
      color: stroke.color,
      width: stroke.width,
      opacity: stroke.opacity,
      dynamic: stroke.dynamic,
      rigidBody: stroke.rigidBody === true,
      fill: stroke.fill,
    },
    set(patch, committing = false) {
      const { edit } = store.getState();
      for (const [key, value] of Object.entries(patch) as [keyof DrawStyle, never][]) {
        if (key === 'fill')
          edit('Change stroke fill', setStrokeFill(id, value), dragKey(`stroke:${id}:fill`));
        else
          edit(`Change stroke ${key}`, setStroke(id, key, value), dragKey(`stroke:${id}:${key}`));
      }
      if (committing) endDrag();
    },
  };
}

/** Reads an image file as a data URL and decodes it, to know that it is an image and its size. */
async function loadTexture(file: File): Promise<{ url: string; width: number; height: number }> {
  const url = await new Promise<string>((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => resolve(String(reader.result));
    reader.onerror = () => reject(reader.error ?? new Error('the file could not be read'));
    reader.readAsDataURL(file);
  });
  // The scene file refuses larger images; better to say so now than at Save.
  if (url.length > SCENE_LIMITS.maxImageChars) {
    const mib = SCENE_LIMITS.maxImageChars / (1024 * 1024);
    throw new Error(`the image is too large (a texture may take up to ${mib} MiB as a data URL)`);
  }
  if (!/^data:image\/(png|jpeg|webp|gif);base64,/.test(url)) {
    throw new Error('it is not a PNG, JPEG, WebP or GIF image');
  }
  // The header says how large the image is before the browser decodes it: a small
  // file can hold a 30000×30000 picture, gigabytes once decoded.
  const checked = checkTextureImage(url);
  if (!checked.ok) throw new Error(`the image ${checked.message}`);
  const image = new Image();
  image.src = url;
  await image.decode().catch(() => {
    throw new Error('the image could not be decoded');
  });
  if (!(image.naturalWidth > 0 && image.naturalHeight > 0)) throw new Error('the image is empty');
  return { url, width: image.naturalWidth, height: image.naturalHeight };
}

/** What a drag on the canvas does in each Draw mode. */
const MODE_HINTS: Record<DrawMode, string> = {
  brush:
    'Drag on the canvas to draw a stroke. Dynamic strokes move with the energy brushes of their layer; with Fill on, a stroke closes into a filled shape.',
  select:
    'Click a stroke to select it, drag it to move it, change its style here; Delete removes it.',
  texture:
    'Drag the image to place it and its corners to size it, then draw round the part to keep: it becomes a textured stroke.',
  anchor: 'Brush over a stroke to pin the part you cover (red): it stays put while the rest moves.',
  rigidity:
    'Brush over a stroke to make the part you cover rigid (green): it moves and turns as one piece.',
  erase: 'Brush over a stroke to take the anchors and rigidity you cover off it.',
};
