# Running-bond brick wall: bevelled bricks of random height and tone (flood fill per brick),
# recessed grainy mortar, pitted brick faces and dirt collecting low.
# Exposed parameters: `rows` (brick courses across the tile), `mortar` (joint width),
# `dirt` (grime in the joints and on the faces).
graph: brick_running
params:
  rows: {type: int, default: 12, min: 4, max: 24, widget: slider, label: Rows}
  mortar: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Mortar}
  dirt: {type: float, default: 0.35, min: 0, max: 1, widget: slider, label: Dirt}
nodes:
- {id: bricks, type: brick_generator, params: {Bricks: "=ivector2(div(get_integer1('rows'), 3), get_integer1('rows'))", Bevel: [0.2, 0.2, 0.5, 0.3], Gap: "=vector2(add(mul(get_float1('mortar'), 0.05), 0.005), add(mul(get_float1('mortar'), 0.12), 0.01))", Height: [0.8, 1, 0.5, 0.7], offset: [0.5, 0.1]}}
- {id: brick_mask, type: levels, in: {input1: bricks}, params: {levelinhigh: [0.02, 0.02, 0.02, 0.02]}}
- {id: fill, type: flood_fill, in: {mask: brick_mask}}
- {id: tone, type: flood_fill_to_random_grayscale, in: {input: fill.output}}
- {id: pits, type: clouds_2, params: {scale: 12}}
- {id: grain, type: perlin_noise, params: {scale: 96}}
- {id: faces, type: blend, in: {source: pits, destination: bricks, opacity: brick_mask}, params: {blendingmode: multiply, opacitymult: 0.25}}
- {id: mortar_noise, type: levels, in: {input1: grain}, params: {leveloutlow: [0.05, 0.05, 0.05, 0.05], levelouthigh: [0.25, 0.25, 0.25, 0.25]}}
- {id: height_map, type: blend, in: {source: mortar_noise, destination: faces}, params: {blendingmode: max}}
- {id: brick_colors, type: gradient, in: {input1: tone}, params: {gradientrgba: [[0, [0.36, 0.13, 0.08]], [0.5, [0.55, 0.22, 0.13]], [1, [0.68, 0.36, 0.24]]]}}
- {id: face_grain, type: gradient, in: {input1: pits}, params: {gradientrgba: [[0, [0.3, 0.26, 0.24]], [0.5, 0.5], [1, [0.72, 0.66, 0.6]]]}}
- {id: bricks_col, type: blend, in: {source: face_grain, destination: brick_colors}, params: {blendingmode: overlay, opacitymult: 0.7}}
- {id: mortar_col, type: gradient, in: {input1: grain}, params: {gradientrgba: [[0, [0.5, 0.48, 0.44]], [1, [0.7, 0.68, 0.63]]]}}
- {id: wall_col, type: blend, in: {source: bricks_col, destination: mortar_col, opacity: brick_mask}}
- {id: grime, type: dirt_1, params: {scale: 2}}
- {id: grime_mask, type: blend, in: {source: grime, destination: brick_mask}, params: {blendingmode: subtract, opacitymult: 0.6}}
- {id: grime_col, type: uniform, params: {outputcolor: [0.16, 0.13, 0.1, 1]}}
- {id: base_color, type: blend, in: {source: grime_col, destination: wall_col, opacity: grime}, params: {opacitymult: "=mul(get_float1('dirt'), 0.7)"}}
- {id: rough_map, type: levels, in: {input1: height_map}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.7, 0.7, 0.7, 0.7], levelouthigh: [0.95, 0.95, 0.95, 0.95]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
