import { LiveSimulation } from '../live/LiveSimulation.ts';
import type { FrameNeeds, Simulation } from '../live/Simulation.ts';
import { WorkerSimulation } from '../live/WorkerSimulation.ts';
import type { EditorState, EditorStore } from '../state/editorStore.ts';
import { textureDraft } from '../state/textureDraft.ts';
import { ImageCache } from './ImageCache.ts';
import { paintScene, type ScenePaint } from '../live/paintScene.ts';
import { panState } from '../keys/panState.ts';
import { editorKeymap } from '../keys/bindings.ts';
import { EDITOR_TOOLS, toolAction, toolById } from '../tools/editorTools.ts';
import type { CanvasTool, ToolContext, ToolPointer } from '../tools/CanvasTool.ts';
import { drawsAnything } from './drawsAnything.ts';
import {
  fitView,
  panView,
  screenToScene,
  wheelZoomFactor,
  zoomAt,
  type Vec,
  type View,
} from '../tools/view.ts';

export { PASTEBOARD } from '../live/paintScene.ts';

type Pan = { pointerId: number; last: Vec };
type Pinch = { ids: [number, number]; last: { centre: Vec; distance: number } };

/**
 * Everything the editor's canvas does, outside React: keeps the backing stores at
 * the element's size in device pixels, pans and zooms the view, hands pointer
 * input to the active tool and draws the gesture in progress.
 *
 * Two canvases lie one on the other. The scene canvas below shows the live
 * animation: painted by the scene worker where the simulation runs in one
 * (WorkerSimulation), otherwise here, each animation frame. The overlay canvas on
 * top takes the pointer and shows the tools' marks, drawn here only when they
 * change, so a stroke being drawn appears at once whatever the scene costs.
 */
/**
 * Opacity of anchors and rigid runs outside the Draw tool: there they cannot be
 * brushed, but an Undo of one must still show, and they explain why a stroke stays put.
 */
const FAINT_CONSTRAINTS = 0.5;

/** One press of Zoom in: √2, so two presses double the zoom. */
const ZOOM_STEP = Math.SQRT2;

export class CanvasController {
  private readonly ctx: CanvasRenderingContext2D;
  /** The scene canvas's context when the scene is painted on this thread. */
  private readonly sceneCtx: CanvasRenderingContext2D | null = null;
  /** What the scene worker was last told to paint (sent again only when it changes). */
  private sentPaint = '';
  private readonly images: ImageCache;
  private readonly tools = new Map<string, CanvasTool>();
  private readonly toolContext: ToolContext;
  private readonly resizeObserver: ResizeObserver;
  private readonly disposers: (() => void)[] = [];

  private view: View = { zoom: 1, x: 0, y: 0 };
  /** Until the user pans or zooms, the view keeps fitting the scene as the canvas resizes. */
  private fitted = true;
  private sceneSize = { width: 0, height: 0 };
  /** CSS size and device pixel ratio the backing store was made for. */
  private size = { width: 0, height: 0, dpr: 1 };
  /** The overlay needs drawing again. */
  private dirty = true;
  /** A finished gesture's marks stay on the overlay until the scene shows its edit. */
  private holding = false;
  /** The animation frame the overlay was last drawn for. */
  private overlayFrame = -1;
  /** The scene needs painting again, when it is painted here. */
  private sceneDirty = true;
  private paintedFrame = -1;
  private raf = 0;

