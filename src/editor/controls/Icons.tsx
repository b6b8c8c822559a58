/*
 * The toolbar's icons: simple line drawings on a 24-unit grid in the text colour,
 * decorative (every button that shows one also has a name).
 */
import type { ReactNode } from 'react';

function Icon({ children }: { children: ReactNode }) {
  return (
    <svg
      className="icon"
      viewBox="0 0 24 24"
      width="18"
      height="18"
      fill="none"
      stroke="currentColor"
      strokeWidth="1.7"
      strokeLinecap="round"
      strokeLinejoin="round"
      aria-hidden="true"
      focusable="false"
    >
      {children}
    </svg>
  );
}

export const DrawIcon = () => (
  <Icon>
    <path d="M4 20c2.5 0 4-1 4.8-2.6l9.7-9.7a2 2 0 0 0-2.8-2.8L6 14.6C4.6 15.4 4 17.5 4 20Z" />
    <path d="m14.5 6.5 3 3" />
  </Icon>
);

export const EnergyIcon = () => (
  <Icon>
    <path d="M3 8h10a3 3 0 1 0-3-3" />
    <path d="M3 12h15a3 3 0 1 1-3 3" />
    <path d="M3 16h6" />
  </Icon>
);

export const MotionIcon = () => (
  <Icon>
    <circle cx="5" cy="18" r="2" />
    <path d="M7 17c4-1 3-7 7-8s4-3 5-4" strokeDasharray="2 2.4" />
    <path d="m15 4 4 1-1 4" />
  </Icon>
);

export const DesignIcon = () => (
  <Icon>
    <rect x="3.5" y="3.5" width="17" height="17" rx="2" />
    <path d="M7 8h4m-1.5-1.5L11 8l-1.5 1.5" />
    <path d="M13 15.5h4m-1.5-1.5L17 15.5 15.5 17" />
    <path d="M8 16v-3m-1.5 1.5L8 13l1.5 1.5" />
  </Icon>
);

export const PlayIcon = () => (
  <Icon>
    <path d="M8 5.5v13l10-6.5-10-6.5Z" fill="currentColor" stroke="none" />
  </Icon>
);

export const StepIcon = () => (
  <Icon>
    <path d="M6 5.5v13l9-6.5-9-6.5Z" fill="currentColor" stroke="none" />
    <path d="M18 5.5v13" strokeWidth="2.5" />
  </Icon>
);

export const PauseIcon = () => (
  <Icon>
    <path d="M8 5.5v13M16 5.5v13" strokeWidth="3" />
  </Icon>
);

export const UndoIcon = () => (
  <Icon>
    <path d="M9 14 4 9l5-5" />
    <path d="M4 9h10a6 6 0 0 1 0 12h-3" />
  </Icon>
);

export const RedoIcon = () => (
  <Icon>
    <path d="m15 14 5-5-5-5" />
    <path d="M20 9H10a6 6 0 0 0 0 12h3" />
  </Icon>
);

export const NewIcon = () => (
  <Icon>
    <path d="M14 3.5H7A1.5 1.5 0 0 0 5.5 5v14A1.5 1.5 0 0 0 7 20.5h10a1.5 1.5 0 0 0 1.5-1.5V8Z" />
    <path d="M14 3.5V8h4.5" />
    <path d="M12 11v6m-3-3h6" />
  </Icon>
);

export const OpenIcon = () => (
  <Icon>
    <path d="M3.5 19V6.5a1.5 1.5 0 0 1 1.5-1.5h4l2 2h7.5a1.5 1.5 0 0 1 1.5 1.5V11" />
    <path d="M3.5 19h14.5l3-8H7l-3.5 8Z" />
  </Icon>
);

/** A clock: work saved a while ago. */
export const RecentIcon = () => (
  <Icon>
    <circle cx="12" cy="12" r="8" />
    <path d="M12 7.5V12l3 2" />
  </Icon>
);

/** A curve with its nodes coming in: a vector drawing imported. */
export const ImportIcon = () => (
  <Icon>
    <path d="M4 18c3-9 9-11 16-12" />
    <path d="M4 18h.01M20 6h.01" />
    <path d="M12 13v7m-3-3 3 3 3-3" />
  </Icon>
);

export const SaveIcon = () => (
  <Icon>
    <path d="M12 4v11m-4.5-4.5L12 15l4.5-4.5" />
    <path d="M5 19.5h14" />
  </Icon>
);

export const ExportIcon = () => (
  <Icon>
    <rect x="3.5" y="5" width="17" height="14" rx="2" />
    <path d="m3.5 16 5-5 4 4 2.5-2.5 5.5 5.5" />
    <circle cx="15.5" cy="9" r="1.5" />
  </Icon>
);

export const ResetIcon = () => (
  <Icon>
    <path d="M4 12a8 8 0 1 0 2.3-5.6L4 8.5" />
    <path d="M4 4v4.5h4.5" />
  </Icon>
);

export const PlusIcon = () => (
  <Icon>
    <path d="M12 5v14M5 12h14" />
  </Icon>
);

export const TrashIcon = () => (
  <Icon>
    <path d="M4.5 7h15M10 7V4.5h4V7" />
    <path d="M6.5 7l1 13h9l1-13" />
  </Icon>
);

export const ClearIcon = () => (
  <Icon>
    <rect x="4" y="4" width="16" height="16" rx="2" />
    <path d="m9 9 6 6m0-6-6 6" />
  </Icon>
);

export const CloseIcon = () => (
  <Icon>
    <path d="m6 6 12 12M18 6 6 18" />
  </Icon>
);

export const ArrowUpIcon = () => (
  <Icon>
    <path d="M12 19V5m-6 6 6-6 6 6" />
  </Icon>
);

export const ArrowDownIcon = () => (
  <Icon>
    <path d="M12 5v14m-6-6 6 6 6-6" />
  </Icon>
);

export const DuplicateIcon = () => (
  <Icon>
    <rect x="8" y="8" width="12" height="12" rx="2" />
    <path d="M16 8V6a2 2 0 0 0-2-2H6a2 2 0 0 0-2 2v8a2 2 0 0 0 2 2h2" />
  </Icon>
);
