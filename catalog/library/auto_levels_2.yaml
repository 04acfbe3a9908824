name: auto_levels_2
kind: library
package: sbs://auto_levels.sbs
graph: auto_levels
label: "Auto Levels (quality)"
category: adjustment
doc: "Stretches the value range so the darkest pixel becomes black and the brightest white, with a speed/precision quality switch."
note: >-
  The newer auto_levels graph with a Quality parameter (the reader binds an instance with
  Quality to this entry, one without it to auto_levels). High: (x - min) / (max - min) with the
  exact global range, as auto_levels. Low: the range is measured on the image averaged 4 x 4 (a
  coarse mip), so isolated extremes count less, and the result is clamped to [0, 1]. The
  reduction used by Low and the default are [uncertain]. A flat input turns white below 0.5
  and black otherwise, as auto_levels.
inputs:
  - {name: Input, type: gray, primary: true, doc: "Grayscale image"}
outputs:
  - {name: Output, type: gray, doc: "Stretched image"}
params:
  - {name: Quality, type: int, enum: [low, high], default: 1,
     doc: "Low measures the range on a reduced image (faster), high on every pixel"}
