# Clay barrel-tile roof (Spanish / mission style): a pixel processor alternates convex caps and
# concave pans across the roof and lets each course overlap the one below; per-tile terracotta
# tones from a tile generator, dirt and moss gathering in the pans.
# Exposed parameters: `columns` (cap-and-pan pairs across), `courses` (tile rows), `weathering`
# (dirt and moss in the pans), `tile_variation` (tone difference between tiles).
graph: roof_clay_tiles
params:
  columns: {type: int, default: 5, min: 2, max: 16, widget: slider, label: Columns}
  courses: {type: int, default: 6, min: 2, max: 16, widget: slider, label: Courses}
  weathering: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Weathering}
  tile_variation: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: "Tile Variation"}
nodes:
- {id: barrels, type: pixelprocessor, params: {colorswitch: false, perpixel: "=v1 = get_float2('$pos'); v2 = mul(swizzle1(v1; 1), tofloat(get_integer1('courses'))); v3 = sub(v2, floor(v2)); add(mul(add(mul(cos(mul(mul(swizzle1(v1; 0), tofloat(get_integer1('columns'))), 6.2831855)), 0.5), 0.5), 0.6), add(mul(sub(1.0, v3), 0.35), mul(ifelse(gt(v3, 0.92), sub(1.0, mul(sub(v3, 0.92), 12.5)), 1.0), 0.05)))"}}
- {id: tile_ids, type: tile_generator, params: {x_amount: "=mul(get_integer1('columns'), 2)", y_amount: "=get_integer1('courses')", pattern: square, global_offset: "=vector2(div(-0.25, tofloat(get_integer1('columns'))), 0.0)", luminance_random: 1}}
- {id: surface, type: perlin_noise, params: {scale: 48}}
- {id: roof, type: blend, in: {source: surface, destination: barrels}, params: {blendingmode: add_sub, opacitymult: 0.04}}
- {id: height_map, type: blur, in: {input1: roof}, params: {intensity: 0.6}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 6}}
- {id: terracotta, type: gradient, in: {input1: tile_ids}, params: {gradientrgba: [[0, [0.5, 0.2, 0.1]], [0.5, [0.62, 0.3, 0.16]], [1, [0.72, 0.42, 0.24]]]}}
- {id: terracotta_flat, type: uniform, params: {outputcolor: [0.62, 0.3, 0.16, 1]}}
- {id: tiles_color, type: blend, in: {source: terracotta, destination: terracotta_flat}, params: {opacitymult: "=get_float1('tile_variation')"}}
- {id: pans, type: levels, in: {input1: barrels}, params: {levelinlow: [0.55, 0.55, 0.55, 0.55], levelinhigh: [0.15, 0.15, 0.15, 0.15]}}
- {id: grime, type: dirt_3}
- {id: grime_mask, type: blend, in: {source: grime, destination: pans}, params: {blendingmode: multiply, opacitymult: 0.7}}
- {id: weather_mask, type: levels, in: {input1: grime_mask}, params: {levelouthigh: "=get_float1('weathering')"}}
- {id: moss_dirt, type: gradient, in: {input1: grime}, params: {gradientrgba: [[0, [0.15, 0.12, 0.08]], [1, [0.28, 0.32, 0.12]]]}}
- {id: shade, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, 0.55], [0.6, 1], [1, 1.05]]}}
- {id: shaded, type: blend, in: {source: shade, destination: tiles_color}, params: {blendingmode: multiply}}
- {id: color_mix, type: blend, in: {source: moss_dirt, destination: shaded, opacity: weather_mask}}
- {id: rough_map, type: levels, in: {input1: weather_mask}, params: {leveloutlow: [0.72, 0.72, 0.72, 0.72], levelouthigh: [0.95, 0.95, 0.95, 0.95]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
