# Pebbled leather: full-grain hide with a pebbled grain (a warped cell noise), a network of fine
# creases, darker dye pooling in the creases and tops polished by wear.
# Exposed parameters: `grain_scale` (pebbles across), `creases` (depth of the crease network),
# `wear` (lighter, glossier polished tops), `leather_color`.
graph: leather_grain
params:
  grain_scale: {type: int, default: 32, min: 8, max: 32, widget: slider, label: "Grain Scale"}
  creases: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Creases}
  wear: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Wear}
  leather_color: {type: float4, default: [0.36, 0.2, 0.11, 1], widget: color, label: "Leather Color"}
nodes:
- {id: pebbles, type: cells_3, params: {scale: "=get_integer1('grain_scale')", disorder: 0.3, hardness: 0.3}}
- {id: distortion, type: perlin_noise, params: {scale: 8}}
- {id: pebbles_warped, type: warp, in: {input1: pebbles, inputgradient: distortion}, params: {intensity: 0.15}}
- {id: crease_net, type: grunge_map_003}
- {id: crease_lines, type: levels, in: {input1: crease_net}, params: {levelinlow: [0.1, 0.1, 0.1, 0.1], levelinhigh: [0.5, 0.5, 0.5, 0.5]}}
- {id: grain, type: blend, in: {source: crease_lines, destination: pebbles_warped}, params: {blendingmode: multiply, opacitymult: "=get_float1('creases')"}}
- {id: height_map, type: blur, in: {input1: grain}, params: {intensity: 0.4}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 1.5}}
- {id: polish_noise, type: clouds_3, params: {scale: 2}}
- {id: polish_tops, type: levels, in: {input1: height_map}, params: {levelinlow: [0.5, 0.5, 0.5, 0.5]}}
- {id: polish, type: blend, in: {source: polish_noise, destination: polish_tops}, params: {blendingmode: multiply, opacitymult: "=get_float1('wear')"}}
- {id: polish_mask, type: levels, in: {input1: polish}, params: {levelouthigh: "=get_float1('wear')"}}
- {id: hide, type: uniform, params: {outputcolor: "=get_float4('leather_color')"}}
- {id: dye_pool, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, 0.35], [0.5, 0.85], [1, 1]]}}
- {id: dyed, type: blend, in: {source: dye_pool, destination: hide}, params: {blendingmode: multiply}}
- {id: worn_tone, type: uniform, params: {outputcolor: [0.62, 0.45, 0.3, 1]}}
- {id: color_mix, type: blend, in: {source: worn_tone, destination: dyed, opacity: polish_mask}, params: {opacitymult: 0.5}}
- {id: rough_base, type: levels, in: {input1: height_map}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.45, 0.45, 0.45, 0.45], levelouthigh: [0.7, 0.7, 0.7, 0.7]}}
- {id: rough_map, type: blend, in: {source: polish_mask, destination: rough_base}, params: {blendingmode: subtract, opacitymult: 0.3}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
