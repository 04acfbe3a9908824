# Lawn grass seen from above: thousands of thin blades scattered by an FX-map (random position,
# angle, length and brightness), over dark soil; blade tips brighter, dry yellowed blades mixed in.
# Exposed parameters: `blades` (density), `blade_length`, `dryness` (share of dry, yellow
# blades and patches).
graph: organic_grass
params:
  blades: {type: int, default: 9000, min: 1000, max: 16000, widget: slider, label: Blades}
  blade_length: {type: float, default: 0.08, min: 0.03125, max: 0.25, widget: slider, label: "Blade Length"}
  dryness: {type: float, default: 0.25, min: 0, max: 1, widget: slider, label: Dryness}
nodes:
- {id: blade_field, type: fxmaps, params: {colorswitch: false}, fxmap: {iterate: {numberadded: "=get_integer1('blades')"}, out: [~, {quadrant: {blendingmode: max, branchoffset: "=vector2(rand(1.0), rand(1.0))", opacity: "=add(0.35, rand(0.65))", patternrotation: "=rand(1.0)", patternsize: "=vector2(0.012, mul(get_float1('blade_length'), add(0.6, rand(0.8))))", patterntype: bell}, out: [~, ~, ~, ~]}]}}
- {id: soil, type: clouds_3, params: {scale: 8}}
- {id: soil_low, type: levels, in: {input1: soil}, params: {levelouthigh: [0.25, 0.25, 0.25, 0.25]}}
- {id: sward, type: blend, in: {source: blade_field, destination: soil_low}, params: {blendingmode: max}}
- {id: height_map, type: blur, in: {input1: sward}, params: {intensity: 0.3}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: green, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.05, 0.04, 0.02]], [0.25, [0.06, 0.08, 0.02]], [0.45, [0.08, 0.2, 0.03]], [0.8, [0.2, 0.42, 0.07]], [1, [0.38, 0.58, 0.14]]]}}
- {id: straw, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.05, 0.04, 0.02]], [0.3, [0.2, 0.17, 0.07]], [1, [0.62, 0.55, 0.3]]]}}
- {id: dry_noise, type: white_noise}
- {id: dry_clouds, type: clouds_2, params: {scale: 3}}
- {id: dry_mix, type: blend, in: {source: dry_noise, destination: dry_clouds}, params: {blendingmode: multiply, opacitymult: 0.7}}
- {id: dry_mask, type: levels, in: {input1: dry_mix}, params: {levelinlow: "=sub(0.7, mul(get_float1('dryness'), 0.6))", levelinhigh: "=sub(0.8, mul(get_float1('dryness'), 0.6))"}}
- {id: color_mix, type: blend, in: {source: straw, destination: green, opacity: dry_mask}}
- {id: rough_map, type: levels, in: {input1: height_map}, params: {leveloutlow: [0.95, 0.95, 0.95, 0.95], levelouthigh: [0.7, 0.7, 0.7, 0.7]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
