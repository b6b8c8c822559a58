/**
 * The bundled examples the player offers: every `examples/*.json`, each loaded
 * only when picked (a scene with textures can be large).
 */

/** The example that plays when the page opens (falls back to the first one listed). */
export const DEFAULT_EXAMPLE = 'smoke';

export interface ExampleEntry {
  /** File name without `.json`, e.g. `smoke`. */
  name: string;
  /** The parsed JSON document, not yet validated. */
  load(): Promise<unknown>;
}

const files = import.meta.glob<unknown>('/examples/*.json', { import: 'default' });

/** All examples, sorted by name; a tiny built-in pair while `examples/` is still empty. */
export function listExamples(): ExampleEntry[] {
  const entries = Object.entries(files)
    .map(([path, load]) => ({ name: baseName(path), load }))
    .sort((a, b) => a.name.localeCompare(b.name));
  return entries.length > 0 ? entries : FALLBACK_EXAMPLES;
}

/** The entry to open first: `DEFAULT_EXAMPLE` if it is there, else the first. */
export function defaultExample(entries: readonly ExampleEntry[]): ExampleEntry | undefined {
  return entries.find((e) => e.name === DEFAULT_EXAMPLE) ?? entries[0];
}

function baseName(path: string): string {
  const file = path.slice(path.lastIndexOf('/') + 1);
  return file.endsWith('.json') ? file.slice(0, -'.json'.length) : file;
}

/** A stroke anchored at both ends, pushed by one energy brush crossing it. */
function fallbackScene(particle: string, description: string): unknown {
  return {
    format: 'energy-brushes-scene',
    version: 1,
    width: 800,
    height: 450,
    background: '#ffffff',
    fps: 60,
    seed: 1,
    description,
    particles: [],
    layers: [
      {
        id: 'l1',
        name: 'Layer 1',
        strokes: [
          {
            id: 's1',
            points: [
              [150, 300],
              [650, 300],
            ],
            color: '#1f2937',
            width: 4,
            anchors: [
              [0, 0.04],
              [0.96, 1],
            ],
          },
        ],
        brushes: [
          {
            id: 'b1',
            particle,
            path: [
              [400, 420],
              [400, 60],
            ],
            interval: 10,
            speed: 3,
            size: 90,
            strength: 1,
          },
        ],
      },
    ],
  };
}

/** Used only until the bundled examples exist. */
const FALLBACK_EXAMPLES: ExampleEntry[] = [
  {
    name: 'smoke',
    load: async () => fallbackScene('smoke', 'A line lifted by a smoke brush.'),
  },
  {
    name: 'swirl',
    load: async () => fallbackScene('swirl', 'A line curled by a swirl brush.'),
  },
];
