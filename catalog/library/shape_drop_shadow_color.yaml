name: shape_drop_shadow_color
kind: library
package: sbs://shape_drop_shadow_color.sbs
graph: shape_drop_shadow_color
label: Shape Drop Shadow
category: filter
doc: A soft drop shadow under a shape with alpha, offset towards an angle, composited like a 2D editor's layer style.
note: >-
  Ours after the documented behaviour: the coverage is moved by distance x size pixels towards
  angle (turns, y down, so 0.25 falls straight down), blurred by Blur HQ of size x 0.1 x image
  size, made solid by spread (divides by 1 - spread) and scaled by opacity; the shape is
  composited over it in the shadow colour. Output `mask` is the shadow's coverage.
  Scales are [uncertain].
  Wraps at the borders.
inputs:
  - {name: input, type: color, primary: true, doc: "Shape with alpha; unconnected is empty"}
outputs:
  - {name: output, type: color, doc: "Shape with its shadow"}
  - {name: mask, type: gray, doc: "Coverage of the shadow"}
params:
  - {name: input_is_premult, type: bool, default: true,
     doc: "The colour input is premultiplied by its alpha"}
  - {name: pre_multiply_output, type: bool, default: false,
     doc: "Premultiply the output colour by its alpha"}
  - {name: angle, type: float, default: 0.25, min: 0, max: 1,
     doc: "Direction the shadow is cast towards, in turns"}
  - {name: size, type: float, default: 0.15, min: 0, max: 1, hard_min: 0, doc: "Softness (blur) of the shadow"}
  - {name: distance, type: float, default: 0.02, min: 0, max: 1,
     doc: "Offset of the shadow, as a fraction of the image"}
  - {name: spread, type: float, default: 0, min: 0, max: 1,
     doc: "Makes the shadow solid before it fades"}
  - {name: opacity, type: float, default: 0.5, min: 0, max: 1, doc: "Opacity of the shadow"}
  - {name: glow_color, type: float3, default: [0, 0, 0], min: 0, max: 1,
     doc: "Colour of the shadow (Designer's identifier is glow_color)"}
versions:
  - id: shared_package
    package: sbs://shape_shadow.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
