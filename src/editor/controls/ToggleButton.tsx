import type { ReactNode } from 'react';

interface Props {
  pressed: boolean;
  onClick(): void;
  children: ReactNode;
  title?: string;
  disabled?: boolean;
  /** The accessible name, when the visible text is a shorter part of it. */
  label?: string;
}

/** A button that is on or off (aria-pressed); in a `.segmented` group, one of several choices. */
export function ToggleButton({ pressed, onClick, children, title, disabled, label }: Props) {
  return (
    <button
      type="button"
      className="toggle"
      aria-pressed={pressed}
      aria-label={label}
      title={title}
      disabled={disabled}
      onClick={onClick}
    >
      {children}
    </button>
  );
}
