import {
  useCallback,
  useEffect,
  useLayoutEffect,
  useMemo,
  useRef,
  useState,
  type KeyboardEvent as ReactKeyboardEvent,
  type PointerEvent,
} from 'react';
import { useStore } from 'zustand';
import type { Simulation } from '../live/Simulation.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { defaultSettings } from '../export/exportSettings.ts';
import { editorKeymap, keysOf } from '../keys/bindings.ts';
import { PauseIcon, PlayIcon, StepIcon } from '../controls/Icons.tsx';
import { PLAYBACK_QUALITIES, type PlaybackQuality } from '../state/playbackQuality.ts';
import {
  endRangeAt,
  exportRange,
  rangeBetween,
  resolveRange,
  setExportRange,
  startRangeAt,
} from '../export/exportRange.ts';
import { Playhead } from './Playhead.ts';
import { formatTime, frameToX, timelineSpan, timelineTicks, xToFrame } from './timelineScale.ts';
import './timeline.css';

interface Props {
  store: EditorStore;
  sim: Simulation;
}

/** What a pointer on the strip is dragging: the playhead, or one end of the export range. */
type Drag = { kind: 'scrub' } | { kind: 'start' | 'end'; keep: number };

/**
 * The timeline under the canvas: Play/Pause, Next frame, the current frame and
 * time, and a strip of the scene's time with the playhead and the export range.
 * A press or drag on the strip scrubs: it pauses and seeks (the document simulated
 * from its start to that frame, so it shows what playing shows); the range's two
 * ends are dragged by their handles, and the export dialog uses that range.
 *
 * The playhead and the counter follow every frame the simulation reports, written
 * straight into the elements: a React render per animation frame would cost the
 * animation (as the frame counter always did).
 */
