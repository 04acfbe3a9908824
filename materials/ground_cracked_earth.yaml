# Cracked dry earth: sun-baked clay broken into curled polygonal plates by deep cracks (warped
# Voronoi walls), plates slightly domed, pale dusty clay with darker crack floors.
# Exposed parameters: `plates` (plates across the tile), `crack_width` (width of the cracks),
# `dust` (pale dust on the plates).
graph: ground_cracked_earth
params:
  plates: {type: int, default: 6, min: 3, max: 14, widget: slider, label: Plates}
  crack_width: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: "Crack width"}
  dust: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Dust}
nodes:
- {id: cells, type: cells_2, params: {scale: "=get_integer1('plates')", disorder: 0.25, edge_width: "=add(0.02, mul(get_float1('crack_width'), 0.08))"}}
- {id: jitter, type: perlin_noise, params: {scale: 12}}
- {id: ragged, type: warp, in: {input1: cells, inputgradient: jitter}, params: {intensity: 0.04}}
- {id: dome, type: distance, in: {mask: ragged}, params: {distance: 6}}
- {id: curl, type: levels, in: {input1: dome}, params: {levelinmid: [0.35, 0.35, 0.35, 0.35]}}
- {id: surface, type: clouds_2, params: {scale: 10}}
- {id: height_map, type: blend, in: {source: surface, destination: curl, opacity: ragged}, params: {blendingmode: add_sub, opacitymult: 0.12}}
- {id: clay_col, type: gradient, in: {input1: surface}, params: {gradientrgba: [[0, [0.5, 0.38, 0.26]], [1, [0.66, 0.52, 0.38]]]}}
- {id: dust_col, type: uniform, params: {outputcolor: [0.8, 0.72, 0.6, 1]}}
- {id: dusty, type: blend, in: {source: dust_col, destination: clay_col, opacity: curl}, params: {opacitymult: "=mul(get_float1('dust'), 0.6)"}}
- {id: crack_col, type: uniform, params: {outputcolor: [0.16, 0.11, 0.07, 1]}}
- {id: base_color, type: blend, in: {source: dusty, destination: crack_col, opacity: ragged}}
- {id: rough_map, type: levels, in: {input1: surface}, params: {leveloutlow: [0.82, 0.82, 0.82, 0.82], levelouthigh: [0.97, 0.97, 0.97, 0.97]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 6}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
