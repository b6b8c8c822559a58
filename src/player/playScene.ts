import { compile, frameOf, step, type Scene, type World } from '../core/index.ts';
import { draw } from '../render/index.ts';
import { createClock, restartClock, tick } from '../playback/fixedStep.ts';
import { fitCanvas, type CanvasFit } from './fitCanvas.ts';
import { decodeTexture, textureUrls } from '../playback/textures.ts';
import { Checkpoints } from '../playback/checkpoints.ts';
import { clampFrame, ENDLESS, type PlaybackRange } from '../playback/playbackRange.ts';

/** The overlays the player's checkboxes switch. */
export interface ViewOptions {
  showFill: boolean;
  showParticles: boolean;
  showField: boolean;
}

export const DEFAULT_VIEW: ViewOptions = { showFill: true, showParticles: false, showField: false };

export interface PlayerEvents {
  /** After every drawn frame (and on reset or seek): the world's frame number. */
  onFrame?(frame: number): void;
  /** Playing started or stopped. */
  onPlayingChange?(playing: boolean): void;
  /** Playback reached the range's last frame without a loop, and paused there. */
  onEnded?(): void;
}

/**
 * Plays a scene into a canvas: compiles it, steps the world at the scene's fps with
 * a fixed step, and draws each new frame with the renderer, the canvas sized to its
 * container (letterboxed, aspect kept) at the device's pixel ratio. Seeks are
 * deterministic: the world at frame n is the one compiled and stepped n times
 * (from a snapshot when one is kept, see Checkpoints).
 */
