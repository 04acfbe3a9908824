name: tile_random
kind: library
package: sbs://pattern_tile_random.sbs
graph: tile_random
label: Tile Random
category: pattern
doc: A grid of tiles with sliding rows whose cells split at random into smaller rectangles, one pattern each with random size, rotation and luminance.
note: >-
  The evaluation is ours (Substance's FX-map is not public); it implements the documented
  behaviour. Row r of an X x Y grid slides along X by r x offset plus offset_random x a random
  value; each cell then goes through split_multiplier split rounds in which its current
  rectangle halves with probability split_threshold (auto: across its longer side in UV, ties at
  random; auto_horizontal: into left and right halves; auto_vertical: top and bottom; random_hv:
  either), and the pixel follows the half it lies in. Every rectangle holds one pattern: the
  rectangle minus interstice (times the smallest possible rectangle, or a whole cell) times
  scale x (1 - scale_random x rand) x (1 - size_random x rand), moved by position_random,
  rotated (quarter turns, free rotation and its random part), mirrored, and clipped to its
  rectangle unless the constraints shrink it to fit. Luminance: pattern_color times the
  parametrisation factor 1 - intensity x (1 - area, width or height in cells), pulled toward a
  random value by pattern_color_random; added to or maxed with the background. Stamps never
  overlap, so Designer's add_sub / alpha blend choice reduces to add or max here. Only
  pattern_color_random appears in the corpus instance; every other identifier, default and enum
  is [uncertain], taken from the documented parameter labels (Tile Sampler's background_input and
  pattern_input slot names).
  bilinear_mipmap samples a mip pyramid of the pattern input (2x2 box means, wrapping)
  trilinearly, at the level of the texels one output pixel spans in that stamp (from its size and
  rotation; level 0, plain bilinear, when a texel covers a pixel or more), as Tile Sampler does.
inputs:
  - {name: background_input, type: gray, doc: "Optional background image (replaces background_color)"}
  - {name: pattern_input, type: gray, doc: "Pattern image (pattern = image)"}
outputs:
  - {name: output, type: gray, doc: "The tile pattern"}
params:
  - {name: x_amount, type: int, default: 10, min: 1, max: 64, hard_min: 1, hard_max: 1024,
     doc: "Number of cells along X"}
  - {name: y_amount, type: int, default: 10, min: 1, max: 64, hard_min: 1, hard_max: 1024,
     doc: "Number of cells (rows) along Y"}
  - {name: pattern, type: enum, default: brick,
     enum: [none, image, square, disc, paraboloid, bell, gaussian, thorn, pyramid, brick, gradation,
            waves, half_bell, ridged_bell, crescent, capsule, cone, gradation_offset],
     doc: "Pattern stamped in every rectangle (image uses the pattern input)"}
  - {name: image_input_filtering, type: enum, enum: [bilinear_mipmap, bilinear, nearest],
     default: bilinear_mipmap, doc: "Sampling of the pattern input: trilinear in a mip pyramid (no aliasing of small stamps), bilinear or nearest"}
  - {name: pattern_specific, type: float, default: 0.2, min: 0, max: 1,
     doc: "Pattern-specific variation: bevel width of brick, ring count of waves, ..."}
  - {name: pattern_specific_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random reduction of each rectangle's pattern-specific value (fraction)"}
  - {name: pattern_rotation, type: enum, enum: [deg0, deg90, deg180, deg270, random_horizontal, random_vertical],
     default: deg0, doc: "Quarter-turn rotation; random horizontal picks 0 or 180 degrees per rectangle, random vertical 90 or 270"}
  - {name: pattern_symmetry_random, type: float, default: 0, min: 0, max: 1,
     doc: "Probability that a rectangle's pattern is mirrored"}
  - {name: pattern_symmetry_random_mode, type: enum, enum: [both, horizontal, vertical], default: both,
     doc: "Which mirrors the random symmetry may apply"}
  - {name: split_mode, type: enum, enum: [none, auto, auto_horizontal, auto_vertical, random_hv], default: auto,
     doc: "How rectangles split: not at all, across their longer side, always into left/right or top/bottom halves, or at random"}
  - {name: split_threshold, type: float, default: 0.5, min: 0, max: 1,
     doc: "Probability that a rectangle splits at each split round"}
  - {name: split_multiplier, type: int, default: 2, min: 0, max: 10, hard_min: 0, hard_max: 10,
     doc: "Number of split rounds (the smallest rectangle is 1 / 2^this of a cell)"}
  - {name: size_random, type: float2, default: [0, 0], min: 0, max: 1,
     doc: "Random reduction of each pattern's width and height (fraction)"}
  - {name: interstice_mode, type: enum, enum: [relative_to_smallest, relative_to_largest], default: relative_to_smallest,
     doc: "Whether the gap is a fraction of the smallest possible rectangle or of a whole cell"}
  - {name: interstice, type: float, default: 0, min: 0, max: 1,
     doc: "Gap between neighbouring patterns"}
  - {name: scale, type: float, default: 1, min: 0, max: 1,
     doc: "Scale of every pattern in its rectangle"}
  - {name: scale_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random reduction of each pattern's scale (fraction)"}
  - {name: rotation, type: float, default: 0, min: 0, max: 1,
     doc: "Free rotation of every pattern, in turns"}
  - {name: rotation_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random rotation of each pattern, up to plus or minus this many turns"}
  - {name: rotation_constraint, type: bool, default: false,
     doc: "Shrinks rotated patterns so they stay inside their rectangle (else they are clipped)"}
  - {name: offset, type: float, default: 0, min: 0, max: 1,
     doc: "Row r slides along X by r times this many cells"}
  - {name: offset_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random extra slide of each row, up to plus or minus this many cells"}
  - {name: position_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random move of each pattern, up to this fraction of half its rectangle per axis"}
  - {name: position_random_constraint, type: bool, default: false,
     doc: "Shrinks moved patterns so they stay inside their rectangle (else they are clipped)"}
  - {name: pattern_color, type: float, default: 1, min: 0, max: 1,
     doc: "Luminance of the patterns"}
  - {name: pattern_color_random, type: float, default: 0, min: 0, max: 1,
     doc: "Pulls each rectangle's luminance toward a random value (1: fully random)"}
  - {name: color_parametrization, type: enum, enum: [none, area, size_x, size_y], default: none,
     doc: "Makes the luminance follow the rectangle's area, width or height (in cells)"}
  - {name: color_parametrization_intensity, type: float, default: 1, min: 0, max: 1,
     doc: "Strength of the parametrisation: factor 1 - this x (1 - area or size)"}
  - {name: background_color, type: float, default: 0, min: 0, max: 1,
     doc: "Background luminance when no background input is connected"}
  - {name: blending_mode, type: enum, enum: [add, max], default: add,
     doc: "How patterns combine with the background: add or max"}
  - {name: mask_random, type: float, default: 0, min: 0, max: 1,
     doc: "Fraction of rectangles hidden at random"}
  - {name: mask_invert, type: bool, default: false,
     doc: "Swaps the hidden and shown rectangles of the random mask"}
versions:
  - id: legacy_package
    package: sbs://tile_random.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
  - id: designer_ids
    package: sbs://pattern_tile_random.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids); code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs)
    params:
      interstice_amount: interstice
      shape_scale: scale
      shape_scale_random: scale_random
      shape_rotation: rotation
      shape_rotation_random: rotation_random
      shape_rotation_constraint: rotation_constraint
      position_offset: offset
      position_offset_random: offset_random
      position_random_constraints: position_random_constraint
      pattern_color_parametrisation: color_parametrization
      pattern_color_parametrisation_intensity: color_parametrization_intensity
