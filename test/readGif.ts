/** Test helper: a GIF's size, frame count and delays, read from its blocks. */

export interface GifInfo {
  width: number;
  height: number;
  frames: number;
  /** Hundredths of a second, per frame. */
  delays: number[];
  localPalettes: number;
  loops: boolean;
}

/** Walks a GIF's blocks (GIF89a spec §17–§27) without decoding the pixels. */
export function readGif(bytes: Uint8Array): GifInfo {
  const text = String.fromCharCode(...bytes.subarray(0, 6));
  if (text !== 'GIF89a' && text !== 'GIF87a') throw new Error(`not a GIF: ${text}`);
  const u16 = (o: number) => bytes[o] | (bytes[o + 1] << 8);
  const info: GifInfo = {
    width: u16(6),
    height: u16(8),
    frames: 0,
    delays: [],
    localPalettes: 0,
    loops: false,
  };
  let o = 13;
  if (bytes[10] & 0x80) o += 3 * (1 << ((bytes[10] & 7) + 1));
  const skipSubBlocks = () => {
    while (bytes[o] !== 0) o += bytes[o] + 1;
    o++;
  };
  for (;;) {
    const block = bytes[o++];
    if (block === 0x3b) return info;
    if (block === 0x21) {
      const label = bytes[o++];
      if (label === 0xf9) info.delays.push(u16(o + 2));
      if (label === 0xff && String.fromCharCode(...bytes.subarray(o + 1, o + 12)) === 'NETSCAPE2.0')
        info.loops = true;
      skipSubBlocks();
    } else if (block === 0x2c) {
      info.frames++;
      const flags = bytes[o + 8];
      o += 9;
      if (flags & 0x80) {
        info.localPalettes++;
        o += 3 * (1 << ((flags & 7) + 1));
      }
      o++; // LZW minimum code size
      skipSubBlocks();
    } else {
      throw new Error(`bad GIF block 0x${block?.toString(16)} at ${o - 1}`);
    }
  }
}
