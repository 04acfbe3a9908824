# Gravel bed: small rounded stones of mixed size packed in two layers (a tile sampler of domes
# at random size, rotation and position over a deeper FX-map scatter of smaller ones), each stone
# its own grey or brown tone (flood fill per layer), dark contact shadows between the stones
# (ambient occlusion), fine grit on their surface and dust settling in the gaps.
# Exposed parameters: `stone_size` (stone size), `dust` (fine dust settling between and on the
# stones), `tone` (grey to warm brown stone).
graph: ground_gravel
params:
  stone_size: {type: float, default: 1.2, min: 0.5, max: 2, widget: slider, label: "Stone size"}
  dust: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Dust}
  tone: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Tone}
nodes:
- {id: top, type: tile_sampler, params: {x_amount: 11, y_amount: 11, pattern: paraboloid, size: [1, 0.8], size_random: [0.3, 0.3], scale: "=mul(get_float1('stone_size'), 0.95)", position_random: 0.5, offset: 0.37, rotation_random: 0.5, color_random: 0.3}}
- {id: under, type: fxmaps, params: {colorswitch: false}, fxmap: {quadrant: {}, out: [{quadrant: {}, out: [{quadrant: {}, out: [{quadrant: {}, out: [{quadrant: {blendingmode: max, frameoffset: "=vector2(sub(rand(0.04), 0.02), sub(rand(0.04), 0.02))", opacity: "=mul(add(0.5, rand(0.2)), 5.0)", patternrotation: "=rand(1.0)", patternsize: "=vector2(mul(get_float1('stone_size'), add(0.8, rand(0.35))), mul(get_float1('stone_size'), add(0.6, rand(0.3))))", patterntype: paraboloid}, out: [~, ~, ~, ~]}, "@4", "@4", "@4"]}, "@3", "@3", "@3"]}, "@2", "@2", "@2"]}, "@1", "@1", "@1"]}}
- {id: stones, type: blend, in: {source: top, destination: under}, params: {blendingmode: max}}
- {id: rounded, type: levels, in: {input1: stones}, params: {levelinmid: [0.42, 0.42, 0.42, 0.42]}}
- {id: grit, type: perlin_noise, params: {scale: 128}}
- {id: height_map, type: blend, in: {source: grit, destination: rounded}, params: {blendingmode: add_sub, opacitymult: 0.03}}
- {id: ao, type: ambient_occlusion_2, in: {Source: height_map}, params: {spreading: 0.06}}
- {id: top_mask, type: levels, in: {input1: top}, params: {levelinlow: [0.14, 0.14, 0.14, 0.14], levelinhigh: [0.16, 0.16, 0.16, 0.16]}}
- {id: top_fill, type: flood_fill, in: {mask: top_mask}}
- {id: top_tone, type: flood_fill_to_random_grayscale, in: {input: top_fill.output}}
- {id: under_mask, type: levels, in: {input1: under}, params: {levelinlow: [0.14, 0.14, 0.14, 0.14], levelinhigh: [0.16, 0.16, 0.16, 0.16]}}
- {id: under_fill, type: flood_fill, in: {mask: under_mask}}
- {id: under_tone, type: flood_fill_to_random_grayscale, in: {input: under_fill.output}}
- {id: under_above, type: blend, in: {source: top, destination: under}, params: {blendingmode: subtract}}
- {id: under_vis, type: levels, in: {input1: under_above}, params: {levelinhigh: [0.01, 0.01, 0.01, 0.01]}}
- {id: tone_ids, type: blend, in: {source: under_tone, destination: top_tone, opacity: under_vis}}
- {id: grey_col, type: gradient, in: {input1: tone_ids}, params: {gradientrgba: [[0, [0.22, 0.22, 0.23]], [0.15, [0.36, 0.36, 0.37]], [0.3, [0.55, 0.54, 0.52]], [0.45, [0.42, 0.4, 0.38]], [0.6, [0.7, 0.69, 0.66]], [0.75, [0.3, 0.31, 0.33]], [0.9, [0.8, 0.79, 0.76]], [1, [0.5, 0.47, 0.44]]]}}
- {id: warm_col, type: gradient, in: {input1: tone_ids}, params: {gradientrgba: [[0, [0.3, 0.24, 0.19]], [0.2, [0.6, 0.47, 0.33]], [0.4, [0.45, 0.36, 0.3]], [0.6, [0.74, 0.64, 0.5]], [0.8, [0.52, 0.33, 0.24]], [1, [0.68, 0.62, 0.54]]]}}
- {id: stone_col, type: blend, in: {source: warm_col, destination: grey_col}, params: {opacitymult: "=get_float1('tone')"}}
- {id: speckle, type: gradient, in: {input1: grit}, params: {gradientrgba: [[0, 0.86], [1, 1.06]]}}
- {id: speckled, type: blend, in: {source: speckle, destination: stone_col}, params: {blendingmode: multiply}}
- {id: dirt, type: dirt_4}
- {id: cavity, type: levels, in: {input1: height_map}, params: {levelinhigh: [0.75, 0.75, 0.75, 0.75], leveloutlow: [1, 1, 1, 1], levelouthigh: [0, 0, 0, 0]}}
- {id: dust_mask, type: blend, in: {source: dirt, destination: cavity}, params: {blendingmode: add, opacitymult: 0.6}}
- {id: dust_col, type: uniform, params: {outputcolor: [0.64, 0.59, 0.51, 1]}}
- {id: dusty, type: blend, in: {source: dust_col, destination: speckled, opacity: dust_mask}, params: {opacitymult: "=get_float1('dust')"}}
- {id: ao_shade, type: gradient, in: {input1: ao}, params: {gradientrgba: [[0, [0.06, 0.05, 0.045]], [1, 1]]}}
- {id: base_color, type: blend, in: {source: ao_shade, destination: dusty}, params: {blendingmode: multiply}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 6}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: rough_stone, type: levels, in: {input1: ao}, params: {leveloutlow: [0.95, 0.95, 0.95, 0.95], levelouthigh: [0.62, 0.62, 0.62, 0.62]}}
- {id: rough_map, type: blend, in: {source: dust_mask, destination: rough_stone}, params: {blendingmode: add, opacitymult: "=mul(get_float1('dust'), 0.3)"}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
