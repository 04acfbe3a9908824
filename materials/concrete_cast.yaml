# Cast concrete wall: smooth formwork surface with board seams, air pores (a pixel processor
# keeps the darkest pits of a noise) and the round tie holes of the formwork on a grid.
# Exposed parameters: `pores` (density of air pores), `ties` (tie holes per side), `stains`
# (darker cloudy staining).
graph: concrete_cast
params:
  pores: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Pores}
  ties: {type: int, default: 2, min: 1, max: 4, widget: slider, label: "Tie holes"}
  stains: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Stains}
nodes:
- {id: pits, type: white_noise}
- {id: pit_soft, type: blur, in: {input1: pits}, params: {intensity: 0.5}}
- {id: pore_mask, type: pixelprocessor, in: {input: pit_soft}, params: {colorswitch: false, perpixel: "=min(max(div(sub(add(0.36, mul(get_float1('pores'), 0.08)), samplelum(get_float2('$pos'); [0, 1])), 0.04), 0.0), 1.0)"}}
- {id: holes, type: shape, params: {Tiling: "=get_integer1('ties')", Pattern: disc, Size: 0.15}}
- {id: boards, type: tile_generator, params: {x_amount: 1, y_amount: "=mul(get_integer1('ties'), 2)", pattern: square, interstice: [0, 0, 0.006, 0]}}
- {id: smooth, type: clouds_3, params: {scale: 3}}
- {id: base_h, type: levels, in: {input1: smooth}, params: {leveloutlow: [0.45, 0.45, 0.45, 0.45], levelouthigh: [0.55, 0.55, 0.55, 0.55]}}
- {id: seamed, type: blend, in: {source: boards, destination: base_h}, params: {blendingmode: multiply, opacitymult: 0.5}}
- {id: pored, type: blend, in: {source: pore_mask, destination: seamed}, params: {blendingmode: subtract, opacitymult: 0.3}}
- {id: height_map, type: blend, in: {source: holes, destination: pored}, params: {blendingmode: subtract, opacitymult: 0.45}}
- {id: concrete_col, type: gradient, in: {input1: smooth}, params: {gradientrgba: [[0, [0.5, 0.5, 0.49]], [1, [0.64, 0.63, 0.61]]]}}
- {id: stain_noise, type: grunge_map_006}
- {id: stain_col, type: uniform, params: {outputcolor: [0.3, 0.3, 0.29, 1]}}
- {id: stained, type: blend, in: {source: stain_col, destination: concrete_col, opacity: stain_noise}, params: {opacitymult: "=mul(get_float1('stains'), 0.6)"}}
- {id: hole_col, type: uniform, params: {outputcolor: [0.2, 0.2, 0.2, 1]}}
- {id: holed, type: blend, in: {source: hole_col, destination: stained, opacity: holes}}
- {id: base_color, type: blend, in: {source: hole_col, destination: holed, opacity: pore_mask}, params: {opacitymult: 0.7}}
- {id: rough_map, type: levels, in: {input1: smooth}, params: {leveloutlow: [0.75, 0.75, 0.75, 0.75], levelouthigh: [0.9, 0.9, 0.9, 0.9]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
