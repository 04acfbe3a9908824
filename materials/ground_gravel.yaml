# Crushed gravel: angular stone chips (pyramid patterns of random size and rotation scattered by
# an FX-map on a depth-5 quadtree), each chip its own grey-brown tone, dusty gaps.
# Exposed parameters: `stone_size` (chip size), `dust` (fine dust settling between and on the
# chips), `tone` (grey to warm brown stone).
graph: ground_gravel
params:
  stone_size: {type: float, default: 1.2, min: 0.5, max: 2, widget: slider, label: "Stone size"}
  dust: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Dust}
  tone: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Tone}
nodes:
- {id: chips, type: fxmaps, params: {colorswitch: false}, fxmap: {quadrant: {}, out: [{quadrant: {}, out: [{quadrant: {}, out: [{quadrant: {}, out: [{quadrant: {}, out: [{quadrant: {blendingmode: max, frameoffset: "=vector2(sub(rand(0.03), 0.015), sub(rand(0.03), 0.015))", opacity: "=mul(add(0.4, rand(0.6)), 6.0)", patternrotation: "=rand(1.0)", patternsize: "=vector2(mul(get_float1('stone_size'), add(1.0, rand(0.6))), mul(get_float1('stone_size'), add(0.8, rand(0.5))))", patterntype: pyramid}, out: [~, ~, ~, ~]}, "@5", "@5", "@5"]}, "@4", "@4", "@4"]}, "@3", "@3", "@3"]}, "@2", "@2", "@2"]}, "@1", "@1", "@1"]}}
- {id: chips_h, type: levels, in: {input1: chips}, params: {levelinmid: [0.4, 0.4, 0.4, 0.4]}}
- {id: ids, type: cells_4, params: {scale: 48}}
- {id: height_map, type: blend, in: {source: ids, destination: chips_h}, params: {blendingmode: add_sub, opacitymult: 0.06}}
- {id: grey_col, type: gradient, in: {input1: ids}, params: {gradientrgba: [[0, 0.3], [0.5, [0.48, 0.47, 0.45]], [1, [0.62, 0.6, 0.58]]]}}
- {id: warm, type: uniform, params: {outputcolor: [0.72, 0.58, 0.42, 1]}}
- {id: stone_col, type: blend, in: {source: warm, destination: grey_col}, params: {blendingmode: multiply, opacitymult: "=get_float1('tone')"}}
- {id: gap_col, type: uniform, params: {outputcolor: [0.12, 0.11, 0.1, 1]}}
- {id: chip_mask, type: levels, in: {input1: chips}, params: {levelinhigh: [0.15, 0.15, 0.15, 0.15]}}
- {id: gravel_col, type: blend, in: {source: stone_col, destination: gap_col, opacity: chip_mask}}
- {id: dust_map, type: dirt_4}
- {id: dust_col, type: uniform, params: {outputcolor: [0.62, 0.58, 0.52, 1]}}
- {id: base_color, type: blend, in: {source: dust_col, destination: gravel_col, opacity: dust_map}, params: {opacitymult: "=get_float1('dust')"}}
- {id: rough_map, type: levels, in: {input1: chips_h}, params: {leveloutlow: [0.7, 0.7, 0.7, 0.7], levelouthigh: [0.92, 0.92, 0.92, 0.92]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
