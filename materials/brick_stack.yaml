# Stack-bond brick wall: pale glazed bricks in straight columns with flush light mortar, soft
# pillowed edges, a few cracked bricks and streaks of water staining running down.
# Exposed parameters: `columns` (bricks per row), `stains` (vertical water streaks),
# `glaze` (glossiness and colour saturation of the brick faces).
graph: brick_stack
params:
  columns: {type: int, default: 4, min: 2, max: 8, widget: slider, label: Columns}
  stains: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Stains}
  glaze: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Glaze}
nodes:
- {id: tiles, type: tile_generator, params: {x_amount: "=get_integer1('columns')", y_amount: "=mul(get_integer1('columns'), 3)", pattern_specific: [0.25, 0], interstice: [0.025, 0, 0.07, 0], luminance_random: 0.3}}
- {id: shape, type: levels, in: {input1: tiles}, params: {levelinhigh: [0.7, 0.7, 0.7, 0.7]}}
- {id: mask, type: levels, in: {input1: tiles}, params: {levelinhigh: [0.01, 0.01, 0.01, 0.01]}}
- {id: cracks, type: grunge_map_003, params: {contrast: 0.6}}
- {id: cracked, type: blend, in: {source: cracks, destination: shape}, params: {blendingmode: multiply, opacitymult: 0.2}}
- {id: mortar_level, type: uniform, params: {colorswitch: false, outputcolor: [0.12, 0.12, 0.12, 1]}}
- {id: height_map, type: blend, in: {source: cracked, destination: mortar_level, opacity: mask}}
- {id: streaks, type: vertical_noise, params: {scale: 6}}
- {id: streak_mask, type: levels, in: {input1: streaks}, params: {levelinlow: [0.45, 0.45, 0.45, 0.45], levelinhigh: [0.95, 0.95, 0.95, 0.95]}}
- {id: brick_col, type: gradient, in: {input1: tiles}, params: {gradientrgba: [[0, [0.62, 0.6, 0.55]], [0.7, [0.84, 0.76, 0.56]], [1, [0.92, 0.84, 0.62]]]}}
- {id: glazed, type: hsl, in: {input1: brick_col}, params: {saturation: "=add(0.35, mul(get_float1('glaze'), 0.3))"}}
- {id: mortar_col, type: uniform, params: {outputcolor: [0.8, 0.79, 0.76, 1]}}
- {id: wall_col, type: blend, in: {source: glazed, destination: mortar_col, opacity: mask}}
- {id: stain_col, type: uniform, params: {outputcolor: [0.35, 0.33, 0.28, 1]}}
- {id: base_color, type: blend, in: {source: stain_col, destination: wall_col, opacity: streak_mask}, params: {blendingmode: multiply, opacitymult: "=mul(get_float1('stains'), 0.8)"}}
- {id: rough_mask, type: blend, in: {source: streak_mask, destination: mask}, params: {blendingmode: subtract, opacitymult: "=mul(get_float1('stains'), 0.6)"}}
- {id: rough_map, type: levels, in: {input1: rough_mask}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: "=sub(0.5, mul(get_float1('glaze'), 0.35))", levelouthigh: [0.85, 0.85, 0.85, 0.85]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
