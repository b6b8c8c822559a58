/**
 * How this project launches Chromium: Debian's build (no browser can be downloaded
 * here), and flags without which it tries the network at start and fails under root.
 * Shared by the browser tests and the editor benchmark.
 */
export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];
