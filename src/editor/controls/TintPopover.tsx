import { useEffect, useRef, useState } from 'react';
import { createPortal } from 'react-dom';
import { TintEditor, type TintEditorProps } from './TintEditor.tsx';
import { tintGradientCss } from './tintEdits.ts';

/**
 * The colour change of a brush in the Energy brush toolbar: a button that shows the
 * tint's gradient (the toolbar stays one row) and opens the editor beneath it, on
 * the page's top layer (the toolbar clips what overflows it). Escape or a press
 * outside closes it.
 */
export function TintPopover(props: TintEditorProps) {
  const [open, setOpen] = useState(false);
  const [at, setAt] = useState({ top: 0, left: 0 });
  const anchor = useRef<HTMLDivElement>(null);
  const panel = useRef<HTMLDivElement>(null);
  const { tint } = props;
  const on = tint !== null && tint.amount > 0;

  useEffect(() => {
    if (!open) return;
    const onDown = (e: PointerEvent) => {
      const t = e.target as Node;
      if (!anchor.current?.contains(t) && !panel.current?.contains(t)) setOpen(false);
    };
    const onKey = (e: KeyboardEvent) => {
      if (e.key === 'Escape') setOpen(false);
    };
    window.addEventListener('pointerdown', onDown, true);
    window.addEventListener('keydown', onKey);
    return () => {
      window.removeEventListener('pointerdown', onDown, true);
      window.removeEventListener('keydown', onKey);
    };
  }, [open]);

  return (
    <div className="menu-anchor" ref={anchor}>
      <button
        type="button"
        aria-label="Colour change"
        aria-expanded={open}
        aria-haspopup="dialog"
        title="Particles that change the colour and opacity of what they pass"
        onClick={() => {
          const r = anchor.current?.getBoundingClientRect();
          if (r)
            setAt({ top: r.bottom + 6, left: Math.max(8, Math.min(r.left, innerWidth - 356)) });
          setOpen(!open);
        }}
      >
        <span
          className="tint-swatch"
          aria-hidden="true"
          style={{
            backgroundImage: on && tint ? `${tintGradientCss(tint)}, var(--checker)` : 'none',
          }}
        />
        {on ? 'On' : 'Off'}
      </button>
      {open &&
        createPortal(
          <div
            ref={panel}
            className="popover"
            role="dialog"
            aria-label="Colour change"
            style={{ top: at.top, left: at.left }}
          >
            <TintEditor {...props} />
          </div>,
          document.body,
        )}
    </div>
  );
}
