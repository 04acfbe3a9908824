name: tile_sampler
kind: library
package: sbs://tile_sampler.sbs
graph: tile_sampler
label: Tile Sampler
category: pattern
doc: A grid of X x Y patterns or input images whose scale, position, rotation, luminance, visibility and choice can each be driven by a map as well as at random.
note: >-
  The evaluation is ours (Substance's FX-map is not public); it implements the documented
  parameters on the Tile Generator's model. Tiles sit at the cell centres of an X x Y grid;
  x_alt / y_alt shift every other row / column by offset cells, x_global / y_global row r (column
  c) by r x offset; position_random moves a tile by up to position_random / max(X, Y) in a random
  direction (library_nodes.md). Maps are read with nearest sampling at the tile's grid position:
  the scale map scales by lerp(1, map, multiplier), the vector map's red / green scale width /
  height the same way, move the tile by (2 rg - 1) x vector_map_displacement UV and turn it
  toward atan2 of that vector; the displacement map moves by map x intensity UV along
  displacement_angle turns; the rotation map adds map x multiplier turns; the mask map hides
  tiles whose value (inverted if asked) is not above the threshold, at the centre or at the
  centre and the four bounding-box corners; the distribution map picks the pattern input (index
  floor(map x number)). Size mode none uses the whole cell. Luminance is color pulled toward a
  random value by color_random, times lerp(1, t, color_parametrization_multiplier) with t the
  colour map (input), the tile's random scale, row / (Y - 1), column / (X - 1) or number /
  (XY - 1). Blending: max (over the background) or add_sub (adds (2 lum - 1) x pattern to the
  background), both times global_opacity and clamped; both are order independent, so
  reverse_rendering_order [not implemented] changes nothing here (the colour variant's alpha
  blend honours it). bilinear_mipmap samples a mip pyramid of each pattern input (2x2 box means,
  wrapping) trilinearly, at the level of the texels one output pixel spans in that tile (from its
  size and rotation; level 0, plain bilinear, when a texel covers a pixel or more). Units of the
  map displacements (UV), the size mode named none, the random-quarter-turn meaning of
  pattern_rotation_random and the parametrisation formulas are [uncertain]; the FX-map shapes
  are lib_common's pattern profiles.
  Tiles are rasterised per tile with copies one period away, so the result tiles.
inputs:
  - {name: background_input, type: gray, doc: "Optional background image (replaces background_color)"}
  - {name: scale_map_input, type: gray, doc: "Per-tile scale, read at each tile centre"}
  - {name: displacement_map_input, type: gray, doc: "Per-tile displacement amount, read at each tile centre"}
  - {name: rotation_map_input, type: gray, doc: "Per-tile rotation, read at each tile centre"}
  - {name: vector_map_input, type: color, doc: "Vector map (red/green around 0.5): non-uniform scale, rotation, displacement"}
  - {name: color_map_input, type: gray, doc: "Per-tile luminance (color parametrization input)"}
  - {name: mask_map_input, type: gray, doc: "Hides tiles where it is below the threshold"}
  - {name: pattern_distribution_map_input, type: gray, doc: "Chooses the pattern input per tile (distribution map)"}
  - {name: pattern_input, type: gray, doc: "Pattern image 1 (pattern = image)"}
  - {name: pattern_input_2, type: gray, doc: "Pattern image 2"}
  - {name: pattern_input_3, type: gray, doc: "Pattern image 3"}
  - {name: pattern_input_4, type: gray, doc: "Pattern image 4"}
  - {name: pattern_input_5, type: gray, doc: "Pattern image 5"}
  - {name: pattern_input_6, type: gray, doc: "Pattern image 6"}
outputs:
  - {name: output, type: gray, doc: "The tiled pattern"}
params:
  - {name: x_amount, type: int, default: 16, min: 1, max: 64, hard_min: 1, hard_max: 1024,
     doc: "Number of tiles along X"}
  - {name: y_amount, type: int, default: 16, min: 1, max: 64, hard_min: 1, hard_max: 1024,
     doc: "Number of tiles along Y"}
  - {name: pattern, type: enum, default: square,
     enum: [none, image, square, disc, paraboloid, bell, gaussian, thorn, pyramid, brick, gradation,
            waves, half_bell, ridged_bell, crescent, capsule, cone, gradation_offset],
     doc: "Pattern stamped in every tile (image uses the pattern inputs)"}
  - {name: pattern_input_number, type: int, default: 1, min: 1, max: 6, hard_min: 1, hard_max: 6,
     doc: "Number of pattern inputs the tiles choose from (image pattern)"}
  - {name: pattern_input_distribution, type: enum, enum: [random, cycle, map], default: random,
     doc: "How tiles pick a pattern input: at random, cycling in tile order, or from the pattern distribution map"}
  - {name: pattern_input_filtering, type: enum, enum: [bilinear_mipmap, bilinear, nearest],
     default: bilinear_mipmap, doc: "Sampling of the pattern inputs: trilinear in a mip pyramid (no aliasing of small tiles), bilinear or nearest"}
  - {name: pattern_specific, type: float, default: 0, min: 0, max: 1,
     doc: "Pattern-specific shape variation (bevel of brick, rings of waves, ...)"}
  - {name: pattern_specific_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random extra pattern-specific variation per tile"}
  - {name: pattern_rotation, type: enum, enum: [deg0, deg90, deg180, deg270], default: deg0,
     doc: "Quarter-turn rotation of every pattern"}
  - {name: pattern_rotation_random, type: float, default: 0, min: 0, max: 1,
     doc: "Probability that a tile gets an extra random quarter-turn rotation"}
  - {name: pattern_symmetry_random, type: float, default: 0, min: 0, max: 1,
     doc: "Probability that a tile's pattern is mirrored"}
  - {name: pattern_symmetry_random_mode, type: enum, enum: [both, horizontal, vertical], default: both,
     doc: "Which mirrors the random symmetry may apply"}
  - {name: size_mode, type: enum, enum: [none, scale, scale_square, absolute, pixel], default: scale,
     doc: "How size is read: the whole cell (none), a fraction of the cell, of its smaller side, UV or pixels"}
  - {name: size, type: float2, default: [1, 1], min: 0, max: 1,
     doc: "Scale modes: tile size as a fraction of the cell, per axis"}
  - {name: size_absolute, type: float2, default: [0.1, 0.1], min: 0, max: 1,
     doc: "Absolute mode: tile size in UV"}
  - {name: size_pixel, type: float2, default: [1, 1], min: 0, max: 256,
     doc: "Pixel mode: tile size in pixels (depends on the resolution)"}
  - {name: size_random, type: float2, default: [0, 0], min: 0, max: 1,
     doc: "Random reduction of each tile's width and height (fraction)"}
  - {name: scale, type: float, default: 0.8, min: 0, max: 10,
     doc: "Global scale of every tile"}
  - {name: scale_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random reduction of each tile's scale (fraction)"}
  - {name: scale_map_multiplier, type: float, default: 0, min: 0, max: 1,
     doc: "Blends in the scale map: each tile is scaled by the map at its centre"}
  - {name: scale_vector_map_multiplier, type: float, default: 0, min: 0, max: 1,
     doc: "Blends in the vector map as a non-uniform scale (red: width, green: height)"}
  - {name: scale_parametrization_affect, type: enum, enum: [both, x, y], default: both,
     doc: "Which axes the map scales affect"}
  - {name: position_random, type: float, default: 0, min: 0, max: 10,
     doc: "Random move of each tile in a random direction, up to this many cells of the larger count"}
  - {name: offset, type: float, default: 0, min: 0, max: 1,
     doc: "Shift of every other row or column (alt) or of each row or column by its index (global), in cells"}
  - {name: offset_type, type: enum, enum: [x_alt, y_alt, x_global, y_global], default: x_alt,
     doc: "Direction of the offset: every other row along X, every other column along Y, or progressive"}
  - {name: global_offset, type: float2, default: [0, 0], min: -1, max: 1,
     doc: "Moves every tile (UV); wraps around"}
  - {name: displacement_map_intensity, type: float, default: 0, min: 0, max: 1,
     doc: "Moves each tile by the displacement map at its centre times this, in UV"}
  - {name: displacement_angle, type: float, default: 0, min: 0, max: 1,
     doc: "Direction of the map displacement, in turns"}
  - {name: vector_map_displacement, type: float, default: 0, min: 0, max: 1,
     doc: "Moves each tile along the vector map (red/green around 0.5) times this, in UV"}
  - {name: rotation, type: float, default: 0, min: 0, max: 1,
     doc: "Free rotation of every tile, in turns"}
  - {name: rotation_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random rotation of each tile, up to plus or minus this many turns"}
  - {name: rotation_map_multiplier, type: float, default: 0, min: 0, max: 1,
     doc: "Adds the rotation map at each tile's centre times this, in turns"}
  - {name: rotation_vector_map_multiplier, type: float, default: 0, min: 0, max: 1,
     doc: "Turns each tile toward the direction of the vector map, blended by this"}
  - {name: mask_map_threshold, type: float, default: 0, min: 0, max: 1,
     doc: "Tiles are shown only where the mask map exceeds this"}
  - {name: mask_map_invert, type: bool, default: false, doc: "Inverts the mask map"}
  - {name: mask_map_sampling_technique, type: enum, enum: [center, bbox], default: center,
     doc: "Test the mask at the tile centre, or at its centre and bounding-box corners (the whole tile)"}
  - {name: mask_random, type: float, default: 0, min: 0, max: 1,
     doc: "Fraction of tiles hidden at random"}
  - {name: mask_invert, type: bool, default: false, doc: "Swaps the randomly hidden and shown tiles"}
  - {name: blending_mode, type: enum, enum: [add_sub, max], default: max,
     doc: "How tiles combine: the maximum, or signed addition around the background (add_sub)"}
  - {name: color, type: float, default: 1, min: 0, max: 1, doc: "Luminance of the tiles"}
  - {name: color_random, type: float, default: 0, min: 0, max: 1,
     doc: "Pulls each tile's luminance toward a random value (1: fully random)"}
  - {name: color_parametrization_mode, type: enum, enum: [input, scale, row, column, number], default: input,
     doc: "What drives the luminance variation: the colour map, the random scale, the row, the column or the tile number"}
  - {name: color_parametrization_multiplier, type: float, default: 0, min: 0, max: 1,
     doc: "Blends in the luminance parametrisation"}
  - {name: global_opacity, type: float, default: 1, min: 0, max: 1, doc: "Opacity of every tile"}
  - {name: background_color, type: float, default: 0, min: 0, max: 1,
     doc: "Background luminance when no background input is connected"}
  - {name: reverse_rendering_order, type: bool, default: false,
     doc: "Draws the tiles from last to first (no effect with the order-independent grayscale blends)"}
versions:
  - id: pattern_package
    package: sbs://pattern_tile_sampler.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
  - id: legacy_output
    package: sbs://tile_sampler.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Output: output}
