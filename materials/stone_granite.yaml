# Polished granite: coarse interlocking mineral grains (fine Voronoi cells) of pink feldspar,
# grey quartz and black mica picked by a gradient map, with white sparkle flecks; smooth polished
# slab with tiny pits.
# Exposed parameters: `grain_size` (mineral grain size), `polish` (gloss of the slab),
# `mica` (amount of black mica).
graph: stone_granite
params:
  grain_size: {type: int, default: 48, min: 16, max: 96, widget: slider, label: "Grain size"}
  polish: {type: float, default: 0.7, min: 0, max: 1, widget: slider, label: Polish}
  mica: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Mica}
nodes:
- {id: grains, type: cells_4, params: {scale: "=get_integer1('grain_size')"}}
- {id: coarse, type: cells_4, params: {scale: 13}}
- {id: mix, type: blend, in: {source: coarse, destination: grains}, params: {opacitymult: 0.35}}
- {id: mica_level, type: levels, in: {input1: mix}, params: {levelinlow: "=mul(get_float1('mica'), 0.35)"}}
- {id: granite_col, type: gradient, in: {input1: mica_level}, params: {gradientrgba: [[0, [0.05, 0.05, 0.06]], [0.15, [0.42, 0.4, 0.4]], [0.45, [0.62, 0.45, 0.42]], [0.7, [0.75, 0.6, 0.55]], [0.9, [0.85, 0.84, 0.82]]], interpmode: none}}
- {id: flecks, type: white_noise}
- {id: fleck_mask, type: levels, in: {input1: flecks}, params: {levelinlow: [0.97, 0.97, 0.97, 0.97]}}
- {id: fleck_col, type: uniform, params: {outputcolor: [0.95, 0.95, 0.95, 1]}}
- {id: base_color, type: blend, in: {source: fleck_col, destination: granite_col, opacity: fleck_mask}, params: {opacitymult: 0.7}}
- {id: pits, type: dirt_2, params: {scale: 4}}
- {id: pit_mask, type: levels, in: {input1: pits}, params: {levelinlow: [0.6, 0.6, 0.6, 0.6]}}
- {id: height_map, type: levels, in: {input1: pit_mask}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.4, 0.4, 0.4, 0.4], levelouthigh: [0.5, 0.5, 0.5, 0.5]}}
- {id: rough_map, type: levels, in: {input1: pit_mask}, params: {leveloutlow: "=sub(0.5, mul(get_float1('polish'), 0.45))", levelouthigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 2}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
