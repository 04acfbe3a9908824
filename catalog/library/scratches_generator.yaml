name: scratches_generator
kind: library
package: sbs://pattern_scratches_generator.sbs
graph: scratches_generator
label: Scratches Generator
category: pattern
doc: Random thin scratches on black with controllable number, length, width, direction, distortion, position spread, luminance and fade.
note: >-
  The evaluation is ours on Adobe's documented parameter list (Substance's FX-map graph is not
  public): spline_number scratches, each centred at a random point (pulled towards the canvas
  centre as spline_position_random falls), turned by spline_rotation turns plus up to +-half
  spline_rotation_random turn, spline_scale of the image long (shortened by up to
  spline_scale_random), bent sideways by two sines of amplitude 0.15 length x spline_distortion
  (lowered by up to spline_distortion_random) with 0.25 + 2 x spline_distortion_frequency waves,
  cut into max_segments_per_spline straight pieces, spline_width x 1/250 of the image wide (or
  pixels when spline_width_in_pixel), thinned by up to spline_width_random, dimmed by up to
  luminance_random, faded over fade_length at the start and/or end; antialiased, combined by
  max, tiling. The package and graph name and spline_number, spline_scale, spline_width,
  spline_width_in_pixel, spline_rotation_random, spline_scale_random and
  spline_distortion_random come from public graph scripts; the other identifiers, every
  default, the width unit, the output name and the distortion shape are [uncertain]. The node
  has no documented inputs; Non Square Expansion is not implemented.
outputs:
  - {name: output, type: gray, doc: "The scratches"}
params:
  - {name: spline_number, type: int, default: 64, min: 1, max: 512, hard_min: 1, hard_max: 512,
     doc: "Number of scratches (splines)"}
  - {name: max_segments_per_spline, type: int, default: 16, min: 2, max: 256, hard_min: 2,
     hard_max: 256, doc: "Straight pieces per scratch: more give smoother curves"}
  - {name: spline_rotation, type: float, default: 0, min: 0, max: 1,
     doc: "Direction of every scratch, in turns"}
  - {name: spline_rotation_random, type: float, default: 1, min: 0, max: 1,
     doc: "Random deviation of each scratch's direction (1: any direction)"}
  - {name: spline_scale, type: float, default: 0.3, min: 0, max: 1,
     doc: "Length of every scratch as a fraction of the image"}
  - {name: spline_scale_random, type: float, default: 0.5, min: 0, max: 1,
     doc: "Random shortening of each scratch (fraction)"}
  - {name: spline_distortion, type: float, default: 0.1, min: 0, max: 1,
     doc: "Sideways waviness of every scratch"}
  - {name: spline_distortion_random, type: float, default: 0.5, min: 0, max: 1,
     doc: "Random lowering of each scratch's waviness (fraction)"}
  - {name: spline_distortion_frequency, type: float, default: 0.5, min: 0, max: 1,
     doc: "Number of waves along a scratch: higher gives finer distortion"}
  - {name: spline_width, type: float, default: 1, min: 0, max: 2,
     doc: "Width of every scratch (1/250 of the image, or pixels when set in px)"}
  - {name: spline_width_random, type: float, default: 0.5, min: 0, max: 1,
     doc: "Random thinning of each scratch (fraction)"}
  - {name: spline_position_random, type: float, default: 1, min: 0, max: 1,
     doc: "Spread of the scratch positions: low values cluster them at the centre"}
  - {name: spline_width_in_pixel, type: bool, default: false,
     doc: "Reads spline_width in pixels of the output"}
  - {name: luminance_random, type: float, default: 0.5, min: 0, max: 1,
     doc: "Random dimming of each scratch (fraction)"}
  - {name: fade_mode, type: int, enum: [none, start, end, start_end], default: none,
     doc: "Which ends of every scratch fade out"}
  - {name: fade_length, type: float, default: 0.2, min: 0, max: 1,
     doc: "Fraction of the scratch length over which it fades"}
versions:
  - id: legacy_package
    package: sbs://scratches_generator.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
