/** A divergence norm for people: three significant digits, small ones as 7.7 × 10⁻⁵. */
export function formatDivergence(v: number): string {
  if (!Number.isFinite(v)) return '—';
  if (v === 0) return '0';
  if (Math.abs(v) >= 0.01) return v.toPrecision(3);
  const [mantissa, exponent] = v.toExponential(1).split('e');
  const sup = [...exponent].map((c) => SUPERSCRIPT[c] ?? '').join('');
  return `${mantissa} × 10${sup}`;
}

const SUPERSCRIPT: Record<string, string> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};
