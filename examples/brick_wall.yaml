# Brick wall: running-bond bricks built from atomic nodes (masks, 2D transforms, blends), with
# clouds-driven irregular edges, a perlin grain, bevelled height, and color, roughness and normal
# derived from the height.
# Exposed parameters: `irregularity` (how much the brick edges wander), `grain` (surface detail).
graph: brick_wall
params:
  irregularity: {type: float, default: 0.12, min: 0, max: 1, widget: slider, label: Irregularity}
  grain: {type: float, default: 0.35, min: 0, max: 1, widget: slider, label: Grain}
nodes:
- {id: white, type: uniform, params: {colorswitch: false, outputcolor: [1, 1, 1, 1]}}
- {id: black, type: uniform, params: {colorswitch: false}}
- {id: brick_cell, type: blend, in: {source: white, destination: black}, params: {maskrectangle: [0.04, 0.96, 0.08, 0.92]}}
- {id: half_cell, type: blend, in: {source: white, destination: black}, params: {maskrectangle: [0, 1, 0, 0.5]}}
- {id: rows_even, type: transformation, in: {input1: brick_cell}, params: {matrix22: [4, 0, 0, 8]}}
- {id: rows_odd, type: transformation, in: {input1: brick_cell}, params: {matrix22: [4, 0, 0, 8], offset: [0.5, 0]}}
- {id: row_mask, type: transformation, in: {input1: half_cell}, params: {matrix22: [1, 0, 0, 4], offset: [0, 0.25], filtering: nearest}}
- {id: bricks, type: blend, in: {source: rows_odd, destination: rows_even, opacity: row_mask}}
- {id: clouds, type: clouds_2, params: {scale: 4}}
- {id: grain_noise, type: perlin_noise, params: {scale: 48}}
- {id: clouds_soft, type: blur, in: {input1: clouds}, params: {intensity: 6}}
- {id: wobble, type: warp, in: {input1: bricks, inputgradient: clouds_soft}, params: {intensity: "=get_float1('irregularity')"}}
- {id: soft, type: blur, in: {input1: wobble}, params: {intensity: 1.5}}
- {id: bevel, type: levels, in: {input1: soft}, params: {levelinhigh: [0.6, 0.6, 0.6, 0.6], levelinmid: [0.4, 0.4, 0.4, 0.4]}}
- {id: chips, type: blend, in: {source: clouds, destination: bevel}, params: {blendingmode: multiply, opacitymult: 0.35}}
- {id: height_map, type: blend, in: {source: grain_noise, destination: chips}, params: {blendingmode: add_sub, opacitymult: "=mul(get_float1('grain'), 0.4)"}}
- {id: brick_colors, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.46, 0.44, 0.4]], [0.18, [0.56, 0.54, 0.5]], [0.3, [0.38, 0.15, 0.09]], [0.7, [0.6, 0.27, 0.17]], [1, [0.7, 0.38, 0.26]]]}}
- {id: tint_map, type: gradient, in: {input1: clouds}, params: {gradientrgba: [[0, [0.35, 0.3, 0.28]], [0.5, 0.5], [1, [0.75, 0.62, 0.5]]]}}
- {id: basecolor_mix, type: blend, in: {source: tint_map, destination: brick_colors}, params: {blendingmode: overlay, opacitymult: 0.6}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: roughness_map, type: levels, in: {input1: height_map}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.6, 0.6, 0.6, 0.6], levelouthigh: [0.92, 0.92, 0.92, 0.92]}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: basecolor_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: roughness_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
