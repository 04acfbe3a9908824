name: brick_1
kind: library
package: sbs://brick_1.sbs
graph: brick_1
label: Brick 1
category: pattern
doc: A simple running-bond brick wall height map, 4 x 8 bricks with black mortar and a linear bevel.
note: >-
  The evaluation is ours (the legacy graph is not public): 4 columns x 8 rows of bricks per
  repetition, odd rows moved by half a brick; Gap removes that fraction of a brick's half height
  as mortar on every side, Bevel ramps each brick from 0 at its edge to 1 over that fraction of
  its half height (the outer edge antialiased). All bricks are equal. The layout, the parameter
  identifiers and defaults and the output name Bricks (that of brick_3 in the corpus) are
  [uncertain].
outputs:
  - {name: Bricks, type: gray, doc: "The bricks (height-like, mortar black)"}
params:
  - {name: Tiling, type: int, default: 1, min: 1, max: 16, hard_min: 1, hard_max: 64,
     doc: "Repetitions of the 4 x 8 brick layout along each side"}
  - {name: Bevel, type: float, default: 0.15, min: 0, max: 1,
     doc: "Width of the bevel as a fraction of the brick half height"}
  - {name: Gap, type: float, default: 0.1, min: 0, max: 1,
     doc: "Width of the mortar as a fraction of the brick half height"}
versions:
  - id: legacy_package
    package: sbs://brick_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    outputs: {Brick: Bricks}
    params:
      Interstice_Width: Gap
      Edge_Smoothness: Bevel
  - id: pattern_package
    package: sbs://pattern_brick_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    outputs: {output: Bricks}
    params:
      scale: Tiling
      interstice_width: Gap
      edge_smoothness: Bevel
