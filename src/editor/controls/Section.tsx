import type { ReactNode } from 'react';

interface Props {
  /** The caption above the controls; also the group's accessible name. */
  title: string;
  children: ReactNode;
  className?: string;
}

/** A captioned group of controls in the contextual toolbar. */
export function Section({ title, children, className }: Props) {
  return (
    // A group, not a <section>: a landmark per toolbar group would crowd the page's outline.
    <div className={className ? `section ${className}` : 'section'} role="group" aria-label={title}>
      <div className="section-title" aria-hidden="true">
        {title}
      </div>
      <div className="section-body">{children}</div>
    </div>
  );
}
