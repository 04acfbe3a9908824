# Asphalt road: dense-graded aggregate (grey stones of random tone, a cell noise) bound in dark
# bitumen, fine sand grain, oil stains, and a worn painted lane marking drawn by a pixel
# processor.
# Exposed parameters: `aggregate` (stones across), `wear` (bleached binder, exposed stones, worn
# paint), `line_width` (width of the lane marking; 0 for none), `line_color`.
graph: asphalt_road
params:
  aggregate: {type: int, default: 32, min: 8, max: 64, widget: slider, label: Aggregate}
  wear: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Wear}
  line_width: {type: float, default: 0.06, min: 0, max: 0.25, widget: slider, label: "Line Width"}
  line_color: {type: float4, default: [0.85, 0.7, 0.2, 1], widget: color, label: "Line Color"}
nodes:
- {id: stones, type: cells_4, params: {scale: "=get_integer1('aggregate')"}}
- {id: stone_shape, type: crystal_1, params: {scale: "=get_integer1('aggregate')"}}
- {id: sand, type: white_noise}
- {id: aggregate_relief, type: blend, in: {source: stone_shape, destination: stones}, params: {blendingmode: multiply, opacitymult: 0.7}}
- {id: binder_level, type: levels, in: {input1: aggregate_relief}, params: {levelinlow: "=sub(0.25, mul(get_float1('wear'), 0.2))"}}
- {id: surface, type: blend, in: {source: sand, destination: binder_level}, params: {blendingmode: add_sub, opacitymult: 0.12}}
- {id: lane_line, type: pixelprocessor, params: {colorswitch: false, perpixel: "=ifelse(lr(abs(sub(swizzle1(get_float2('$pos'); 0), 0.5)), mul(get_float1('line_width'), 0.5)), 1.0, 0.0)"}}
- {id: paint_wear, type: grunge_map_006}
- {id: paint_worn, type: levels, in: {input1: paint_wear}, params: {levelinlow: "=mul(get_float1('wear'), 0.7)", levelinhigh: "=add(mul(get_float1('wear'), 0.7), 0.1)"}}
- {id: paint_mask, type: blend, in: {source: paint_worn, destination: lane_line}, params: {blendingmode: multiply}}
- {id: height_map, type: blend, in: {source: paint_mask, destination: surface}, params: {blendingmode: add, opacitymult: 0.08}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: stone_color, type: gradient, in: {input1: stones}, params: {gradientrgba: [[0, 0.22], [0.5, [0.36, 0.35, 0.34]], [1, [0.56, 0.54, 0.5]]]}}
- {id: binder_color, type: uniform, params: {outputcolor: [0.08, 0.08, 0.085, 1]}}
- {id: exposed, type: blend, in: {source: stone_color, destination: binder_color, opacity: binder_level}}
- {id: stains, type: clouds_2, params: {scale: 3}}
- {id: stain_mask, type: levels, in: {input1: stains}, params: {levelinlow: [0.6, 0.6, 0.6, 0.6], levelouthigh: [0.6, 0.6, 0.6, 0.6]}}
- {id: stained, type: blend, in: {source: binder_color, destination: exposed, opacity: stain_mask}}
- {id: line_paint, type: uniform, params: {outputcolor: "=get_float4('line_color')"}}
- {id: color_mix, type: blend, in: {source: line_paint, destination: stained, opacity: paint_mask}}
- {id: rough_base, type: levels, in: {input1: binder_level}, params: {leveloutlow: [0.85, 0.85, 0.85, 0.85], levelouthigh: [0.95, 0.95, 0.95, 0.95]}}
- {id: rough_stain, type: blend, in: {source: stain_mask, destination: rough_base}, params: {blendingmode: subtract, opacitymult: 0.4}}
- {id: rough_map, type: blend, in: {source: paint_mask, destination: rough_stain}, params: {blendingmode: subtract, opacitymult: 0.25}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
