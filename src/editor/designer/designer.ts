/**
 * The Flow particle design tool's state and actions, outside React: the draft
 * being designed (see designDraft.ts), the sketch settings, and its link to the
 * document. A design saved once is linked to its document particle by id: every
 * finished change is applied to the document at once, as one undoable command,
 * so the brushes that use it change live (patchWorld recompiles the particle).
 * Undo and redo in the editor flow back: the draft reloads the particle as the
 * document now has it.
 */
import { createStore, type StoreApi } from 'zustand/vanilla';
import type { CustomParticle } from '../../core/index.ts';
import { saveParticle } from '../state/commands.ts';
import type { EditorStore } from '../state/editorStore.ts';
import {
  draftFromParticle,
  newDraft,
  particleIdFor,
  toParticle,
  type DesignDraft,
} from './designDraft.ts';
import { DEFAULT_PREVIEW_FORCES, type PreviewForceSettings } from './previewScene.ts';

export type SketchMode = 'sketch' | 'erase';

export interface DesignerState {
  draft: DesignDraft;
  mode: SketchMode;
  /** Soft radius of the sketch brush, in the particle's local units (the disk's radius is 1). */
  radius: number;
  /** Show the projected field (what the particle does) or the raw sketch. */
  showRaw: boolean;
  /** Bumped when the active key-frame's raw field changes in place, mid-stroke. */
  revision: number;
  /** The static forces the preview acts with (the design's, not the document's). */
  previewForces: PreviewForceSettings;
}

export class Designer {
  readonly state: StoreApi<DesignerState>;
  /** The document particle as this design last wrote it; another value there is an undo. */
  private committed: CustomParticle | null = null;
  /** True while this design edits the document itself (the store notifies synchronously). */
  private writing = false;

  constructor(private readonly editor: EditorStore) {
    this.state = createStore<DesignerState>()(() => ({
      draft: newDraft(),
      mode: 'sketch',
      radius: 0.2,
      showRaw: false,
      revision: 0,
      previewForces: DEFAULT_PREVIEW_FORCES,
    }));
    editor.subscribe((s, prev) => {
      if (s.doc !== prev.doc) this.followDocument();
    });
  }

  get draft(): DesignDraft {
    return this.state.getState().draft;
  }

  set(partial: Partial<Omit<DesignerState, 'draft'>>): void {
    this.state.setState(partial);
  }

  /** Start on another design (new, a preset, a document particle). */
  open(draft: DesignDraft): void {
    this.committed = draft.sourceId ? this.docParticle(draft.sourceId) : null;
    this.state.setState({ draft, revision: this.state.getState().revision + 1 });
  }

  /** Edit a document particle. */
  openParticle(id: string): void {
    const p = this.docParticle(id);
    if (p) this.open(draftFromParticle(p));
  }

  /**
   * Change the draft. A linked design writes through to the document (one undo step;
   * edits with the same mergeKey, such as typing a name, join into one).
   */
  update(next: DesignDraft, label = 'Edit particle', mergeKey?: string): void {
    this.state.setState({ draft: next, revision: this.state.getState().revision + 1 });
    if (next.sourceId !== null) this.writeThrough(next, label, mergeKey);
  }

  /** The raw field changed in place while sketching: redraw, but nothing is committed yet. */
  touched(): void {
    this.state.setState({ revision: this.state.getState().revision + 1 });
  }

  /**
   * `Save particle`: add the design to the document's particles (a new id from its name),
   * make it the particle new energy brushes paint with, and link it for live edits.
   * Returns the id. A linked design is saved as a new copy.
   */
  saveAsNew(): string {
    const { doc } = this.editor.getState();
    const taken = new Set(doc.particles.map((p) => p.id));
    const id = particleIdFor(this.draft.name, taken);
    const draft = { ...this.draft, sourceId: id };
    const particle = toParticle(draft, id);
    this.writing = true;
    try {
      this.editor.getState().edit(`Save particle ${particle.name}`, saveParticle(particle));
    } finally {
      this.writing = false;
    }
    this.committed = this.docParticle(id);
    this.state.setState({ draft });
    this.editor.getState().set({ brushParticle: id });
    return id;
  }

  private writeThrough(d: DesignDraft, label: string, mergeKey?: string): void {
    const id = d.sourceId!;
    const current = this.docParticle(id);
    if (!current) return;
    const particle = toParticle(d, id);
    // Selecting a key-frame changes the draft, not the particle: no undo step for it.
    if (JSON.stringify(current) === JSON.stringify(particle)) return;
    this.writing = true;
    try {
      this.editor.getState().edit(`${label} ${d.name}`, saveParticle(particle), mergeKey);
    } finally {
      this.writing = false;
    }
    this.committed = this.docParticle(id);
  }

  private docParticle(id: string): CustomParticle | null {
    return this.editor.getState().doc.particles.find((p) => p.id === id) ?? null;
  }

  /** The document changed: if not by this design's own edit (undo, redo, open), follow it. */
  private followDocument(): void {
    const d = this.draft;
    if (this.writing || d.sourceId === null) return;
    const p = this.docParticle(d.sourceId);
    if (p === this.committed) return;
    this.committed = p;
    if (!p) {
      // Its save was undone (or another file opened): the design lives on, unsaved.
      this.state.setState({ draft: { ...d, sourceId: null } });
      return;
    }
    const next = draftFromParticle(p);
    next.active = Math.min(d.active, next.keyframes.length - 1);
    this.state.setState({ draft: next, revision: this.state.getState().revision + 1 });
  }
}

const designers = new WeakMap<EditorStore, Designer>();

/** The one designer of an editor: its draft survives switching tools. */
export function designerFor(editor: EditorStore): Designer {
  let d = designers.get(editor);
  if (!d) designers.set(editor, (d = new Designer(editor)));
  return d;
}
