import { useRef, useState, type ChangeEvent } from 'react';
import { useStore } from 'zustand';
import { SCENE_LIMITS } from '../../core/index.ts';
import { ANCHOR_COLOR, RIGID_COLOR } from '../../render/index.ts';
import type { DrawMode, DrawStyle, EditorStore } from '../state/editorStore.ts';
import { Section } from './Section.tsx';
import { Slider, percent } from './Slider.tsx';
import { ToggleButton } from './ToggleButton.tsx';
import { placeTexture } from './textureDraft.ts';

/** The fill colour offered before the user picks one. */
const FIRST_FILL = '#93c5fd';

/** The Draw tool's contextual toolbar (Figure 10): what the pointer does and how new strokes look. */
export function DrawToolbar({ store }: { store: EditorStore }) {
  const mode = useStore(store, (s) => s.drawMode);
  const style = useStore(store, (s) => s.drawStyle);
  // The fill colour is remembered while Fill is off, so turning it on again brings it back.
  const [fillColor, setFillColor] = useState(style.fill ?? FIRST_FILL);
  const file = useRef<HTMLInputElement>(null);

  const setMode = (drawMode: DrawMode) => store.getState().set({ drawMode });
  const setStyle = (patch: Partial<DrawStyle>) =>
    store.getState().set({ drawStyle: { ...store.getState().drawStyle, ...patch } });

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
      <Section title="Tool">
        <div className="segmented">
          <ToggleButton
            pressed={mode === 'brush'}
            title="Draw strokes"
            onClick={() => setMode('brush')}
          >
            Brush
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

      <Section title="Constraints">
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
            title="Brush over strokes to make them rigid (green)"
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

      <Section title="New strokes">
        <div className="segmented">
          <ToggleButton
            pressed={!style.dynamic}
            title="Static strokes are not moved by energy brushes"
            onClick={() => setStyle({ dynamic: false })}
          >
            Static
          </ToggleButton>
          <ToggleButton
            pressed={style.dynamic}
            title="Dynamic strokes are moved by the energy brushes of their layer"
            onClick={() => setStyle({ dynamic: true })}
          >
            Dynamic
          </ToggleButton>
        </div>
        <div className="segmented">
          <ToggleButton
            pressed={style.fill !== null}
            title="Close new strokes and fill them with the fill colour"
            onClick={() => setStyle({ fill: style.fill === null ? fillColor : null })}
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
            />
          </label>
        </div>
      </Section>

      <Section title="Style">
        <label className="colour-field" title="Colour of new strokes">
          <span>Colour</span>
          <span className="swatch">
            <input
              type="color"
              value={style.color}
              onChange={(e) => setStyle({ color: e.currentTarget.value })}
            />
          </span>
        </label>
        <Slider
          label="Thickness"
          min={0.5}
          max={40}
          step={0.5}
          value={style.width}
          format={(v) => `${v.toFixed(1)} px`}
          onChange={(width) => setStyle({ width })}
        />
        <Slider
          label="Opacity"
          min={0}
          max={1}
          step={0.01}
          value={style.opacity}
          format={percent}
          onChange={(opacity) => setStyle({ opacity })}
        />
      </Section>
    </div>
  );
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
  const image = new Image();
  image.src = url;
  await image.decode().catch(() => {
    throw new Error('the image could not be decoded');
  });
  if (!(image.naturalWidth > 0 && image.naturalHeight > 0)) throw new Error('the image is empty');
  return { url, width: image.naturalWidth, height: image.naturalHeight };
}
