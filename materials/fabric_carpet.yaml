# Loop-pile carpet: a dense grid of yarn tufts (a tile generator of bells jittered in position and
# brightness), fur noise for the fibre ends, a two-tone heathered colour and flattened, darker
# traffic lanes.
# Exposed parameters: `tufts` (tuft density), `traffic` (flattened, darkened wear), `color_a` and
# `color_b` (the two yarn colours mixed in the heather).
graph: fabric_carpet
params:
  tufts: {type: int, default: 48, min: 16, max: 96, widget: slider, label: Tufts}
  traffic: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Traffic}
  color_a: {type: float4, default: [0.58, 0.47, 0.37, 1], widget: color, label: "Color A"}
  color_b: {type: float4, default: [0.42, 0.34, 0.28, 1], widget: color, label: "Color B"}
nodes:
- {id: tuft_grid, type: tile_generator, params: {x_amount: "=get_integer1('tufts')", y_amount: "=get_integer1('tufts')", pattern: paraboloid, size_mode: scale, pattern_size: [2, 2], position_random: [0.3, 0.3], luminance_random: 0.5, blending_mode: max}}
- {id: fibre_ends, type: fur_1}
- {id: pile, type: blend, in: {source: fibre_ends, destination: tuft_grid}, params: {blendingmode: screen, opacitymult: 0.5}}
- {id: lanes, type: clouds_2, params: {scale: 2}}
- {id: traffic_mask, type: levels, in: {input1: lanes}, params: {levelinlow: [0.4, 0.4, 0.4, 0.4], levelinhigh: [0.85, 0.85, 0.85, 0.85], levelouthigh: "=get_float1('traffic')"}}
- {id: flattened, type: blur, in: {input1: pile}, params: {intensity: 2}}
- {id: pile_worn, type: blend, in: {source: flattened, destination: pile, opacity: traffic_mask}}
- {id: height_map, type: levels, in: {input1: pile_worn}, params: {levelouthigh: [0.85, 0.85, 0.85, 0.85]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: heather, type: white_noise}
- {id: heather_mask, type: blur, in: {input1: heather}, params: {intensity: 0.6}}
- {id: yarn_a, type: uniform, params: {outputcolor: "=get_float4('color_a')"}}
- {id: yarn_b, type: uniform, params: {outputcolor: "=get_float4('color_b')"}}
- {id: heathered, type: blend, in: {source: yarn_b, destination: yarn_a, opacity: heather_mask}}
- {id: depth_shade, type: gradient, in: {input1: pile_worn}, params: {gradientrgba: [[0, 0.55], [0.7, 0.95], [1, 1.1]]}}
- {id: shaded, type: blend, in: {source: depth_shade, destination: heathered}, params: {blendingmode: multiply}}
- {id: grime, type: uniform, params: {outputcolor: [0.22, 0.2, 0.18, 1]}}
- {id: color_mix, type: blend, in: {source: grime, destination: shaded, opacity: traffic_mask}, params: {opacitymult: 0.5}}
- {id: rough_map, type: uniform, params: {colorswitch: false, outputcolor: [0.93, 0.93, 0.93, 1]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
