"""
Writes the deck's "Deck Text" faces (deck-text-*.woff2 beside this file), for deck.css.

KaTeX_Main, the deck's body font, has no accented letters (the "é" of "Bézier" came from another font) and
its prime is the large glyph that TeX sets as a superscript (in running text "f′" read as a slash, and with a
fallback prime the hook of the f ran into it). Each face here holds, drawn from KaTeX_Main's own glyphs of
the same style:
- the accented letters of Latin-1 (À to ÿ that are a letter and an accent): the letter, with the accent
  centred over it as TeX's \\accent places it (raised by the letter's height above the x-height, shifted
  along the slant in the italics);
- the primes ′ ″ ‴ ⁗: KaTeX_Main's prime at the size and height of a superscript, as KaTeX sets f' in a
  formula, with room after the letter before them (more in the italics, whose f leans into them).
deck.css uses the faces before KaTeX_Main for the body text (the accents and the primes) and before the
labels' sans-serif (the primes only).

KaTeX's fonts are under the SIL Open Font License 1.1 with the Reserved Font Name KaTeX_Main; these faces
are a modified version, under the same licence, named "Deck Text". Run after a KaTeX update, from the
project's folder, with fonttools and brotli installed (pip install fonttools brotli, in a virtual environment
outside the project):
  python src/styles/fonts/make-fonts.py
"""

import os
import unicodedata

from fontTools.fontBuilder import FontBuilder
from fontTools.pens.recordingPen import DecomposingRecordingPen
from fontTools.pens.transformPen import TransformPen
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.pens.boundsPen import BoundsPen
from fontTools.ttLib import TTFont

HERE = os.path.dirname(os.path.abspath(__file__))
KATEX = os.path.join(HERE, "../../../node_modules/katex/dist/fonts")
# Face: (KaTeX_Main source, where its prime comes from, slant, room before the first prime in em/1000).
FACES = {
    "regular": ("Regular", "Regular", 0.0, 60),
    "italic": ("Italic", "Regular", 0.25, 130),
    "bold": ("Bold", "Bold", 0.0, 60),
    "bolditalic": ("BoldItalic", "Bold", 0.25, 130),
}
ACCENTS = {
    "GRAVE": 0x2CB,
    "ACUTE": 0x2CA,
    "CIRCUMFLEX": 0x2C6,
    "TILDE": 0x2DC,
    "DIAERESIS": 0xA8,
    "RING ABOVE": 0x2DA,
    "CEDILLA": 0xB8,
}
PRIMES = {0x2032: 1, 0x2033: 2, 0x2034: 3, 0x2057: 4}
# A superscript: KaTeX's script size and its superscript shift in text style (sup2).
SCRIPT, RAISE = 0.7, 363


def outline(font, name):
    pen = DecomposingRecordingPen(font.getGlyphSet())
    font.getGlyphSet()[name].draw(pen)
    return pen


def bounds(font, name):
    pen = BoundsPen(font.getGlyphSet())
    font.getGlyphSet()[name].draw(pen)
    return pen.bounds


def letters(font):
    """Each Latin-1 letter with an accent that the font has both parts of: code point, letter, accent."""
    cmap = font.getBestCmap()
    for cp in list(range(0xC0, 0xD7)) + list(range(0xD8, 0xF7)) + list(range(0xF8, 0x100)):
        parts = unicodedata.decomposition(chr(cp)).split()
        if len(parts) != 2:
            continue
        base = int(parts[0], 16)
        mark = unicodedata.name(chr(int(parts[1], 16))).replace("COMBINING ", "").replace(" ACCENT", "")
        if base == ord("i"):
            base = 0x131  # the dotless i carries the accent
        if base in cmap and mark in ACCENTS and ACCENTS[mark] in cmap:
            yield cp, cmap[base], cmap[ACCENTS[mark]]


