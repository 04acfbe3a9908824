# Painted and chipped steel: a flat coat of paint (slight orange peel, faint grime) over a
# red-oxide primer on bare steel; wear flakes the paint off in jagged chips clustered in worn
# zones (a thresholded mix of large clouds and detailed spots), each chip ringed by exposed
# primer and sunk by the paint's thickness in the height, the bare steel brushed and partly
# rusted in older chips, and fine scratches through the paint.
# Exposed parameters: `wear` (how much paint is chipped away), `paint_color`, `primer_width`
# (how much primer shows around each chip), `paint_gloss`.
graph: metal_painted_chipped
params:
  wear: {type: float, default: 0.35, min: 0, max: 1, widget: slider, label: Wear}
  paint_color: {type: float4, default: [0.1, 0.32, 0.5, 1], widget: color, label: "Paint Color"}
  primer_width: {type: float, default: 0.12, min: 0, max: 0.25, widget: slider, label: "Primer Width"}
  paint_gloss: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: "Paint Gloss"}
nodes:
- {id: zones, type: clouds_2, params: {scale: 3}}
- {id: flakes, type: bnw_spots_3, params: {scale: 4}}
- {id: jag, type: perlin_noise, params: {scale: 64}}
- {id: wear_mix, type: blend, in: {source: flakes, destination: zones}, params: {blendingmode: multiply, opacitymult: 0.7}}
- {id: wear_jag, type: blend, in: {source: jag, destination: wear_mix}, params: {blendingmode: add_sub, opacitymult: 0.15}}
- {id: wear_field, type: auto_levels, in: {Input: wear_jag}}
- {id: metal_mask, type: levels, in: {input1: wear_field}, params: {levelinlow: "=sub(1.0, mul(get_float1('wear'), 0.6))", levelinhigh: "=add(sub(1.0, mul(get_float1('wear'), 0.6)), 0.01)"}}
- {id: primer_mask, type: levels, in: {input1: wear_field}, params: {levelinlow: "=sub(sub(1.0, mul(get_float1('wear'), 0.6)), mul(get_float1('primer_width'), 0.8))", levelinhigh: "=add(sub(sub(1.0, mul(get_float1('wear'), 0.6)), mul(get_float1('primer_width'), 0.8)), 0.01)"}}
- {id: scratches, type: scratches_1, params: {Pattern_size_width: 40, Pattern_size_height: 120}}
- {id: scratch_mask, type: levels, in: {input1: scratches}, params: {levelinlow: [0.45, 0.45, 0.45, 0.45], levelinhigh: [0.7, 0.7, 0.7, 0.7], levelouthigh: "=mul(get_float1('wear'), 1.5)"}}
- {id: bare, type: blend, in: {source: scratch_mask, destination: metal_mask}, params: {blendingmode: max}}
- {id: rust_noise, type: clouds_2, params: {scale: 6}}
- {id: rust_spread, type: levels, in: {input1: rust_noise}, params: {levelinlow: [0.55, 0.55, 0.55, 0.55], levelinhigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: rust_mask, type: blend, in: {source: rust_spread, destination: metal_mask}, params: {blendingmode: multiply}}
- {id: orange_peel, type: perlin_noise, params: {scale: 128}}
- {id: brushed, type: anisotropic_noise, params: {X_Amount: 64, Y_Amount: 512}}
- {id: coat, type: levels, in: {input1: primer_mask}, params: {leveloutlow: [0.75, 0.75, 0.75, 0.75], levelouthigh: [0.55, 0.55, 0.55, 0.55]}}
- {id: coat_chip, type: blend, in: {source: bare, destination: coat}, params: {blendingmode: subtract, opacitymult: 0.2}}
- {id: coat_peel, type: blend, in: {source: orange_peel, destination: coat_chip}, params: {blendingmode: add_sub, opacitymult: 0.02}}
- {id: height_map, type: blend, in: {source: brushed, destination: coat_peel, opacity: bare}, params: {blendingmode: add_sub, opacitymult: 0.03}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: grime_src, type: grunge_map_002}
- {id: paint, type: uniform, params: {outputcolor: "=get_float4('paint_color')"}}
- {id: grime, type: gradient, in: {input1: grime_src}, params: {gradientrgba: [[0, 0.78], [1, 1.05]]}}
- {id: paint_aged, type: blend, in: {source: grime, destination: paint}, params: {blendingmode: multiply}}
- {id: primer, type: uniform, params: {outputcolor: [0.45, 0.17, 0.1, 1]}}
- {id: steel, type: gradient, in: {input1: brushed}, params: {gradientrgba: [[0, [0.52, 0.52, 0.54]], [1, [0.7, 0.7, 0.72]]]}}
- {id: rust, type: gradient, in: {input1: jag}, params: {gradientrgba: [[0, [0.16, 0.08, 0.04]], [0.5, [0.33, 0.16, 0.07]], [1, [0.52, 0.3, 0.13]]]}}
- {id: paint_over_primer, type: blend, in: {source: primer, destination: paint_aged, opacity: primer_mask}}
- {id: with_steel, type: blend, in: {source: steel, destination: paint_over_primer, opacity: bare}}
- {id: color_mix, type: blend, in: {source: rust, destination: with_steel, opacity: rust_mask}}
- {id: rough_paint, type: levels, in: {input1: primer_mask}, params: {leveloutlow: "=sub(0.6, mul(get_float1('paint_gloss'), 0.4))", levelouthigh: [0.7, 0.7, 0.7, 0.7]}}
- {id: rough_steel, type: blend, in: {source: brushed, destination: rough_paint, opacity: bare}, params: {opacitymult: 0.45}}
- {id: rough_map, type: blend, in: {source: rust_mask, destination: rough_steel}, params: {blendingmode: max}}
- {id: metal_map, type: blend, in: {source: rust_mask, destination: bare}, params: {blendingmode: subtract}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
