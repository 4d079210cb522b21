#!/usr/bin/env bash
# Rebuilds label-sans.ttf, the font the figures' labels are drawn with (crates/render/src/font.rs):
# DejaVu Sans 2.37 (Debian's fonts-dejavu-core, /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
# cut down to the characters below with fontTools (pip install fonttools), hinting dropped
# (ab_glyph does not hint) and renamed "shlight label sans" as the Bitstream Vera licence asks
# of modified versions (LICENSE beside this file). Run from this folder.
set -euo pipefail
src="${1:-/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf}"
# Printable ASCII; Latin-1 signs (° ± ² ³ µ · ¹ × ÷); superscripts ⁰ ⁴-⁹ ⁺ ⁻; dashes and minus;
# Greek; ≈ ≤ ≥ ‖ → ∞ √ ∫ Σ-like operators used in captions.
unicodes="U+0020-007E,U+00B0,U+00B1,U+00B2,U+00B3,U+00B5,U+00B7,U+00B9,U+00D7,U+00F7,U+2070,U+2074-207B,U+2013,U+2014,U+2212,U+0391-03A9,U+03B1-03C9,U+2248,U+2264,U+2265,U+2016,U+2192,U+221E,U+221A,U+222B,U+2211,U+2026"
pyftsubset "$src" --unicodes="$unicodes" --no-hinting --desubroutinize --layout-features='kern' \
  --name-IDs='*' --output-file=label-sans.ttf.tmp
python3 - <<'PY'
from fontTools.ttLib import TTFont
f = TTFont("label-sans.ttf.tmp")
name = f["name"]
for rec in list(name.names):
    if rec.nameID in (1, 4, 16):
        name.setName("shlight label sans", rec.nameID, rec.platformID, rec.platEncID, rec.langID)
    elif rec.nameID == 6:
        name.setName("shlightLabelSans", rec.nameID, rec.platformID, rec.platEncID, rec.langID)
    elif rec.nameID == 3:
        name.setName("shlight label sans: a subset of DejaVu Sans 2.37", rec.nameID, rec.platformID, rec.platEncID, rec.langID)
f.save("label-sans.ttf")
PY
rm label-sans.ttf.tmp