  /** The gesture in progress: the tool that took the pointer, and which pointer. */
  private gesture: { tool: CanvasTool; pointerId: number } | null = null;
  private pan: Pan | null = null;
  private pinch: Pinch | null = null;
  private readonly touches = new Map<number, Vec>();
  private spaceHeld = false;
  private hover: ToolPointer | null = null;
  /** Whether the overlay canvas holds nothing (cleared, and nothing drawn since). */
  private overlayBlank = false;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private sceneCanvas: HTMLCanvasElement,
    private readonly store: EditorStore,
    private readonly sim: Simulation,
  ) {
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('This browser cannot draw on a canvas (no 2D context).');
    this.ctx = ctx;
    if (sim instanceof WorkerSimulation) {
      sim.attach(sceneCanvas);
      sim.onCanvasLost = () => this.replaceSceneCanvas(sim);
    } else {
      this.sceneCtx = sceneCanvas.getContext('2d');
      if (!this.sceneCtx) throw new Error('This browser cannot draw on a canvas (no 2D context).');
    }
    this.images = new ImageCache(() => this.invalidate());
    this.toolContext = {
      store,
      sim,
      zoom: () => this.view.zoom,
      image: (url) => this.images.get(url),
    };

    this.resizeObserver = new ResizeObserver((entries) => this.onResize(entries));
    try {
      // Exact device pixels where the browser tells them (no blur from rounding).
      this.resizeObserver.observe(canvas, { box: 'device-pixel-content-box' });
    } catch {
      this.resizeObserver.observe(canvas);
    }

    this.listen(canvas, 'pointerdown', this.onPointerDown);
    this.listen(canvas, 'pointermove', this.onPointerMove);
    this.listen(canvas, 'pointerup', this.onPointerUp);
    this.listen(canvas, 'pointercancel', this.onPointerCancel);
    this.listen(canvas, 'lostpointercapture', this.onLostCapture);
    this.listen(canvas, 'pointerleave', this.onPointerLeave);
    // Not passive: the wheel zooms the canvas instead of scrolling (or zooming) the page.
    this.listen(canvas, 'wheel', this.onWheel, { passive: false });
    // The middle button's autoscroll and the context menu would fight a pan.
    this.listen(canvas, 'auxclick', (e: MouseEvent) => e.preventDefault());
    this.listen(window, 'blur', () => this.setSpace(false));
    this.registerKeys();

    this.disposers.push(store.subscribe((s, prev) => this.onStoreChange(s, prev)));
    this.disposers.push(textureDraft.subscribe(() => (this.dirty = true)));
    this.raf = requestAnimationFrame(this.onFrame);
  }

  /** The scene canvas element, which a restarted painter replaces (`replaceSceneCanvas`). */
  get sceneElement(): HTMLCanvasElement {
    return this.sceneCanvas;
  }

  /** The painter that had the scene canvas failed: a new element in its place, for the new one. */
  private replaceSceneCanvas(sim: WorkerSimulation): void {
    const fresh = this.sceneCanvas.cloneNode(false) as HTMLCanvasElement;
    this.sceneCanvas.replaceWith(fresh);
    this.sceneCanvas = fresh;
    sim.attach(fresh);
    this.sentPaint = '';
  }

  dispose(): void {
    cancelAnimationFrame(this.raf);
    if (this.sim instanceof WorkerSimulation) {
      this.sim.onCanvasLost = null;
      this.sim.detach();
    }
    this.resizeObserver.disconnect();
    for (const d of this.disposers) d();
    this.gesture?.tool.cancel();
    this.gesture = null;
  }

  private readonly viewListeners = new Set<() => void>();

  /** Calls `listener` whenever the view changes (the zoom readout listens). */
  subscribeView(listener: () => void): () => void {
    this.viewListeners.add(listener);
    return () => this.viewListeners.delete(listener);
  }

  /** Fit the whole scene into the canvas again, as when the editor opens. */
  fit(): void {
    this.fitted = true;
    this.refit();
  }

  /** One zoom step in (+1) or out (−1), around the middle of the canvas. */
  zoomStep(direction: 1 | -1): void {
    const middle = { x: this.size.width / 2, y: this.size.height / 2 };
    this.setView(zoomAt(this.view, middle, direction > 0 ? ZOOM_STEP : 1 / ZOOM_STEP), false);
  }

  /** One scene px per CSS px, around the middle of the canvas. */
  actualSize(): void {
    const middle = { x: this.size.width / 2, y: this.size.height / 2 };
    this.setView(zoomAt(this.view, middle, 1 / this.view.zoom), false);
  }

  get currentView(): View {
    return this.view;
  }

  private listen<E extends Event>(
    target: EventTarget,
    type: string,
    handler: (e: E) => void,
    options?: AddEventListenerOptions,
  ): void {
    const h = handler as EventListener;
    target.addEventListener(type, h, options);
    this.disposers.push(() => target.removeEventListener(type, h, options));
  }

  // ——— Drawing ———

  private readonly onFrame = (now: number): void => {
    this.raf = requestAnimationFrame(this.onFrame);
    // A zoom of the page or a move to another screen changes the ratio without a resize.
    if (window.devicePixelRatio !== this.size.dpr && this.size.width > 0) {
      this.resize(this.size.width, this.size.height, null);
    }
    const sim = this.sim;
    const steps = sim instanceof LiveSimulation ? sim.advance(now) : 0;
    this.gesture?.tool.tick?.();
    const needs = this.frameNeeds();
    this.sim.needFrames(needs);
    // Marks on the strokes as they move (a selection, constraints being brushed) follow them.
    if (needs === 'all' && this.sim.frameNumber !== this.overlayFrame) {
      this.overlayFrame = this.sim.frameNumber;
      this.dirty = true;
    }
    const paint = this.scenePaint();
    if (sim instanceof WorkerSimulation) {
      const key = `${this.canvas.width}x${this.canvas.height} ${JSON.stringify(paint)}`;
      if (key !== this.sentPaint) {
        this.sentPaint = key;
        sim.setPaint(this.canvas.width, this.canvas.height, paint);
      }
    } else if (this.sceneCtx && sim instanceof LiveSimulation) {
      // A still scene costs nothing: paint only when something changed (a Reset while
      // paused changes the frame without a step).
      const frame = sim.frameNumber;
      if (steps > 0 || this.sceneDirty || frame !== this.paintedFrame) {
        this.sceneDirty = false;
        this.paintedFrame = frame;
        paintScene(this.sceneCtx, sim.frame(), paint, this.images);
      }
    }
    if (this.dirty && !this.holding) {
      this.dirty = false;
      this.drawOverlay();
    }
  };

  /** What the active tool reads of the live frame: brush handles, or the strokes as they move. */
  private frameNeeds(): FrameNeeds {
    const { tool } = this.store.getState();
    if (tool === 'energy') return 'brushes';
    // All of the Draw tool, not only the modes that read strokes: a person switches
    // from Brush to Anchor and brushes at once, before a worker could answer a change.
    if (tool === 'draw') return 'all';
    return 'none';
  }

  /** Scene and overlay both to be drawn again (the view, the document or an image changed). */
  private invalidate(): void {
    this.dirty = true;
    this.sceneDirty = true;
  }

  /** What the scene canvas shows: the view, and the overlays the tool and view options ask for. */
  private scenePaint(): ScenePaint {
    const s = this.store.getState();
    return {
      view: { zoom: this.view.zoom, x: this.view.x, y: this.view.y },
      dpr: this.size.dpr,
      showFill: s.view.showFill,
      showParticles: s.view.showParticles,
      showField: s.view.showField,
      showBrushes: s.tool === 'energy',
      // In every tool: in Draw, where they are brushed, at full strength, elsewhere faint.
      showConstraints: true,
      constraintAlpha: s.tool === 'draw' ? 1 : FAINT_CONSTRAINTS,
      selectedBrush: s.selectedBrushId,
      selectedForce: s.selectedForceId,
      quality: s.playbackQuality,
    };
  }

  /** The gesture in progress and the tool's own marks, in scene coordinates, over the scene. */
  private drawOverlay(): void {
    const { canvas, ctx } = this;
    const dpr = this.size.dpr;
    const scale = this.view.zoom * dpr;
    const current = this.currentTool();
    const draw = (ctx: CanvasRenderingContext2D) => {
      ctx.setTransform(scale, 0, 0, scale, this.view.x * dpr, this.view.y * dpr);
      if (current && current !== this.gesture?.tool) current.drawOverlay(ctx, scale);
      this.gesture?.tool.drawOverlay(ctx, scale);
    };
    // A blank overlay that stays blank is left alone (see drawsAnything): while a scene
    // plays with the Draw tool, the overlay is redrawn every frame, mostly with nothing.
    const draws = canvas.width > 0 && canvas.height > 0 && drawsAnything(ctx, draw);
    if (this.overlayBlank && !draws) return;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    this.overlayBlank = !draws;
    if (!draws) return;
    ctx.save();
    draw(ctx);
    ctx.restore();
  }

  // ——— Size and view ———

  private onResize(entries: ResizeObserverEntry[]): void {
    const entry = entries[entries.length - 1];
    const box = entry.contentBoxSize?.[0];
    const cssW = box ? box.inlineSize : entry.contentRect.width;
    const cssH = box ? box.blockSize : entry.contentRect.height;
    const device = entry.devicePixelContentBoxSize?.[0];
    this.resize(cssW, cssH, device ? { w: device.inlineSize, h: device.blockSize } : null);
  }

  private resize(cssW: number, cssH: number, device: { w: number; h: number } | null): void {
    const dpr = window.devicePixelRatio || 1;
    const old = this.size;
    this.size = { width: cssW, height: cssH, dpr };
    // The device box is exact where it agrees with the ratio (an emulated ratio may not).
    const agrees =
      device && Math.abs(device.w - cssW * dpr) <= 2 && Math.abs(device.h - cssH * dpr) <= 2;
    const pw = agrees ? device.w : Math.max(1, Math.round(cssW * dpr));
    const ph = agrees ? device.h : Math.max(1, Math.round(cssH * dpr));
    if (this.canvas.width !== pw) this.canvas.width = pw;
    if (this.canvas.height !== ph) this.canvas.height = ph;
    // The worker sizes its canvas itself (scenePaint carries the size).
    if (this.sceneCtx) {
      if (this.sceneCanvas.width !== pw) this.sceneCanvas.width = pw;
      if (this.sceneCanvas.height !== ph) this.sceneCanvas.height = ph;
    }
    if (this.fitted) this.refit();
    // Otherwise keep what the user looks at in the middle of the canvas.
    else this.setView(panView(this.view, (cssW - old.width) / 2, (cssH - old.height) / 2), false);
    this.invalidate();
  }

  private refit(): void {
    const { width, height } = this.store.getState().doc;
    this.sceneSize = { width, height };
    if (this.size.width > 0 && this.size.height > 0) {
      this.setView(fitView(width, height, this.size.width, this.size.height), true);
    }
  }

  private setView(view: View, fitted: boolean): void {
    this.view = view;
    this.fitted = fitted;
    this.invalidate();
    for (const l of this.viewListeners) l();
    // For tests and tools outside: where the scene is on screen.
    const d = this.canvas.dataset;
    d.zoom = String(view.zoom);
    d.viewX = String(view.x);
    d.viewY = String(view.y);
  }

  private onStoreChange(s: EditorState, prev: EditorState): void {
    this.invalidate();
    if (s.doc !== prev.doc) {
      // A document of another size (Open, restore) is shown whole again.
      if (s.doc.width !== this.sceneSize.width || s.doc.height !== this.sceneSize.height)
        this.fit();
      this.images.keepOnly(usedImages(s));
    }
    if (s.tool !== prev.tool || s.drawMode !== prev.drawMode) this.updateCursor();
  }

  // ——— Tools ———

  /** The tool the store's tool and draw mode select (one instance each, kept). */
  private currentTool(): CanvasTool | null {
    const { tool, drawMode } = this.store.getState();
    const make = toolById(tool).canvasTool;
    // The particle design tool works in its own canvas; here the scene is only shown.
    if (make === null) return null;
    const key = typeof make === 'function' ? tool : `${tool}:${drawMode}`;
    let t = this.tools.get(key);
    if (!t) {
      t = typeof make === 'function' ? make(this.toolContext) : make[drawMode](this.toolContext);
      this.tools.set(key, t);
    }
    return t;
  }

  private toolPointer(e: PointerEvent, rect: DOMRect): ToolPointer {
    const sx = e.clientX - rect.left;
    const sy = e.clientY - rect.top;
    const p = screenToScene(this.view, { x: sx, y: sy });
    return {
      x: p.x,
      y: p.y,
      // Only a pen's pressure is the hand's: a mouse reports 0.5 while pressed, and most
      // touch screens a constant too, which would thin every stroke to half its width.
      pressure: e.pointerType === 'pen' && e.pressure > 0 ? e.pressure : undefined,
      inCanvas: sx >= 0 && sy >= 0 && sx <= rect.width && sy <= rect.height,
      alt: e.altKey,
    };
  }

  private screenPoint(e: PointerEvent | WheelEvent): Vec {
    const rect = this.canvas.getBoundingClientRect();
    return { x: e.clientX - rect.left, y: e.clientY - rect.top };
  }

  private updateCursor(): void {
    let cursor: string;
    if (this.pan || this.pinch) cursor = 'grabbing';
    else if (this.spaceHeld) cursor = 'grab';
    else if (this.gesture) cursor = this.gesture.tool.cursor(this.hover);
    else cursor = this.currentTool()?.cursor(this.hover) ?? 'default';
    if (this.canvas.style.cursor !== cursor) this.canvas.style.cursor = cursor;
  }

  // ——— Pointer input ———

  /** Keep the overlay as it is until the scene canvas shows the document as it is now. */
  private holdOverlay(): void {
    if (this.holding) return;
    this.holding = true;
    this.sim.whenPainted(() => {
      this.holding = false;
      this.dirty = true;
    });
  }

  private readonly onPointerDown = (e: PointerEvent): void => {
    this.holding = false;
    // Keys go to the canvas now, not to the last button pressed (Space would press it).
    this.canvas.focus({ preventScroll: true });
    if (e.pointerType === 'touch') {
      this.touches.set(e.pointerId, this.screenPoint(e));
      if (this.touches.size === 2) {
        // A second finger turns the gesture into a pinch: what the first drew is dropped.
        this.gesture?.tool.cancel();
        this.gesture = null;
        this.startPinch();
        this.capture(e);
        return;
      }
      if (this.touches.size > 2 || this.pinch) return;
    }
    if (this.gesture || this.pan) return;
    if (e.button === 1 || (e.button === 0 && this.spaceHeld)) {
      e.preventDefault();
      if (this.spaceHeld) panState.spaceDragged = true;
      this.pan = { pointerId: e.pointerId, last: this.screenPoint(e) };
      this.capture(e);
      this.updateCursor();
      return;
    }
    if (e.button !== 0) return;
    const tool = this.currentTool();
    if (!tool) return;
    const p = this.toolPointer(e, this.canvas.getBoundingClientRect());
    if (!tool.down(p)) return;
    e.preventDefault();
    this.gesture = { tool, pointerId: e.pointerId };
    this.capture(e);
    this.dirty = true;
    this.updateCursor();
  };

  private readonly onPointerMove = (e: PointerEvent): void => {
    if (this.touches.has(e.pointerId)) this.touches.set(e.pointerId, this.screenPoint(e));
    if (this.pinch) {
      this.movePinch();
      return;
    }
    if (this.pan && e.pointerId === this.pan.pointerId) {
      const p = this.screenPoint(e);
      this.setView(panView(this.view, p.x - this.pan.last.x, p.y - this.pan.last.y), false);
      this.pan.last = p;
      return;
    }
    const rect = this.canvas.getBoundingClientRect();
    if (this.gesture && e.pointerId === this.gesture.pointerId) {
      // Every position the pointer passed through since the last event, for smooth fast strokes.
      const events = e.getCoalescedEvents?.() ?? [];
      for (const ev of events.length > 0 ? events : [e]) {
        this.gesture.tool.move(this.toolPointer(ev, rect));
      }
      this.hover = this.toolPointer(e, rect);
      this.dirty = true;
      this.updateCursor();
      return;
    }
    if (e.pointerType === 'touch') return;
    this.hover = this.toolPointer(e, rect);
    this.currentTool()?.hover?.(this.hover);
    this.dirty = true;
    this.updateCursor();
  };

  private readonly onPointerUp = (e: PointerEvent): void => {
    this.touches.delete(e.pointerId);
    if (this.pinch) {
      if (this.touches.size < 2) this.pinch = null;
      this.updateCursor();
      return;
    }
    if (this.pan && e.pointerId === this.pan.pointerId) {
      this.pan = null;
      this.updateCursor();
      return;
    }
    if (this.gesture && e.pointerId === this.gesture.pointerId) {
      const { tool } = this.gesture;
      this.gesture = null;
      tool.up(this.toolPointer(e, this.canvas.getBoundingClientRect()));
      this.dirty = true;
      this.holdOverlay();
      this.updateCursor();
    }
  };

  private readonly onPointerCancel = (e: PointerEvent): void => {
    this.touches.delete(e.pointerId);
    if (this.touches.size < 2) this.pinch = null;
    if (this.pan?.pointerId === e.pointerId) this.pan = null;
    if (this.gesture?.pointerId === e.pointerId) this.cancelGesture();
    this.updateCursor();
  };

  /** Capture taken away without a pointerup (the element hidden, a system gesture). */
  private readonly onLostCapture = (e: PointerEvent): void => {
    if (this.gesture?.pointerId === e.pointerId) this.cancelGesture();
    if (this.pan?.pointerId === e.pointerId) this.pan = null;
  };

  private readonly onPointerLeave = (): void => {
    if (this.gesture) return;
    this.hover = null;
    this.currentTool()?.hover?.(null);
    this.dirty = true;
  };

  private cancelGesture(): void {
    this.gesture?.tool.cancel();
    this.gesture = null;
    this.dirty = true;
  }

  private capture(e: PointerEvent): void {
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      // The pointer is already gone (a synthetic or finished event): nothing to capture.
    }
  }

  private startPinch(): void {
    const [a, b] = [...this.touches.keys()];
    this.pinch = { ids: [a, b], last: this.pinchGeometry(a, b) };
    this.updateCursor();
  }

  private pinchGeometry(a: number, b: number): { centre: Vec; distance: number } {
    const p = this.touches.get(a) ?? { x: 0, y: 0 };
    const q = this.touches.get(b) ?? p;
    return {
      centre: { x: (p.x + q.x) / 2, y: (p.y + q.y) / 2 },
      distance: Math.max(1, Math.hypot(p.x - q.x, p.y - q.y)),
    };
  }

  /** Two fingers: the scene under them follows their centre and their spread. */
  private movePinch(): void {
    if (!this.pinch) return;
    const now = this.pinchGeometry(...this.pinch.ids);
    const last = this.pinch.last;
    const moved = panView(this.view, now.centre.x - last.centre.x, now.centre.y - last.centre.y);
    this.setView(zoomAt(moved, now.centre, now.distance / last.distance), false);
    this.pinch.last = now;
  }

  private readonly onWheel = (e: WheelEvent): void => {
    e.preventDefault();
    const factor = wheelZoomFactor(e.deltaY, e.deltaMode, e.ctrlKey);
    this.setView(zoomAt(this.view, this.screenPoint(e), factor), false);
  };

  // ——— Keys ———

  /** The canvas's keys in the keymap: the tool keys, the hand, the view, Esc on a drag. */
  private registerKeys(): void {
    const register = (...args: Parameters<typeof editorKeymap.register>) =>
      this.disposers.push(editorKeymap.register(...args));
    for (const t of EDITOR_TOOLS) {
      for (const k of t.keys) {
        const patch =
          k.drawMode === undefined ? { tool: t.id } : { tool: t.id, drawMode: k.drawMode };
        register(toolAction(t.id, k.drawMode), () => this.store.getState().set(patch));
      }
    }
    register('pan', {
      down: (e) => {
        // A new press: no pan has happened with it yet (the shortcuts read this on keyup).
        if (!e.repeat) panState.spaceDragged = false;
        this.setSpace(true);
      },
      up: () => this.setSpace(false),
    });
    register('newBrushFromHandle', { down: () => this.setAlt(true), up: () => this.setAlt(false) });
    register('escape', () => {
      if (!this.gesture) return;
      this.cancelGesture();
      this.updateCursor();
    });
    register('zoom', (e) => {
      this.zoomStep(e.key === '+' || e.key === '=' ? 1 : -1);
      return true;
    });
    register('fit', () => (this.fit(), true));
    register('actualSize', () => (this.actualSize(), true));
  }

  /** Alt pressed or released over the canvas: the tool's hover (a handle's ring) follows at once. */
  private setAlt(held: boolean): void {
    if (!this.hover || this.hover.alt === held || this.gesture) return;
    this.hover = { ...this.hover, alt: held };
    this.currentTool()?.hover?.(this.hover);
    this.dirty = true;
    this.updateCursor();
  }

  private setSpace(held: boolean): void {
    if (this.spaceHeld === held) return;
    this.spaceHeld = held;
    this.updateCursor();
  }
}

/** Data URLs the document's strokes and the texture being placed use. */
function usedImages(s: EditorState): Set<string> {
  const urls = new Set<string>();
  for (const l of s.doc.layers)
    for (const st of l.strokes) if (st.texture) urls.add(st.texture.image);
  const draft = textureDraft.getState().image;
  if (draft) urls.add(draft);
  return urls;
}
