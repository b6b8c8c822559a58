/**
 * √(dx² + dy²). Not Math.hypot: it is much slower in V8, and its
 * rounding is left to each engine, while Math.sqrt is correctly rounded
 * everywhere, which keeps runs bit-identical across Node and browsers.
 */
export function length(dx: number, dy: number): number {
  return Math.sqrt(dx * dx + dy * dy);
}
