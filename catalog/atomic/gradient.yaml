name: gradient
kind: atomic
filter: gradient
label: Gradient Map
category: color
doc: Maps grayscale values to colors (or gray levels) through a gradient of keys.
mode: {param: colorswitch}
note: >-
  Keys are sorted by position; below the first key the first color, above the last the last.
  Grayscale output uses the mean of the key's R, G and B [uncertain: some code uses 0.33 sum].
  Interpolation index 2 is taken as 'none' (step to the left key) [uncertain]. Key midpoints are
  kept for round trips but do not bend the interpolation (files store 0, legacy files -1).
  Evaluated through a 4097-entry table with linear interpolation (exact for linear segments,
  about 1e-7 error for smooth ones). Without keys the output is the input itself (gray to color copy).
inputs:
  - {name: input1, type: gray, primary: true, doc: "Grayscale values to map; unconnected reads as black"}
outputs:
  - {name: output, type: variant}
params:
  - {name: gradientrgba, type: gradient, default: [],
     doc: "Gradient keys: position, RGBA color (and midpoint)"}
  - {name: colorswitch, type: bool, default: true, doc: "Output color (true) or grayscale (false)"}
  - {name: interpmode, type: enum, default: linear, enum: [linear, smooth, none],
     doc: "Interpolation between keys: linear, smoothstep, or none (constant until the next key)"}
  - {name: addressingrepeat, type: bool, default: false,
     doc: "Inputs outside [0, 1]: false clamps them, true wraps them into [0, 1]"}
