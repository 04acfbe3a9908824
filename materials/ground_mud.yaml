# Wet mud: churned dark mud with footprint-like hollows filled with glossy puddles (a height
# blend of the mud and a flat water level), clay-brown where it dries.
# Exposed parameters: `water_level` (how much of the hollows hold water), `churn` (how churned
# and lumpy the mud is), `dryness` (paler, matte dried mud on the tops).
graph: ground_mud
params:
  water_level: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: "Water level"}
  churn: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Churn}
  dryness: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Dryness}
nodes:
- {id: ruts, type: fractal_sum_base, params: {roughness: 0.55, min_level: 3}}
- {id: lumps, type: liquid}
- {id: mud_h, type: blend, in: {source: lumps, destination: ruts}, params: {blendingmode: overlay, opacitymult: "=get_float1('churn')"}}
- {id: water_h, type: uniform, params: {colorswitch: false, outputcolor: "=add(0.2, mul(get_float1('water_level'), 0.4))"}}
- {id: blended, type: height_blend, in: {height_top: water_h, height_bottom: mud_h}, params: {contrast: 0.95}}
- {id: mud_col, type: gradient, in: {input1: mud_h}, params: {gradientrgba: [[0, [0.1, 0.07, 0.04]], [0.6, [0.22, 0.16, 0.1]], [1, [0.38, 0.3, 0.2]]]}}
- {id: dry_mask, type: levels, in: {input1: mud_h}, params: {levelinlow: "=sub(0.9, mul(get_float1('dryness'), 0.4))"}}
- {id: dry_col, type: uniform, params: {outputcolor: [0.4, 0.32, 0.23, 1]}}
- {id: dried, type: blend, in: {source: dry_col, destination: mud_col, opacity: dry_mask}}
- {id: water_col, type: uniform, params: {outputcolor: [0.09, 0.07, 0.05, 1]}}
- {id: base_color, type: blend, in: {source: water_col, destination: dried, opacity: blended.height_mask}, params: {opacitymult: 0.85}}
- {id: wet_rough, type: levels, in: {input1: blended.height_mask}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.03, 0.03, 0.03, 0.03], levelouthigh: [0.5, 0.5, 0.5, 0.5]}}
- {id: rough_map, type: blend, in: {source: dry_mask, destination: wet_rough}, params: {blendingmode: add, opacitymult: 0.4}}
- {id: normal_map, type: normal, in: {input1: blended.blended_height}, params: {intensity: 4}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: blended.blended_height}}
