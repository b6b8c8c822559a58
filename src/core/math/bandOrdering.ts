/**
 * An order of a graph's nodes that keeps its adjacency matrix a narrow band: reverse
 * Cuthill–McKee (George and Liu, "Computer Solution of Large Sparse Positive Definite
 * Systems", 1981, ch. 4). Breadth-first from a pseudo-peripheral node, each node's
 * unvisited neighbours taken by increasing degree, the whole order then reversed
 * (the reversal does not change the bandwidth but shrinks the envelope).
 *
 * The graph is in compressed rows: node i's neighbours are
 * neighbors[start[i]] … neighbors[start[i + 1] − 1]. Only nodes with include[i] ≠ 0
 * are ordered, and only edges between two included nodes count. Ties (equal degree)
 * go to the lower index, so the order depends only on the graph: deterministic.
 *
 * Returns the included nodes in band order (order[k] = node at position k).
 */
export function bandOrdering(
  start: Int32Array,
  neighbors: Int32Array,
  include: Uint8Array,
): Int32Array {
  const n = start.length - 1;
  const degree = new Int32Array(n);
  let count = 0;
  for (let i = 0; i < n; i++) {
    if (!include[i]) continue;
    count++;
    for (let k = start[i]; k < start[i + 1]; k++) if (include[neighbors[k]]) degree[i]++;
  }
  const order = new Int32Array(count);
  const placed = new Uint8Array(n);
  // Scratch for the level structures of the pseudo-peripheral search.
  const queue = new Int32Array(count);
  const seen = new Int32Array(n); // stamp of the last search that reached the node
  let stamp = 0;
  let filled = 0;

  /** Breadth-first levels from root: out = [depth, first and end index in queue of the last level]. */
  const levels = (root: number, out: Int32Array): void => {
    stamp++;
    let head = 0;
    let tail = 0;
    queue[tail++] = root;
    seen[root] = stamp;
    let depth = 0;
    let levelStart = 0;
    while (head < tail) {
      const levelEnd = tail;
      levelStart = head;
      for (; head < levelEnd; head++) {
        const v = queue[head];
        for (let k = start[v]; k < start[v + 1]; k++) {
          const w = neighbors[k];
          if (include[w] && seen[w] !== stamp) {
            seen[w] = stamp;
            queue[tail++] = w;
          }
        }
      }
      if (tail > levelEnd) depth++;
    }
    out[0] = depth;
    out[1] = levelStart;
    out[2] = tail;
  };

  const info = new Int32Array(3);
  for (let seed = 0; seed < n; seed++) {
    if (!include[seed] || placed[seed]) continue;
    // Pseudo-peripheral node of seed's component: hop to the lowest-degree node of the
    // last level while that makes the level structure deeper.
    let root = seed;
    levels(root, info);
    for (;;) {
      const depth = info[0];
      let best = -1;
      for (let q = info[1]; q < info[2]; q++) {
        const v = queue[q];
        if (best < 0 || degree[v] < degree[best] || (degree[v] === degree[best] && v < best))
          best = v;
      }
      levels(best, info);
      if (info[0] <= depth) break;
      root = best;
    }
    // Cuthill–McKee from root; order[] doubles as the queue.
    let head = filled;
    order[filled++] = root;
    placed[root] = 1;
    while (head < filled) {
      const v = order[head++];
      const first = filled;
      for (let k = start[v]; k < start[v + 1]; k++) {
        const w = neighbors[k];
        if (!include[w] || placed[w]) continue;
        placed[w] = 1;
        // Insertion by (degree, index): lists are a handful long.
        let p = filled++;
        while (
          p > first &&
          (degree[order[p - 1]] > degree[w] ||
            (degree[order[p - 1]] === degree[w] && order[p - 1] > w))
        ) {
          order[p] = order[p - 1];
          p--;
        }
        order[p] = w;
      }
    }
  }
  order.reverse();
  return order;
}
