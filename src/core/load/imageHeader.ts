/**
 * The kind and pixel size of an embedded image, read from the first bytes of its
 * base64 data URL without decoding the rest (issue 15, items 1–2): a decoder given
 * a 30000×30000 PNG allocates 3.6 GB before it finds out, so the loader refuses
 * by the header. Pure: no canvas, no Blob, no atob.
 */

export type ImageKind = 'PNG' | 'JPEG' | 'GIF' | 'WebP';

export type ImageHeaderResult =
  { ok: true; kind: ImageKind; width: number; height: number } | { ok: false; message: string };

const BASE64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
const VALUE = new Int8Array(128).fill(-1);
for (let i = 0; i < 64; i++) VALUE[BASE64.charCodeAt(i)] = i;

/**
 * Bytes of a base64 payload, decoded on demand: byte o lives in the 4-character
 * group floor(o / 3), so a reader can skip through a JPEG's segments, or look at
 * a PNG's last chunk, without decoding what it skips.
 */
class Base64Bytes {
  readonly length: number;

  constructor(
    private readonly text: string,
    private readonly start: number,
  ) {
    const chars = text.length - start;
    let pad = 0;
    if (text.endsWith('==')) pad = 2;
    else if (text.endsWith('=')) pad = 1;
    this.length = Math.max(0, Math.floor((chars * 3) / 4) - pad);
  }

  /** The byte at o, or -1 past the end or at a character that is not base64. */
  at(o: number): number {
    if (o < 0 || o >= this.length) return -1;
    const g = this.start + Math.floor(o / 3) * 4;
    const v = (k: number) => {
      const code = this.text.charCodeAt(g + k);
      return code < 128 ? VALUE[code] : -1;
    };
    const [a, b, c, d] = [v(0), v(1), v(2), v(3)];
    switch (o % 3) {
      case 0:
        return a < 0 || b < 0 ? -1 : (a << 2) | (b >> 4);
      case 1:
        return b < 0 || c < 0 ? -1 : ((b & 15) << 4) | (c >> 2);
      default:
        return c < 0 || d < 0 ? -1 : ((c & 3) << 6) | d;
    }
  }

  u16be(o: number): number {
    return this.at(o) * 256 + this.at(o + 1);
  }

  u16le(o: number): number {
    return this.at(o) + this.at(o + 1) * 256;
  }

  u32be(o: number): number {
    return this.u16be(o) * 65536 + this.u16be(o + 2);
  }

  u32le(o: number): number {
    return this.u16le(o) + this.u16le(o + 2) * 65536;
  }

  /** Whether bytes o… spell `ascii`. */
  is(o: number, ascii: string): boolean {
    for (let i = 0; i < ascii.length; i++) if (this.at(o + i) !== ascii.charCodeAt(i)) return false;
    return true;
  }
}

const PNG_SIGNATURE = '\x89PNG\r\n\x1a\n';

/**
 * Reads `data:image/…;base64,…`: the image's kind and size from its header, or
 * why it cannot be an image (empty, not an image, cut short). The MIME type is not
 * trusted: browsers and canvas decode by the bytes.
 */