export class Player {
  private world: World | null = null;
  private checkpoints: Checkpoints | null = null;
  private range: PlaybackRange = ENDLESS;
  private images = new Map<string, HTMLImageElement>();
  private view: ViewOptions = { ...DEFAULT_VIEW };
  private fit: CanvasFit | null = null;
  private readonly clock = createClock();
  private playing = false;
  /** Off screen, time does not advance (nobody sees it; the CPU is shared). */
  private onScreen = true;
  private animation: number | null = null;
  private redraw: number | null = null;
  private readonly ctx: CanvasRenderingContext2D;
  private readonly resizeObserver: ResizeObserver;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly area: HTMLElement,
    private readonly events: PlayerEvents = {},
  ) {
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('This browser cannot draw on a canvas (no 2D context).');
    this.ctx = ctx;
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(area);
    // A zoom or a move to another screen changes the pixel ratio without a resize.
    window.addEventListener('resize', this.onWindowResize);
  }

  get isPlaying(): boolean {
    return this.playing;
  }

  get frame(): number {
    return this.world?.frame ?? 0;
  }

  /** The running world, for tests and tools. */
  get currentWorld(): World | null {
    return this.world;
  }

  get scene(): Scene | null {
    return this.world?.scene ?? null;
  }

  get playbackRange(): PlaybackRange {
    return this.range;
  }

  /** Replaces the scene: the range's start of the new world; playing stays as it was. */
  setScene(scene: Scene): void {
    const world = compile(scene);
    this.checkpoints = new Checkpoints(scene);
    this.checkpoints.keep(world);
    this.world = world;
    this.images = new Map();
    const images = this.images;
    for (const url of textureUrls(scene)) {
      decodeTexture(url).then(
        (image) => {
          if (this.images !== images) return; // the scene changed meanwhile
          images.set(url, image);
          this.requestRedraw();
        },
        (e: unknown) => console.warn('A texture could not be decoded; drawn without it.', e),
      );
    }
    this.canvas.style.background = scene.background;
    restartClock(this.clock);
    if (this.range.start > 0) this.moveTo(this.range.start);
    this.resize();
    this.events.onFrame?.(this.frame);
  }

  /**
   * Which frames play (see PlaybackRange). A current frame outside the new range
   * moves to its start; the start's world is kept as a snapshot, for the loop.
   */
  setRange(range: PlaybackRange): void {
    this.range = range;
    const world = this.world;
    if (!world) return;
    const outside = world.frame < range.start || (range.last !== null && world.frame > range.last);
    if (outside) this.seek(range.start);
  }

  play(): void {
    if (this.playing) return;
    // Play at the end of a range that does not loop starts it again, as a video does.
    const { start, last, loop } = this.range;
    if (!loop && last !== null && this.frame >= last) this.seek(start);
    this.playing = true;
    restartClock(this.clock);
    this.animation = requestAnimationFrame(this.animate);
    this.events.onPlayingChange?.(true);
  }

  pause(): void {
    if (!this.playing) return;
    this.playing = false;
    if (this.animation !== null) cancelAnimationFrame(this.animation);
    this.animation = null;
    this.events.onPlayingChange?.(false);
  }

  toggle(): void {
    if (this.playing) this.pause();
    else this.play();
  }

  /**
   * Shows frame `frame` (clamped to 0…MAX_FRAME): the document simulated from its
   * start to there, so it equals what playing to it shows. Synchronous.
   */
  seek(frame: number): void {
    if (!this.world) return;
    this.moveTo(clampFrame(frame));
    restartClock(this.clock);
    this.render();
  }

  /** The recovery tool: back to the document's initial shapes, frame 0. */
  reset(): void {
    this.seek(0);
  }

  /** Whether the canvas is in view; off screen, playing holds still until it is back. */
  setOnScreen(onScreen: boolean): void {
    if (onScreen === this.onScreen) return;
    this.onScreen = onScreen;
    restartClock(this.clock);
  }

  setView(view: Partial<ViewOptions>): void {
    this.view = { ...this.view, ...view };
    this.requestRedraw();
  }

  /** Fits the canvas to its area again and redraws. */
  resize(): void {
    if (!this.world) return;
    const { width, height } = this.world.scene;
    const area = contentSize(this.area);
    const fit = fitCanvas(width, height, area.width, area.height, window.devicePixelRatio);
    const old = this.fit;
    if (
      !old ||
      old.pixelWidth !== fit.pixelWidth ||
      old.pixelHeight !== fit.pixelHeight ||
      old.cssWidth !== fit.cssWidth ||
      old.cssHeight !== fit.cssHeight
    ) {
      this.canvas.width = fit.pixelWidth;
      this.canvas.height = fit.pixelHeight;
      this.canvas.style.width = `${fit.cssWidth}px`;
      this.canvas.style.height = `${fit.cssHeight}px`;
    }
    this.fit = fit;
    this.render();
  }

  dispose(): void {
    this.pause();
    this.resizeObserver.disconnect();
    window.removeEventListener('resize', this.onWindowResize);
    if (this.redraw !== null) cancelAnimationFrame(this.redraw);
  }

  private readonly onWindowResize = (): void => this.resize();

  private readonly animate = (now: number): void => {
    this.animation = requestAnimationFrame(this.animate);
    const world = this.world;
    if (!world || !this.onScreen) return;
    const steps = tick(this.clock, now, world.scene.fps);
    if (steps === 0) return;
    const { start, last, loop } = this.range;
    for (let i = 0; i < steps; i++) {
      if (last !== null && this.frame >= last) {
        if (loop) {
          this.moveTo(start);
          continue;
        }
        this.render();
        this.pause();
        this.events.onEnded?.();
        return;
      }
      this.stepOnce();
    }
    this.render();
  };

  /** One step of the current world, keeping the snapshots due on the way. */
  private stepOnce(): void {
    const world = this.world;
    if (!world) return;
    step(world);
    this.checkpoints?.offer(world);
  }

  private moveTo(frame: number): void {
    if (!this.checkpoints) return;
    const world = this.checkpoints.worldAt(frame, this.world);
    this.world = world;
    // The loop comes back to its start: keep it, so each lap starts from a copy.
    if (frame === this.range.start && !this.checkpoints.has(frame)) this.checkpoints.keep(world);
  }

  /** Draws once on the next animation frame (when paused, nothing else would). */
  private requestRedraw(): void {
    if (this.redraw !== null) return;
    this.redraw = requestAnimationFrame(() => {
      this.redraw = null;
      this.render();
    });
  }

  private render(): void {
    const world = this.world;
    const fit = this.fit;
    if (!world || !fit) return;
    draw(this.ctx, frameOf(world), { scale: fit.scale, images: this.images, ...this.view });
    this.events.onFrame?.(world.frame);
  }
}

/** An element's size inside its padding. */
function contentSize(element: HTMLElement): { width: number; height: number } {
  const style = getComputedStyle(element);
  const px = (v: string) => Number.parseFloat(v) || 0;
  return {
    width: Math.max(0, element.clientWidth - px(style.paddingLeft) - px(style.paddingRight)),
    height: Math.max(0, element.clientHeight - px(style.paddingTop) - px(style.paddingBottom)),
  };
}
