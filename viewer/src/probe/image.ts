/**
 * The image every probe reader produces (as crates/maps/src/image.rs): linear RGB, f32,
 * row-major with row 0 at the **top**, channels interleaved: texel (x, y) is
 * `data[3 (y·width + x) …][…3]`.
 */
export interface FloatImage {
  width: number;
  height: number;
  /** width·height·3 values. */
  data: Float32Array;
}

/**
 * An error reading or projecting a probe. `message` is a complete sentence that names the file
 * and the problem, like the CLI's (`grace.hdr: truncated or corrupt: scanline 4 of 512: …`).
 */
export class ProbeError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ProbeError';
  }
}

/** A black image; zero or absurd sizes are an error naming `file`. */
export function newImage(width: number, height: number, file: string): FloatImage {
  if (width === 0 || height === 0) throw new ProbeError(`${file}: zero size image (${width}×${height})`);
  const n = width * height * 3;
  // 2^31 floats (8 GiB) is beyond what a browser tab can hold; fail with a message instead.
  if (!Number.isSafeInteger(n) || n > 2 ** 31 - 1) throw new ProbeError(`${file}: image size ${width}×${height} is too large`);
  try {
    return { width, height, data: new Float32Array(n) };
  } catch {
    throw new ProbeError(`${file}: image size ${width}×${height} is too large (out of memory)`);
  }
}
