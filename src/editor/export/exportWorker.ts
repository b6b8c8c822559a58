/**
 * The export worker: renders and encodes off the page's thread, so the editor keeps
 * animating and taking input meanwhile. One job per worker; Cancel terminates it.
 */
import type { Scene } from '../../core/index.ts';
import type { ExportSettings } from './exportSettings.ts';
import { renderAnimation } from './renderAnimation.ts';

export type ExportRequest = { scene: Scene; settings: ExportSettings };

export type ExportReply =
  | { type: 'progress'; done: number; total: number }
  | {
      type: 'done';
      bytes: ArrayBuffer;
      mime: string;
      extension: string;
      frames: number;
      width: number;
      height: number;
      fps: number;
      codec: string | null;
      loop: string | null;
      warnings: string[];
    }
  | { type: 'error'; message: string };

// The DOM lib types `self` as a window; this is a dedicated worker's scope.
const scope = self as unknown as {
  onmessage: ((e: MessageEvent<ExportRequest>) => void) | null;
  postMessage(message: ExportReply, transfer?: Transferable[]): void;
};

scope.onmessage = (e) => {
  const { scene, settings } = e.data;
  renderAnimation(scene, settings, (done, total) =>
    scope.postMessage({ type: 'progress', done, total }),
  )
    .then((r) => {
      const bytes = r.bytes.buffer.slice(
        r.bytes.byteOffset,
        r.bytes.byteOffset + r.bytes.byteLength,
      ) as ArrayBuffer;
      scope.postMessage({ ...r, type: 'done', bytes }, [bytes]);
    })
    .catch((err: unknown) => {
      scope.postMessage({
        type: 'error',
        message: err instanceof Error ? err.message : String(err),
      });
    });
};