def make(face, source, prime_source, slant, room):
    font = TTFont(os.path.join(KATEX, f"KaTeX_Main-{source}.ttf"))
    primes = TTFont(os.path.join(KATEX, f"KaTeX_Main-{prime_source}.ttf"))
    hmtx, os2 = font["hmtx"], font["OS/2"]
    x_height = os2.sxHeight
    glyphs, metrics, cmap = {".notdef": TTGlyphPen(None).glyph()}, {".notdef": (500, 0)}, {}

    def add(name, cp, advance, parts):
        pen = TTGlyphPen(None)
        for rec, transform in parts:
            rec.replay(TransformPen(pen, transform))
        glyph = pen.glyph()
        glyph.recalcBounds(None)
        glyphs[name], metrics[name], cmap[cp] = glyph, (advance, getattr(glyph, "xMin", 0)), name

    for cp, base, accent in letters(font):
        advance = hmtx[base][0]
        top = bounds(font, base)[3]
        # TeX's \accent: centred on the letter's box, raised by its height over the x-height (not below it),
        # shifted along the slant by as much; a cedilla stays where it is drawn, under the letter.
        lift = 0 if accent == "cedilla" else max(0, top - x_height)
        dx = (advance - hmtx[accent][0]) / 2 + slant * lift
        add(f"uni{cp:04X}", cp, advance, [(outline(font, base), (1, 0, 0, 1, 0, 0)),
                                          (outline(font, accent), (1, 0, 0, 1, dx, lift))])
    prime = outline(primes, "minute")
    step = primes["hmtx"]["minute"][0] * SCRIPT
    for cp, count in PRIMES.items():
        parts = [(prime, (SCRIPT, 0, 0, SCRIPT, room + i * step, RAISE)) for i in range(count)]
        add(f"uni{cp:04X}", cp, round(room + count * step + 30), parts)

    order = list(glyphs)
    bold = source.startswith("Bold")
    italic = source.endswith("Italic")
    style = {"Regular": "Regular", "Italic": "Italic", "Bold": "Bold", "BoldItalic": "Bold Italic"}[source]
    names = font["name"]
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap(cmap)
    fb.setupGlyf(glyphs)
    fb.setupHorizontalMetrics({n: (round(a), round(l)) for n, (a, l) in metrics.items()})
    fb.setupHorizontalHeader(ascent=font["hhea"].ascent, descent=font["hhea"].descent, lineGap=font["hhea"].lineGap)
    fb.setupNameTable(
        {
            "copyright": names.getDebugName(0),
            "familyName": "Deck Text",
            "styleName": style,
            "uniqueFontIdentifier": f"Deck Text {style}",
            "fullName": f"Deck Text {style}",
            "psName": f"DeckText-{source}",
            "description": "Accented letters and primes drawn from KaTeX_Main's glyphs (make-fonts.py).",
            "licenseDescription": names.getDebugName(13),
            "licenseInfoURL": "https://openfontlicense.org",
        }
    )
    fb.setupOS2(
        sTypoAscender=os2.sTypoAscender,
        sTypoDescender=os2.sTypoDescender,
        sTypoLineGap=os2.sTypoLineGap,
        usWinAscent=os2.usWinAscent,
        usWinDescent=os2.usWinDescent,
        sxHeight=x_height,
        sCapHeight=os2.sCapHeight,
        usWeightClass=700 if bold else 400,
        # Installable, as KaTeX_Main is (fontTools' default, 4, would say preview and print only).
        fsType=os2.fsType,
        fsSelection=(0x20 if bold else 0) | (0x01 if italic else 0) | (0x40 if not (bold or italic) else 0),
    )
    fb.setupPost(italicAngle=-14.04 if italic else 0)
    fb.font["head"].macStyle = (1 if bold else 0) | (2 if italic else 0)
    # KaTeX's dates, not today's: the same KaTeX writes the same files.
    fb.font["head"].created, fb.font["head"].modified = font["head"].created, font["head"].modified
    fb.font.flavor = "woff2"
    out = os.path.join(HERE, f"deck-text-{face}.woff2")
    fb.save(out)
    print(out, len(cmap), "characters", os.path.getsize(out), "bytes")


for face, spec in FACES.items():
    make(face, *spec)
