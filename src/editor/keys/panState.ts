/**
 * Shared with the keyboard shortcuts: Space both pans (held while dragging) and
 * plays/pauses (pressed alone). The canvas sets `spaceDragged` when a drag pans
 * while Space is held; the shortcuts read it on Space's keyup and toggle playing
 * only when it is false. The canvas clears it when Space goes down again.
 */
export const panState = { spaceDragged: false };
