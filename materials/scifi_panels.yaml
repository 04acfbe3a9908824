# Sci-fi hull panels: a pixel processor lays out a panel grid where a per-cell hash subdivides
# some panels in four, and returns the distance to the nearest seam (bevelled into raised
# plates); a second one gives each panel a random id for height offsets and hazard-stripe
# accents; bolts at the panel corners; worn, bare-metal edges from the curvature.
# Exposed parameters: `panels` (large panels across), `subdivision` (share of panels split in
# four), `wear` (paint worn off the edges, scuffed duller paint), `accent_color` (hazard stripe colour).
graph: scifi_panels
params:
  panels: {type: int, default: 4, min: 1, max: 12, widget: slider, label: Panels}
  subdivision: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Subdivision}
  wear: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Wear}
  accent_color: {type: float4, default: [0.9, 0.55, 0.08, 1], widget: color, label: "Accent Color"}
nodes:
- {id: seam_distance, type: pixelprocessor, params: {colorswitch: false, perpixel: "=v1 = mulscalar(get_float2('$pos'), tofloat(get_integer1('panels'))); v2 = floor(v1); v3 = sub(v1, v2); v4 = mul(sin(dot(v2, [12.9898, 78.233])), 43758.547); v5 = mulscalar(v3, 2.0); v6 = ifelse(gt(sub(v4, floor(v4)), sub(1.0, get_float1('subdivision'))), sub(v5, floor(v5)), v3); min(min(swizzle1(v6; 0), sub(1.0, swizzle1(v6; 0))), min(swizzle1(v6; 1), sub(1.0, swizzle1(v6; 1))))"}}
- {id: panel_id, type: pixelprocessor, params: {colorswitch: false, perpixel: "=v1 = mulscalar(get_float2('$pos'), tofloat(get_integer1('panels'))); v2 = mul(sin(dot(floor(v1), [12.9898, 78.233])), 43758.547); v3 = sub(v2, floor(v2)); v4 = mul(sin(dot(floor(mulscalar(v1, 2.0)), [39.346, 11.135])), 24634.635); ifelse(gt(v3, sub(1.0, get_float1('subdivision'))), sub(v4, floor(v4)), v3)"}}
- {id: plates, type: levels, in: {input1: seam_distance}, params: {levelinlow: [0.01, 0.01, 0.01, 0.01], levelinhigh: [0.05, 0.05, 0.05, 0.05]}}
- {id: plate_offsets, type: levels, in: {input1: panel_id}, params: {leveloutlow: [0.8, 0.8, 0.8, 0.8]}}
- {id: plate_heights, type: blend, in: {source: plate_offsets, destination: plates}, params: {blendingmode: multiply}}
- {id: bolts, type: tile_generator, params: {x_amount: "=get_integer1('panels')", y_amount: "=get_integer1('panels')", pattern: paraboloid, size_mode: scale, pattern_size: [0.08, 0.08], global_offset: "=v1 = div(0.5, tofloat(get_integer1('panels'))); vector2(v1, v1)"}}
- {id: bolt_ring, type: tile_generator, params: {x_amount: "=get_integer1('panels')", y_amount: "=get_integer1('panels')", pattern: disc, size_mode: scale, pattern_size: [0.12, 0.12], global_offset: "=v1 = div(0.5, tofloat(get_integer1('panels'))); vector2(v1, v1)"}}
- {id: bolt_holes, type: blend, in: {source: bolt_ring, destination: plate_heights}, params: {blendingmode: subtract, opacitymult: 0.3}}
- {id: height_bolts, type: blend, in: {source: bolts, destination: bolt_holes}, params: {blendingmode: max}}
- {id: height_map, type: blur, in: {input1: height_bolts}, params: {intensity: 0.5}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: edges, type: curvature_sobel, in: {normal: normal_map}, params: {intensity: 1}}
- {id: edge_noise, type: grunge_map_005}
- {id: edge_mask, type: levels, in: {input1: edges}, params: {levelinlow: [0.55, 0.55, 0.55, 0.55], levelinhigh: [0.7, 0.7, 0.7, 0.7]}}
- {id: wear_mask, type: blend, in: {source: edge_noise, destination: edge_mask}, params: {blendingmode: multiply, opacitymult: "=sub(1.0, get_float1('wear'))"}}
- {id: wear_levels, type: levels, in: {input1: wear_mask}, params: {levelouthigh: "=get_float1('wear')"}}
- {id: hazard_stripes, type: stripes, params: {Stripes: 16, Shift: 16}}
- {id: accent_panels, type: levels, in: {input1: panel_id}, params: {levelinlow: [0.86, 0.86, 0.86, 0.86], levelinhigh: [0.87, 0.87, 0.87, 0.87]}}
- {id: accent_mask, type: blend, in: {source: hazard_stripes, destination: accent_panels}, params: {blendingmode: multiply}}
- {id: hull_paint, type: gradient, in: {input1: panel_id}, params: {gradientrgba: [[0, [0.62, 0.64, 0.66]], [1, [0.78, 0.79, 0.8]]]}}
- {id: accent, type: uniform, params: {outputcolor: "=get_float4('accent_color')"}}
- {id: painted, type: blend, in: {source: accent, destination: hull_paint, opacity: accent_mask}}
- {id: seam_dark, type: gradient, in: {input1: plates}, params: {gradientrgba: [[0, 0.15], [1, 1]]}}
- {id: seamed, type: blend, in: {source: seam_dark, destination: painted}, params: {blendingmode: multiply}}
- {id: bare_metal, type: uniform, params: {outputcolor: [0.55, 0.56, 0.58, 1]}}
- {id: color_mix, type: blend, in: {source: bare_metal, destination: seamed, opacity: wear_levels}}
- {id: rough_paint, type: levels, in: {input1: edge_noise}, params: {leveloutlow: "=add(0.3, mul(get_float1('wear'), 0.2))", levelouthigh: "=add(0.45, mul(get_float1('wear'), 0.3))"}}
- {id: rough_map, type: blend, in: {source: wear_levels, destination: rough_paint}, params: {blendingmode: subtract, opacitymult: 0.25}}
- {id: metal_map, type: passthrough, in: {input: wear_levels}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
