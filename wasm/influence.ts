// AssemblyScript: the influence loop of src/core/particles/influence.ts (addVelocities) in
// WebAssembly SIMD, two samples of the same grid cell at a time in the lanes of
// f64x2. Built by scripts/build-wasm.ts into src/core/particles/wasm/influenceWasm.ts; run by
// src/core/particles/influenceKernel.ts.
//
// The same bits as the JS loop, by construction: each lane is one sample, summing
// the particles of its cell in the JS order with the JS arithmetic (WebAssembly has
// no fused or reordered operations, and binaryen keeps IEEE semantics); a lane out
// of a particle's range keeps its sum untouched (bitselect, not + 0, which would
// turn −0 into +0); Math.exp is fdlibm's (V8's), written out below. A custom
// particle's key-frame grid is copied into this memory by the JS, its n in the 8
// bytes before its values.

// A grid item's copy of its particle: the layout of packParticleItems (influence.ts).
const X = 0;
const Y = 8;
const INV_SIZE = 16;
const DX = 24;
const DY = 32;
const GAIN = 40;
const KIND = 48;
/** A custom item's key-frame grid: here the JS's copy of it puts the grid's byte offset. */
const FIELD = 56;
const STRIDE = 64;

// The field codes of src/core/format/particleKinds.ts, copied (this compiles alone):
// test/particleKinds.test.ts holds them equal.
const WIND: f64 = 0;
const SWIRL_CW: f64 = 1;
const SWIRL_CCW: f64 = 2;
const SMOKE: f64 = 3;
const CUSTOM: f64 = 4;

// fdlibm e_exp.c, for x in [−1, 0]: there k (the power of 2 split off) is 0 or −1.
const LN2_HI: f64 = 6.9314718036912381649e-1;
const LN2_LO: f64 = 1.90821492927058770002e-10;
const P1: f64 = 1.66666666666666019037e-1;
const P2: f64 = -2.77777777770155933842e-3;
const P3: f64 = 6.61375632143793436117e-5;
const P4: f64 = -1.6533902205465251539e-6;
const P5: f64 = 4.13813679705723846039e-8;
/** |x| > 0.5·ln 2 (fdlibm: high word above 0x3fd62e42): reduce by ln 2. */
const REDUCE_ABOVE = reinterpret<f64>(0x3fd62e4300000000);
/** |x| < 2⁻²⁸ (fdlibm: high word below 0x3e300000): exp(x) is 1 + x. */
const TINY_BELOW = reinterpret<f64>(0x3e30000000000000);

/**
 * addVelocities of influence.ts over `count` samples (a layer's strokes end to end):
 * sets vel[2s], vel[2s + 1] to the velocity at each sample s not marked in skip,
 * from the particles of its grid cell, and to 0 elsewhere. Pointers are byte offsets: xy, vel f64[2·count]; skip u8[count]; start
 * i32[cols·rows + 1]; data the items (STRIDE bytes each; a custom item whose brush
 * has no such key-frame any more has a kind of −1, and adds nothing, as in JS).
 */
