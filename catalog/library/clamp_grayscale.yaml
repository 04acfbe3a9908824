name: clamp_grayscale
kind: library
package: sbs://clamp_grayscale.sbs
graph: clamp_grayscale
label: "Clamp Grayscale"
category: adjustment
doc: "Clamps values between min and max."
note: >-
  Exact documented behaviour: min(max(x, min), max) per channel; apply_to_alpha [not implemented]
  has nothing to act on in the grayscale variant (no alpha) but is part of its interface.
inputs:
  - {name: input, type: gray, primary: true, doc: "Image to clamp"}
outputs:
  - {name: output, type: gray, doc: "Clamped image"}
params:
  - {name: apply_to_alpha, type: bool, default: true,
     doc: "Clamps the alpha channel too (color only)"}
  - {name: min, type: float, default: 0, min: 0, max: 1,
     doc: "Lower bound"}
  - {name: max, type: float, default: 1, min: 0, max: 1,
     doc: "Upper bound"}
versions:
  - id: shared_package
    package: sbs://clamp.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
