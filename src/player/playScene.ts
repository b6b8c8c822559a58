import { compile, frameOf, reset, step, type Scene, type World } from '../core/index.ts';
import { draw } from '../render/index.ts';
import { createClock, restartClock, tick } from './fixedStep.ts';
import { fitCanvas, type CanvasFit } from './fitCanvas.ts';
import { decodeTexture, textureUrls } from './textures.ts';

/** The overlays the player's checkboxes switch. */
export interface ViewOptions {
  showFill: boolean;
  showParticles: boolean;
  showField: boolean;
}

export const DEFAULT_VIEW: ViewOptions = { showFill: true, showParticles: false, showField: false };

export interface PlayerEvents {
  /** After every drawn frame (and on reset): the world's frame number. */
  onFrame?(frame: number): void;
  /** Playing started or stopped. */
  onPlayingChange?(playing: boolean): void;
}

/**
 * Plays a scene into a canvas: compiles it, steps the world at the scene's fps with
 * a fixed step, and draws each new frame with the renderer, the canvas sized to its
 * container (letterboxed, aspect kept) at the device's pixel ratio.
 */
export class Player {
  private world: World | null = null;
  private images = new Map<string, HTMLImageElement>();
  private view: ViewOptions = { ...DEFAULT_VIEW };
  private fit: CanvasFit | null = null;
  private readonly clock = createClock();
  private playing = false;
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

  /** Replaces the scene: frame 0 of the new world; playing stays as it was. */
  setScene(scene: Scene): void {
    this.world = compile(scene);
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
    this.resize();
    this.events.onFrame?.(this.frame);
  }

  play(): void {
    if (this.playing) return;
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

  /** The recovery tool: back to the document's initial shapes, frame 0. */
  reset(): void {
    if (!this.world) return;
    reset(this.world);
    restartClock(this.clock);
    this.render();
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
    if (!world) return;
    const steps = tick(this.clock, now, world.scene.fps);
    if (steps === 0) return;
    for (let i = 0; i < steps; i++) step(world);
    this.render();
  };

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
