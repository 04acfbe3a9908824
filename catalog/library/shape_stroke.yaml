name: shape_stroke
kind: library
package: sbs://shape_stroke.sbs
graph: shape_stroke
label: Shape Stroke
category: filter
doc: An outline of a chosen width around (or, with negative width, inside) a shape with alpha, like a 2D editor's stroke layer style.
note: >-
  Ours after the documented behaviour: the stroke covers the pixels within |width| x 0.1 x the
  smaller image side of the shape's edge (coverage 0.5, exact wrapping Euclidean distance,
  anti-aliased over one pixel), outside the shape for width > 0 and inside it for width < 0;
  opacity scales it. The shape is composited over the stroke in outline_color (inner stroke: the
  stroke over the shape). Output `mask` is the stroke's coverage. The width scale, the
  identifiers other than width and the defaults are [uncertain]. Wraps at the borders.
inputs:
  - {name: input, type: color, primary: true, doc: "Shape with alpha; unconnected is empty"}
outputs:
  - {name: output, type: color, doc: "Shape with its stroke"}
  - {name: mask, type: gray, doc: "Coverage of the stroke"}
params:
  - {name: width, type: float, default: 0.25, min: -1, max: 1,
     doc: "Stroke width; negative strokes inside the shape"}
  - {name: opacity, type: float, default: 1, min: 0, max: 1, doc: "Opacity of the stroke"}
  - {name: outline_color, type: float3, default: [0, 0, 0], min: 0, max: 1,
     doc: "Colour of the stroke"}
  - {name: input_is_premult, type: bool, default: true,
     doc: "The colour input is premultiplied by its alpha"}
  - {name: pre_multiply_output, type: bool, default: false,
     doc: "Premultiply the output colour by its alpha"}
versions:
  - id: designer_ids
    package: sbs://shape_stroke.sbs
    graph: shape_stroke_color
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    params:
      Opacity: opacity
      premult_output: pre_multiply_output