export function addVelocities(
  xy: usize,
  skip: usize,
  count: i32,
  vel: usize,
  minX: f64,
  minY: f64,
  invCell: f64,
  cols: i32,
  rows: i32,
  start: usize,
  data: usize,
): void {
  const one = f64x2.splat(1);
  const two = f64x2.splat(2);
  const three = f64x2.splat(3);
  const four = f64x2.splat(4);
  const half = f64x2.splat(0.5);
  const ln2Hi = f64x2.splat(LN2_HI);
  const lo = f64x2.splat(-LN2_LO);
  const p1 = f64x2.splat(P1);
  const p2 = f64x2.splat(P2);
  const p3 = f64x2.splat(P3);
  const p4 = f64x2.splat(P4);
  const p5 = f64x2.splat(P5);
  const reduceAbove = f64x2.splat(REDUCE_ABOVE);
  const tinyBelow = f64x2.splat(TINY_BELOW);
  const zero = f64x2.splat(0);
  let s = 0;
  while (s < count) {
    const c = cellOf(xy, skip, s, minX, minY, invCell, cols, rows);
    if (c < 0) {
      store<f64>(vel + ((<usize>s) << 4), 0);
      store<f64>(vel + ((<usize>s) << 4) + 8, 0);
      s++;
      continue;
    }
    // The next sample in the same cell shares the particles: it takes lane 1.
    const pair = s + 1 < count && cellOf(xy, skip, s + 1, minX, minY, invCell, cols, rows) === c;
    const t = pair ? s + 1 : s;
    const px = f64x2(load<f64>(xy + ((<usize>s) << 4)), load<f64>(xy + ((<usize>t) << 4)));
    const py = f64x2(load<f64>(xy + ((<usize>s) << 4) + 8), load<f64>(xy + ((<usize>t) << 4) + 8));
    // Summed from +0, as the JS loop sums into a zeroed array.
    let vx = zero;
    let vy = zero;
    const first = data + <usize>load<i32>(start + ((<usize>c) << 2)) * STRIDE;
    const end = data + <usize>load<i32>(start + ((<usize>c) << 2) + 4) * STRIDE;
    for (let o = first; o < end; o += STRIDE) {
      const inv = f64x2.splat(load<f64>(o + INV_SIZE));
      const rx = f64x2.mul(f64x2.sub(px, f64x2.splat(load<f64>(o + X))), inv);
      const ry = f64x2.mul(f64x2.sub(py, f64x2.splat(load<f64>(o + Y))), inv);
      const near = f64x2.lt(f64x2.add(f64x2.mul(rx, rx), f64x2.mul(ry, ry)), one);
      if (!v128.any_true(near)) continue;
      const dx = f64x2.splat(load<f64>(o + DX));
      const dy = f64x2.splat(load<f64>(o + DY));
      const lx = f64x2.sub(f64x2.mul(rx, dy), f64x2.mul(ry, dx));
      const ly = f64x2.add(f64x2.mul(rx, dx), f64x2.mul(ry, dy));
      let fx: v128;
      let fy: v128;
      const kind = load<f64>(o + KIND);
      if (kind === SMOKE) {
        const r2 = f64x2.add(f64x2.mul(lx, lx), f64x2.mul(ly, ly));
        const inside = f64x2.lt(r2, one);
        // gs = exp(−r2) as V8's Math.exp (fdlibm's e_exp.c) computes it: for x in
        // [−1, 0], the power of 2 it splits off is 2⁰ or 2⁻¹.
        const x = f64x2.neg(r2);
        const reduce = f64x2.ge(r2, reduceAbove);
        const hi = f64x2.add(x, ln2Hi);
        const r = v128.bitselect(f64x2.sub(hi, lo), x, reduce);
        const t = f64x2.mul(r, r);
        let poly = f64x2.add(p4, f64x2.mul(t, p5));
        poly = f64x2.add(p3, f64x2.mul(t, poly));
        poly = f64x2.add(p2, f64x2.mul(t, poly));
        poly = f64x2.add(p1, f64x2.mul(t, poly));
        const cr = f64x2.sub(r, f64x2.mul(t, poly));
        // q = r·c/(c − 2); fdlibm's r·c/(2 − c) for 2⁻¹ is −q, to the bit.
        const q = f64x2.div(f64x2.mul(r, cr), f64x2.sub(cr, two));
        const y0 = f64x2.sub(one, f64x2.sub(q, r));
        const y1 = f64x2.mul(f64x2.sub(one, f64x2.sub(f64x2.add(lo, q), hi)), half);
        const gs = v128.bitselect(
          f64x2.add(one, x),
          v128.bitselect(y1, y0, reduce),
          f64x2.lt(r2, tinyBelow),
        );
        const w = f64x2.sub(one, r2);
        // 4·lx·ly·gs·w·(3 − r2), left to right as in JS.
        const sx = f64x2.mul(
          f64x2.mul(f64x2.mul(f64x2.mul(f64x2.mul(four, lx), ly), gs), w),
          f64x2.sub(three, r2),
        );
        // 2·gs·w·(w·(1 − 2·lx·lx) − 4·lx·lx).
        const twoLx2 = f64x2.mul(f64x2.mul(two, lx), lx);
        const fourLx2 = f64x2.mul(f64x2.mul(four, lx), lx);
        const sy = f64x2.mul(
          f64x2.mul(f64x2.mul(two, gs), w),
          f64x2.sub(f64x2.mul(w, f64x2.sub(one, twoLx2)), fourLx2),
        );
        fx = v128.bitselect(sx, zero, inside);
        fy = v128.bitselect(sy, zero, inside);
      } else if (kind === WIND) {
        const r = f64x2.sqrt(f64x2.add(f64x2.mul(lx, lx), f64x2.mul(ly, ly)));
        fx = zero;
        fy = v128.bitselect(f64x2.sub(one, r), zero, f64x2.lt(r, one));
      } else if (kind === SWIRL_CW || kind === SWIRL_CCW) {
        const r = f64x2.sqrt(f64x2.add(f64x2.mul(lx, lx), f64x2.mul(ly, ly)));
        const inside = v128.and(f64x2.lt(r, one), f64x2.ne(r, zero));
        // (±1)·(1 − r)/r: −1·a is −a, to the bit.
        const rest = f64x2.sub(one, r);
        const k = f64x2.div(kind === SWIRL_CW ? f64x2.neg(rest) : rest, r);
        fx = v128.bitselect(f64x2.mul(k, ly), zero, inside);
        fy = v128.bitselect(f64x2.mul(f64x2.neg(k), lx), zero, inside);
      } else if (kind === CUSTOM) {
        // gridField of fields.ts: bilinear in the key-frame's n × n grid of [fx, fy].
        const field = <usize>load<f64>(o + FIELD);
        const n = f64x2.splat(load<f64>(field - 8));
        const inside = f64x2.lt(f64x2.add(f64x2.mul(lx, lx), f64x2.mul(ly, ly)), one);
        const n1 = f64x2.sub(n, one);
        const n2 = f64x2.sub(n, two);
        const gx = f64x2.div(f64x2.mul(f64x2.add(lx, one), n1), two);
        const gy = f64x2.div(f64x2.mul(f64x2.add(ly, one), n1), two);
        const gi = f64x2.min(n2, f64x2.max(zero, f64x2.floor(gx)));
        const gj = f64x2.min(n2, f64x2.max(zero, f64x2.floor(gy)));
        const tx = f64x2.sub(gx, gi);
        const ty = f64x2.sub(gy, gj);
        // Each lane's corner (gi, gj), in bytes: ((gj·n + gi)·2)·8. A lane out of the
        // disk may hold anything here, NaN too (it converts to 0): it is masked below.
        const at = f64x2.mul(f64x2.add(f64x2.mul(gj, n), gi), two);
        const a0 = field + ((<usize>(<i32>f64x2.extract_lane(at, 0))) << 3);
        const a1 = field + ((<usize>(<i32>f64x2.extract_lane(at, 1))) << 3);
        const row = (<usize>(<i32>load<f64>(field - 8))) << 4;
        const ux = f64x2.sub(one, tx);
        const uy = f64x2.sub(one, ty);
        const w00 = f64x2.mul(ux, uy);
        const w10 = f64x2.mul(tx, uy);
        const w01 = f64x2.mul(ux, ty);
        const w11 = f64x2.mul(tx, ty);
        const gfx = f64x2.add(
          f64x2.add(
            f64x2.add(
              f64x2.mul(w00, f64x2(load<f64>(a0), load<f64>(a1))),
              f64x2.mul(w10, f64x2(load<f64>(a0 + 16), load<f64>(a1 + 16))),
            ),
            f64x2.mul(w01, f64x2(load<f64>(a0 + row), load<f64>(a1 + row))),
          ),
          f64x2.mul(w11, f64x2(load<f64>(a0 + row + 16), load<f64>(a1 + row + 16))),
        );
        const gfy = f64x2.add(
          f64x2.add(
            f64x2.add(
              f64x2.mul(w00, f64x2(load<f64>(a0 + 8), load<f64>(a1 + 8))),
              f64x2.mul(w10, f64x2(load<f64>(a0 + 24), load<f64>(a1 + 24))),
            ),
            f64x2.mul(w01, f64x2(load<f64>(a0 + row + 8), load<f64>(a1 + row + 8))),
          ),
          f64x2.mul(w11, f64x2(load<f64>(a0 + row + 24), load<f64>(a1 + row + 24))),
        );
        fx = v128.bitselect(gfx, zero, inside);
        fy = v128.bitselect(gfy, zero, inside);
      } else continue;
      const e = f64x2.splat(load<f64>(o + GAIN));
      const nx = f64x2.add(vx, f64x2.mul(e, f64x2.add(f64x2.mul(fx, dy), f64x2.mul(fy, dx))));
      const ny = f64x2.add(
        vy,
        f64x2.mul(e, f64x2.add(f64x2.mul(f64x2.neg(fx), dx), f64x2.mul(fy, dy))),
      );
      vx = v128.bitselect(nx, vx, near);
      vy = v128.bitselect(ny, vy, near);
    }
    store<f64>(vel + ((<usize>s) << 4), f64x2.extract_lane(vx, 0));
    store<f64>(vel + ((<usize>s) << 4) + 8, f64x2.extract_lane(vy, 0));
    if (pair) {
      store<f64>(vel + ((<usize>t) << 4), f64x2.extract_lane(vx, 1));
      store<f64>(vel + ((<usize>t) << 4) + 8, f64x2.extract_lane(vy, 1));
      s += 2;
    } else s++;
  }
}

/** Sample s's grid cell, or −1 if it is skipped or outside the grid (or not a number). */
function cellOf(
  xy: usize,
  skip: usize,
  s: i32,
  minX: f64,
  minY: f64,
  invCell: f64,
  cols: i32,
  rows: i32,
): i32 {
  if (load<u8>(skip + s)) return -1;
  const col = Math.floor((load<f64>(xy + ((<usize>s) << 4)) - minX) * invCell);
  const row = Math.floor((load<f64>(xy + ((<usize>s) << 4) + 8) - minY) * invCell);
  // Written so NaN fails too: JS's loop skips such a sample as well.
  if (!(col >= 0 && row >= 0 && col < <f64>cols && row < <f64>rows)) return -1;
  return <i32>row * cols + <i32>col;
}

/** The first byte after the kernel's constants: the caller's memory starts there. */
export function heapBase(): usize {
  return __heap_base;
}
