# River pebbles: smooth oval stones scattered densely by an FX-map (random position, size,
# rotation and height per pebble on a depth-3 quadtree), in varied grey and ochre river-stone
# tones over dark wet sand.
# Exposed parameters: `size` (pebble size), `wetness` (glossy wet look and darker colour),
# `variety` (colour variation between pebbles).
graph: stone_pebbles
params:
  size: {type: float, default: 1.2, min: 0.5, max: 1.5, widget: slider, label: Size}
  wetness: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Wetness}
  variety: {type: float, default: 0.6, min: 0, max: 1, widget: slider, label: Variety}
nodes:
- {id: scatter, type: fxmaps, params: {colorswitch: false}, fxmap: {quadrant: {}, out: [{quadrant: {}, out: [{quadrant: {}, out: [{quadrant: {}, out: [{quadrant: {blendingmode: max, frameoffset: "=vector2(sub(rand(0.06), 0.03), sub(rand(0.06), 0.03))", opacity: "=mul(add(0.55, rand(0.45)), 5.0)", patternrotation: "=rand(1.0)", patternsize: "=vector2(mul(get_float1('size'), add(0.85, rand(0.3))), mul(get_float1('size'), add(0.6, rand(0.3))))", patterntype: paraboloid}, out: [~, ~, ~, ~]}, "@4", "@4", "@4"]}, "@3", "@3", "@3"]}, "@2", "@2", "@2"]}, "@1", "@1", "@1"]}}
- {id: mask, type: levels, in: {input1: scatter}, params: {levelinhigh: [0.05, 0.05, 0.05, 0.05]}}
- {id: domes, type: levels, in: {input1: scatter}, params: {levelinmid: [0.35, 0.35, 0.35, 0.35]}}
- {id: fill, type: flood_fill, in: {mask: mask}}
- {id: tone, type: flood_fill_to_random_grayscale, in: {input: fill.output}}
- {id: grain, type: perlin_noise, params: {scale: 128}}
- {id: height_map, type: blend, in: {source: grain, destination: domes}, params: {blendingmode: add_sub, opacitymult: 0.05}}
- {id: tone_var, type: histogram_range, in: {input: tone}, params: {range: "=get_float1('variety')"}}
- {id: pebble_col, type: gradient, in: {input1: tone_var}, params: {gradientrgba: [[0, [0.3, 0.3, 0.31]], [0.3, [0.5, 0.48, 0.45]], [0.55, [0.62, 0.52, 0.38]], [0.8, [0.7, 0.68, 0.64]], [1, [0.45, 0.36, 0.3]]]}}
- {id: sand_col, type: gradient, in: {input1: grain}, params: {gradientrgba: [[0, [0.16, 0.14, 0.12]], [1, [0.3, 0.26, 0.21]]]}}
- {id: dry_col, type: blend, in: {source: pebble_col, destination: sand_col, opacity: mask}}
- {id: base_color, type: hsl, in: {input1: dry_col}, params: {saturation: "=add(0.5, mul(get_float1('wetness'), 0.1))", luminosity: "=sub(0.5, mul(get_float1('wetness'), 0.12))"}}
- {id: rough_map, type: levels, in: {input1: domes}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: "=sub(0.5, mul(get_float1('wetness'), 0.4))", levelouthigh: "=sub(0.9, mul(get_float1('wetness'), 0.5))"}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
