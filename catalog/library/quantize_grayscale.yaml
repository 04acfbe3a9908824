name: quantize_grayscale
kind: library
package: sbs://quantize_grayscale.sbs
graph: quantize_grayscale
label: "Quantize Grayscale"
category: adjustment
doc: "Reduces a grayscale image to a number of evenly spaced levels (terraces)."
note: >-
  Formula ours: round(x (N - 1)) / (N - 1). This is the interface of quantize_grayscale.sbs
  (Quantize, Input); the newer quantize_2.sbs graph of the same identifier (steps, slope_curve,
  input/output) is kept as a custom node by the reader [uncertain: its behaviour].
inputs:
  - {name: Input, type: gray, primary: true, doc: "Grayscale image"}
outputs:
  - {name: Quantize, type: gray, doc: "Quantized image"}
params:
  - {name: Quantize, type: int, default: 3, min: 2, max: 32, hard_min: 2, hard_max: 256,
     doc: "Number of levels"}
versions:
  - id: shared_package
    package: sbs://quantize.sbs
    source: >-
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
