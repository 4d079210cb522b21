/** One or two sentences per mode: which paper, what runs per vertex and what per pixel. */
import type { Mode } from "../viewer";

export const MODE_LABELS: Record<Mode, string> = {
  irradiance: "Irradiance (SH, per pixel)",
  unshadowed: "Diffuse PRT, unshadowed",
  shadowed: "Diffuse PRT, shadowed",
  interreflected: "Diffuse PRT, interreflected",
  glossy: "Glossy PRT (CPCA)",
  shrm: "SH reflection map",
  environment: "Environment only",
};

export const MODE_LEGENDS: Record<Mode, string> = {
  irradiance:
    "Ramamoorthi & Hanrahan 2001, “An efficient representation for irradiance environment maps”: " +
    "B = ρ/π Σ Â_l L_lm y_lm(n), evaluated per pixel at the interpolated normal (lmax 2 is the paper's nine terms). No shadows.",
  unshadowed:
    "Sloan, Kautz & Snyder 2002, “Precomputed radiance transfer”: per vertex B = ρ (T·L) with T the clamped cosine " +
    "about the normal (no visibility), computed per vertex in a GPU pass into a float texture when the lighting changes; " +
    "colours interpolated per pixel.",
  shadowed:
    "Sloan, Kautz & Snyder 2002: per vertex B = ρ (T·L), T the cosine-weighted visibility baked by ray tracing, " +
    "dotted with the light per vertex in a GPU pass into a float texture when the lighting changes; colours interpolated per pixel.",
  interreflected:
    "Sloan, Kautz & Snyder 2002: the shadowed transfer plus diffuse interreflection, B = Σ_b ρ^(b+1) (T^b·L) per vertex " +
    "(the bounces folded on the CPU when the albedo changes, if it is grey), in the same per-vertex pass; colours interpolated per pixel.",
  glossy:
    "Sloan, Hall, Hart & Snyder 2003, “Clustered principal components”: per lighting change the CPU multiplies each cluster's " +
    "mean and PCA matrices by the light; a GPU pass blends pca+1 of those vectors per vertex into the shadowed incident " +
    "radiance L'_p; per pixel the three vertices' L'_p are interpolated and a normalized Phong lobe is evaluated about the pixel's reflected view.",
  shrm:
    "Ramamoorthi & Hanrahan 2002, “Frequency space environment map rendering”: per pixel a bilinear fetch of (P_B+1)² " +
    "coefficients on the (α, β) grid of the map's axis (N or R), dotted with the SH basis at the local view. Unshadowed.",
  environment: "Only the environment, as the background: the map itself, or its SH reconstruction at the chosen lmax and window " +
    "(ringing shows; a 512×256 lat-long map redrawn when the light, lmax or window changes, looked up per pixel).",
};
