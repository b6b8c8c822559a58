/**
 * Which video codec each container gets in this browser, and why not where none:
 * Debian's Chromium, for one, may ship without an H.264 encoder. Asked of WebCodecs
 * through mediabunny, at the size about to be encoded (codec levels cap the size).
 */
import type { VideoCodec } from 'mediabunny';

export interface VideoSupport {
  codec: VideoCodec | null;
  /** Why the format is off (no codec), for people; null when it is on. */
  reason: string | null;
  /** A caveat about the codec it gets, or null. */
  warning: string | null;
}

const CODEC_NAMES: Record<string, string> = {
  avc: 'H.264',
  hevc: 'HEVC',
  vp9: 'VP9',
  vp8: 'VP8',
  av1: 'AV1',
};

/** The same lists, in the same order, as createVideoEncoder tries. */
const CANDIDATES: Record<'mp4' | 'webm', VideoCodec[]> = {
  mp4: ['avc', 'hevc', 'vp9', 'av1'],
  webm: ['vp9', 'vp8', 'av1'],
};

export function codecName(codec: string): string {
  return CODEC_NAMES[codec] ?? codec;
}

export async function probeVideoSupport(
  width: number,
  height: number,
): Promise<Record<'mp4' | 'webm', VideoSupport>> {
  if (typeof VideoEncoder !== 'function') {
    const none = {
      codec: null,
      reason: 'This browser has no WebCodecs video encoder',
      warning: null,
    };
    return { mp4: none, webm: none };
  }
  const { getFirstEncodableVideoCodec, QUALITY_HIGH } = await import('mediabunny');
  const size = { width: width + (width % 2), height: height + (height % 2), bitrate: QUALITY_HIGH };
  const [mp4, webm] = await Promise.all([
    getFirstEncodableVideoCodec(CANDIDATES.mp4, size).catch(() => null),
    getFirstEncodableVideoCodec(CANDIDATES.webm, size).catch(() => null),
  ]);
  const cannot = (what: string) =>
    `This browser cannot encode ${what} video at ${size.width} × ${size.height}`;
  return {
    mp4: {
      codec: mp4,
      reason: mp4 ? null : cannot('MP4'),
      warning:
        mp4 && mp4 !== 'avc'
          ? `This browser has no H.264 encoder; some players cannot open ${codecName(mp4)} in MP4`
          : null,
    },
    webm: { codec: webm, reason: webm ? null : cannot('WebM'), warning: null },
  };
}
