name: quad_transform_grayscale
kind: library
package: sbs://quad_transform_grayscale.sbs
graph: quad_transform_grayscale
label: Quad Transform (Grayscale)
category: transform
doc: "Pins the image's four corners to any four points (perspective-like distortion)."
note: >-
  Ours: the unit square is mapped onto the bilinear patch p00 p10 p11 p01 and each output point
  solves the patch equation for its (s, t) (a quadratic: up to two solutions). A solution is
  front-facing when the patch Jacobian keeps the square's orientation; culling picks among them.
  Designer's mapping may be projective rather than bilinear [uncertain]; enable_tiling continues
  the patch coordinates outside the quad and wraps the image [uncertain].
inputs:
  - {name: input, type: gray, primary: true, doc: "Image to distort; unconnected reads as transparent black"}
outputs:
  - {name: output, type: gray, doc: "The distorted image"}
params:
  - {name: culling, type: int, enum: [f, b, f-b, b-f], default: f-b,
     doc: "Which faces of a folded quad show: front only, back only, front over back, or back over front"}
  - {name: enable_tiling, type: bool, default: false,
     doc: "Continue the image beyond the quad (repeating) instead of showing the background"}
  - {name: sampling, type: int, enum: [bilinear, nearest], default: bilinear,
     doc: "Sampling filter"}
  - {name: p00, type: float2, default: [0, 0], min: -1, max: 2,
     doc: "Where the image's top-left corner goes (UV)"}
  - {name: p01, type: float2, default: [0, 1], min: -1, max: 2,
     doc: "Where the image's bottom-left corner goes (UV)"}
  - {name: p10, type: float2, default: [1, 0], min: -1, max: 2,
     doc: "Where the image's top-right corner goes (UV)"}
  - {name: p11, type: float2, default: [1, 1], min: -1, max: 2,
     doc: "Where the image's bottom-right corner goes (UV)"}
  - {name: background_color, type: float4, default: [0, 0, 0, 1], min: 0, max: 1,
     doc: "Gray level outside the quad (first component)"}
versions:
  - id: shared_package
    package: sbs://quad_transform.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
