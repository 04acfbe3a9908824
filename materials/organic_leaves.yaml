# Autumn leaf litter: fallen leaves scattered by an FX-map (an Image pattern of one almond leaf
# drawn by a pixel processor) at random positions, angles and sizes; each later
# leaf lies on top (max blend of its stacking order), coloured from that order by an autumn
# palette, over dark soil.
# Exposed parameters: `leaves` (how many), `leaf_size`, `greenness` (fresh green instead of
# autumn colours).
graph: organic_leaves
params:
  leaves: {type: int, default: 700, min: 100, max: 2000, widget: slider, label: Leaves}
  leaf_size: {type: float, default: 0.12, min: 0.0625, max: 0.25, widget: slider, label: "Leaf Size"}
  greenness: {type: float, default: 0.15, min: 0, max: 1, widget: slider, label: Greenness}
nodes:
- {id: leaf_shape, type: pixelprocessor, params: {colorswitch: false, perpixel: "=v1 = get_float2('$pos'); min(max(mul(sub(mul(0.32, sin(mul(swizzle1(v1; 0), 3.1415927))), abs(sub(swizzle1(v1; 1), 0.5))), 60.0), 0.0), 1.0)"}}
- {id: litter, type: fxmaps, in: {inputpattern: leaf_shape}, params: {colorswitch: false}, fxmap: {iterate: {numberadded: "=get_integer1('leaves')"}, out: [~, {quadrant: {blendingmode: max, branchoffset: "=vector2(rand(1.0), rand(1.0))", opacity: "=add(0.2, mul(div(get_float1('$number'), tofloat(get_integer1('leaves'))), 0.8))", patternrotation: "=rand(1.0)", patternsize: "=v1 = mul(get_float1('leaf_size'), add(0.7, rand(0.6))); vector2(v1, v1)", patterntype: image}, out: [~, ~, ~, ~]}]}}
- {id: veins, type: fibers_1}
- {id: leafy, type: blend, in: {source: veins, destination: litter}, params: {blendingmode: multiply, opacitymult: 0.05}}
- {id: soil, type: dirt_1, params: {scale: 2}}
- {id: soil_low, type: levels, in: {input1: soil}, params: {levelouthigh: [0.15, 0.15, 0.15, 0.15]}}
- {id: height_map, type: blend, in: {source: leafy, destination: soil_low}, params: {blendingmode: max}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: autumn, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.06, 0.04, 0.03]], [0.19, [0.06, 0.04, 0.03]], [0.2, [0.55, 0.2, 0.05]], [0.28, [0.42, 0.1, 0.04]], [0.36, [0.62, 0.42, 0.1]], [0.44, [0.35, 0.2, 0.08]], [0.52, [0.58, 0.25, 0.06]], [0.6, [0.66, 0.5, 0.14]], [0.68, [0.45, 0.12, 0.05]], [0.76, [0.3, 0.18, 0.08]], [0.84, [0.62, 0.32, 0.07]], [0.92, [0.5, 0.38, 0.12]]], interpmode: none}}
- {id: fresh, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.06, 0.04, 0.03]], [0.2, [0.2, 0.35, 0.06]], [0.36, [0.32, 0.45, 0.1]], [0.52, [0.18, 0.3, 0.05]], [0.68, [0.4, 0.5, 0.12]], [0.84, [0.25, 0.38, 0.08]]], interpmode: none}}
- {id: color_leaves, type: blend, in: {source: fresh, destination: autumn}, params: {opacitymult: "=get_float1('greenness')"}}
- {id: vein_shade, type: gradient, in: {input1: leafy}, params: {gradientrgba: [[0, 1], [1, 0.8]]}}
- {id: color_mix, type: blend, in: {source: vein_shade, destination: color_leaves}, params: {blendingmode: multiply, opacitymult: 0.3}}
- {id: rough_map, type: levels, in: {input1: height_map}, params: {leveloutlow: [0.95, 0.95, 0.95, 0.95], levelouthigh: [0.6, 0.6, 0.6, 0.6]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
