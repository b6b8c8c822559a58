/**
 * The player page: until the editor lands, `npm start` serves this. It plays the
 * default example with the renderer and offers the view's basic controls.
 */
import './player.css';
import { formatSceneError, loadScene } from '../core/index.ts';
import { defaultExample, listExamples, type ExampleEntry } from './examples.ts';
import { DEFAULT_VIEW, Player } from './playScene.ts';

function element<T extends HTMLElement>(id: string, type: new () => T): T {
  const el = document.getElementById(id);
  if (!(el instanceof type)) throw new Error(`The page lacks its #${id} element.`);
  return el;
}

const canvas = element('canvas', HTMLCanvasElement);
const viewport = element('viewport', HTMLDivElement);
const playButton = element('play', HTMLButtonElement);
const resetButton = element('reset', HTMLButtonElement);
const counter = element('frame', HTMLOutputElement);
const picker = element('example', HTMLSelectElement);
const showParticles = element('show-particles', HTMLInputElement);
const showField = element('show-field', HTMLInputElement);
const showFill = element('show-fill', HTMLInputElement);
const caption = element('caption', HTMLParagraphElement);
const message = element('message', HTMLParagraphElement);

const player = new Player(canvas, viewport, {
  onFrame: (frame) => {
    counter.value = `Frame ${frame}`;
  },
  onPlayingChange: (playing) => {
    // The button names what it does: `Pause` while playing, `Play` while paused.
    playButton.textContent = playing ? 'Pause' : 'Play';
  },
});

showParticles.checked = DEFAULT_VIEW.showParticles;
showField.checked = DEFAULT_VIEW.showField;
showFill.checked = DEFAULT_VIEW.showFill;
const readView = () =>
  player.setView({
    showParticles: showParticles.checked,
    showField: showField.checked,
    showFill: showFill.checked,
  });
for (const box of [showParticles, showField, showFill]) box.addEventListener('change', readView);

playButton.addEventListener('click', () => player.toggle());
resetButton.addEventListener('click', () => player.reset());

// Space plays and pauses, as in drawing tools, except where it types or picks.
// On buttons and checkboxes it would also press them: keydown's default is cancelled.
document.addEventListener('keydown', (event) => {
  if (!isSpace(event) || event.ctrlKey || event.metaKey || event.altKey) return;
  if (takesSpace(event.target)) return;
  event.preventDefault();
  if (!event.repeat) player.toggle();
});
document.addEventListener('keyup', (event) => {
  if (isSpace(event) && !takesSpace(event.target)) event.preventDefault();
});

function isSpace(event: KeyboardEvent): boolean {
  return event.key === ' ' || event.code === 'Space';
}

function takesSpace(target: EventTarget | null): boolean {
  if (target instanceof HTMLInputElement) {
    return !['checkbox', 'radio', 'button', 'submit', 'reset', 'range'].includes(target.type);
  }
  return (
    target instanceof HTMLSelectElement ||
    target instanceof HTMLTextAreaElement ||
    (target instanceof HTMLElement && target.isContentEditable)
  );
}

const examples = listExamples();
for (const entry of examples) picker.add(new Option(entry.name, entry.name));
let current: string | null = null;
let request = 0;

picker.addEventListener('change', () => {
  const entry = examples.find((e) => e.name === picker.value);
  if (entry) void open(entry);
});

/** Loads an example; one that fails leaves the current one playing. */
async function open(entry: ExampleEntry): Promise<boolean> {
  const mine = ++request;
  let failure: string;
  try {
    const doc = await entry.load();
    if (mine !== request) return false; // a later pick won
    const result = loadScene(doc);
    if (result.ok) {
      player.setScene(result.scene);
      current = entry.name;
      picker.value = entry.name;
      canvas.setAttribute('aria-label', `Animation: ${entry.name}`);
      caption.textContent = describe(doc);
      // It plays either way; a heavy scene or a far-off stroke is said, not hidden.
      showMessage(
        result.warnings.length
          ? `“${entry.name}” opened with a warning: ${result.warnings.map(formatSceneError).join('\n')}`
          : '',
      );
      return true;
    }
    failure = result.errors.map(formatSceneError).join('\n');
  } catch (e) {
    failure = e instanceof Error ? e.message : String(e);
  }
  if (mine === request) {
    if (current !== null) picker.value = current;
    showMessage(`The example “${entry.name}” could not be opened: ${failure}`);
  }
  return false;
}

function describe(doc: unknown): string {
  const text = (doc as { description?: unknown } | null)?.description;
  return typeof text === 'string' ? text : '';
}

function showMessage(text: string): void {
  message.textContent = text;
  message.hidden = text === '';
}

const first = defaultExample(examples);
if (first) {
  void open(first).then((opened) => {
    if (opened) player.play();
  });
} else {
  showMessage('No examples are bundled.');
}
