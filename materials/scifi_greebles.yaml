# Sci-fi greebles: a dense field of machined blocks, plates and vents at three scales (tile
# generators with random size, position and height, max-blended so smaller parts sit on larger
# ones), pipes running along one axis, gunmetal with painted blocks; fully metallic.
# Exposed parameters: `density` (blocks across at the finest scale), `height_variation` (how
# much the block heights differ), `paint` (share of painted blocks), `paint_color`.
graph: scifi_greebles
params:
  density: {type: int, default: 16, min: 4, max: 32, widget: slider, label: Density}
  height_variation: {type: float, default: 0.7, min: 0, max: 1, widget: slider, label: "Height Variation"}
  paint: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Paint}
  paint_color: {type: float4, default: [0.55, 0.12, 0.08, 1], widget: color, label: "Paint Color"}
nodes:
- {id: large_blocks, type: tile_generator, params: {x_amount: "=div(get_integer1('density'), 4)", y_amount: "=div(get_integer1('density'), 4)", pattern: square, size_mode: scale, pattern_size: [0.9, 0.7], scale_random: 0.3, position_random: [0.1, 0.1], pattern_color: 0.5, luminance_random: "=get_float1('height_variation')", blending_mode: max}}
- {id: medium_blocks, type: tile_generator, params: {x_amount: "=div(get_integer1('density'), 2)", y_amount: "=div(get_integer1('density'), 2)", pattern: square, pattern_rotation_random: 1, size_mode: scale, pattern_size: [0.6, 0.8], scale_random: 0.5, position_random: [0.2, 0.2], pattern_color: 0.7, luminance_random: "=get_float1('height_variation')", random_mask: 0.4, blending_mode: max}}
- {id: small_parts, type: tile_generator, params: {x_amount: "=get_integer1('density')", y_amount: "=get_integer1('density')", pattern: square, pattern_rotation_random: 1, size_mode: scale, pattern_size: [0.5, 0.3], scale_random: 0.5, position_random: [0.3, 0.3], luminance_random: "=get_float1('height_variation')", random_mask: 0.6, blending_mode: max}}
- {id: pipes, type: stripes, params: {Stripes: 24, Width: 0.3, Softness: 0.8, Shift: 0}}
- {id: pipe_rows, type: tile_generator, params: {x_amount: 6, y_amount: 1, pattern: square, size_mode: scale, pattern_size: [0.3, 1], random_mask: 0.5}}
- {id: pipe_mask, type: blend, in: {source: pipes, destination: pipe_rows}, params: {blendingmode: multiply}}
- {id: stack_1, type: blend, in: {source: medium_blocks, destination: large_blocks}, params: {blendingmode: max}}
- {id: stack_2, type: blend, in: {source: small_parts, destination: stack_1}, params: {blendingmode: max}}
- {id: stack_3, type: blend, in: {source: pipe_mask, destination: stack_2}, params: {blendingmode: max, opacitymult: 0.6}}
- {id: height_map, type: blur, in: {input1: stack_3}, params: {intensity: 0.4}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 6}}
- {id: occlusion, type: ambient_occlusion_2, in: {Source: height_map}}
- {id: block_ids, type: tile_generator, params: {x_amount: "=div(get_integer1('density'), 2)", y_amount: "=div(get_integer1('density'), 2)", pattern: square, luminance_random: 1}}
- {id: paint_mask, type: levels, in: {input1: block_ids}, params: {levelinlow: "=sub(1.0, get_float1('paint'))", levelinhigh: "=add(sub(1.0, get_float1('paint')), 0.01)"}}
- {id: painted_parts, type: blend, in: {source: paint_mask, destination: medium_blocks}, params: {blendingmode: multiply}}
- {id: paint_sel, type: levels, in: {input1: painted_parts}, params: {levelinhigh: [0.05, 0.05, 0.05, 0.05]}}
- {id: gunmetal, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.2, 0.21, 0.23]], [1, [0.45, 0.46, 0.48]]]}}
- {id: paint_layer, type: uniform, params: {outputcolor: "=get_float4('paint_color')"}}
- {id: with_paint, type: blend, in: {source: paint_layer, destination: gunmetal, opacity: paint_sel}}
- {id: occlusion_color, type: gradient, in: {input1: occlusion}, params: {gradientrgba: [[0, 0], [1, 1]]}}
- {id: color_mix, type: blend, in: {source: occlusion_color, destination: with_paint}, params: {blendingmode: multiply, opacitymult: 0.7}}
- {id: rough_map, type: levels, in: {input1: height_map}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.25, 0.25, 0.25, 0.25], levelouthigh: [0.55, 0.55, 0.55, 0.55]}}
- {id: metal_map, type: levels, in: {input1: paint_sel}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0]}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
