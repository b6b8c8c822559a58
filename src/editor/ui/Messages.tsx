import { useEffect, useEffectEvent } from 'react';
import { useStore } from 'zustand';
import type { EditorState, EditorStore } from '../state/editorStore.ts';
import { CloseIcon } from '../controls/Icons.tsx';

type Message = EditorState['messages'][number];

/** Information goes away by itself after this long (ms); errors stay until dismissed. */
const INFO_LIFETIME = 8000;
/** Information that offers something to do stays longer: time to read it and reach the button. */
const INFO_ACTION_LIFETIME = 20000;
/** Details shown before the list folds (a broken file can have a hundred errors). */
const DETAILS_SHOWN = 6;

/** The store's messages as banners over the top of the canvas, newest last. */
export function Messages({ store }: { store: EditorStore }) {
  const messages = useStore(store, (s) => s.messages);
  if (messages.length === 0) return null;
  return (
    <div className="messages">
      {messages.map((m) => (
        <Banner key={m.id} message={m} onDismiss={() => store.getState().dismiss(m.id)} />
      ))}
    </div>
  );
}

function Banner({ message, onDismiss }: { message: Message; onDismiss(): void }) {
  const { kind, text, details = [], action } = message;
  // The timer belongs to the message: a re-render (another message arriving) must not restart it.
  const dismiss = useEffectEvent(() => onDismiss());
  const hasAction = action !== undefined;
  useEffect(() => {
    if (kind !== 'info') return;
    const timer = setTimeout(() => dismiss(), hasAction ? INFO_ACTION_LIFETIME : INFO_LIFETIME);
    return () => clearTimeout(timer);
  }, [kind, hasAction]);
  const shown = details.slice(0, DETAILS_SHOWN);
  const folded = details.slice(DETAILS_SHOWN);
  return (
    <div className={`banner ${kind}`} role={kind === 'error' ? 'alert' : 'status'}>
      <div className="banner-text">
        <p>{text}</p>
        {details.length > 0 && (
          <ul className="banner-details">
            {shown.map((d, i) => (
              <li key={i}>{d}</li>
            ))}
          </ul>
        )}
        {folded.length > 0 && (
          <details>
            <summary>{folded.length} more</summary>
            <ul className="banner-details">
              {folded.map((d, i) => (
                <li key={i}>{d}</li>
              ))}
            </ul>
          </details>
        )}
      </div>
      {action && (
        <button type="button" className="banner-action" onClick={() => action.run()}>
          {action.label}
        </button>
      )}
      <button
        type="button"
        className="icon-button"
        aria-label="Dismiss"
        title="Dismiss"
        onClick={onDismiss}
      >
        <CloseIcon />
      </button>
    </div>
  );
}
