name: stripes
kind: library
package: sbs://stripes.sbs
graph: stripes
label: Stripes
category: pattern
doc: Parallel stripes with adjustable count, width, edge softness and an integer shift that slants them.
note: >-
  The formula is ours, written from the documented behaviour and corpus usage: the phase
  Stripes x u + Shift x v (both integers, so the pattern tiles; Shift = Stripes gives 45-degree
  diagonals) is cut into stripes covering Width of each period, aligned to the period start
  (edges) or centred (center); Softness ramps the stripe edges over that fraction of the half
  width (Width 1 with Softness 1 gives a triangle wave). Filtering antialiases hard edges over one
  pixel. The output keeps its legacy name Stripes.
outputs:
  - {name: Stripes, type: gray, doc: "The stripes"}
params:
  - {name: Stripes, type: int, default: 10, min: 1, max: 64, hard_min: 0, hard_max: 4096,
     doc: "Number of stripes across the image"}
  - {name: Width, type: float, default: 0.5, min: 0, max: 1, hard_min: 0, hard_max: 1,
     doc: "Fraction of each period covered by the white stripe"}
  - {name: Softness, type: float, default: 0, min: 0, max: 1, hard_min: 0, hard_max: 1,
     doc: "Softness of the stripe edges: 0 hard, 1 a ramp over the whole half width"}
  - {name: Shift, type: int, default: 10, min: -64, max: 64,
     doc: "Integer slant: the stripes move by this many periods from the top to the bottom"}
  - {name: Align, type: enum, enum: [edges, center], default: edges,
     doc: "Stripe position in its period: starting at the period edge, or centred"}
  - {name: Filtering, type: bool, default: true,
     doc: "Antialiases hard stripe edges over one pixel"}
versions:
  - id: pattern_package
    package: sbs://pattern_stripes.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
