name: tile_sampler_color
kind: library
package: sbs://tile_sampler.sbs
graph: tile_sampler_color
label: Tile Sampler Color
category: pattern
doc: A grid of X x Y patterns or colour images, tinted per tile and alpha-blended, whose scale, position, rotation, colour, visibility and choice can each be driven by a map.
note: >-
  Same layout, maps and random draws as tile_sampler (see its note). Colour: color pulled toward a
  random colour by color_random (per channel), times lerp(1, P, multiplier) where P is the colour
  map, the random scale, row, column, number, the tile centre (u, v, 0) or the centre and the
  bounding-sphere radius (u, v, r); color_parametrization_affect applies it to RGB and alpha, RGB
  only or alpha only. A tile's coverage is the pattern profile (or the pattern input's alpha)
  times its colour alpha, its colour the tile colour (times the input's RGB). alpha_blend
  composites the tiles over the background in rendering order (reverse_rendering_order matters);
  add_sub adds coverage x (2 colour - 1) to the RGB and the coverage to the alpha, clamped. The
  graph identifier, the package, the identifiers color_parametrization_affect and the two extra
  parametrisation modes and the defaults of color and blending_mode are [uncertain] (no corpus
  instance; taken from Adobe's parameter list).
inputs:
  - {name: background_input, type: color, doc: "Optional background image (replaces background_color)"}
  - {name: scale_map_input, type: gray, doc: "Per-tile scale, read at each tile centre"}
  - {name: displacement_map_input, type: gray, doc: "Per-tile displacement amount, read at each tile centre"}
  - {name: rotation_map_input, type: gray, doc: "Per-tile rotation, read at each tile centre"}
  - {name: vector_map_input, type: color, doc: "Vector map (red/green around 0.5): non-uniform scale, rotation, displacement"}
  - {name: color_map_input, type: color, doc: "Per-tile colour (color parametrization input)"}
  - {name: mask_map_input, type: gray, doc: "Hides tiles where it is below the threshold"}
  - {name: pattern_distribution_map_input, type: gray, doc: "Chooses the pattern input per tile (distribution map)"}
  - {name: pattern_input, type: color, doc: "Pattern image 1 (pattern = image), its alpha is the coverage"}
  - {name: pattern_input_2, type: color, doc: "Pattern image 2"}
  - {name: pattern_input_3, type: color, doc: "Pattern image 3"}
  - {name: pattern_input_4, type: color, doc: "Pattern image 4"}
  - {name: pattern_input_5, type: color, doc: "Pattern image 5"}
  - {name: pattern_input_6, type: color, doc: "Pattern image 6"}
outputs:
  - {name: output, type: color, doc: "The tiled pattern"}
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
  - {name: blending_mode, type: enum, enum: [add_sub, alpha_blend], default: alpha_blend,
     doc: "How tiles combine: alpha compositing in rendering order, or signed addition (add_sub)"}
  - {name: color, type: float4, default: [1, 1, 1, 1], min: 0, max: 1, doc: "Colour of the tiles"}
  - {name: color_random, type: float, default: 0, min: 0, max: 1,
     doc: "Pulls each tile's colour toward a random colour (1: fully random)"}
  - {name: color_parametrization_mode, type: enum,
     enum: [input, scale, row, column, number, center_position, center_position_bsphere_size],
     default: input,
     doc: "What drives the colour variation: colour map, random scale, row, column, number, tile centre, or centre and size"}
  - {name: color_parametrization_multiplier, type: float, default: 0, min: 0, max: 1,
     doc: "Blends in the colour parametrisation"}
  - {name: color_parametrization_affect, type: enum, enum: [rgb_alpha, rgb, alpha], default: rgb_alpha,
     doc: "Whether the parametrisation changes the colour, the alpha or both"}
  - {name: background_color, type: float4, default: [0, 0, 0, 1], min: 0, max: 1,
     doc: "Background colour when no background input is connected"}
  - {name: reverse_rendering_order, type: bool, default: false,
     doc: "Draws the tiles from last to first (changes which tile covers which with alpha_blend)"}
