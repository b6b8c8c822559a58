import type { ComponentType } from 'react';
import type { CanvasTool, ToolContext } from './CanvasTool.ts';
import { ConstraintTool } from './constraintTool.ts';
import { EnergyBrushTool } from './energyBrushTool.ts';
import { MotionTool } from './motionTool.ts';
import { SelectTool } from './selectTool.ts';
import { StrokeTool } from './strokeTool.ts';
import { TextureTool } from './textureTool.ts';
import type { DrawMode, Tool } from '../state/editorStore.ts';
import { DesignIcon, DrawIcon, EnergyIcon, MotionIcon } from '../controls/Icons.tsx';

type MakeTool = (c: ToolContext) => CanvasTool;

/** A key that chooses a tool (and, for Draw, a draw mode); the keymap binds it. */
export interface ToolKey {
  /** A letter a–z, on any keyboard layout. */
  letter: string;
  drawMode?: DrawMode;
  /** What the help says the key does. */
  does: string;
}

/** One of the global toolbar's tools (the paper's Figure 9c). */
export interface EditorTool {
  id: string;
  /** The accessible name (browser tests find it by it); its contextual toolbar is "<name> options". */
  name: string;
  /** What fits under the icon; always a part of the name, so speech input finds it. */
  short: string;
  /** The tooltip, before its key. */
  hint: string;
  icon: ComponentType;
  keys: readonly ToolKey[];
  /**
   * Its canvas tool, made once and kept: one for the tool, or one per draw mode;
   * null where the tool works in a canvas of its own (the particle designer).
   */
  canvasTool: MakeTool | Record<DrawMode, MakeTool> | null;
}

const TOOL_TABLE = [
  {
    id: 'draw',
    name: 'Draw',
    short: 'Draw',
    hint: 'Draw strokes',
    icon: DrawIcon,
    keys: [
      { letter: 'b', drawMode: 'brush', does: 'Draw, with the brush' },
      { letter: 'v', drawMode: 'select', does: 'Draw, Select a stroke' },
    ],
    canvasTool: {
      brush: (c) => new StrokeTool(c),
      select: (c) => new SelectTool(c),
      anchor: (c) => new ConstraintTool(c, 'anchors'),
      rigidity: (c) => new ConstraintTool(c, 'rigid'),
      erase: (c) => new ConstraintTool(c, 'erase'),
      texture: (c) => new TextureTool(c),
    },
  },
  {
    id: 'energy',
    name: 'Energy brush',
    short: 'Energy',
    hint: 'Paint energy brushes that animate strokes',
    icon: EnergyIcon,
    keys: [{ letter: 'e', does: 'Energy brush' }],
    canvasTool: (c) => new EnergyBrushTool(c),
  },
  {
    id: 'motion',
    name: 'Motion',
    short: 'Motion',
    hint: 'Record a motion path for a layer',
    icon: MotionIcon,
    keys: [],
    canvasTool: (c) => new MotionTool(c),
  },
  {
    id: 'design',
    name: 'Flow particle design',
    short: 'Particle',
    hint: 'Design custom flow particles',
    icon: DesignIcon,
    keys: [],
    canvasTool: null,
  },
] as const satisfies readonly (EditorTool & { id: Tool })[];

/** A tool of the store's `Tool` without its entry above: the type check names it here. */
type Missing = Exclude<Tool, (typeof TOOL_TABLE)[number]['id']>;
const _everyTool: [Missing] extends [never] ? true : Missing = true;

/**
 * The editor's tools, in the toolbar's order. The store's `Tool`, the toolbar, the
 * contextual toolbar's name, the canvas's choice of tool and the tool keys (with
 * their help) derive from it.
 */
export const EDITOR_TOOLS: readonly (EditorTool & { id: Tool })[] = TOOL_TABLE;

/** The keymap's action for a tool key. */
export function toolAction(id: string, drawMode?: DrawMode): `tool:${string}` {
  return drawMode === undefined ? `tool:${id}` : `tool:${id}:${drawMode}`;
}

export function toolById(id: Tool): EditorTool {
  const tool = EDITOR_TOOLS.find((t) => t.id === id);
  if (!tool) throw new Error(`No tool ${id}`);
  return tool;
}
