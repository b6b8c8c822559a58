/**
 * Which video codec each container gets in this browser, and why not where none:
 * Debian's Chromium, for one, may ship without an H.264 encoder. Asked of WebCodecs
 * through mediabunny, at the size about to be encoded (codec levels cap the size).
 */
import type { VideoCodec } from 'mediabunny';

export interface VideoSupport {
  codec: VideoCodec | null;
  /** For people: the codec, or the reason the format is off. */
  note: string;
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
    const none = { codec: null, note: 'This browser has no WebCodecs video encoder' };
    return { mp4: none, webm: none };
  }
  const { getFirstEncodableVideoCodec, QUALITY_HIGH } = await import('mediabunny');
  const size = { width: width + (width % 2), height: height + (height % 2), bitrate: QUALITY_HIGH };
  const [mp4, webm] = await Promise.all([
    getFirstEncodableVideoCodec(CANDIDATES.mp4, size).catch(() => null),
    getFirstEncodableVideoCodec(CANDIDATES.webm, size).catch(() => null),
  ]);
  return {
    mp4: {
      codec: mp4,
      note: !mp4
        ? `This browser cannot encode MP4 video at ${size.width} × ${size.height}`
        : mp4 === 'avc'
          ? 'H.264'
          : `${codecName(mp4)}: this browser has no H.264 encoder, and some players cannot open ${codecName(mp4)} in MP4`,
    },
    webm: {
      codec: webm,
      note: webm
        ? codecName(webm)
        : `This browser cannot encode WebM video at ${size.width} × ${size.height}`,
    },
  };
}
