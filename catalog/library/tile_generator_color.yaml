name: tile_generator_color
kind: library
package: sbs://tile_generator_color.sbs
graph: tile_generator_color
label: Tile Generator Color
category: pattern
doc: A grid of X x Y colour instances of a built-in pattern or colour input images, with offsets, random size, rotation, per-tile colour and masks.
note: >-
  Same layout as tile_generator (the evaluation is ours and shares its code: cell-centred tiles,
  row offsets, jitter, size modes, middle size, scale, rotations, mirrors, masks; see that
  entry's note). Colour: each tile's colour is pattern_color, its RGB times the luminance by
  number / by scale factor, then each channel c is pulled toward its own uniform random value by
  pattern_color_random[c] (0: the plain colour, 1: fully random), so pattern_color_random
  [0.5, 0.5, 0.5, 0] varies hue and brightness and [0, 0, 0, 0.5] only the alpha. A stamp
  (pattern profile in every channel, or the sampled colour pattern input) times the tile colour
  and global_opacity is added to (add) or maxed with (max) background_color or the background
  input, per channel, clamped to [0, 1]. Designer's colour variant has no add_sub mode (the
  reference lists add and max only); both are order independent, so reverse_rendering_order
  [not implemented] changes nothing. The per-channel colour randomisation is [uncertain]. Legacy
  packages (pkg://tile_generator_color of tile_generator_color.sbs) used Nb_X, Nb_Y, Middle_Size
  and Pattern_Type, accepted as aliases; whether Pattern_Type indices match the current pattern
  enum is [uncertain]; their Source input is pattern_input_1.
  bilinear_mipmap samples a mip pyramid of each pattern input (2x2 box means, wrapping)
  trilinearly, at the level of the texels one output pixel spans in that stamp (from its size and
  rotation; level 0, plain bilinear, when a texel covers a pixel or more), as Tile Sampler does.
inputs:
  - {name: background, type: color, doc: "Optional background image (replaces background_color)"}
  - {name: pattern_input_1, type: color, doc: "Colour pattern image 1 (pattern = image)", aliases: [Source]}
  - {name: pattern_input_2, type: color, doc: "Colour pattern image 2"}
  - {name: pattern_input_3, type: color, doc: "Colour pattern image 3"}
  - {name: pattern_input_4, type: color, doc: "Colour pattern image 4"}
  - {name: pattern_input_5, type: color, doc: "Colour pattern image 5"}
  - {name: pattern_input_6, type: color, doc: "Colour pattern image 6"}
outputs:
  - {name: output, type: color, doc: "The tiled colour pattern", aliases: [TileGenerator_Color]}
params:
  - {name: x_amount, aliases: [Nb_X], type: int, default: 10, min: 1, max: 64, hard_min: 1, hard_max: 1024,
     doc: "Number of tiles along X"}
  - {name: y_amount, aliases: [Nb_Y], type: int, default: 10, min: 1, max: 64, hard_min: 1, hard_max: 1024,
     doc: "Number of tiles along Y"}
  - {name: pattern, aliases: [Pattern_Type], type: enum, default: brick,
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
  - {name: middle_size, aliases: [Middle_Size], type: float2, default: [0.5, 0.5], min: 0, max: 1,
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
  - {name: pattern_color, type: float4, default: [1, 1, 1, 1], min: 0, max: 1,
     doc: "Colour of the patterns (RGBA)"}
  - {name: pattern_color_random, type: float4, default: [0, 0, 0, 0], min: 0, max: 1,
     doc: "Per channel: pulls each tile's colour toward a random value (1: fully random)"}
  - {name: luminance_by_number, type: bool, default: false,
     doc: "RGB brightness grows with the tile number (row-major order)"}
  - {name: luminance_by_scale, type: bool, default: false,
     doc: "RGB brightness follows each tile's random scale"}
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
  - {name: blending_mode, type: enum, enum: [add, max], enum_values: [0, 2], default: add,
     doc: "How overlapping tiles combine, per channel: add or max"}
  - {name: background_color, type: float4, default: [0, 0, 0, 1], min: 0, max: 1,
     doc: "Background colour when no background input is connected"}
  - {name: global_opacity, type: float, default: 1, min: 0, max: 1,
     doc: "Opacity of every tile"}
  - {name: reverse_rendering_order, type: bool, default: false,
     doc: "Draws the tiles in reverse order (no effect with the order-independent blends implemented here)"}
versions:
  - id: legacy_nb
    package: sbs://tile_generator_color.sbs
    source: >-
      gbtunney/gbt-substance2023@5407c0e2 packages/sd-utilities/src/GBT_Hex_Tile_Generator.sbs (instance
      of the legacy graph; exposed copies of its parameters: ranges, defaults, dropdowns);
      grondag/Hard-Science-Old@1217ff8e textures/procedural/stone.sbs (1.1.0.15151); code index file
      74228437144 (reimplementation of the legacy Tile Generator: ids, ranges, defaults); code index file
      72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    outputs: {TileGenerator_Color: output}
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
      Color: pattern_color
      Color_Variation:
        type: float
        default: 0
        ignored: >-
          one colour variation amount; the current entry randomises per channel (pattern_color_random
          float4) with no known equivalence
      BlendingMode: {to: blending_mode, enum: {0: add, 1: max}}
  - id: pattern_package
    package: sbs://pattern_tile_generator.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    params:
      scale_random_Seed: scale_random_seed
