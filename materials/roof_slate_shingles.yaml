# Slate shingle roof: staggered courses of split slates (a tile generator in brick bond with
# random size and tone), each slate thicker at its exposed lower edge (a repeated linear
# gradient), chipped, ragged edges (a warp of the slate mask) and a cleft, layered surface.
# Exposed parameters: `courses` (rows of slates), `chipping` (how ragged the slate edges are),
# `tone_variation` (colour difference between slates).
graph: roof_slate_shingles
params:
  courses: {type: int, default: 8, min: 3, max: 20, widget: slider, label: Courses}
  chipping: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Chipping}
  tone_variation: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: "Tone Variation"}
nodes:
- {id: slates, type: tile_generator, params: {x_amount: "=div(get_integer1('courses'), 2)", y_amount: "=get_integer1('courses')", pattern: square, interstice: [0.03, 0.01, 0, 0], scale_random: 0.03, position_offset: 0.5, luminance_random: 1}}
- {id: slate_cut, type: tile_generator, params: {x_amount: "=div(get_integer1('courses'), 2)", y_amount: "=get_integer1('courses')", pattern: square, interstice: [0.03, 0.01, 0, 0], scale_random: 0.03, position_offset: 0.5}}
- {id: slate_mask, type: levels, in: {input1: slate_cut}, params: {levelinhigh: [0.01, 0.01, 0.01, 0.01]}}
- {id: ragged, type: perlin_noise, params: {scale: 24}}
- {id: slate_ragged, type: warp, in: {input1: slate_mask, inputgradient: ragged}, params: {intensity: "=mul(get_float1('chipping'), 0.12)"}}
- {id: thickness, type: gradient_linear_1, params: {Tiling: "=get_integer1('courses')", rotation: deg180}}
- {id: cleft, type: directional_noise, params: {scale: 12, angle_random: 0.1}}
- {id: thickness_ramp, type: levels, in: {input1: thickness}, params: {leveloutlow: [0.35, 0.35, 0.35, 0.35]}}
- {id: slate_base, type: blend, in: {source: thickness_ramp, destination: slate_ragged}, params: {blendingmode: multiply}}
- {id: height_map, type: blend, in: {source: cleft, destination: slate_base, opacity: slate_ragged}, params: {blendingmode: add_sub, opacitymult: 0.08}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: tones, type: gradient, in: {input1: slates}, params: {gradientrgba: [[0, [0.15, 0.16, 0.19]], [0.5, [0.24, 0.25, 0.29]], [1, [0.3, 0.3, 0.32]]]}}
- {id: tone_flat, type: uniform, params: {outputcolor: [0.23, 0.24, 0.27, 1]}}
- {id: slate_tone, type: blend, in: {source: tones, destination: tone_flat}, params: {opacitymult: "=get_float1('tone_variation')"}}
- {id: cleft_shade, type: gradient, in: {input1: cleft}, params: {gradientrgba: [[0, 0.8], [1, 1.15]]}}
- {id: slate_color, type: blend, in: {source: cleft_shade, destination: slate_tone}, params: {blendingmode: multiply}}
- {id: gap_color, type: uniform, params: {outputcolor: [0.04, 0.04, 0.05, 1]}}
- {id: color_mix, type: blend, in: {source: slate_color, destination: gap_color, opacity: slate_ragged}}
- {id: rough_map, type: levels, in: {input1: cleft}, params: {leveloutlow: [0.55, 0.55, 0.55, 0.55], levelouthigh: [0.75, 0.75, 0.75, 0.75]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
