# Diamond tread plate: raised lozenges in the classic alternating pattern (two tile generators
# of capsules turned +-45 degrees on a checker), bevelled, on worn steel whose lozenge tops are
# polished bright by foot traffic and whose flats gather dirt.
# Exposed parameters: `tiles` (lozenge pairs across), `wear` (polish on the tops, dirt in the
# flats), `lozenge_length`.
graph: metal_diamond_plate
params:
  tiles: {type: int, default: 8, min: 2, max: 24, widget: slider, label: Tiles}
  wear: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Wear}
  lozenge_length: {type: float, default: 0.75, min: 0.5, max: 1, widget: slider, label: "Lozenge Length"}
nodes:
- {id: lozenges_a, type: tile_generator, params: {x_amount: "=get_integer1('tiles')", y_amount: "=get_integer1('tiles')", pattern: capsule, size_mode: scale, pattern_size: "=vector2(get_float1('lozenge_length'), 0.2)", rotation: 0.125, checker_mask: true}}
- {id: lozenges_b, type: tile_generator, params: {x_amount: "=get_integer1('tiles')", y_amount: "=get_integer1('tiles')", pattern: capsule, size_mode: scale, pattern_size: "=vector2(get_float1('lozenge_length'), 0.2)", rotation: 0.875, checker_mask: true, invert_mask: true}}
- {id: lozenges, type: blend, in: {source: lozenges_a, destination: lozenges_b}, params: {blendingmode: max}}
- {id: lozenge_soft, type: blur, in: {input1: lozenges}, params: {intensity: 1.5}}
- {id: dirt, type: dirt_1, params: {scale: 2}}
- {id: scratches, type: scratches_1, params: {Grid_Number: 6, Lum_Var: 0.8}}
- {id: plate, type: blend, in: {source: scratches, destination: lozenge_soft}, params: {blendingmode: subtract, opacitymult: 0.04}}
- {id: height_map, type: levels, in: {input1: plate}, params: {leveloutlow: [0.3, 0.3, 0.3, 0.3], levelouthigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 6}}
- {id: polish, type: levels, in: {input1: lozenges}, params: {levelinlow: [0.5, 0.5, 0.5, 0.5], levelouthigh: "=get_float1('wear')"}}
- {id: flats, type: invert_grayscale, in: {Source: lozenge_soft}}
- {id: dirt_mask, type: blend, in: {source: dirt, destination: flats}, params: {blendingmode: multiply, opacitymult: "=get_float1('wear')"}}
- {id: steel, type: gradient, in: {input1: scratches}, params: {gradientrgba: [[0, [0.46, 0.47, 0.48]], [1, [0.62, 0.63, 0.65]]]}}
- {id: bright, type: uniform, params: {outputcolor: [0.8, 0.8, 0.82, 1]}}
- {id: grime, type: uniform, params: {outputcolor: [0.2, 0.18, 0.15, 1]}}
- {id: polished, type: blend, in: {source: bright, destination: steel, opacity: polish}}
- {id: color_mix, type: blend, in: {source: grime, destination: polished, opacity: dirt_mask}}
- {id: rough_base, type: levels, in: {input1: polish}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.2, 0.2, 0.2, 0.2], levelouthigh: [0.45, 0.45, 0.45, 0.45]}}
- {id: rough_map, type: blend, in: {source: dirt_mask, destination: rough_base}, params: {blendingmode: add, opacitymult: 0.5}}
- {id: metal_map, type: levels, in: {input1: dirt_mask}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.3, 0.3, 0.3, 0.3]}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
