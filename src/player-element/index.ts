/**
 * The embeddable player's entry: defines `<energy-brushes-player>` (once, so two
 * copies of the script on a page do not clash) and exports its class.
 *
 * ```html
 * <script type="module">import 'energy-brushes/player';</script>
 * <energy-brushes-player src="smoke.json" autoplay loop controls duration="8"></energy-brushes-player>
 * ```
 *
 * @module energy-brushes/player
 */
import { EnergyBrushesPlayerElement } from './EnergyBrushesPlayerElement.ts';

export { EnergyBrushesPlayerElement };
export type {
  PlayerErrorDetail,
  PlayerFrameDetail,
  PlayerLoadDetail,
} from './EnergyBrushesPlayerElement.ts';

export const TAG_NAME = 'energy-brushes-player';

if (!customElements.get(TAG_NAME)) customElements.define(TAG_NAME, EnergyBrushesPlayerElement);

declare global {
  interface HTMLElementTagNameMap {
    'energy-brushes-player': EnergyBrushesPlayerElement;
  }
}
