# Forest floor: dark humus (dirt and clouds) strewn with pine needles (thin fibres), a few twigs
# (long scratches), small pebbles and moss patches, combined by height blends so each layer
# lies on the one below; wetness darkens the soil and makes it glossy.
# Exposed parameters: `needles` (pine needle cover), `moss` (moss patch cover), `wetness`.
graph: organic_forest_floor
params:
  needles: {type: float, default: 0.6, min: 0, max: 1, widget: slider, label: Needles}
  moss: {type: float, default: 0.35, min: 0, max: 1, widget: slider, label: Moss}
  wetness: {type: float, default: 0.2, min: 0, max: 1, widget: slider, label: Wetness}
nodes:
- {id: humus, type: dirt_2, params: {scale: 2}}
- {id: humus_clouds, type: clouds_3, params: {scale: 6}}
- {id: soil, type: blend, in: {source: humus, destination: humus_clouds}, params: {blendingmode: overlay, opacitymult: 0.6}}
- {id: soil_low, type: levels, in: {input1: soil}, params: {leveloutlow: [0.05, 0.05, 0.05, 0.05], levelouthigh: [0.35, 0.35, 0.35, 0.35]}}
- {id: pebbles, type: gaussian_spots_1, params: {scale: 6}}
- {id: pebbles_low, type: levels, in: {input1: pebbles}, params: {levelinlow: [0.3, 0.3, 0.3, 0.3], levelouthigh: [0.5, 0.5, 0.5, 0.5]}}
- {id: ground, type: blend, in: {source: pebbles_low, destination: soil_low}, params: {blendingmode: max}}
- {id: pine, type: fibers_1}
- {id: pine_mask, type: levels, in: {input1: pine}, params: {levelinlow: [0.3, 0.3, 0.3, 0.3], levelouthigh: "=get_float1('needles')"}}
- {id: needle_layer, type: height_blend, in: {height_top: pine_mask, height_bottom: ground}, params: {height_position: 0.3, contrast: 0.5}}
- {id: twigs, type: scratches_1, params: {Pattern_size_width: 60, Pattern_size_height: 400, Grid_Number: 2, Size_Var: 0.6}}
- {id: twig_layer, type: blend, in: {source: twigs, destination: needle_layer.blended_height}, params: {blendingmode: max, opacitymult: 0.8}}
- {id: moss_patches, type: clouds_2, params: {scale: 3}}
- {id: moss_mask, type: levels, in: {input1: moss_patches}, params: {levelinlow: "=sub(0.95, mul(get_float1('moss'), 0.6))", levelinhigh: "=sub(1.0, mul(get_float1('moss'), 0.5))"}}
- {id: moss_fuzz, type: fur_1}
- {id: moss_height, type: blend, in: {source: moss_fuzz, destination: moss_mask}, params: {blendingmode: multiply, opacitymult: 0.4}}
- {id: height_map, type: blend, in: {source: moss_height, destination: twig_layer, opacity: moss_mask}, params: {blendingmode: max}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: soil_color, type: gradient, in: {input1: soil}, params: {gradientrgba: [[0, [0.09, 0.06, 0.04]], [1, [0.3, 0.22, 0.14]]]}}
- {id: pebble_color, type: uniform, params: {outputcolor: [0.4, 0.38, 0.35, 1]}}
- {id: with_pebbles, type: blend, in: {source: pebble_color, destination: soil_color, opacity: pebbles_low}}
- {id: needle_color, type: gradient, in: {input1: pine}, params: {gradientrgba: [[0, [0.4, 0.25, 0.12]], [1, [0.7, 0.48, 0.25]]]}}
- {id: with_needles, type: blend, in: {source: needle_color, destination: with_pebbles, opacity: pine_mask}}
- {id: twig_color, type: uniform, params: {outputcolor: [0.26, 0.18, 0.12, 1]}}
- {id: with_twigs, type: blend, in: {source: twig_color, destination: with_needles, opacity: twigs}, params: {opacitymult: 0.8}}
- {id: moss_color, type: gradient, in: {input1: moss_fuzz}, params: {gradientrgba: [[0, [0.1, 0.16, 0.04]], [1, [0.32, 0.45, 0.1]]]}}
- {id: with_moss, type: blend, in: {source: moss_color, destination: with_twigs, opacity: moss_mask}}
- {id: wet_dark, type: uniform, params: {outputcolor: [0.55, 0.55, 0.55, 1]}}
- {id: color_mix, type: blend, in: {source: wet_dark, destination: with_moss}, params: {blendingmode: multiply, opacitymult: "=get_float1('wetness')"}}
- {id: rough_dry, type: levels, in: {input1: height_map}, params: {leveloutlow: [0.95, 0.95, 0.95, 0.95], levelouthigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: rough_map, type: levels, in: {input1: rough_dry}, params: {levelouthigh: "=sub(1.0, mul(get_float1('wetness'), 0.5))"}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
