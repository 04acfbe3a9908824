# Brushed steel: fine straight brush strokes (white noise smeared by a directional motion blur)
# with a few longer scratches and faint handling smudges; fully metallic, anisotropic-looking
# roughness from the stroke pattern.
# Exposed parameters: `stroke_length` (how far each brush stroke drags), `scratches` (amount of
# deeper, brighter scratches), `roughness_base` (overall gloss), `tint` (steel, aluminium, titanium colour).
graph: metal_brushed
params:
  stroke_length: {type: float, default: 40, min: 4, max: 128, widget: slider, label: "Stroke Length"}
  scratches: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Scratches}
  roughness_base: {type: float, default: 0.3, min: 0.0625, max: 0.75, widget: slider, label: "Base Roughness"}
  tint: {type: float4, default: [0.72, 0.73, 0.75, 1], widget: color, label: Tint}
nodes:
- {id: noise, type: white_noise}
- {id: strokes, type: dirmotionblur, in: {input1: noise}, params: {intensity: "=get_float1('stroke_length')"}}
- {id: strokes_eq, type: auto_levels, in: {Input: strokes}}
- {id: fine, type: anisotropic_noise, params: {X_Amount: 4, Y_Amount: 256}}
- {id: brushed, type: blend, in: {source: fine, destination: strokes_eq}, params: {blendingmode: overlay, opacitymult: 0.5}}
- {id: scratch_lines, type: scratches_1, params: {Pattern_size_width: 40, Pattern_size_height: 900, Rotation: 90, Rotation_Var: 12, Grid_Number: 4}}
- {id: scratch_mask, type: levels, in: {input1: scratch_lines}, params: {levelouthigh: "=get_float1('scratches')"}}
- {id: smudges, type: clouds_2, params: {scale: 2}}
- {id: smudge_mask, type: levels, in: {input1: smudges}, params: {levelinlow: [0.3, 0.3, 0.3, 0.3]}}
- {id: grooves, type: blend, in: {source: scratch_mask, destination: brushed}, params: {blendingmode: subtract, opacitymult: 0.6}}
- {id: height_map, type: levels, in: {input1: grooves}, params: {leveloutlow: [0.45, 0.45, 0.45, 0.45], levelouthigh: [0.55, 0.55, 0.55, 0.55]}}
- {id: normal_map, type: normal, in: {input1: grooves}, params: {intensity: 0.6}}
- {id: tint_color, type: uniform, params: {outputcolor: "=get_float4('tint')"}}
- {id: shade, type: gradient, in: {input1: brushed}, params: {gradientrgba: [[0, 0.82], [1, 1]]}}
- {id: tinted, type: blend, in: {source: shade, destination: tint_color}, params: {blendingmode: multiply}}
- {id: scratch_glint, type: uniform, params: {outputcolor: [0.9, 0.9, 0.92, 1]}}
- {id: color_mix, type: blend, in: {source: scratch_glint, destination: tinted, opacity: scratch_mask}, params: {opacitymult: 0.6}}
- {id: rough_strokes, type: levels, in: {input1: brushed}, params: {leveloutlow: "=get_float1('roughness_base')", levelouthigh: "=add(get_float1('roughness_base'), 0.12)"}}
- {id: rough_smudge, type: blend, in: {source: smudge_mask, destination: rough_strokes}, params: {blendingmode: add, opacitymult: 0.08}}
- {id: rough_map, type: blend, in: {source: scratch_mask, destination: rough_smudge}, params: {blendingmode: add, opacitymult: 0.5}}
- {id: metal_map, type: uniform, params: {colorswitch: false, outputcolor: [1, 1, 1, 1]}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
