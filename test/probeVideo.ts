import { ALL_FORMATS, BufferSource, Input, VideoSampleSink } from 'mediabunny';
import { installWebCodecs } from '../src/export/node/installWebCodecs.ts';

/**
 * Test helper: demuxes and decodes a video file with mediabunny, returning its
 * container, size, duration and the red channel of each decoded frame's centre.
 */
export async function probeVideo(bytes: Uint8Array) {
  await installWebCodecs();
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = await input.getPrimaryVideoTrack();
  if (!track) throw new Error('no video track');
  const reds: number[] = [];
  for await (const sample of new VideoSampleSink(track).samples()) {
    const rgba = new Uint8Array(sample.allocationSize({ format: 'RGBA' }));
    await sample.copyTo(rgba, { format: 'RGBA' });
    const w = sample.codedWidth;
    const h = sample.codedHeight;
    reds.push(rgba[4 * ((h >> 1) * w + (w >> 1))]);
    sample.close();
  }
  return {
    mime: (await input.getFormat()).mimeType,
    codec: track.codec,
    width: track.displayWidth,
    height: track.displayHeight,
    duration: await input.computeDuration(),
    reds,
  };
}
