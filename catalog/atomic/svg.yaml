name: svg
kind: atomic
filter: svg
label: SVG
category: generator
doc: Rasterises the filled shapes of an SVG vector document over a background.
note: >-
  The document's viewBox is fitted into the image keeping its aspect ratio, centred (SVG's
  default); shapes are filled with their own colours and opacity (no strokes: the Designer
  documentation says outlines are not supported), composited over the background colour or
  image. Rendered with Cairo: path (all commands), rect, circle, ellipse, polygon, polyline,
  group transforms and fill rules; gradients, text and CSS classes are not drawn. The file is
  read from vectorresourcepath inside the graph's folder. Designer packages usually embed the
  document in the .sbs (a <resource> of type svg whose <binembedded> holds base64 of a 4-byte
  big-endian length followed by a zlib stream); such pkg:/// references are not read yet and
  fail with a message. Gray mode uses the mean of RGB.
mode: {param: colorswitch}
# it needs an SVG resource file (docs/constrained_decoding.md)
generate: no
inputs:
  - {name: background, type: variant, primary: true, doc: "Image drawn under the shapes; unconnected: the background colour"}
outputs:
  - {name: output, type: variant}
params:
  - {name: colorswitch, type: bool, default: true, doc: "Output color (true) or grayscale (false)"}
  - {name: vectorresourcepath, type: string, default: "",
     doc: "The SVG document: a .svg file path (relative to the graph's folder) or a pkg:/// resource"}
  - {name: background, type: float4, default: [0, 0, 0, 0], min: 0, max: 1,
     doc: "Background colour when no background image is connected"}
