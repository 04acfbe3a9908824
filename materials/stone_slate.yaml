# Natural cleft slate: broken layers stepping down in ledges (a smooth field stretched along the
# cleavage, quantized into terraces, each terrace keeping a little tilt, with chipped, slightly
# rounded ledge edges), fine parallel lineation on the split faces, blue-grey layers of distinctly
# different tone, paler chipped edges in places, a soft shadow below the ledges and rusty iron
# stains; roughness follows the lineation and the chipped edges.
# Exposed parameters: `layers` (number of cleavage steps), `stains` (rust-coloured iron
# staining), `angle` (direction of the cleavage).
graph: stone_slate
params:
  layers: {type: int, default: 6, min: 2, max: 16, widget: slider, label: Layers}
  stains: {type: float, default: 0.35, min: 0, max: 1, widget: slider, label: Stains}
  angle: {type: float, default: 0.05, min: 0, max: 0.25, widget: slider, label: Angle}
nodes:
- {id: sheets, type: directional_noise, params: {scale: 2, angle: "=get_float1('angle')", angle_random: 0.02}}
- {id: swell, type: clouds_1, params: {scale: 2}}
- {id: field, type: blend, in: {source: swell, destination: sheets}, params: {opacitymult: 0.2}}
- {id: field_n, type: auto_levels, in: {Input: field}}
- {id: ragged, type: perlin_noise, params: {scale: 12}}
- {id: field_w, type: warp, in: {input1: field_n, inputgradient: ragged}, params: {intensity: 0.15}}
- {id: steps, type: quantize_grayscale, in: {Input: field_w}, params: {Quantize: "=get_integer1('layers')"}}
- {id: chips, type: perlin_noise, params: {scale: 24}}
- {id: chipped, type: warp, in: {input1: steps, inputgradient: chips}, params: {intensity: 0.035}}
- {id: ledges, type: blur, in: {input1: chipped}, params: {intensity: 1.5}}
- {id: tilted, type: blend, in: {source: field_w, destination: ledges}, params: {opacitymult: 0.25}}
- {id: streak_seed, type: white_noise_fast}
- {id: lineation, type: dirmotionblur, in: {input1: streak_seed}, params: {intensity: 6, mblurangle: "=sub(1.0, get_float1('angle'))"}}
- {id: lineation_c, type: levels, in: {input1: lineation}, params: {levelinlow: [0.35, 0.35, 0.35, 0.35], levelinhigh: [0.65, 0.65, 0.65, 0.65]}}
- {id: grain, type: perlin_noise, params: {scale: 160}}
- {id: fine, type: blend, in: {source: grain, destination: lineation_c}, params: {opacitymult: 0.15}}
- {id: height_map, type: blend, in: {source: fine, destination: tilted}, params: {blendingmode: add_sub, opacitymult: 0.018}}
- {id: layer_tone, type: gradient, in: {input1: steps}, params: {gradientrgba: [[0, [0.15, 0.17, 0.2]], [0.2, [0.24, 0.26, 0.28]], [0.4, [0.19, 0.21, 0.21]], [0.6, [0.28, 0.29, 0.31]], [0.8, [0.21, 0.21, 0.25]], [1, [0.3, 0.31, 0.33]]]}}
- {id: mottle_src, type: clouds_2, params: {scale: 3}}
- {id: mottle, type: gradient, in: {input1: mottle_src}, params: {gradientrgba: [[0, [0.45, 0.49, 0.48]], [0.5, 0.5], [1, [0.54, 0.51, 0.52]]]}}
- {id: slate_col, type: blend, in: {source: mottle, destination: layer_tone}, params: {blendingmode: overlay}}
- {id: edges, type: edge_detect, in: {input: chipped}, params: {edge_width: 1, edge_roundness: 1}}
- {id: chip_n, type: perlin_noise, params: {scale: 6}}
- {id: chip_mask, type: levels, in: {input1: chip_n}, params: {levelinlow: [0.55, 0.55, 0.55, 0.55], levelinhigh: [0.75, 0.75, 0.75, 0.75]}}
- {id: edges_some, type: blend, in: {source: chip_mask, destination: edges}, params: {blendingmode: multiply}}
- {id: edge_col, type: uniform, params: {outputcolor: [0.36, 0.37, 0.38, 1]}}
- {id: fresh, type: blend, in: {source: edge_col, destination: slate_col, opacity: edges_some}, params: {opacitymult: 0.35}}
- {id: iron, type: clouds_2, params: {scale: 4}}
- {id: iron_mask, type: levels, in: {input1: iron}, params: {levelinlow: [0.72, 0.72, 0.72, 0.72], levelinhigh: [0.95, 0.95, 0.95, 0.95]}}
- {id: rust_col, type: uniform, params: {outputcolor: [0.45, 0.26, 0.12, 1]}}
- {id: stained, type: blend, in: {source: rust_col, destination: fresh, opacity: iron_mask}, params: {blendingmode: overlay, opacitymult: "=get_float1('stains')"}}
- {id: ao, type: ambient_occlusion_2, in: {Source: height_map}, params: {spreading: 0.12}}
- {id: ao_shade, type: gradient, in: {input1: ao}, params: {gradientrgba: [[0, [0.7, 0.71, 0.73]], [1, 1]]}}
- {id: base_color, type: blend, in: {source: ao_shade, destination: stained}, params: {blendingmode: multiply}}
- {id: rough_src, type: blend, in: {source: edges_some, destination: lineation_c}, params: {blendingmode: max}}
- {id: rough_map, type: levels, in: {input1: rough_src}, params: {leveloutlow: [0.62, 0.62, 0.62, 0.62], levelouthigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 8}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
