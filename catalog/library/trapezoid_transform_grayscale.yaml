name: trapezoid_transform_grayscale
kind: library
package: sbs://trapezoid_transform_grayscale.sbs
graph: trapezoid_transform_grayscale
label: Trapezoid Transform (Grayscale)
category: transform
doc: "Stretches the top and bottom edges independently into a trapezoid."
note: >-
  Ours from the docs: each row is scaled horizontally about the centre by 1 + stretch, the stretch
  interpolated linearly from top_stretch (top) to bottom_stretch (bottom); uncovered parts show
  background_color. The exact stretch scale is [uncertain].
inputs:
  - {name: input, type: gray, primary: true, doc: "Image to distort; unconnected reads as transparent black"}
outputs:
  - {name: output, type: gray, doc: "The distorted image"}
params:
  - {name: sampling, type: int, enum: [bilinear, nearest], default: bilinear,
     doc: "Sampling filter"}
  - {name: top_stretch, type: float, default: 0, min: -1, max: 1,
     doc: "Horizontal stretch of the top row: positive widens, negative narrows (-1 to a point)"}
  - {name: bottom_stretch, type: float, default: 0, min: -1, max: 1,
     doc: "Horizontal stretch of the bottom row"}
  - {name: background_color, type: float, default: 0, min: 0, max: 1,
     doc: "Gray level where a narrowed row leaves the image uncovered"}
versions:
  - id: shared_package
    package: sbs://trapezoid_transform.sbs
    source: >-
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
