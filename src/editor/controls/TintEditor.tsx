import type { Tint } from '../../core/index.ts';
import { endDrag } from './dragKey.ts';
import { Slider, percent } from './Slider.tsx';
import {
  addStop,
  copyTint,
  DEFAULT_TINT,
  moveStop,
  removeStop,
  setStop,
  TINT_PRESETS,
  tintGradientCss,
} from './tintEdits.ts';

export interface TintEditorProps {
  /** The tint in effect (amount 0 counts as off). */
  tint: Tint | null;
  /** Where the tint shown comes from when it is not the edited object's own (a custom particle). */
  inheritedFrom?: string | null;
  /**
   * A new tint (null: off). `key` names the control, so a drag can be one undo step;
   * `committing` is true when the gesture ends.
   */
  onChange(next: Tint | null, label: string, key: string, committing: boolean): void;
}

/**
 * Colour change of flow particles (an extension of the paper): on or off, presets,
 * the stops over the particle's progress along its brush (colour or the stroke's
 * own, opacity), how fast samples take the colour and how fast they recover it.
 */
export function TintEditor({ tint, inheritedFrom = null, onChange }: TintEditorProps) {
  const on = tint !== null && tint.amount > 0;
  const set = (next: Tint | null, label: string, key: string, committing = true) =>
    onChange(next, label, key, committing);
  return (
    <div className="tint-editor">
      <label className="check" title="Particles change the colour and opacity of what they pass">
        <input
          type="checkbox"
          checked={on}
          onChange={(e) =>
            set(
              e.currentTarget.checked ? copyTint(DEFAULT_TINT) : null,
              e.currentTarget.checked ? 'Turn colour change on' : 'Turn colour change off',
              'on',
            )
          }
        />
        Change colour
      </label>
      {inheritedFrom && on && <p className="tint-note">From the particle {inheritedFrom}</p>}
      {on && tint && (
        <>
          <div className="tint-presets" role="group" aria-label="Colour presets">
            {TINT_PRESETS.map((p) => (
              <button
                key={p.name}
                type="button"
                title={p.hint}
                onClick={() => set(copyTint(p.tint), `Colour preset ${p.name}`, 'preset')}
              >
                {p.name}
              </button>
            ))}
          </div>
          <div
            className="tint-bar"
            aria-hidden="true"
            style={{ backgroundImage: `${tintGradientCss(tint)}, var(--checker)` }}
          />
          <div className="tint-stops">
            <div className="tint-stops-head" aria-hidden="true">
              <span>Colour</span>
              <span />
              <span>Position</span>
              <span>Opacity</span>
              <span />
            </div>
            {tint.stops.map((s, i) => {
              const n = i + 1;
              return (
                <div className="tint-stop" key={i} role="group" aria-label={`Stop ${n}`}>
                  <input
                    type="color"
                    aria-label={`Stop ${n} colour`}
                    title="The colour particles lend at this point of their path"
                    value={s.color ?? '#808080'}
                    disabled={s.color === null}
                    onChange={(e) =>
                      set(
                        setStop(tint, i, { color: e.currentTarget.value }),
                        'Change stop colour',
                        `stop-${i}-colour`,
                        false,
                      )
                    }
                    onBlur={endDrag}
                  />
                  <label
                    className="check"
                    title="Keep the stroke's own colour: change only opacity"
                  >
                    <input
                      type="checkbox"
                      aria-label={`Stop ${n} keeps the stroke colour`}
                      checked={s.color === null}
                      onChange={(e) =>
                        set(
                          setStop(tint, i, {
                            color: e.currentTarget.checked ? null : '#e4572e',
                          }),
                          'Change stop colour',
                          `stop-${i}-own`,
                        )
                      }
                    />
                    Own
                  </label>
                  <Slider
                    label={`Stop ${n} position`}
                    hideLabel
                    title="Where along the brush path this stop is"
                    min={0}
                    max={1}
                    step={0.01}
                    value={s.at}
                    format={percent}
                    onChange={(v, c) => set(moveStop(tint, i, v), 'Move stop', `stop-${i}-at`, c)}
                  />
                  <Slider
                    label={`Stop ${n} opacity`}
                    hideLabel
                    title="Factor on the stroke's opacity"
                    min={0}
                    max={1}
                    step={0.01}
                    value={s.opacity}
                    format={percent}
                    onChange={(v, c) =>
                      set(setStop(tint, i, { opacity: v }), 'Change stop opacity', `stop-${i}-o`, c)
                    }
                  />
                  <button
                    type="button"
                    className="link"
                    aria-label={`Remove stop ${n}`}
                    title="Remove this stop"
                    disabled={tint.stops.length <= 1}
                    onClick={() => set(removeStop(tint, i), 'Remove colour stop', 'remove')}
                  >
                    ×
                  </button>
                </div>
              );
            })}
            <button
              type="button"
              disabled={tint.stops.length >= 8}
              onClick={() => set(addStop(tint), 'Add colour stop', 'add')}
            >
              Add stop
            </button>
          </div>
          <Slider
            label="Colour amount"
            title="How far toward the particle's colour a sample moves each frame, at its centre"
            min={0.01}
            max={1}
            step={0.01}
            value={tint.amount}
            format={percent}
            onChange={(v, c) => set({ ...tint, amount: v }, 'Change colour amount', 'amount', c)}
          />
          <Slider
            label="Colour recovery"
            title="How fast a sample goes back to its own colour where no particle is"
            min={0}
            max={0.2}
            step={0.005}
            value={tint.recovery}
            format={percent}
            onChange={(v, c) =>
              set({ ...tint, recovery: v }, 'Change colour recovery', 'recovery', c)
            }
          />
        </>
      )}
    </div>
  );
}
