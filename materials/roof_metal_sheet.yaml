# Standing-seam metal roof: painted steel pans between tall folded seams (a pixel processor, an
# integer number of seams so it tiles), slight oil-canning waves in the pans, chalky faded paint
# and rust where the paint has failed along the seams.
# Exposed parameters: `seams` (number of pans across), `paint_color`, `weathering` (chalking,
# paint loss and rust).
graph: roof_metal_sheet
params:
  seams: {type: int, default: 4, min: 2, max: 12, widget: slider, label: Seams}
  paint_color: {type: float4, default: [0.12, 0.3, 0.2, 1], widget: color, label: "Paint Color"}
  weathering: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Weathering}
nodes:
- {id: seam_profile, type: pixelprocessor, params: {colorswitch: false, perpixel: "=v1 = mul(swizzle1(get_float2('$pos'); 0), tofloat(get_integer1('seams'))); v2 = abs(sub(sub(v1, floor(v1)), 0.5)); add(ifelse(gt(v2, 0.47), 1.0, ifelse(gt(v2, 0.44), mul(sub(v2, 0.44), 33.0), 0.0)), mul(ifelse(gt(v2, 0.3), ifelse(lr(v2, 0.33), 1.0, 0.0), 0.0), 0.06))"}}
- {id: oil_canning, type: clouds_3, params: {scale: 3}}
- {id: sheet, type: blend, in: {source: oil_canning, destination: seam_profile}, params: {blendingmode: add_sub, opacitymult: 0.05}}
- {id: height_map, type: blur, in: {input1: sheet}, params: {intensity: 0.6}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 6}}
- {id: chalk_noise, type: clouds_2, params: {scale: 2}}
- {id: streaks, type: dirt_5}
- {id: seam_zone, type: levels, in: {input1: seam_profile}, params: {levelinhigh: [0.3, 0.3, 0.3, 0.3]}}
- {id: seam_wide, type: blur, in: {input1: seam_zone}, params: {intensity: 4}}
- {id: rust_field, type: blend, in: {source: streaks, destination: seam_wide}, params: {blendingmode: multiply}}
- {id: rust_mask, type: levels, in: {input1: rust_field}, params: {levelinlow: "=sub(0.7, mul(get_float1('weathering'), 0.6))", levelinhigh: "=sub(0.8, mul(get_float1('weathering'), 0.6))"}}
- {id: paint, type: uniform, params: {outputcolor: "=get_float4('paint_color')"}}
- {id: chalk, type: uniform, params: {outputcolor: [0.55, 0.58, 0.56, 1]}}
- {id: chalked, type: blend, in: {source: chalk, destination: paint, opacity: chalk_noise}, params: {opacitymult: "=mul(get_float1('weathering'), 0.5)"}}
- {id: seam_shade, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, 0.9], [1, 1.1]]}}
- {id: shaded, type: blend, in: {source: seam_shade, destination: chalked}, params: {blendingmode: multiply}}
- {id: rust, type: gradient, in: {input1: streaks}, params: {gradientrgba: [[0, [0.25, 0.1, 0.04]], [1, [0.5, 0.24, 0.08]]]}}
- {id: color_mix, type: blend, in: {source: rust, destination: shaded, opacity: rust_mask}}
- {id: rough_paint, type: levels, in: {input1: chalk_noise}, params: {leveloutlow: [0.35, 0.35, 0.35, 0.35], levelouthigh: "=add(0.4, mul(get_float1('weathering'), 0.4))"}}
- {id: rough_map, type: blend, in: {source: rust_mask, destination: rough_paint}, params: {blendingmode: max, opacitymult: 0.9}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
