/** Encoders shared by the editor and the command line (no Node APIs here; see ./node). */
export { createGifEncoder } from './createGifEncoder.ts';
export type { GifEncoder, GifOptions } from './createGifEncoder.ts';
export type { RGBAPixels } from './RGBAPixels.ts';
export { encodeGif } from './encodeGif.ts';
export { createVideoEncoder } from './createVideoEncoder.ts';
export type { VideoContainer, VideoEncoder, VideoOptions } from './createVideoEncoder.ts';
export { encodeVideo } from './encodeVideo.ts';
