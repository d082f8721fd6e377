// Colour maps. Values are sRGB in [0, 1]; the 3D view converts them to linear.

// matplotlib's viridis at 0, 1/8, ..., 1 (perceptually uniform, colour-blind safe)
const VIRIDIS = [
  [0x44, 0x01, 0x54], [0x48, 0x28, 0x78], [0x3e, 0x49, 0x89], [0x31, 0x68, 0x8e],
  [0x26, 0x82, 0x8e], [0x1f, 0x9e, 0x89], [0x35, 0xb7, 0x79], [0x6e, 0xce, 0x58],
  [0xfd, 0xe7, 0x25],
].map((c) => c.map((x) => x / 255));

/** viridis(t) for t in [0, 1] (clamped), as [r, g, b]. */
export function viridis(t) {
  const x = Math.min(Math.max(t, 0), 1) * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(x), VIRIDIS.length - 2);
  const w = x - i;
  const a = VIRIDIS[i];
  const b = VIRIDIS[i + 1];
  return [a[0] + (b[0] - a[0]) * w, a[1] + (b[1] - a[1]) * w, a[2] + (b[2] - a[2]) * w];
}

/**
 * Similarity colours: small distance bright (yellow), large dark (purple). The scale runs
 * from the smallest distance to the ``fraction`` quantile; larger distances are all darkest.
 */
export function distanceColors(values, fraction = 1) {
  const sorted = Float32Array.from(values).sort();
  const lo = sorted[0];
  const hi = sorted[Math.min(sorted.length - 1, Math.floor(fraction * (sorted.length - 1)))];
  const span = hi > lo ? hi - lo : 1;
  const rgb = new Float32Array(values.length * 3);
  for (let i = 0; i < values.length; i++) {
    const c = viridis(1 - (values[i] - lo) / span);
    rgb.set(c, 3 * i);
  }
  return { rgb, lo, hi };
}

/** The colour bar: left = smallest distance, right = largest. */
export function drawColorBar(canvas) {
  const ctx = canvas.getContext('2d');
  const { width, height } = canvas;
  for (let x = 0; x < width; x++) {
    const [r, g, b] = viridis(1 - x / (width - 1));
    ctx.fillStyle = `rgb(${Math.round(r * 255)},${Math.round(g * 255)},${Math.round(b * 255)})`;
    ctx.fillRect(x, 0, 1, height);
  }
}

/** A smooth colouring by position: coordinates in the shape's bounding box mapped to RGB. */
export function positionColors(vertices) {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const v of vertices) {
    for (let k = 0; k < 3; k++) {
      if (v[k] < lo[k]) lo[k] = v[k];
      if (v[k] > hi[k]) hi[k] = v[k];
    }
  }
  const rgb = new Float32Array(vertices.length * 3);
  vertices.forEach((v, i) => {
    for (let k = 0; k < 3; k++) {
      const t = hi[k] > lo[k] ? (v[k] - lo[k]) / (hi[k] - lo[k]) : 0.5;
      rgb[3 * i + k] = 0.12 + 0.83 * t;
    }
  });
  return rgb;
}

export const BASE_COLOR = [0.78, 0.78, 0.76];
