import { useEffect, useEffectEvent, useId, useRef } from 'react';

export interface SliderProps {
  /** The visible label and the accessible name. */
  label: string;
  min: number;
  max: number;
  step: number;
  value: number;
  /**
   * Called on every move (`committing` false) and once when the user lets go or
   * finishes a keyboard step (`committing` true), so a drag can be one undo step.
   */
  onChange(value: number, committing: boolean): void;
  /** Keep the label for assistive technology only (a table's column header shows it). */
  hideLabel?: boolean;
  /** How the value is shown next to the slider; default: decimals of `step`. */
  format?: (value: number) => string;
  disabled?: boolean;
  /** A longer description, shown as a tooltip. */
  title?: string;
  /** Shown instead of `label` where room is short; `label` stays the accessible name. */
  shortLabel?: string;
}

/** A labelled range input with its value shown beside it. */
export function Slider(props: SliderProps) {
  const { label, min, max, step, value, hideLabel = false, disabled = false, title } = props;
  const id = useId();
  const input = useRef<HTMLInputElement>(null);
  const format = props.format ?? ((v: number) => v.toFixed(decimals(step)));

  // React's onChange is the `input` event (every move); the native `change` event
  // fires once when a drag ends or a key step is done: that is the commit.
  const commitValue = useEffectEvent((value: number) => props.onChange(value, true));
  useEffect(() => {
    const el = input.current;
    if (!el) return;
    const commit = () => commitValue(el.valueAsNumber);
    el.addEventListener('change', commit);
    return () => el.removeEventListener('change', commit);
  }, []);

  const shown = format(value);
  return (
    <div className={hideLabel ? 'slider bare' : 'slider'} title={title}>
      <label htmlFor={id} className={hideLabel ? 'visually-hidden' : 'slider-label'}>
        {props.shortLabel ?? label}
      </label>
      <input
        ref={input}
        id={id}
        type="range"
        min={min}
        max={max}
        step={step}
        value={Number.isFinite(value) ? value : min}
        disabled={disabled}
        aria-label={props.shortLabel ? label : undefined}
        aria-valuetext={shown}
        onChange={(e) => props.onChange(e.currentTarget.valueAsNumber, false)}
      />
      {/* The input already reports its value to assistive technology. */}
      <span className="slider-value" aria-hidden="true">
        {shown}
      </span>
    </div>
  );
}

function decimals(step: number): number {
  if (step >= 1) return 0;
  return Math.min(4, Math.ceil(-Math.log10(step) - 1e-9));
}

/** Fractions 0..1 shown as whole percent, the way the paper speaks of "5 % randomness". */
export function percent(value: number): string {
  return `${Math.round(value * 100)}%`;
}
