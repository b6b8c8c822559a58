import { formatSceneError, loadScene, type Scene, type SceneError } from '../core/index.ts';
import { Player } from '../player/playScene.ts';
import {
  DEFAULT_LOOP_SECONDS,
  playbackRange,
  type PlaybackRange,
} from '../playback/playbackRange.ts';
import { frameReadout, scrubberSpan } from './frameReadout.ts';
import { loadSceneFrom } from './loadSceneFrom.ts';
import { PLAYER_STYLES } from './playerStyles.ts';

/** `detail` of the element's `error` event, and its `error` property. */
export interface PlayerErrorDetail {
  /** One line per error, each `path: message` (at most MAX_SHOWN_ERRORS, then a count). */
  message: string;
  /** Every error the loader reported, with its JSON path. */
  errors: SceneError[];
}

/** `detail` of the `load` event: what loads but is worth saying (a heavy scene, a far-off stroke). */
export interface PlayerLoadDetail {
  warnings: SceneError[];
}

/** `detail` of the `frame` event. */
export interface PlayerFrameDetail {
  frame: number;
}

/** Errors listed in the message shown on the element; the event has them all. */
const MAX_SHOWN_ERRORS = 5;
const ICON_PLAY =
  '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M4 2.2v11.6L13.5 8z"/></svg>';
const ICON_PAUSE =
  '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M3.5 2h3.2v12H3.5zM9.3 2h3.2v12H9.3z"/></svg>';

const template = document.createElement('template');
template.innerHTML = `
<style>${PLAYER_STYLES}</style>
<style class="aspect"></style>
<div class="player" part="player">
  <div class="stage" part="stage"><canvas part="canvas" role="img" aria-label="Animation"></canvas></div>
  <div class="controls" part="controls" hidden>
    <button type="button" class="toggle" part="button" aria-label="Play">${ICON_PLAY}</button>
    <input type="range" class="scrubber" part="scrubber" aria-label="Seek" min="0" max="1" step="1" value="0" />
    <output class="readout" part="readout" aria-label="Frame">0</output>
  </div>
  <p class="message" part="message" role="alert" hidden></p>
  <div class="notice" part="notice" role="status" aria-label="Load warning" hidden>
    <span class="notice-text"></span>
    <button type="button" class="dismiss" part="dismiss" aria-label="Dismiss warning">×</button>
  </div>
</div>`;

/**
 * `<energy-brushes-player src="scene.json" autoplay loop controls>`: plays an Energy
 * Brushes scene on any page (README, "Embedding the player"). Attributes:
 *
 * - `src`: URL of a scene file; `load(doc)` takes a parsed one instead.
 * - `autoplay`: play once a scene is loaded (not when the reader asks for reduced motion).
 * - `loop`: after the last frame, start again at `start`.
 * - `frames` (a count) or `duration` (seconds at the scene's fps): the clip's length;
 *   without either the animation runs on, except that `loop` then means every
 *   DEFAULT_LOOP_SECONDS. Without `loop`, playback stops at the last frame (`ended`).
 * - `start`: first frame shown (a warm-up, simulated but not shown); default 0.
 * - `controls`: a play/pause button, a scrubber and a frame readout.
 *
 * Events: `load` (detail.warnings), `play`, `pause`, `ended`, `frame` (detail.frame),
 * `error` (detail: PlayerErrorDetail). Off screen, a playing element holds still until
 * it is back. A scene that loads with warnings (heavy, or a stroke far off the canvas)
 * plays, with a one-line notice in its top corner that a press dismisses.
 */
export class EnergyBrushesPlayerElement extends HTMLElement {
  static readonly observedAttributes = ['src', 'loop', 'frames', 'duration', 'start', 'controls'];

  readonly #root: ShadowRoot;
  readonly #canvas: HTMLCanvasElement;
  readonly #stage: HTMLElement;
  readonly #wrapper: HTMLElement;
  readonly #controls: HTMLElement;
  readonly #toggle: HTMLButtonElement;
  readonly #scrubber: HTMLInputElement;
  readonly #readout: HTMLOutputElement;
  readonly #message: HTMLElement;
  readonly #notice: HTMLElement;
  readonly #noticeText: HTMLElement;
  readonly #aspect: HTMLStyleElement;
  #player: Player | null = null;
  #scene: Scene | null = null;
  /** The frame to come back to when the element is put back in a page. */
  #savedFrame = 0;
  #error: PlayerErrorDetail | null = null;
  #warnings: SceneError[] = [];
  #fetching: AbortController | null = null;
  #loadedSrc: string | null = null;
  #visibility: IntersectionObserver | null = null;
  /** Playing when the scrubber was grabbed: playing resumes when it is let go. */
  #resumeAfterScrub = false;