export function readImageHeader(dataUrl: string): ImageHeaderResult {
  const comma = dataUrl.indexOf(',');
  if (!dataUrl.startsWith('data:') || comma < 0 || !dataUrl.slice(0, comma).endsWith(';base64')) {
    return { ok: false, message: 'is not a base64 data URL' };
  }
  const bytes = new Base64Bytes(dataUrl, comma + 1);
  if (bytes.length === 0)
    return { ok: false, message: 'holds no image data (nothing after "base64,")' };
  const size = (kind: ImageKind, width: number, height: number): ImageHeaderResult =>
    width > 0 && height > 0
      ? { ok: true, kind, width, height }
      : { ok: false, message: `is a ${kind} of ${width}×${height} pixels: it has no pixels` };
  const cut = (kind: ImageKind): ImageHeaderResult => ({
    ok: false,
    message: `is a ${kind} cut short (its end is missing; ${bytes.length} bytes)`,
  });

  if (bytes.is(0, PNG_SIGNATURE)) {
    if (!bytes.is(12, 'IHDR')) return cut('PNG');
    const width = bytes.u32be(16);
    const height = bytes.u32be(20);
    if (height < 0 || bytes.at(23) < 0) return cut('PNG');
    // The last chunk is IEND: its length (0) and type, then its CRC.
    if (!bytes.is(bytes.length - 12, '\0\0\0\0IEND')) return cut('PNG');
    return size('PNG', width, height);
  }
  if (bytes.is(0, 'GIF87a') || bytes.is(0, 'GIF89a')) {
    if (bytes.at(9) < 0) return cut('GIF');
    // The trailer byte ends every complete GIF.
    if (bytes.at(bytes.length - 1) !== 0x3b) return cut('GIF');
    return size('GIF', bytes.u16le(6), bytes.u16le(8));
  }
  if (bytes.at(0) === 0xff && bytes.at(1) === 0xd8) return readJpeg(bytes, size, cut);
  if (bytes.is(0, 'RIFF') && bytes.is(8, 'WEBP')) {
    if (bytes.u32le(4) + 8 > bytes.length) return cut('WebP');
    if (bytes.is(12, 'VP8 ')) {
      // A key frame: 3-byte frame tag, start code 9d 01 2a, then 14-bit sizes.
      if (bytes.at(23) !== 0x9d || bytes.at(24) !== 0x01 || bytes.at(25) !== 0x2a) {
        return { ok: false, message: 'is a WebP whose lossy frame header is broken' };
      }
      return size('WebP', bytes.u16le(26) & 0x3fff, bytes.u16le(28) & 0x3fff);
    }
    if (bytes.is(12, 'VP8L')) {
      if (bytes.at(20) !== 0x2f)
        return { ok: false, message: 'is a WebP whose lossless header is broken' };
      const bits = bytes.u32le(21);
      return size('WebP', (bits & 0x3fff) + 1, ((bits >>> 14) & 0x3fff) + 1);
    }
    if (bytes.is(12, 'VP8X')) {
      const u24 = (o: number) => bytes.at(o) + bytes.at(o + 1) * 256 + bytes.at(o + 2) * 65536;
      return size('WebP', u24(24) + 1, u24(27) + 1);
    }
    return { ok: false, message: 'is a WebP of an unknown kind (no VP8, VP8L or VP8X chunk)' };
  }
  const head = Array.from({ length: Math.min(8, bytes.length) }, (_, i) => bytes.at(i))
    .map((b) => (b < 0 ? '??' : b.toString(16).padStart(2, '0')))
    .join(' ');
  return {
    ok: false,
    message: `is not a PNG, JPEG, GIF or WebP image (its data starts with the bytes ${head})`,
  };
}

/**
 * A JPEG's size is in its start-of-frame segment, after any number of others
 * (EXIF, ICC profiles: tens of kB): walk the segments by their lengths.
 */
function readJpeg(
  bytes: Base64Bytes,
  size: (kind: ImageKind, width: number, height: number) => ImageHeaderResult,
  cut: (kind: ImageKind) => ImageHeaderResult,
): ImageHeaderResult {
  let o = 2;
  // Each segment is at least 4 bytes, so this loop ends.
  for (;;) {
    if (bytes.at(o) !== 0xff) {
      return o >= bytes.length
        ? cut('JPEG')
        : { ok: false, message: 'is a JPEG whose segments are broken' };
    }
    while (bytes.at(o) === 0xff) o++;
    const marker = bytes.at(o);
    o++;
    if (marker < 0) return cut('JPEG');
    // Markers without a length: TEM, RST0–7.
    if (marker === 0x01 || (marker >= 0xd0 && marker <= 0xd7)) continue;
    if (marker === 0xc0 || marker === 0xc1 || marker === 0xc2) {
      if (bytes.at(o + 6) < 0) return cut('JPEG');
      return size('JPEG', bytes.u16be(o + 5), bytes.u16be(o + 3));
    }
    // Other frame kinds (lossless, arithmetic, hierarchical): browsers do not draw them.
    if (marker >= 0xc3 && marker <= 0xcf && marker !== 0xc4 && marker !== 0xc8 && marker !== 0xcc) {
      return {
        ok: false,
        message: 'is a JPEG of a kind browsers do not decode (only baseline and progressive)',
      };
    }
    if (marker === 0xda || marker === 0xd9) {
      return { ok: false, message: 'is a JPEG without a frame header (no SOF before its data)' };
    }
    const length = bytes.u16be(o);
    if (length < 2)
      return bytes.at(o + 1) < 0
        ? cut('JPEG')
        : { ok: false, message: 'is a JPEG whose segments are broken' };
    o += length;
  }
}
