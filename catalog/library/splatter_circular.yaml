name: splatter_circular
kind: library
package: sbs://pattern_splatter_circular.sbs
graph: splatter_circular
label: Splatter Circular
category: pattern
doc: Patterns placed on concentric rings (or spirals) around the centre, with random radius, angle, scale, rotation and luminance.
note: >-
  The evaluation is ours (Substance's FX-map is not public); it implements the documented
  parameters. Ring r (0 outermost) of ring_amount has radius radius x (1 - ring_radius_mutliplier
  x r / ring_amount) and pattern_amount patterns (fewer under pattern_amount_random, at least
  pattern_amount_random_min); pattern k of n sits at angle ring_rotation + r x
  ring_rotation_offset + ring random + spread x k / n (+ angle_random jitter) turns, radius times
  (1 - spiral_factor + spiral_factor x k / n) and (1 - radius_random x rand), around
  (0.5, 0.5) + global_offset. Pattern x runs along the ring, y toward the centre
  (center_orientation), or all keep pattern_rotation (turns) plus its random part; the pivot
  is the placed point; position_offset_direction moves a pattern along its own y axis (UV).
  Sizes are pattern_size (UV), or when connected the gap to the next pattern x
  pattern_size_connected.x and radius x pattern_size_connected.y, times size randomness,
  pattern_scale, (1 - pattern_scale_random x rand) and the by-number factors 1 - s x (1 - t) with
  t = (k + 1) / n or (r + 1) / ring_amount (inverted: 1 - k / n). Luminance: pattern_color times
  1 - luminance_by_scale x (1 - scale factor) and the by-number factors, pulled toward a random
  value by luminance_random; stamps blend add / max / add_sub over the background, times
  global_opacity, clamped. The layout wraps (each stamp is seen at its nearest periodic copy), so
  the result tiles. The exact ring spacing, spiral, angle-random and offset scales are
  [uncertain]; non_square_expansion is not exposed. At most 4096 stamps (pattern_amount x
  ring_amount).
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
  - {name: Splatter_Circular, type: gray, doc: "The ring pattern"}
params:
  - {name: pattern_amount, type: int, default: 10, min: 1, max: 64, hard_min: 1, hard_max: 256,
     doc: "Number of patterns on each ring"}
  - {name: pattern_amount_random, type: float, default: 0, min: 0, max: 1,
     doc: "Randomly lowers the number of patterns of each ring (toward pattern_amount_random_min)"}
  - {name: pattern_amount_random_min, type: int, default: 1, min: 1, max: 10, hard_min: 1, hard_max: 256,
     doc: "Smallest number of patterns a ring keeps under pattern_amount_random"}
  - {name: ring_amount, type: int, default: 1, min: 1, max: 10, hard_min: 1, hard_max: 64,
     doc: "Number of concentric rings, evenly spaced inside the outer one"}
  - {name: pattern, type: enum, default: paraboloid,
     enum: [none, image, square, disc, paraboloid, bell, gaussian, thorn, pyramid, brick, gradation,
            waves, half_bell, ridged_bell, crescent, capsule, cone, gradation_offset],
     doc: "Pattern stamped at every position (image uses the pattern inputs)"}
  - {name: pattern_input_number, type: int, default: 1, min: 1, max: 6, hard_min: 1, hard_max: 6,
     doc: "Number of pattern inputs used with the image pattern"}
  - {name: pattern_input_distribution, type: enum, enum: [random, by_pattern, by_ring], default: random,
     doc: "How stamps pick among the pattern inputs: at random, cycling by pattern number or by ring"}
  - {name: image_input_filtering, type: enum, enum: [bilinear_mipmap, bilinear, nearest],
     default: bilinear_mipmap, doc: "Sampling of the pattern inputs: trilinear in a mip pyramid (no aliasing of small stamps), bilinear or nearest"}
  - {name: pattern_specific, type: float, default: 0, min: 0, max: 1,
     doc: "Pattern-specific variation: bevel width of brick, ring count of waves, ..."}
  - {name: pattern_symmetry_random, type: float, default: 0, min: 0, max: 1,
     doc: "Probability that a stamp is mirrored"}
  - {name: pattern_symmetry_random_mode, type: enum, enum: [both, horizontal, vertical], default: both,
     doc: "Which mirrors the random symmetry may apply"}
  - {name: radius, type: float, default: 0.25, min: 0, max: 1,
     doc: "Radius of the outer ring (UV) around the centre"}
  - {name: radius_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random reduction of each pattern's radius (fraction)"}
  - {name: ring_radius_mutliplier, type: float, default: 1, min: 0, max: 1,
     doc: "Spacing of the inner rings: ring r sits at radius x (1 - this x r / ring_amount)"}
  - {name: angle_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random angular move of each pattern along its ring, up to plus or minus half this many turns"}
  - {name: spiral_factor, type: float, default: 0, min: 0, max: 1,
     doc: "Turns rings into spirals: the radius grows along the ring from (1 - this) x radius"}
  - {name: spread, type: float, default: 1, min: 0, max: 2,
     doc: "Turns covered by a ring (1: a full circle, 0.5: a half circle)"}
  - {name: position_offset_direction, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every pattern along its own direction (UV), outward when facing the centre"}
  - {name: global_offset, type: float2, default: [0, 0], min: -1, max: 1,
     doc: "Moves the whole layout (UV); wraps around"}
  - {name: connect_patterns, type: bool, default: false,
     doc: "Sizes patterns from the ring: length to touch their neighbours, width relative to the radius"}
  - {name: pattern_size_connected, type: float2, default: [1, 0.1], min: 0, max: 1,
     doc: "Connected sizes: length as a fraction of the gap to the next pattern, width as a fraction of the radius"}
  - {name: pattern_size, type: float2, default: [0.1, 0.1], min: 0, max: 1,
     doc: "Pattern size in UV (along the ring, toward the centre) when not connected"}
  - {name: pattern_size_random, type: float2, default: [0, 0], min: 0, max: 1,
     doc: "Random reduction of each pattern's length and width (fraction)"}
  - {name: pattern_scale, type: float, default: 1, min: 0, max: 2,
     doc: "Uniform scale of every pattern"}
  - {name: pattern_scale_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random reduction of each pattern's scale (fraction)"}
  - {name: pattern_scale_by_pattern_number, type: float, default: 0, min: 0, max: 1,
     doc: "Scale grows along each ring: 1 - this x (1 - (k + 1) / count)"}
  - {name: pattern_scale_by_pattern_number_invert, type: bool, default: false,
     doc: "Scale by pattern number shrinks along the ring instead"}
  - {name: pattern_scale_by_ring_number, type: float, default: 0, min: 0, max: 1,
     doc: "Scale changes from ring to ring: 1 - this x (1 - (r + 1) / ring_amount), ring 0 outermost"}
  - {name: pattern_scale_by_ring_number_invert, type: bool, default: false,
     doc: "Scale by ring number runs the other way"}
  - {name: pattern_rotation, type: float, default: 0, min: 0, max: 1,
     doc: "Rotation of every pattern, in turns"}
  - {name: pattern_rotation_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random rotation of each pattern, up to plus or minus this many turns"}
  - {name: pattern_rotation_pivot, type: enum, enum: [center, min_x, max_x, min_y, max_y], default: center,
     doc: "Point of the pattern placed on the ring and turned around"}
  - {name: center_orientation, type: bool, default: true,
     doc: "Turns every pattern to face the centre (off: all keep the same orientation)"}
  - {name: ring_rotation, type: float, default: 0, min: 0, max: 1,
     doc: "Rotation of every ring around the centre, in turns"}
  - {name: ring_rotation_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random rotation of each ring, up to plus or minus this many turns"}
  - {name: ring_rotation_offset, type: float, default: 0, min: 0, max: 1,
     doc: "Extra rotation of ring r by r times this many turns"}
  - {name: pattern_color, type: float, default: 1, min: 0, max: 1,
     doc: "Luminance multiplied with every pattern"}
  - {name: luminance_random, type: float, default: 0, min: 0, max: 1,
     doc: "Pulls each pattern's luminance toward a random value (1: fully random)"}
  - {name: luminance_by_scale, type: float, default: 0, min: 0, max: 1,
     doc: "Luminance follows each pattern's scale factor (smaller patterns darker)"}
  - {name: luminance_by_pattern_number, type: float, default: 0, min: 0, max: 1,
     doc: "Luminance grows along each ring: 1 - this x (1 - (k + 1) / count)"}
  - {name: luminance_by_pattern_number_invert, type: bool, default: false,
     doc: "Luminance by pattern number fades the other way"}
  - {name: luminance_by_ring_number, type: float, default: 0, min: 0, max: 1,
     doc: "Luminance changes from ring to ring: 1 - this x (1 - (r + 1) / ring_amount)"}
  - {name: luminance_by_ring_number_invert, type: bool, default: false,
     doc: "Luminance by ring number runs the other way"}
  - {name: random_mask, type: float, default: 0, min: 0, max: 1,
     doc: "Fraction of patterns hidden at random"}
  - {name: background_color, type: float, default: 0, min: 0, max: 1,
     doc: "Background luminance when no background input is connected"}
  - {name: blending_mode, type: enum, enum: [add, max, add_sub], enum_values: [0, 2, 3], default: max,
     doc: "How overlapping patterns combine: add, max, or signed add around the background (add_sub)"}
  - {name: global_opacity, type: float, default: 1, min: 0, max: 1,
     doc: "Opacity of every pattern"}
versions:
  - id: legacy_package
    package: sbs://splatter_circular.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs); code index file 77910735847 (test matrix listing legacy Splatter Circular parameter ids)
    inputs: {Source: pattern_input_1}
    params:
      Number: pattern_amount
      Radius: radius
      Radius_Random: radius_random
      Pattern: pattern
      Pattern_Specific: pattern_specific
      PatternSize: pattern_size
      PatternSize_Random: {to: pattern_size_random, splat: true}
      Rotation: pattern_rotation
      Rotation_Random: pattern_rotation_random
      CenterOrientation: center_orientation
      RandomMask: random_mask
      Luminance_Random: luminance_random
      BlendingMode: {to: blending_mode, enum: {0: add, 1: max}}
      Position_Random:
        type: float
        default: 0
        ignored: "random move of each pattern; no equivalent in the current ring layout"
