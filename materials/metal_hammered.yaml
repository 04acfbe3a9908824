# Hammered copper: a sheet beaten by hand, overlapping round dents scattered by an FX-map, with a
# fine polish grain, darker tarnish in the dent rims and bright metal on the flats.
# Exposed parameters: `dents` (how many hammer blows), `dent_size` (blow size), `tarnish` (dark
# oxidised copper in the hollows), `metal_color` (copper, brass, steel...).
graph: metal_hammered
params:
  dents: {type: int, default: 420, min: 40, max: 800, widget: slider, label: Dents}
  dent_size: {type: float, default: 0.12, min: 0.03125, max: 0.25, widget: slider, label: "Dent Size"}
  tarnish: {type: float, default: 0.45, min: 0, max: 1, widget: slider, label: Tarnish}
  metal_color: {type: float4, default: [0.95, 0.58, 0.42, 1], widget: color, label: "Metal Color"}
nodes:
- {id: blows, type: fxmaps, params: {colorswitch: false}, fxmap: {iterate: {numberadded: "=get_integer1('dents')"}, out: [~, {quadrant: {blendingmode: max, branchoffset: "=vector2(rand(1.0), rand(1.0))", opacity: "=add(0.6, rand(0.4))", patternsize: "=v1 = mul(get_float1('dent_size'), add(0.7, rand(0.6))); vector2(v1, v1)", patterntype: paraboloid}, out: [~, ~, ~, ~]}]}}
- {id: dents_soft, type: blur, in: {input1: blows}, params: {intensity: 1}}
- {id: grain, type: perlin_noise, params: {scale: 64}}
- {id: clouds, type: clouds_2, params: {scale: 3}}
- {id: hammered, type: levels, in: {input1: dents_soft}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0]}}
- {id: height_map, type: blend, in: {source: grain, destination: hammered}, params: {blendingmode: add_sub, opacitymult: 0.06}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3.5}}
- {id: cavity, type: curvature_sobel, in: {normal: normal_map}, params: {intensity: 1}}
- {id: hollows, type: levels, in: {input1: cavity}, params: {levelinlow: [0.5, 0.5, 0.5, 0.5], levelinhigh: [0.2, 0.2, 0.2, 0.2]}}
- {id: tarnish_mask, type: blend, in: {source: clouds, destination: hollows}, params: {blendingmode: multiply, opacitymult: "=get_float1('tarnish')"}}
- {id: metal, type: uniform, params: {outputcolor: "=get_float4('metal_color')"}}
- {id: oxide, type: gradient, in: {input1: clouds}, params: {gradientrgba: [[0, [0.22, 0.1, 0.05]], [1, [0.35, 0.2, 0.1]]]}}
- {id: color_mix, type: blend, in: {source: oxide, destination: metal, opacity: tarnish_mask}}
- {id: rough_map, type: levels, in: {input1: tarnish_mask}, params: {leveloutlow: [0.22, 0.22, 0.22, 0.22], levelouthigh: [0.6, 0.6, 0.6, 0.6]}}
- {id: metal_map, type: levels, in: {input1: tarnish_mask}, params: {leveloutlow: [1, 1, 1, 1], levelouthigh: [0.4, 0.4, 0.4, 0.4]}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