  constructor() {
    super();
    this.#root = this.attachShadow({ mode: 'open' });
    this.#root.append(template.content.cloneNode(true));
    const $ = <T extends Element>(selector: string) => this.#root.querySelector(selector) as T;
    this.#canvas = $('canvas');
    this.#stage = $('.stage');
    this.#wrapper = $('.player');
    this.#controls = $('.controls');
    this.#toggle = $('.toggle');
    this.#scrubber = $('.scrubber');
    this.#readout = $('.readout');
    this.#message = $('.message');
    this.#notice = $('.notice');
    this.#noticeText = $('.notice-text');
    this.#aspect = $('style.aspect');
    this.#toggle.addEventListener('click', () => this.#togglePlaying());
    this.#root.querySelector('.dismiss')!.addEventListener('click', () => {
      this.#notice.hidden = true;
    });
    // With controls, a click on the picture plays and pauses too, as on a <video>.
    this.#stage.addEventListener('click', () => {
      if (this.controls) this.#togglePlaying();
    });
    this.#scrubber.addEventListener('pointerdown', () => {
      this.#resumeAfterScrub = this.playing;
      this.pause();
    });
    this.#scrubber.addEventListener('input', () => this.seek(Number(this.#scrubber.value)));
    this.#scrubber.addEventListener('change', () => {
      if (this.#resumeAfterScrub) this.play();
      this.#resumeAfterScrub = false;
    });
  }

  connectedCallback(): void {
    this.#showControls();
    const player = this.#ensurePlayer();
    this.#visibility = new IntersectionObserver((entries) => {
      for (const e of entries) player.setOnScreen(e.isIntersecting);
    });
    this.#visibility.observe(this);
    const src = this.src;
    if (src && src !== this.#loadedSrc) void this.#fetch(src);
  }

  disconnectedCallback(): void {
    this.#visibility?.disconnect();
    this.#visibility = null;
    if (this.#player) {
      this.#savedFrame = this.#player.frame;
      this.#player.dispose();
      this.#player = null;
    }
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (old === value) return;
    if (name === 'controls') this.#showControls();
    else if (name === 'src') {
      if (value && this.isConnected) void this.#fetch(value);
    } else this.#applyRange();
  }

  // ---- the API ------------------------------------------------------------------

  get src(): string {
    return this.getAttribute('src') ?? '';
  }
  set src(value: string) {
    this.setAttribute('src', value);
  }
  get autoplay(): boolean {
    return this.hasAttribute('autoplay');
  }
  set autoplay(on: boolean) {
    this.toggleAttribute('autoplay', on);
  }
  get loop(): boolean {
    return this.hasAttribute('loop');
  }
  set loop(on: boolean) {
    this.toggleAttribute('loop', on);
  }
  get controls(): boolean {
    return this.hasAttribute('controls');
  }
  set controls(on: boolean) {
    this.toggleAttribute('controls', on);
  }

  /** The frame shown; setting it seeks. */
  get frame(): number {
    return this.#player?.frame ?? this.#savedFrame;
  }
  set frame(frame: number) {
    this.seek(frame);
  }

  get playing(): boolean {
    return this.#player?.isPlaying ?? false;
  }
  get paused(): boolean {
    return !this.playing;
  }

  /** The loaded scene (validated and normalised), or null. */
  get scene(): Scene | null {
    return this.#scene;
  }

  /** Frames shown: `start` to `last` (null: no end), and whether they loop. */
  get range(): PlaybackRange {
    return this.#range();
  }

  /** What the loader warned of for the scene shown (it plays regardless); empty if nothing. */
  get warnings(): readonly SceneError[] {
    return this.#warnings;
  }

  /** The last load's problem, or null once a scene loaded. */
  get error(): PlayerErrorDetail | null {
    return this.#error;
  }

  play(): void {
    if (!this.#scene) return;
    this.#ensurePlayer().play();
  }

  pause(): void {
    this.#player?.pause();
  }

  /** Shows frame `frame`, simulated from the document's start (or a kept snapshot). */
  seek(frame: number): void {
    if (!this.#scene) return;
    this.#ensurePlayer().seek(frame);
  }

  /**
   * Plays a parsed scene document instead of `src`. Returns whether it loaded; an
   * invalid one fires `error` (its JSON paths in detail.errors) and leaves the
   * current scene as it is.
   */
  load(doc: unknown): boolean {
    this.#fetching?.abort();
    this.#fetching = null;
    const result = loadScene(doc);
    if (!result.ok) {
      this.#fail(result.errors);
      return false;
    }
    this.#show(result.scene, result.warnings);
    return true;
  }

  // ---- inside -----------------------------------------------------------------

  /** Controls when asked for, once there is a scene to control. */
  #showControls(): void {
    this.#controls.hidden = !this.controls || !this.#scene;
    this.#updateControls(this.frame);
  }

  #togglePlaying(): void {
    if (this.playing) this.pause();
    else this.play();
  }

  #ensurePlayer(): Player {
    if (this.#player) return this.#player;
    const player = new Player(this.#canvas, this.#stage, {
      onFrame: (frame) => this.#onFrame(frame),
      onPlayingChange: (playing) => this.#onPlayingChange(playing),
      onEnded: () => this.dispatchEvent(new CustomEvent('ended')),
    });
    this.#player = player;
    if (this.#scene) {
      player.setRange(this.#range());
      player.setScene(this.#scene);
      player.seek(this.#savedFrame);
    }
    return player;
  }

  async #fetch(src: string): Promise<void> {
    this.#fetching?.abort();
    const request = new AbortController();
    this.#fetching = request;
    this.#loadedSrc = src;
    // Relative to the page, as for <img> and <video>.
    const url = new URL(src, document.baseURI).href;
    try {
      const result = await loadSceneFrom(url, request.signal);
      if (this.#fetching !== request) return; // a later src or load() won
      this.#fetching = null;
      if (result.ok) this.#show(result.scene, result.warnings);
      else this.#fail(result.errors);
    } catch {
      // Aborted: a later request took over.
    }
  }

  #show(scene: Scene, warnings: SceneError[]): void {
    this.#scene = scene;
    this.#error = null;
    this.#message.hidden = true;
    this.#message.textContent = '';
    this.#showWarnings(warnings);
    this.#aspect.textContent = `:host { aspect-ratio: ${scene.width} / ${scene.height}; }`;
    this.#canvas.setAttribute('aria-label', this.#label(scene));
    this.#showControls();
    const player = this.#ensurePlayer();
    player.pause();
    player.setRange(this.#range());
    player.setScene(scene);
    this.dispatchEvent(new CustomEvent<PlayerLoadDetail>('load', { detail: { warnings } }));
    if (this.autoplay && !prefersReducedMotion()) player.play();
  }

  /**
   * One line over the picture's top edge, cut with an ellipsis (every warning in full,
   * with its JSON path, as its tooltip and in `warnings`): an embed stays a picture, and says once why it
   * may run slowly. It takes no room from the controls and never pauses playback.
   */
  #showWarnings(warnings: SceneError[]): void {
    this.#warnings = warnings;
    const lines = warnings.map(formatSceneError);
    const more = lines.length > 1 ? ` (+${lines.length - 1} more)` : '';
    // What, before where: at 200 px wide the line shows little more than its start.
    const first = warnings[0]?.message ?? '';
    this.#noticeText.textContent = first
      ? `⚠ ${first[0].toUpperCase()}${first.slice(1)}${more}`
      : '';
    this.#notice.title = lines.join('\n');
    this.#notice.hidden = lines.length === 0;
  }

  #fail(errors: SceneError[]): void {
    const lines = errors.slice(0, MAX_SHOWN_ERRORS).map(formatSceneError);
    if (errors.length > MAX_SHOWN_ERRORS) {
      lines.push(`… and ${errors.length - MAX_SHOWN_ERRORS} more`);
    }
    const detail: PlayerErrorDetail = { message: lines.join('\n'), errors };
    this.#error = detail;
    this.#message.textContent = `This scene could not be played:\n${detail.message}`;
    this.#message.hidden = false;
    this.dispatchEvent(new CustomEvent<PlayerErrorDetail>('error', { detail }));
  }

  #range(): PlaybackRange {
    return playbackRange(
      {
        start: this.getAttribute('start'),
        frames: this.getAttribute('frames'),
        duration: this.getAttribute('duration'),
        loop: this.loop,
      },
      this.#scene?.fps ?? 60,
    );
  }

  #applyRange(): void {
    this.#player?.setRange(this.#range());
    this.#updateControls(this.frame);
  }

  #label(scene: Scene): string {
    const own = this.getAttribute('aria-label') ?? this.getAttribute('title');
    const description = (scene as { description?: unknown }).description;
    if (own) return own;
    return typeof description === 'string' && description
      ? `Animation: ${description}`
      : 'Animation';
  }

  #onFrame(frame: number): void {
    this.#updateControls(frame);
    this.dispatchEvent(new CustomEvent<PlayerFrameDetail>('frame', { detail: { frame } }));
  }

  #onPlayingChange(playing: boolean): void {
    this.#wrapper.classList.toggle('playing', playing);
    // The button names what it does: `Pause` while playing, `Play` while paused.
    this.#toggle.setAttribute('aria-label', playing ? 'Pause' : 'Play');
    this.#toggle.innerHTML = playing ? ICON_PAUSE : ICON_PLAY;
    this.dispatchEvent(new CustomEvent(playing ? 'play' : 'pause'));
  }

  #updateControls(frame: number): void {
    if (this.#controls.hidden) return;
    const range = this.#range();
    const fps = this.#scene?.fps ?? 60;
    const span = scrubberSpan(range, frame, Math.round(DEFAULT_LOOP_SECONDS * fps));
    this.#scrubber.min = String(span.min);
    this.#scrubber.max = String(span.max);
    this.#scrubber.value = String(frame);
    this.#scrubber.setAttribute('aria-valuetext', `Frame ${frame}`);
    this.#readout.value = frameReadout(range, frame);
  }
}

function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}
