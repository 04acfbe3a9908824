name: polygon_2
kind: library
package: sbs://pattern_polygon_2.sbs
graph: polygon_2
label: Polygon 2
category: pattern
doc: A regular polygon with straight, bulging or hollow sides, filled white or with a ramp from its rim, tiled.
note: >-
  The construction is ours, written from the documented behaviour: a regular polygon of Sides
  sides (a vertex at the top) with circumradius Scale x half a tile; Curve bends every side
  towards the circumcircle (1: a disc) or inward (-1: the side's middle sinks by the
  circumradius minus the apothem), by blending the polygon's radius at each angle with the
  circle's; Gradient 0 fills white (antialiased rim), otherwise the value ramps from 0 at the rim
  to 1 at Gradient x the local radius inside. Tiling repeats it, shifted by half a tile when even
  so a shape sits at the centre. Sides, Scale, Tiling, Curve and Gradient are corpus identifiers;
  the defaults and the exact curve and gradient shapes are [uncertain].
outputs:
  - {name: output, type: gray, doc: "The polygon"}
params:
  - {name: Sides, type: int, default: 6, min: 3, max: 32, hard_min: 3, hard_max: 256,
     doc: "Number of sides"}
  - {name: Scale, type: float, default: 1, min: 0, max: 2,
     doc: "Size: the circumradius relative to half a tile"}
  - {name: Tiling, type: int, default: 1, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of repetitions along each side"}
  - {name: Curve, type: float, default: 0, min: -1, max: 1, hard_min: -1, hard_max: 1,
     doc: "Bends the sides: positive bulges them into a disc, negative hollows them into a star"}
  - {name: Gradient, type: float, default: 0, min: 0, max: 1,
     doc: "Width of a ramp from the rim inward (fraction of the radius); 0 is a flat fill"}
versions:
  - id: legacy_package
    package: sbs://polygon_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Polygon_2: output}
