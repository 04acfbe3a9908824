# Stylized ice: a frozen surface of pale faceted crystals (a crystal noise quantized into flat
# facets), long white fracture lines (scratches), bluer depth in the facets and frost drifting
# over the surface; very glossy except where frosted.
# Exposed parameters: `fractures` (amount of fracture lines), `frost` (snow and frost cover),
# `tint` (ice colour).
graph: stylized_ice
params:
  fractures: {type: float, default: 0.6, min: 0, max: 1, widget: slider, label: Fractures}
  frost: {type: float, default: 0.2, min: 0, max: 1, widget: slider, label: Frost}
  tint: {type: float4, default: [0.55, 0.8, 0.95, 1], widget: color, label: Tint}
nodes:
- {id: facets, type: crystal_1, params: {scale: 6}}
- {id: facets_flat, type: quantize_grayscale, in: {Input: facets}, params: {Quantize: 6}}
- {id: fracture_lines, type: scratches_1, params: {Pattern_size_width: 60, Pattern_size_height: 700, Grid_Number: 6}}
- {id: fracture_mask, type: levels, in: {input1: fracture_lines}, params: {levelouthigh: "=get_float1('fractures')"}}
- {id: frost_clouds, type: clouds_2, params: {scale: 3}}
- {id: frost_grain, type: white_noise}
- {id: frost_field, type: blend, in: {source: frost_grain, destination: frost_clouds}, params: {blendingmode: overlay, opacitymult: 0.5}}
- {id: frost_mask, type: levels, in: {input1: frost_field}, params: {levelinlow: "=sub(0.9, mul(get_float1('frost'), 0.6))", levelinhigh: "=sub(1.0, mul(get_float1('frost'), 0.5))"}}
- {id: ice_surface, type: levels, in: {input1: facets_flat}, params: {leveloutlow: [0.4, 0.4, 0.4, 0.4], levelouthigh: [0.6, 0.6, 0.6, 0.6]}}
- {id: fractured, type: blend, in: {source: fracture_mask, destination: ice_surface}, params: {blendingmode: subtract, opacitymult: 0.15}}
- {id: height_map, type: blend, in: {source: frost_mask, destination: fractured}, params: {blendingmode: add, opacitymult: 0.1}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: ice_tint, type: uniform, params: {outputcolor: "=get_float4('tint')"}}
- {id: depth, type: gradient, in: {input1: facets_flat}, params: {gradientrgba: [[0, [0.55, 0.72, 0.92]], [0.5, [0.85, 0.93, 1]], [1, 1]]}}
- {id: ice_color, type: blend, in: {source: depth, destination: ice_tint}, params: {blendingmode: multiply}}
- {id: white, type: uniform, params: {outputcolor: [0.95, 0.97, 1, 1]}}
- {id: with_fractures, type: blend, in: {source: white, destination: ice_color, opacity: fracture_mask}}
- {id: color_mix, type: blend, in: {source: white, destination: with_fractures, opacity: frost_mask}}
- {id: rough_ice, type: levels, in: {input1: fracture_mask}, params: {leveloutlow: [0.05, 0.05, 0.05, 0.05], levelouthigh: [0.4, 0.4, 0.4, 0.4]}}
- {id: rough_map, type: blend, in: {source: frost_mask, destination: rough_ice}, params: {blendingmode: max, opacitymult: 0.8}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
