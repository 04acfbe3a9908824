name: gradient_linear_1
kind: library
package: sbs://gradient_linear_1.sbs
graph: gradient_linear_1
label: Gradient Linear 1
category: pattern
doc: A linear black-to-white ramp, repeated Tiling times (a sawtooth), turned in quarter turns.
note: >-
  The formula is ours, written from the documented behaviour (a linear ramp, Tiling repetitions,
  four rotations): value = frac(Tiling x t) with t running bottom-to-top at rotation 0 (white at
  the top row, as diffmat reads Designer), left-to-right at 90, top-to-bottom at 180 and
  right-to-left at 270. The orientation at rotation 0 is [uncertain: compare with a reference
  render]. Each repetition ends on a hard white-to-black edge, which is also where the image
  wraps, so it tiles as a sawtooth does.
outputs:
  - {name: Simple_Gradient, type: gray, doc: "The gradient"}
params:
  - {name: Tiling, type: int, default: 1, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of repetitions of the ramp across the image"}
  - {name: rotation, type: enum, enum: [deg0, deg90, deg180, deg270], default: deg0,
     doc: "Direction of the ramp in quarter turns: 0 black-to-white upwards, 90 to the right, 180 downwards, 270 to the left"}
