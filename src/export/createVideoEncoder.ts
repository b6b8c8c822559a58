import type { Quality, VideoCodec, VideoSample } from 'mediabunny';
import type { RGBAPixels } from './RGBAPixels.ts';
import { rgbaToI420, VIDEO_COLOR_SPACE } from './rgbaToI420.ts';

export type VideoContainer = 'mp4' | 'webm';

export interface VideoOptions {
  /** Bits per second, or a mediabunny quality; default QUALITY_HIGH. */
  bitrate?: number | Quality;
  /** Seconds between key frames. */
  keyFrameInterval?: number;
  /** Use this codec (one the caller found encodable) instead of the first that is. */
  codec?: VideoCodec;
}

export interface VideoEncoder {
  /** The codec chosen for this container on this platform, e.g. 'avc' or 'vp9'. */
  readonly codec: VideoCodec;
  /** Size of the encoded picture: the frame size rounded up to even numbers. */
  readonly width: number;
  readonly height: number;
  addFrame(rgba: RGBAPixels): Promise<void>;
  /**
   * Adds a canvas's picture without reading its pixels back (browsers: WebCodecs
   * takes the canvas as it is). Only for frames of an even size, which need no padding.
   */
  addCanvas?(canvas: OffscreenCanvas | HTMLCanvasElement): Promise<void>;
  /** Flushes the encoder, closes the container and returns the file. */
  finish(): Promise<Uint8Array>;
  /** Abandons the file (after an error, say). */
  cancel(): Promise<void>;
}

/** Codecs to try per container, most widely playable first. */
const CODECS: Record<VideoContainer, VideoCodec[]> = {
  mp4: ['avc', 'hevc', 'vp9', 'av1'],
  webm: ['vp9', 'vp8', 'av1'],
};

/**
 * A streaming MP4 or WebM encoder (mediabunny over WebCodecs): frames go in one
 * at a time as RGBA. Needs WebCodecs' `VideoEncoder` as a global: browsers have
 * it; in Node call `installWebCodecs()` (src/export/node) first.
 *
 * H.264 and VP9 in 4:2:0 need even sizes, so odd frames are padded by repeating
 * their last column and row.
 */
export async function createVideoEncoder(
  container: VideoContainer,
  width: number,
  height: number,
  fps: number,
  options: VideoOptions = {},
): Promise<VideoEncoder> {
  if (!(Number.isInteger(width) && width > 0 && Number.isInteger(height) && height > 0)) {
    throw new RangeError(`video size must be positive integers, got ${width}×${height}`);
  }
  if (!(fps > 0 && Number.isFinite(fps)))
    throw new RangeError(`video fps must be positive, got ${fps}`);
  // Loaded when a video is made: the editor's page then carries none of it until then.
  const {
    BufferTarget,
    Mp4OutputFormat,
    Output,
    QUALITY_HIGH,
    VideoSample,
    VideoSampleSource,
    WebMOutputFormat,
    getFirstEncodableVideoCodec,
  } = await import('mediabunny');
  const w = width + (width % 2);
  const h = height + (height % 2);
  const bitrate = options.bitrate ?? QUALITY_HIGH;
  const codec = await getFirstEncodableVideoCodec(
    options.codec ? [options.codec] : CODECS[container],
    {
      width: w,
      height: h,
      bitrate,
    },
  );
  if (!codec) {
    throw new Error(
      `no ${container.toUpperCase()} video encoder${options.codec ? ` for ${options.codec}` : ''} is available here`,
    );
  }

  const target = new BufferTarget();
  const output = new Output({
    // fastStart puts the index first so players can start before the download ends.
    format:
      container === 'mp4'
        ? new Mp4OutputFormat({ fastStart: 'in-memory' })
        : new WebMOutputFormat(),
    target,
  });
  const source = new VideoSampleSource({
    codec,
    bitrate,
    keyFrameInterval: options.keyFrameInterval ?? 2,
  });
  output.addVideoTrack(source, { frameRate: fps });
  await output.start();

  const padded = w !== width || h !== height ? new Uint8Array(w * h * 4) : null;
  const planes = new Uint8Array((w * h * 3) / 2);
  let index = 0;
  const addSample = async (sample: VideoSample) => {
    try {
      await source.add(sample);
    } finally {
      sample.close();
    }
    index++;
  };
  return {
    codec,
    width: w,
    height: h,
    addCanvas: padded
      ? undefined
      : (canvas) =>
          addSample(new VideoSample(canvas, { timestamp: index / fps, duration: 1 / fps })),
    async addFrame(rgba) {
      if (rgba.length !== width * height * 4) {
        throw new RangeError(
          `frame ${index} has ${rgba.length} bytes, expected ${width * height * 4}`,
        );
      }
      const data = padded ? padTo(rgba, width, height, padded, w, h) : rgba;
      // Every sample carries its duration: without one the container cannot
      // know how long the last frame lasts, and players drop it.
      await addSample(
        new VideoSample(rgbaToI420(data, w, h, planes), {
          format: 'I420',
          codedWidth: w,
          codedHeight: h,
          timestamp: index / fps,
          duration: 1 / fps,
          colorSpace: VIDEO_COLOR_SPACE,
        }),
      );
    },
    async finish() {
      await output.finalize();
      if (!target.buffer) throw new Error('the video muxer produced no data');
      return new Uint8Array(target.buffer);
    },
    async cancel() {
      await output.cancel();
    },
  };
}

/** Copies rgba into out, repeating the last column and row to fill the extra ones. */
function padTo(
  rgba: RGBAPixels,
  width: number,
  height: number,
  out: Uint8Array,
  w: number,
  h: number,
): Uint8Array {
  for (let y = 0; y < h; y++) {
    const sy = Math.min(y, height - 1);
    out.set(rgba.subarray(sy * width * 4, (sy + 1) * width * 4), y * w * 4);
    for (let x = width; x < w; x++) {
      out.copyWithin((y * w + x) * 4, (y * w + width - 1) * 4, (y * w + width) * 4);
    }
  }
  return out;
}
