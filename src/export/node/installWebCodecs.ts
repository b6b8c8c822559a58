/**
 * Makes WebCodecs (`VideoEncoder`, `VideoFrame`, …) global in Node, where
 * mediabunny expects them, using @napi-rs/webcodecs (FFmpeg compiled into a
 * native addon; no system package needed). Loaded on demand because the addon
 * is large and only video export needs it. Does nothing where they already exist.
 */
export async function installWebCodecs(): Promise<void> {
  if (typeof globalThis.VideoEncoder === 'function') return;
  await import('@napi-rs/webcodecs/polyfill');
}
