import { useLayoutEffect, useRef, type SyntheticEvent } from 'react';

/**
 * A <dialog> shown modal while its component is mounted: spread the result on it.
 * Esc (the cancel event) asks `onClose` rather than closing behind React's back, and
 * however else it closes (a close request the page cannot cancel) the state follows.
 * Closed in a layout effect, before the node goes, so focus returns to what opened it.
 */
export function useModalDialog(onClose: () => void) {
  const ref = useRef<HTMLDialogElement>(null);
  useLayoutEffect(() => {
    const d = ref.current;
    if (d && !d.open) d.showModal();
    return () => d?.close();
  }, []);
  return {
    ref,
    onCancel: (e: SyntheticEvent<HTMLDialogElement>) => {
      e.preventDefault();
      onClose();
    },
    onClose,
  };
}
