name: tile_generator
kind: library
package: sbs://pattern_tile_generator.sbs
graph: tile_generator
label: Tile Generator
category: pattern
doc: A grid of X x Y instances of a built-in pattern or input images, with offsets, random size, rotation, luminance and masks.
note: >-
  The evaluation is ours (Substance's FX-map is not public); it implements the documented
  parameters: tiles sit at cell centres of an X x Y grid; row r moves by r x position_offset
  cells (columns with vertical_offset) plus a random part seeded by offset_random_seed;
  position_random jitters each tile by up to that many cells per axis; sizes follow size_mode
  (interstice: the cell minus interstice x (1 - random x interstice_random); scale: pattern_size
  x cell; scale_square: pattern_size x the smaller cell side; absolute: UV; pixel: pixels),
  middle_size alternates even/odd columns and rows around 0.5, then scale x (1 - scale_random x
  rand, seeded by scale_random_seed) x (1 - pattern_size_random x rand). Rotation is in turns
  plus its random part, quarter turns globally, randomly (pattern_rotation_random is the
  probability) and on odd rows (quincunx flip); pattern_symmetry_random is the probability of a
  mirror. Luminance is pattern_color, times (index+1)/(X Y) by number or the random scale by
  scale, then lerped toward a random value by luminance_random. Masks hide odd checker cells, odd
  rows (horizontal), odd columns (vertical) or a random fraction; invert_mask swaps shown and
  hidden. Blending adds, takes the max, or adds (2 lum - 1) x pattern (add_sub) over
  background_color or the background input, times global_opacity, clamped to [0, 1]. Pattern
  image uses pattern_input_1..pattern_input_number (random or cycling), unconnected ones draw
  nothing. Since all three blends are order independent, reverse_rendering_order [not implemented]
  does not change the result here. Which of horizontal/vertical mask hides rows is [uncertain]; row-offset random
  and the FX-map pattern shapes are statistically, not pixel, equivalent. Legacy package
  tile_generator.sbs outputs TileGenerator.
  bilinear_mipmap samples a mip pyramid of each pattern input (2x2 box means, wrapping)
  trilinearly, at the level of the texels one output pixel spans in that stamp (from its size and
  rotation; level 0, plain bilinear, when a texel covers a pixel or more), as Tile Sampler does.
inputs:
  - {name: background, type: gray, doc: "Optional background image (replaces background_color)"}
  - {name: pattern_input_1, type: gray, doc: "Pattern image 1 (pattern = image)"}
  - {name: pattern_input_2, type: gray, doc: "Pattern image 2"}
  - {name: pattern_input_3, type: gray, doc: "Pattern image 3"}
  - {name: pattern_input_4, type: gray, doc: "Pattern image 4"}
  - {name: pattern_input_5, type: gray, doc: "Pattern image 5"}
  - {name: pattern_input_6, type: gray, doc: "Pattern image 6"}
outputs:
  - {name: output, type: gray, doc: "The tiled pattern", aliases: [TileGenerator]}
params:
  - {name: x_amount, type: int, default: 10, min: 1, max: 64, hard_min: 1, hard_max: 1024,
     doc: "Number of tiles along X"}
  - {name: y_amount, type: int, default: 10, min: 1, max: 64, hard_min: 1, hard_max: 1024,
     doc: "Number of tiles along Y"}
  - {name: pattern, type: enum, default: brick,
     enum: [none, image, square, disc, paraboloid, bell, gaussian, thorn, pyramid, brick, gradation,
            waves, half_bell, ridged_bell, crescent, capsule, cone, gradation_offset],
     doc: "Pattern stamped in every tile (image uses the pattern inputs)"}
  - {name: pattern_input_number, type: int, default: 1, min: 1, max: 6, hard_min: 1, hard_max: 6,
     doc: "Number of pattern inputs used with the image pattern"}
  - {name: pattern_input_distribution, type: enum, enum: [random, cycle], default: random,
     doc: "How tiles pick among the pattern inputs: at random or cycling in tile order"}
  - {name: pattern_specific, type: float2, default: [0.2, 0], min: 0, max: 1,
     doc: "Pattern-specific variation (x): bevel width of brick, ring count of waves, ..."}
  - {name: image_input_filtering, type: enum, enum: [bilinear_mipmap, bilinear, nearest],
     default: bilinear_mipmap, doc: "Sampling of the pattern inputs: trilinear in a mip pyramid (no aliasing of small stamps), bilinear or nearest"}
  - {name: pattern_rotation, type: enum, enum: [deg0, deg90, deg180, deg270], default: deg0,
     doc: "Quarter-turn rotation of every pattern"}
  - {name: pattern_rotation_random, type: float, default: 0, min: 0, max: 1,
     doc: "Probability that a tile gets an extra random quarter-turn rotation"}
  - {name: pattern_quincunx_flip, type: bool, default: false,
     doc: "Turns the patterns of every other row by half a turn"}
  - {name: pattern_symmetry_random, type: float, default: 0, min: 0, max: 1,
     doc: "Probability that a tile's pattern is mirrored"}
  - {name: pattern_symmetry_random_mode, type: enum, enum: [both, horizontal, vertical], default: both,
     doc: "Which mirrors the random symmetry may apply"}
  - {name: size_mode, type: enum, enum: [interstice, scale, scale_square, absolute, pixel],
     default: interstice, doc: "How the pattern size is given: gap to the cell, fraction of the cell, square fraction, UV or pixels"}
  - {name: middle_size, type: float2, default: [0.5, 0.5], min: 0, max: 1,
     doc: "Size balance of even versus odd columns (x) and rows (y); 0.5 makes them equal"}
  - {name: interstice, type: float4, default: [0, 0, 0, 0], min: 0, max: 1,
     doc: "Interstice mode: gap in X, its randomness, gap in Y, its randomness (fractions of the cell)"}
  - {name: pattern_size, type: float2, default: [1, 1], min: 0, max: 2,
     doc: "Scale modes: pattern size as a fraction of the cell"}
  - {name: pattern_size_absolute, type: float2, default: [0.1, 0.1], min: 0, max: 1,
     doc: "Absolute mode: pattern size in UV"}
  - {name: pattern_size_pixel, type: float2, default: [1, 1], min: 0, max: 256,
     doc: "Pixel mode: pattern size in pixels (depends on the resolution)"}
  - {name: pattern_size_random, type: float2, default: [0, 0], min: 0, max: 1,
     doc: "Random reduction of each tile's width and height (fraction)"}
  - {name: scale, type: float, default: 1, min: 0, max: 2,
     doc: "Global scale of every pattern"}
  - {name: scale_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random reduction of each tile's scale (fraction)"}
  - {name: scale_random_seed, type: int, default: 0, min: 0, max: 100,
     doc: "Seed of the random scale, independent of the other draws"}
  - {name: position_offset, type: float, default: 0, min: -1, max: 1,
     doc: "Row offset: row r moves by r times this many cells (columns with vertical_offset)"}
  - {name: position_offset_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random extra offset of each row, up to this many cells"}
  - {name: offset_random_seed, type: int, default: 0, min: 0, max: 100,
     doc: "Seed of the random row offsets"}
  - {name: vertical_offset, type: bool, default: false,
     doc: "Offsets columns instead of rows"}
  - {name: position_random, type: float2, default: [0, 0], min: 0, max: 1,
     doc: "Random jitter of each tile, up to this many cells per axis"}
  - {name: global_offset, type: float2, default: [0, 0], min: -1, max: 1,
     doc: "Moves the whole pattern (UV); wraps around"}
  - {name: rotation, type: float, default: 0, min: 0, max: 1,
     doc: "Free rotation of every pattern, in turns"}
  - {name: rotation_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random rotation of each tile, up to plus or minus this many turns"}
  - {name: pattern_color, type: float, default: 1, min: 0, max: 1,
     doc: "Luminance of the patterns"}
  - {name: luminance_random, type: float, default: 0, min: 0, max: 1,
     doc: "Pulls each tile's luminance toward a random value (1: fully random)"}
  - {name: luminance_by_number, type: bool, default: false,
     doc: "Luminance grows with the tile number (row-major order)"}
  - {name: luminance_by_scale, type: bool, default: false,
     doc: "Luminance follows each tile's random scale"}
  - {name: checker_mask, type: bool, default: false,
     doc: "Hides every other tile in a checker arrangement"}
  - {name: horizontal_mask, type: bool, default: false,
     doc: "Hides every other row"}
  - {name: vertical_mask, type: bool, default: false,
     doc: "Hides every other column"}
  - {name: random_mask, type: float, default: 0, min: 0, max: 1,
     doc: "Fraction of tiles hidden at random"}
  - {name: invert_mask, type: bool, default: false,
     doc: "Swaps the hidden and shown tiles of the active masks"}
  - {name: blending_mode, type: enum, enum: [add, max, add_sub], enum_values: [0, 2, 3], default: add,
     doc: "How overlapping tiles combine: add, max, or signed add around the background (add_sub)"}
  - {name: background_color, type: float, default: 0, min: 0, max: 1,
     doc: "Background luminance when no background input is connected"}
  - {name: global_opacity, type: float, default: 1, min: 0, max: 1,
     doc: "Opacity of every tile"}
  - {name: reverse_rendering_order, type: bool, default: false,
     doc: "Draws the tiles in reverse order (no effect with the order-independent blends implemented here)"}
versions:
  - id: legacy_package
    package: sbs://tile_generator.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 74228437144 (reimplementation of the legacy Tile Generator: ids, ranges, defaults);
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs); code index file 72987162931 (MCP guide: tile_generator Nb_X, Pattern_Type 1 image, 2
      square, 9 brick)
    outputs: {TileGenerator: output}
    inputs: {Source: pattern_input_1}
    params:
      Nb_X: x_amount
      Nb_Y: y_amount
      Pattern_Type: pattern
      Pattern_Specific: pattern_specific
      Middle_Size: middle_size
      Interstice: interstice
      Scale: scale
      ScaleVariation: scale_random
      ScaleVariation_Seed: scale_random_seed
      LuminanceByScaleVariation: luminance_by_scale
      LuminanceByNumber: luminance_by_number
      Offset: position_offset
      Offset_Random: position_offset_random
      Offset_Random_Seed: offset_random_seed
      Vertical_Offset: vertical_offset
      Global_Offset: global_offset
      Position_Random: position_random
      Free_Rotation: {to: rotation, scale: 0.0027777778}
      Free_Rotation_Random: {to: rotation_random, scale: 0.0027777778}
      Fixed_Rotation: {to: pattern_rotation, enum: {0: deg0, 1: deg90, 2: deg180, 3: deg270}}
      Fixed_Rotation_Random: pattern_rotation_random
      QuincunxFlip: pattern_quincunx_flip
      CheckerMask: checker_mask
      HorizontalMask: horizontal_mask
      VerticalMask: vertical_mask
      RandomMask: random_mask
      InvertMask: invert_mask
      BackgroundColor: background_color
      GlobalOpacity: global_opacity
      Luminance_Variation-Contrast:
        type: float2
        default: [0, 0]
        ignored: >-
          x is the random luminance per tile (luminance_random), y a contrast with no equivalent; a float2
          lane cannot be mapped to a float
      BlendingMode: {to: blending_mode, enum: {0: add, 1: max, 2: add_sub}}
  - id: designer_ids
    package: sbs://pattern_tile_generator.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    params:
      scale_random_Seed: scale_random_seed
