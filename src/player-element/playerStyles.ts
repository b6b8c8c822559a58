/**
 * The element's shadow styles. The host behaves like a <video>: a block as wide as
 * its container with the scene's aspect ratio, unless the page's CSS sizes it (page
 * rules win over `:host` ones); the picture is letterboxed inside.
 */
export const PLAYER_STYLES = `
:host {
  display: block;
  position: relative;
  overflow: hidden;
  aspect-ratio: 16 / 9;
  contain: content;
  font: 13px/1.2 system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif;
  -webkit-tap-highlight-color: transparent;
}
:host([hidden]) { display: none; }
.stage { position: absolute; inset: 0; }
canvas {
  position: absolute;
  top: 50%;
  left: 50%;
  transform: translate(-50%, -50%);
  display: block;
}
.controls {
  position: absolute;
  left: 0;
  right: 0;
  bottom: 0;
  display: flex;
  align-items: center;
  gap: 10px;
  padding: 18px 10px 8px;
  color: #fff;
  background: linear-gradient(to top, rgb(0 0 0 / 55%), rgb(0 0 0 / 0%));
  transition: opacity 0.25s;
}
.controls[hidden] { display: none; }
.player.playing:not(:hover):not(:focus-within) .controls { opacity: 0; }
button {
  flex: none;
  display: grid;
  place-items: center;
  width: 32px;
  height: 32px;
  padding: 0;
  border: 0;
  border-radius: 50%;
  color: inherit;
  background: rgb(255 255 255 / 18%);
  cursor: pointer;
}
button:hover { background: rgb(255 255 255 / 30%); }
button:focus-visible, input:focus-visible { outline: 2px solid #8fb3ff; outline-offset: 2px; }
svg { width: 16px; height: 16px; fill: currentColor; }
input[type='range'] {
  flex: 1;
  min-width: 40px;
  margin: 0;
  accent-color: #fff;
  cursor: pointer;
}
output {
  flex: none;
  min-width: 7ch;
  text-align: right;
  font-variant-numeric: tabular-nums;
  text-shadow: 0 1px 2px rgb(0 0 0 / 50%);
}
.message {
  position: absolute;
  inset: auto 12px 50% 12px;
  transform: translateY(50%);
  margin: 0;
  padding: 10px 12px;
  border-radius: 6px;
  color: #7a1d12;
  background: #fff4f2;
  border: 1px solid #f3b8ad;
  white-space: pre-line;
  /* A long URL or JSON path breaks where it must rather than run out of the box. */
  overflow-wrap: anywhere;
  max-height: 80%;
  overflow: auto;
}
.message[hidden] { display: none; }
.notice {
  position: absolute;
  top: 6px;
  left: 6px;
  right: 6px;
  display: flex;
  align-items: center;
  gap: 4px;
  width: fit-content;
  max-width: calc(100% - 12px);
  box-sizing: border-box;
  padding: 2px 2px 2px 8px;
  border-radius: 4px;
  font-size: 11px;
  color: #5c4300;
  background: rgb(255 248 225 / 92%);
  border: 1px solid #f0d58a;
}
.notice[hidden] { display: none; }
.notice-text { overflow: hidden; white-space: nowrap; text-overflow: ellipsis; }
.notice button {
  width: 20px;
  height: 20px;
  font-size: 14px;
  line-height: 1;
  background: transparent;
}
.notice button:hover { background: rgb(0 0 0 / 8%); }
`;
