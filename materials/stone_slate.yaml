# Natural slate: a cleft surface of thin stepped layers (quantized, warped directional noise),
# blue-grey with rusty iron stains, matte with slightly shinier flat layer tops.
# Exposed parameters: `layers` (number of cleavage steps), `stains` (rust-coloured iron
# staining), `angle` (direction of the cleavage).
graph: stone_slate
params:
  layers: {type: int, default: 6, min: 2, max: 16, widget: slider, label: Layers}
  stains: {type: float, default: 0.35, min: 0, max: 1, widget: slider, label: Stains}
  angle: {type: float, default: 0.05, min: 0, max: 0.25, widget: slider, label: Angle}
nodes:
- {id: sheets, type: directional_noise, params: {scale: 3, angle: "=get_float1('angle')", angle_random: 0.02}}
- {id: base_relief, type: fractal_sum_base, params: {roughness: 0.4, min_level: 1, max_level: 5}}
- {id: relief, type: blend, in: {source: base_relief, destination: sheets}, params: {opacitymult: 0.5}}
- {id: stretched, type: auto_levels, in: {Input: relief}}
- {id: steps, type: quantize_grayscale, in: {Input: stretched}, params: {Quantize: "=get_integer1('layers')"}}
- {id: steps_warped, type: warp, in: {input1: steps, inputgradient: base_relief}, params: {intensity: 0.04}}
- {id: cleft, type: slope_blur_grayscale, in: {Source: steps_warped, Effect: base_relief}, params: {Samples: 4, Intensity: 2}}
- {id: fine, type: clouds_2, params: {scale: 16}}
- {id: height_map, type: blend, in: {source: fine, destination: cleft}, params: {blendingmode: add_sub, opacitymult: 0.1}}
- {id: slate_col, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.13, 0.15, 0.17]], [0.5, [0.22, 0.25, 0.28]], [1, [0.32, 0.35, 0.38]]]}}
- {id: iron, type: bnw_spots_2, params: {scale: 3}}
- {id: iron_mask, type: levels, in: {input1: iron}, params: {levelinlow: [0.55, 0.55, 0.55, 0.55], levelinhigh: [0.9, 0.9, 0.9, 0.9]}}
- {id: rust_col, type: uniform, params: {outputcolor: [0.45, 0.26, 0.12, 1]}}
- {id: base_color, type: blend, in: {source: rust_col, destination: slate_col, opacity: iron_mask}, params: {blendingmode: overlay, opacitymult: "=get_float1('stains')"}}
- {id: edges, type: edge_detect, in: {input: steps}, params: {edge_width: 1.5}}
- {id: rough_map, type: levels, in: {input1: edges}, params: {leveloutlow: [0.62, 0.62, 0.62, 0.62], levelouthigh: [0.9, 0.9, 0.9, 0.9]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 6}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
