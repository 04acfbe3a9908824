name: herb_1
kind: library
package: sbs://herb_1.sbs
graph: herb_1
label: Herb 1
category: noise
doc: Grass or herb blades, thin tapered curved strokes of varied length, direction and brightness, Tiling tufts per side.
note: >-
  The evaluation is ours (the library graph is not documented or public): blades rooted at
  jittered points of a periodic 12 Tiling x 12 Tiling lattice (two slots per cell, each holding
  a blade with probability density), blade_length x 12 lattice cells long (shortened by up to
  blade_length_random), pointing along angle turns (0.25: up) plus up to +-angle_random quarter
  turn, turning progressively by up to +-curvature quarter turns, blade_width cells wide at the
  root and tapering to a point, brightening from 0.35 at the root to 1 at the tip, dimmed by up
  to luminance_random; five antialiased segments per blade, combined by max; it tiles and is
  seeded. The package, the output name, every parameter identifier and every default are
  [uncertain]; the look is matched in kind only.
outputs:
  - {name: output, type: gray, doc: "The blades"}
params:
  - {name: Tiling, type: int, default: 1, min: 1, max: 8, hard_min: 1, hard_max: 16,
     doc: "Number of repeats of the blade layout along each side"}
  - {name: density, type: float, default: 0.6, min: 0, max: 1,
     doc: "Share of the blade slots holding a blade"}
  - {name: blade_length, type: float, default: 0.25, min: 0, max: 1,
     doc: "Blade length as a fraction of one repeat"}
  - {name: blade_length_random, type: float, default: 0.5, min: 0, max: 1,
     doc: "Random shortening of each blade (fraction)"}
  - {name: blade_width, type: float, default: 0.35, min: 0, max: 2,
     doc: "Blade width at the root, in lattice cells (1/12 of a repeat)"}
  - {name: angle, type: float, default: 0.25, min: 0, max: 1,
     doc: "Main blade direction in turns, counter-clockwise from the right (0.25: up)"}
  - {name: angle_random, type: float, default: 0.3, min: 0, max: 1,
     doc: "Random deviation of each blade's direction, up to this many quarter turns"}
  - {name: curvature, type: float, default: 0.4, min: 0, max: 1,
     doc: "Bending of the blades: each turns by up to this many quarter turns, either way"}
  - {name: luminance_random, type: float, default: 0.5, min: 0, max: 1,
     doc: "Random dimming of each blade (fraction)"}
