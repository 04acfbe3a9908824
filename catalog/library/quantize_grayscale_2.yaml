name: quantize_grayscale_2
kind: library
package: sbs://quantize_2.sbs
graph: quantize_grayscale
label: Quantize Grayscale (steps)
category: adjustment
doc: Terraces a grayscale image into a number of steps, with an offset and sloped (linear, smooth or curve-shaped) transitions.
note: >-
  The newer quantize_2.sbs version of quantize_grayscale (the reader binds an instance to the
  version whose interface fits). Ours after the documented parameters: u = (x + offset / steps)
  x steps; the output is floor(u) / (steps - 1) (x = 1 is the top level); in the last `slope`
  part of each step the value ramps to the next level along slope_curve (linear, smoothstep, or
  the curve_input image read left to right along its middle row). steps and slope_curve are
  identifiers from the corpus; offset, slope, curve_input and the defaults are [uncertain].
inputs:
  - {name: input, type: gray, primary: true, doc: "Grayscale image"}
  - {name: curve_input, type: gray, doc: "Transition curve (slope_curve = curve input), read along x"}
outputs:
  - {name: output, type: gray, doc: "Quantized image"}
params:
  - {name: steps, type: int, default: 4, min: 2, max: 32, hard_min: 2, hard_max: 4096,
     doc: "Number of separate values the range is reduced to"}
  - {name: offset, type: float, default: 0, min: -1, max: 1,
     doc: "Shifts the input range, in steps"}
  - {name: slope, type: float, default: 0, min: 0, max: 1,
     doc: "Part of each step given to the transition towards the next value"}
  - {name: slope_curve, type: int, enum: [linear, smoothstep, curve_input], default: 0,
     doc: "Shape of the transition: straight, smooth, or the curve input"}
