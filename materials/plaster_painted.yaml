# Painted plaster wall: flat painted plaster whose paint cracks and flakes off (chipped-paint
# mask), revealing raw grey plaster and a thin shadowed paint edge; faint damp discolouration.
# Exposed parameters: `peeling` (how much paint has flaked off), `damp` (damp stains),
# `paint` (the paint colour).
graph: plaster_painted
params:
  peeling: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Peeling}
  damp: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Damp}
  paint: {type: float4, default: [0.55, 0.68, 0.62, 1], min: 0, max: 1, widget: color, label: Paint}
nodes:
- {id: flakes, type: grunge_map_012}
- {id: flake_mask, type: histogram_scan, in: {Input_1: flakes}, params: {Position: "=add(0.25, mul(get_float1('peeling'), 0.5))", Contrast: 0.85}}
- {id: paint_mask, type: invert_grayscale, in: {Source: flake_mask}}
- {id: plaster_relief, type: clouds_2, params: {scale: 8}}
- {id: plaster_h, type: levels, in: {input1: plaster_relief}, params: {leveloutlow: [0.3, 0.3, 0.3, 0.3], levelouthigh: [0.45, 0.45, 0.45, 0.45]}}
- {id: paint_layer, type: uniform, params: {colorswitch: false, outputcolor: [0.6, 0.6, 0.6, 1]}}
- {id: height_map, type: blend, in: {source: paint_layer, destination: plaster_h, opacity: paint_mask}}
- {id: edge, type: edge_detect, in: {input: paint_mask}, params: {edge_width: 1}}
- {id: paint_col, type: uniform, params: {outputcolor: "=get_float4('paint')"}}
- {id: plaster_col, type: gradient, in: {input1: plaster_relief}, params: {gradientrgba: [[0, [0.55, 0.53, 0.5]], [1, [0.72, 0.7, 0.66]]]}}
- {id: wall_col, type: blend, in: {source: paint_col, destination: plaster_col, opacity: paint_mask}}
- {id: edge_col, type: uniform, params: {outputcolor: [0.25, 0.24, 0.22, 1]}}
- {id: edged, type: blend, in: {source: edge_col, destination: wall_col, opacity: edge}, params: {opacitymult: 0.5}}
- {id: damp_map, type: dirt_gradient}
- {id: damp_col, type: uniform, params: {outputcolor: [0.5, 0.45, 0.35, 1]}}
- {id: base_color, type: blend, in: {source: damp_col, destination: edged, opacity: damp_map}, params: {blendingmode: multiply, opacitymult: "=get_float1('damp')"}}
- {id: rough_map, type: levels, in: {input1: paint_mask}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.5, 0.5, 0.5, 0.5], levelouthigh: [0.9, 0.9, 0.9, 0.9]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
