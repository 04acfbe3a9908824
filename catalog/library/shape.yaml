name: shape
kind: library
package: sbs://pattern_shape.sbs
graph: shape
label: Shape
category: pattern
doc: One analytic, antialiased pattern (square, disc, bell, pyramid, ...) centred in each of Tiling x Tiling tiles.
note: >-
  The evaluation is ours, written from the documented behaviour and the known construction: the
  pattern is evaluated on a grid rotated by Angle (turns, plus 1/8 turn when Rotation is set) and
  scaled by Size x Size_xy, then repeated Tiling x Tiling, shifted by half a tile when Tiling is
  even so a shape sits at the image centre. Profiles in pattern space [-1, 1]^2 follow the
  FX-map patterns (square, disc, paraboloid, bell (min(r^2,1)-1)^4, gaussian exp(-r^2/0.09),
  thorn, pyramid, brick with bevels of width Pattern_Specific, gradation, waves, cone,
  hemisphere sqrt(1-r^2)); half bell, ridged bell, crescent and capsule are our own readings of
  their names [uncertain]. Hard edges are antialiased over one pixel. Legacy package shape.sbs
  outputs Simple_Shape.
outputs:
  - {name: output, type: gray, doc: "The pattern", aliases: [Simple_Shape]}
params:
  - {name: Tiling, type: int, default: 1, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of repetitions of the shape along each axis"}
  - {name: Pattern, type: enum, default: square,
     enum: [none, square, disc, paraboloid, bell, gaussian, thorn, pyramid, brick, gradation, waves,
            half_bell, ridged_bell, crescent, capsule, cone, hemisphere],
     doc: "The pattern drawn in every tile"}
  - {name: Pattern_Specific, type: float, default: 0, min: 0, max: 1, hard_min: 0, hard_max: 1,
     doc: "Pattern-specific variation: bevel width of brick, darkening of gradation, ring count of waves, ..."}
  - {name: Size, type: float, default: 1, min: 0, max: 2,
     doc: "Size of the pattern relative to its tile (1 spans the tile)"}
  - {name: Size_xy, type: float2, default: [1, 1], min: 0, max: 2,
     doc: "Separate width and height multipliers of the pattern"}
  - {name: Angle, type: float, default: 0, min: 0, max: 1,
     doc: "Rotation of the pattern in turns"}
  - {name: Rotation, type: bool, default: false,
     doc: "Adds a 45-degree rotation"}
versions:
  - id: legacy_package
    package: sbs://shape.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      grondag/Hard-Science-Old@1217ff8e textures/procedural/stone.sbs (1.1.0.15151);
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs)
    outputs: {Simple_Shape: output}