export function Timeline({ store, sim }: Props) {
  const playing = useStore(store, (s) => s.playing);
  const quality = useStore(store, (s) => s.playbackQuality);
  const fps = useStore(store, (s) => s.doc.fps);
  const defaultSeconds = useStore(store, (s) => defaultSettings(s.doc).seconds);
  const rangeSet = useStore(exportRange, (s) => s);
  const range = resolveRange(rangeSet, fps, defaultSeconds);
  const rangeLast = range.start + range.frames - 1;

  const track = useRef<HTMLDivElement>(null);
  const head = useRef<HTMLDivElement>(null);
  const counter = useRef<HTMLOutputElement>(null);
  const time = useRef<HTMLSpanElement>(null);
  const [width, setWidth] = useState(0);
  const [furthest, setFurthest] = useState(0);
  const span = timelineSpan(fps, Math.max(furthest, rangeLast + 1));
  const drag = useRef<Drag | null>(null);
  const playhead = useMemo(() => new Playhead(sim), [sim]);

  // The latest values, for the listeners installed once.
  const latest = useRef({ span, width, fps, range, rangeLast, playing });
  useLayoutEffect(() => {
    latest.current = { span, width, fps, range, rangeLast, playing };
  });

  const placeHead = useCallback((frame: number) => {
    const { span, width, fps } = latest.current;
    if (head.current)
      head.current.style.transform = `translateX(${frameToX(frame, span, width)}px)`;
    if (track.current) {
      track.current.setAttribute('aria-valuenow', String(frame));
      track.current.setAttribute('aria-valuetext', `Frame ${frame}, ${formatTime(frame, fps)}`);
    }
  }, []);

  // Follow the simulation's frames.
  useEffect(() => {
    let queued = false;
    const show = () => {
      queued = false;
      const frame = sim.frameNumber;
      const follows = playhead.reported(drag.current !== null);
      if (counter.current) counter.current.value = `Frame ${frame}`;
      if (time.current) time.current.textContent = formatTime(frame, latest.current.fps);
      if (follows) placeHead(frame);
      // A render only when the strip must grow (doubling: once in a long while).
      if (frame > latest.current.span) setFurthest(frame);
    };
    show();
    // At most once per display frame, however many frames a worker report carries.
    const unsubscribe = sim.subscribe(() => {
      if (queued) return;
      queued = true;
      requestAnimationFrame(show);
    });
    return unsubscribe;
  }, [sim, playhead, placeHead]);

  // The strip's width, for the mapping and the ticks.
  useLayoutEffect(() => {
    const el = track.current;
    if (!el) return;
    const measure = () => setWidth(el.clientWidth);
    measure();
    const observer = new ResizeObserver(measure);
    observer.observe(el);
    return () => observer.disconnect();
  }, []);

  // A new width or span moves the playhead with the ticks.
  useLayoutEffect(() => placeHead(playhead.current()));

  const seek = useCallback(
    (frame: number) => placeHead(playhead.seek(frame)),
    [placeHead, playhead],
  );

  // The timeline's keys (the keymap keeps them from other sliders and from fields).
  useEffect(() => {
    const keys = editorKeymap;
    const unregister = [
      keys.register('seekStart', () => (seek(0), true)),
      keys.register('seekEnd', () => (seek(latest.current.rangeLast), true)),
      keys.register('frameBackOn', (e) => {
        if (latest.current.playing) return false;
        const by = e.shiftKey ? 10 : 1;
        if (e.key === 'ArrowLeft') seek(Math.max(0, playhead.current() - by));
        // On, as Next frame does: the live world steps (an edit made here carries on).
        else for (let i = 0; i < by; i++) sim.stepOnce();
        return true;
      }),
      keys.register('rangeAtPlayhead', (e) => {
        const { range, fps } = latest.current;
        const f = playhead.current();
        const r = e.key.toLowerCase() === 'i' ? startRangeAt(f, range) : endRangeAt(f, range);
        setExportRange(r.start, r.frames, fps);
        return true;
      }),
      // One frame on while paused, as the Next frame button.
      keys.register('step', () => {
        if (store.getState().playing) return false;
        sim.stepOnce();
        return true;
      }),
    ];
    return () => unregister.forEach((u) => u());
  }, [store, sim, playhead, seek]);

  const frameAt = (e: PointerEvent) => {
    const r = track.current!.getBoundingClientRect();
    return xToFrame(e.clientX - r.left, latest.current.span, r.width);
  };

  const apply = (d: Drag, frame: number) => {
    if (d.kind === 'scrub') seek(frame);
    else {
      const r = rangeBetween(d.keep, frame, fps);
      setExportRange(r.start, r.frames, fps);
    }
  };

  const onPointerDown = (e: PointerEvent<HTMLDivElement>, kind: Drag['kind']) => {
    if (e.button !== 0) return;
    e.preventDefault();
    e.stopPropagation();
    const d: Drag =
      kind === 'scrub' ? { kind } : { kind, keep: kind === 'start' ? rangeLast : range.start };
    drag.current = d;
    e.currentTarget.setPointerCapture(e.pointerId);
    if (kind === 'scrub') {
      if (playing) store.getState().set({ playing: false });
      track.current?.focus({ preventScroll: true });
    }
    apply(d, frameAt(e));
  };
  const onPointerMove = (e: PointerEvent) => {
    if (drag.current) apply(drag.current, frameAt(e));
  };
  const onPointerUp = () => {
    drag.current = null;
  };

  const handleKeys = (end: 'start' | 'end') => (e: ReactKeyboardEvent) => {
    const by = e.shiftKey ? 10 : 1;
    const delta =
      e.key === 'ArrowLeft' || e.key === 'ArrowDown'
        ? -by
        : e.key === 'ArrowRight' || e.key === 'ArrowUp'
          ? by
          : 0;
    if (delta === 0) return;
    e.preventDefault();
    const r =
      end === 'start'
        ? rangeBetween(rangeLast, Math.min(rangeLast, range.start + delta), fps)
        : rangeBetween(range.start, Math.max(range.start, rangeLast + delta), fps);
    setExportRange(r.start, r.frames, fps);
  };

  const x = (f: number) => frameToX(f, span, width);
  const ticks = timelineTicks(span, fps, width);
  const rangeTitle = `Export range: frames ${range.start}–${rangeLast} (${formatTime(range.frames, fps)}); drag its ends, or I / O at the playhead`;

  return (
    <div className="timeline" role="group" aria-label="Timeline and playback">
      <div className="timeline-transport" role="group" aria-label="Playback">
        <button
          type="button"
          className={playing ? 'play playing' : 'play'}
          title={`${playing ? 'Pause' : 'Play'} the animation (${keysOf('play')})`}
          onClick={() => store.getState().set({ playing: !playing })}
        >
          {playing ? <PauseIcon /> : <PlayIcon />}
          {playing ? 'Pause' : 'Play'}
        </button>
        <button
          type="button"
          aria-label="Next frame"
          title={`One frame on, while paused (${keysOf('step')} or →)`}
          disabled={playing}
          onClick={() => sim.stepOnce()}
        >
          <StepIcon />
        </button>
        <span className="timeline-readout">
          <output ref={counter} className="counter" aria-label="Frame counter">
            Frame 0
          </output>
          <span ref={time} className="timeline-time" aria-label="Time">
            0.00 s
          </span>
        </span>
      </div>

      <div
        ref={track}
        className="timeline-track"
        role="slider"
        tabIndex={0}
        aria-label="Timeline"
        // Its keys are the keymap's timeline keys, unlike another slider's.
        data-keymap=""
        aria-valuemin={0}
        aria-valuemax={span}
        aria-valuenow={0}
        aria-orientation="horizontal"
        title="Drag to scrub (pauses); Home: frame 0, ← / →: a frame back / on"
        data-span={span}
        onPointerDown={(e) => onPointerDown(e, 'scrub')}
        onPointerMove={onPointerMove}
        onPointerUp={onPointerUp}
        onPointerCancel={onPointerUp}
      >
        <div className="timeline-ticks" aria-hidden="true">
          {ticks.map((t) => (
            <span
              key={`${t.frame}-${t.seconds === null ? 'm' : 'l'}`}
              className={t.seconds === null ? 'tick minor' : 'tick'}
              style={{ left: x(t.frame) }}
            >
              {t.seconds !== null && <span className="tick-label">{`${t.seconds} s`}</span>}
            </span>
          ))}
        </div>
        <div
          className="timeline-range"
          title={rangeTitle}
          style={{ left: x(range.start), width: Math.max(2, x(rangeLast) - x(range.start)) }}
        />
        {(['start', 'end'] as const).map((end) => {
          const frame = end === 'start' ? range.start : rangeLast;
          return (
            <div
              key={end}
              className={`timeline-handle ${end}`}
              role="slider"
              tabIndex={0}
              aria-label={end === 'start' ? 'Export start' : 'Export end'}
              aria-valuemin={0}
              aria-valuemax={span}
              aria-valuenow={frame}
              aria-valuetext={`Frame ${frame}, ${formatTime(frame, fps)}`}
              title={`${end === 'start' ? 'First' : 'Last'} frame exported: ${frame} (${formatTime(frame, fps)}). ${rangeTitle}`}
              style={{ left: x(frame) }}
              // Moves and the release bubble to the strip, which handles them.
              onPointerDown={(e) => onPointerDown(e, end)}
              onKeyDown={handleKeys(end)}
            />
          );
        })}
        <div ref={head} className="timeline-head" aria-hidden="true" />
      </div>
      <label
        className="timeline-quality"
        title="Playback quality of the canvas while playing. Draft paints at half resolution, for large scenes on a machine without a GPU; Auto turns to it when frames take longer than the display's; paused and in every export, the picture is at full quality"
      >
        <span>Quality</span>
        <select
          aria-label="Playback quality"
          value={quality}
          onChange={(e) =>
            store.getState().set({ playbackQuality: e.currentTarget.value as PlaybackQuality })
          }
        >
          {PLAYBACK_QUALITIES.map((q) => (
            <option key={q.value} value={q.value}>
              {q.label}
            </option>
          ))}
        </select>
      </label>
    </div>
  );
}
