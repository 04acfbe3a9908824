name: text
kind: atomic
filter: text
label: Text
category: generator
doc: Draws a line (or lines) of text in a font colour over a background colour or image.
note: >-
  Drawn with Cairo from a TrueType font, anti-aliased. Units are our reading of the
  documentation [uncertain]: position is the text anchor's offset from the image centre in
  UV units (y down), fontsize the em height as a fraction of the image height, alignment places
  the anchor at the left end, centre or right end of each line (lines split at newlines, one
  font height apart), vertically centred on the anchor; matrix22 [a b c d] maps the text
  around the anchor (u' = a u + b v, v' = c u + d v). With tiling on, text crossing an edge
  wraps to the opposite one. fontdata: a system font name (e.g. "Arial|Bold") is drawn with
  DejaVu Sans (Bold when the style says bold), since system fonts are not shipped; a .ttf/.otf
  file name resolves inside the graph's folder, and otherwise inside the DejaVu font folder.
  Gray mode uses the mean of a colour's RGB.
mode: {param: colorswitch}
# in the grammar; not proposed by the embedded model: it needs a font and a text (docs/constrained_decoding.md)
generate: allowed
inputs:
  - {name: background, type: variant, primary: true, doc: "Image drawn under the text; unconnected: the background colour"}
outputs:
  - {name: output, type: variant}
params:
  - {name: colorswitch, type: bool, default: false, doc: "Output color (true) or grayscale (false)"}
  - {name: text, type: string, default: "", doc: "The text; newlines start new lines"}
  - {name: fontdata, type: string, default: "",
     doc: "Font: a font file (.ttf/.otf) or a system font name 'Family|Style' (drawn with DejaVu Sans)"}
  - {name: fontsize, type: float, default: 0.25, min: 0, max: 1, hard_min: 0,
     doc: "Font size (em height) as a fraction of the image height"}
  - {name: alignment, type: enum, default: center, enum: [left, center, right],
     doc: "Horizontal alignment of each line on the anchor"}
  - {name: position, type: float2, default: [0, 0], min: -1, max: 1,
     doc: "Anchor offset from the image centre, in UV units (y down)"}
  - {name: matrix22, type: float4, default: [1, 0, 0, 1], min: -16, max: 16,
     doc: "2x2 matrix (scale, rotation, shear) applied to the text around the anchor"}
  - {name: frontcolor, type: float4, default: [1, 1, 1, 1], min: 0, max: 1,
     doc: "Font colour (RGBA; its alpha scales the text's coverage)"}
  - {name: background, type: float4, default: [0, 0, 0, 1], min: 0, max: 1,
     doc: "Background colour when no background image is connected"}
