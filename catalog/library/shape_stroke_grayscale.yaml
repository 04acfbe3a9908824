name: shape_stroke_grayscale
kind: library
package: sbs://shape_stroke.sbs
graph: shape_stroke_grayscale
label: Shape Stroke Grayscale
category: filter
doc: An outline of a chosen width around (or, with negative width, inside) a black and white mask, like a 2D editor's stroke layer style.
note: >-
  Same stroke as shape_stroke (|width| x 0.1 x the smaller image side, exact distance to the
  mask's 0.5 edge, outside for width > 0, inside for width < 0), with the mask painted in
  mask_color as the shape. Output `output` is the coloured result with alpha, `mask` the
  stroke's coverage. The width scale, the identifiers other than width and the defaults are
  [uncertain]. Wraps at the borders.
inputs:
  - {name: input, type: gray, primary: true, doc: "Black and white mask; unconnected is empty"}
outputs:
  - {name: output, type: color, doc: "Mask in mask_color with its stroke"}
  - {name: mask, type: gray, doc: "Coverage of the stroke"}
params:
  - {name: width, type: float, default: 0.25, min: -1, max: 1,
     doc: "Stroke width; negative strokes inside the mask"}
  - {name: opacity, type: float, default: 1, min: 0, max: 1, doc: "Opacity of the stroke"}
  - {name: outline_color, type: float3, default: [0, 0, 0], min: 0, max: 1,
     doc: "Colour of the stroke"}
  - {name: mask_color, type: float3, default: [1, 1, 1], min: 0, max: 1,
     doc: "Colour the mask is painted in"}
  - {name: pre_multiply_output, type: bool, default: false,
     doc: "Premultiply the output colour by its alpha"}
versions:
  - id: designer_ids
    package: sbs://shape_stroke.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    params:
      Opacity: opacity
      premult_output: pre_multiply_output
