name: brick_2
kind: library
package: sbs://brick_2.sbs
graph: brick_2
label: Brick 2
category: pattern
doc: A running-bond brick wall height map whose bricks have random brightness, 4 x 8 bricks with a bevel.
note: >-
  The evaluation is ours: the layout of brick_1 (4 x 8 bricks per repetition, half-brick row
  offset, Gap mortar, linear Bevel), each brick darkened by Lum_Var x a random draw per brick,
  seeded by the node seed and Lum_seed. The parameter identifiers other than Lum_seed (seen on
  brick_3 in the corpus), the defaults and the output name are [uncertain].
outputs:
  - {name: Bricks, type: gray, doc: "The bricks (height-like, mortar black)"}
params:
  - {name: Tiling, type: int, default: 1, min: 1, max: 16, hard_min: 1, hard_max: 64,
     doc: "Repetitions of the 4 x 8 brick layout along each side"}
  - {name: Bevel, type: float, default: 0.15, min: 0, max: 1,
     doc: "Width of the bevel as a fraction of the brick half height"}
  - {name: Gap, type: float, default: 0.1, min: 0, max: 1,
     doc: "Width of the mortar as a fraction of the brick half height"}
  - {name: Lum_Var, type: float, default: 0.5, min: 0, max: 1,
     doc: "How much each brick is darkened at random (0: all bricks white)"}
  - {name: Lum_seed, type: int, default: 0, min: 0, max: 1000,
     doc: "Seed of the random brick brightness, on top of the node seed"}
versions:
  - id: legacy_package
    package: sbs://brick_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    outputs: {Brick_2: Bricks}
    params:
      Interstice_Width: Gap
      Edge_Smoothness: Bevel
  - id: pattern_package
    package: sbs://pattern_brick_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    outputs: {output: Bricks}
    params:
      scale: Tiling
      interstice_width: Gap
      edge_smoothness: Bevel
