# Painted and chipped steel: a coat of paint over a red-oxide primer on bare steel; wear chips
# the paint off in blotches (a thresholded spot noise), each chip ringed by exposed primer, with
# an orange-peel texture on the paint and scuffs on the metal.
# Exposed parameters: `wear` (how much paint is chipped away), `paint_color`, `primer_width`
# (how much primer shows around each chip), `paint_gloss`.
graph: metal_painted_chipped
params:
  wear: {type: float, default: 0.35, min: 0, max: 1, widget: slider, label: Wear}
  paint_color: {type: float4, default: [0.1, 0.32, 0.5, 1], widget: color, label: "Paint Color"}
  primer_width: {type: float, default: 0.12, min: 0, max: 0.25, widget: slider, label: "Primer Width"}
  paint_gloss: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: "Paint Gloss"}
nodes:
- {id: spots, type: bnw_spots_2, params: {scale: 3}}
- {id: grunge, type: grunge_map_004}
- {id: chip_noise, type: blend, in: {source: grunge, destination: spots}, params: {blendingmode: multiply, opacitymult: 0.5}}
- {id: chip_noise_warped, type: warp, in: {input1: chip_noise, inputgradient: grunge}, params: {intensity: 0.5}}
- {id: chip_field, type: blur, in: {input1: chip_noise_warped}, params: {intensity: 3}}
- {id: metal_mask, type: levels, in: {input1: chip_field}, params: {levelinlow: "=sub(1.0, mul(get_float1('wear'), 0.75))", levelinhigh: "=add(sub(1.0, mul(get_float1('wear'), 0.75)), 0.02)"}}
- {id: primer_mask, type: levels, in: {input1: chip_field}, params: {levelinlow: "=sub(sub(1.0, mul(get_float1('wear'), 0.75)), get_float1('primer_width'))", levelinhigh: "=add(sub(sub(1.0, mul(get_float1('wear'), 0.75)), get_float1('primer_width')), 0.02)"}}
- {id: orange_peel, type: perlin_noise, params: {scale: 96}}
- {id: scuffs, type: fibers_2}
- {id: paint_layer, type: blend, in: {source: orange_peel, destination: primer_mask}, params: {blendingmode: multiply, opacitymult: 0.08}}
- {id: height_coat, type: levels, in: {input1: paint_layer}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.4, 0.4, 0.4, 0.4], levelouthigh: [0.9, 0.9, 0.9, 0.9]}}
- {id: height_chip, type: blend, in: {source: metal_mask, destination: height_coat}, params: {blendingmode: subtract, opacitymult: 0.15}}
- {id: height_map, type: blend, in: {source: scuffs, destination: height_chip, opacity: metal_mask}, params: {blendingmode: subtract, opacitymult: 0.05}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: paint, type: uniform, params: {outputcolor: "=get_float4('paint_color')"}}
- {id: primer, type: uniform, params: {outputcolor: [0.42, 0.16, 0.1, 1]}}
- {id: steel, type: gradient, in: {input1: scuffs}, params: {gradientrgba: [[0, [0.5, 0.5, 0.52]], [1, [0.68, 0.68, 0.7]]]}}
- {id: paint_over_primer, type: blend, in: {source: primer, destination: paint, opacity: primer_mask}}
- {id: color_mix, type: blend, in: {source: steel, destination: paint_over_primer, opacity: metal_mask}}
- {id: rough_paint, type: levels, in: {input1: primer_mask}, params: {leveloutlow: "=sub(0.75, mul(get_float1('paint_gloss'), 0.5))", levelouthigh: [0.7, 0.7, 0.7, 0.7]}}
- {id: rough_map, type: blend, in: {source: scuffs, destination: rough_paint, opacity: metal_mask}, params: {opacitymult: 0.45}}
- {id: metal_map, type: passthrough, in: {input: metal_mask}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
