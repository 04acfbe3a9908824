name: gradient_linear_2
kind: library
package: sbs://gradient_linear_2.sbs
graph: gradient_linear_2
label: Gradient Linear 2
category: pattern
doc: A smooth black-white-black ramp (a parabola), repeated Tiling times, vertical or horizontal.
note: >-
  The formula is ours, written from the documented behaviour: 1 - s^2 with s running from -1 to 1
  across each repetition, so every repetition is black at its edges and white in the middle and
  the image tiles seamlessly. Rotation 0 varies down the image (horizontal bands), 90 across it.
outputs:
  - {name: Simple_Gradient_2, type: gray, doc: "The gradient"}
params:
  - {name: Tiling, type: int, default: 1, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of repetitions of the black-white-black ramp across the image"}
  - {name: rotation, type: enum, enum: [deg0, deg90], default: deg0,
     doc: "Direction of the ramp: 0 varies vertically (horizontal bands), 90 horizontally"}
