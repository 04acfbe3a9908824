name: brick_generator
kind: library
package: sbs://brick_generator.sbs
graph: brick_generator
label: Brick Generator
category: pattern
doc: Man-made brick layouts (running bond) with gaps, bevels and per-brick random height and slope.
note: >-
  The evaluation is ours, computed analytically per pixel as the node is known to be: Bricks
  (columns, rows) cells; row r moves by r x offset.x bricks plus a random part up to offset.y
  bricks. Gap removes that fraction of each brick's half extent as black mortar; Middle_Size
  shrinks odd versus even bricks and rows (0.5 even). Bevel (x, y, smoothness, roundness): bevel
  widths as fractions of the half extent (Keep_Ratio measures y in the same length as x), a
  smoothstep blend, and a blend from sharp (min) to round (euclidean) corners. Height (min, max,
  balance, variation): variation is the share of bricks whose height is drawn between min and
  max, balance skews the draw toward max; Slope (x, y, balance, variation) tilts a brick along x
  or y by up to Slope.x / Slope.y with the same kind of draw. Designer builds the bevel with
  directional blurs; ours is an analytic ramp, so shapes match in kind, not pixel for pixel. The
  balance/variation reading is [uncertain]. The output keeps its name Bricks_Generator.
outputs:
  - {name: Bricks_Generator, type: gray, doc: "The bricks (height-like, mortar black)"}
params:
  - {name: Bricks, type: int2, default: [4, 8], min: 1, max: 64,
     doc: "Number of bricks along X and of rows along Y"}
  - {name: Bevel, type: float4, default: [0.5, 0.5, 0, 0], min: 0, max: 1,
     doc: "Bevel width in x, in y, smoothness of the bevel, roundness of the corners"}
  - {name: Keep_Ratio, type: bool, default: true,
     doc: "Makes the y bevel as wide (in the image) as the x bevel"}
  - {name: Gap, type: float2, default: [0, 0], min: 0, max: 1,
     doc: "Mortar gap between bricks in x and y, as a fraction of the brick"}
  - {name: Middle_Size, type: float2, default: [0.5, 0.5], min: 0, max: 1,
     doc: "Size balance of alternating bricks (x) and rows (y); 0.5 makes them equal"}
  - {name: Height, type: float4, default: [1, 1, 0, 0], min: 0, max: 1,
     doc: "Brick height: minimum, maximum, balance (skew toward max), variation (share of bricks that vary)"}
  - {name: Slope, type: float4, default: [0, 0, 0, 0], min: 0, max: 1,
     doc: "Brick tilt: maximum along x, along y, balance, variation (share of tilted bricks)"}
  - {name: offset, type: float2, default: [0.5, 0], min: 0, max: 1,
     doc: "Row offset in bricks (x) and its random part (y)"}
versions:
  - id: designer_ids
    package: sbs://brick_generator.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids); code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs)
    params:
      Offset: offset
  - id: pattern_package
    package: sbs://pattern_brick_generator.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    params:
      Offset: offset
