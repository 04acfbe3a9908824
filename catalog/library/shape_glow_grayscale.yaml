name: shape_glow_grayscale
kind: library
package: sbs://shape_glow_grayscale.sbs
graph: shape_glow_grayscale
label: Shape Glow Grayscale
category: filter
doc: A soft outer (or, with negative width, inner) glow around a gray mask, composited like a 2D editor's layer style.
note: >-
  Ours after the documented behaviour: the glow reaches |width| x 0.1 x size pixels; soft mode
  blurs the coverage with Blur HQ, precise mode uses the exact distance to the shape; spread
  makes it solid near the edge (divides by 1 - spread); opacity scales it. The shape is
  composited over the glow in glow_color (inner glow: the glow over the shape). Output `mask`
  is the glow's coverage. The gray input is a mask painted in mask_color;
  input_is_premult [not implemented] has no colour to act on in this variant. The
  width scale and the soft/precise difference are [uncertain]. Wraps at the borders.
inputs:
  - {name: input, type: gray, primary: true, doc: "Mask; unconnected is empty"}
outputs:
  - {name: output, type: color, doc: "Shape with its glow"}
  - {name: mask, type: gray, doc: "Coverage of the glow"}
params:
  - {name: input_is_premult, type: bool, default: true,
     doc: "The colour input is premultiplied by its alpha"}
  - {name: pre_multiply_output, type: bool, default: false,
     doc: "Premultiply the output colour by its alpha"}
  - {name: mode, type: int, enum: [soft, precise], default: 0,
     doc: "Soft (blurred) or precise (distance-based) glow falloff"}
  - {name: width, type: float, default: 0.25, min: -1, max: 1,
     doc: "How far the glow reaches; negative gives an inner glow"}
  - {name: spread, type: float, default: 0, min: 0, max: 1,
     doc: "Makes the glow solid near the shape before it fades"}
  - {name: opacity, type: float, default: 1, min: 0, max: 1, doc: "Opacity of the glow"}
  - {name: glow_color, type: float3, default: [1, 1, 1], min: 0, max: 1, doc: "Colour of the glow"}
  - {name: mask_color, type: float3, default: [1, 1, 1], min: 0, max: 1,
     doc: "Colour the gray mask is painted in"}
versions:
  - id: shared_package
    package: sbs://shape_glow.sbs
    source: "corpus: grondag/Hard-Science-Old@1217ff8e textures/procedural/Basalt_multi.sbs"
