/**
 * The demo page (demo.html): one `<energy-brushes-player>` per bundled example,
 * each fetching its scene file by `src`, as a page that embeds the player would.
 */
import './demo.css';
import './index.ts';

/** Each example's file, emitted by the build beside the page (small ones inline). */
const files = import.meta.glob<string>('/examples/*.json', {
  query: '?url',
  import: 'default',
  eager: true,
});

/** Frames simulated before the loop starts, so each card opens mid-motion. */
const WARM_UP = 60;
const LOOP_SECONDS = 8;

const gallery = document.getElementById('gallery');
if (!gallery) throw new Error('The page lacks its #gallery element.');

const names = Object.keys(files).sort((a, b) => baseName(a).localeCompare(baseName(b)));
for (const path of names) {
  const name = baseName(path);
  const card = document.createElement('figure');
  card.className = 'card';
  const player = document.createElement('energy-brushes-player');
  player.setAttribute('src', files[path]);
  player.setAttribute('aria-label', `Example: ${name}`);
  player.setAttribute('start', String(WARM_UP));
  player.setAttribute('duration', String(LOOP_SECONDS));
  player.toggleAttribute('autoplay', true);
  player.toggleAttribute('loop', true);
  player.toggleAttribute('controls', true);
  player.dataset.example = name;
  const caption = document.createElement('figcaption');
  const title = document.createElement('strong');
  title.textContent = name;
  const text = document.createElement('span');
  caption.append(title, text);
  player.addEventListener('load', () => {
    const description = (player.scene as { description?: unknown } | null)?.description;
    text.textContent = typeof description === 'string' ? description : '';
  });
  card.append(player, caption);
  gallery.append(card);
}

function baseName(path: string): string {
  return path.slice(path.lastIndexOf('/') + 1).replace(/\.json$/, '');
}
