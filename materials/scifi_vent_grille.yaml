# Sci-fi vent grille: a painted metal access plate with a recessed vent of rounded slots (a
# pixel processor: inset frame, slot count from a parameter), four corner screws placed by an
# FX-map iterating over the corners, dark soot blown out of the slots and worn paint on the
# raised edges.
# Exposed parameters: `slots` (number of vent slots), `margin` (frame width around the vent),
# `soot` (exhaust stains), `paint_color`.
graph: scifi_vent_grille
params:
  slots: {type: int, default: 7, min: 2, max: 16, widget: slider, label: Slots}
  margin: {type: float, default: 0.14, min: 0.0625, max: 0.25, widget: slider, label: Margin}
  soot: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Soot}
  paint_color: {type: float4, default: [0.32, 0.36, 0.3, 1], widget: color, label: "Paint Color"}
nodes:
- {id: vent_shape, type: pixelprocessor, params: {colorswitch: false, perpixel: "=v1 = get_float2('$pos'); v2 = get_float1('margin'); v3 = abs(sub(swizzle1(v1; 0), 0.5)); v4 = sub(0.5, v2); v5 = mul(div(add(sub(swizzle1(v1; 1), v2), 0.0), mul(v4, 2.0)), tofloat(get_integer1('slots'))); ifelse(and(lr(v3, v4), lr(abs(sub(swizzle1(v1; 1), 0.5)), v4)), ifelse(and(lr(abs(sub(sub(v5, floor(v5)), 0.5)), 0.3), lr(v3, sub(v4, 0.03))), 0.0, 0.6), 0.8)"}}
- {id: vent_soft, type: blur, in: {input1: vent_shape}, params: {intensity: 1}}
- {id: screws, type: fxmaps, params: {colorswitch: false}, fxmap: {iterate: {numberadded: 4}, out: [~, {quadrant: {blendingmode: max, branchoffset: "=v1 = get_float1('$number'); vector2(ifelse(lr(mod(v1, 2.0), 0.5), -0.45, 0.45), ifelse(lr(v1, 1.5), -0.45, 0.45))", opacity: [1, 1, 1, 1], patternsize: [0.05, 0.05], patterntype: paraboloid}, out: [~, ~, ~, ~]}]}}
- {id: screw_slots, type: fxmaps, params: {colorswitch: false}, fxmap: {iterate: {numberadded: 4}, out: [~, {quadrant: {blendingmode: max, branchoffset: "=v1 = get_float1('$number'); vector2(ifelse(lr(mod(v1, 2.0), 0.5), -0.45, 0.45), ifelse(lr(v1, 1.5), -0.45, 0.45))", opacity: [1, 1, 1, 1], patternrotation: "=rand(0.5)", patternsize: [0.04, 0.008], patterntype: square}, out: [~, ~, ~, ~]}]}}
- {id: plate, type: blend, in: {source: screws, destination: vent_soft}, params: {blendingmode: add, opacitymult: 0.3}}
- {id: plate_slotted, type: blend, in: {source: screw_slots, destination: plate}, params: {blendingmode: subtract, opacitymult: 0.2}}
- {id: sheet_noise, type: clouds_3, params: {scale: 4}}
- {id: height_map, type: blend, in: {source: sheet_noise, destination: plate_slotted}, params: {blendingmode: add_sub, opacitymult: 0.02}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 6}}
- {id: slot_holes, type: levels, in: {input1: vent_soft}, params: {levelinlow: [0.3, 0.3, 0.3, 0.3], levelinhigh: [0, 0, 0, 0]}}
- {id: exhaust, type: blur, in: {input1: slot_holes}, params: {intensity: 12}}
- {id: soot_noise, type: dirt_2}
- {id: soot_mask, type: blend, in: {source: soot_noise, destination: exhaust}, params: {blendingmode: multiply, opacitymult: 0.6}}
- {id: soot_levels, type: levels, in: {input1: soot_mask}, params: {levelouthigh: "=get_float1('soot')"}}
- {id: edges, type: curvature_sobel, in: {normal: normal_map}}
- {id: edge_wear, type: levels, in: {input1: edges}, params: {levelinlow: [0.55, 0.55, 0.55, 0.55], levelinhigh: [0.75, 0.75, 0.75, 0.75]}}
- {id: paint, type: uniform, params: {outputcolor: "=get_float4('paint_color')"}}
- {id: bare, type: uniform, params: {outputcolor: [0.6, 0.6, 0.62, 1]}}
- {id: worn, type: blend, in: {source: bare, destination: paint, opacity: edge_wear}}
- {id: screw_metal, type: blend, in: {source: bare, destination: worn, opacity: screws}}
- {id: soot_color, type: uniform, params: {outputcolor: [0.04, 0.04, 0.04, 1]}}
- {id: sooty, type: blend, in: {source: soot_color, destination: screw_metal, opacity: soot_levels}}
- {id: color_mix, type: blend, in: {source: soot_color, destination: sooty, opacity: slot_holes}}
- {id: metal_mask, type: blend, in: {source: screws, destination: edge_wear}, params: {blendingmode: max}}
- {id: rough_base, type: levels, in: {input1: metal_mask}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.3, 0.3, 0.3, 0.3], levelouthigh: [0.55, 0.55, 0.55, 0.55]}}
- {id: rough_map, type: blend, in: {source: soot_levels, destination: rough_base}, params: {blendingmode: add, opacitymult: 0.4}}
- {id: metal_map, type: passthrough, in: {input: metal_mask}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
