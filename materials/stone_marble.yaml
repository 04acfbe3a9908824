# Polished marble: white Carrara-like stone with grey veins (a turbulent warped crease noise
# selected into thin bands), faint secondary veins and a mirror polish with barely any relief.
# Exposed parameters: `veins` (vein amount and darkness), `turbulence` (how much the veins
# meander), `warmth` (white to warm cream stone).
graph: stone_marble
params:
  veins: {type: float, default: 0.6, min: 0, max: 1, widget: slider, label: Veins}
  turbulence: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Turbulence}
  warmth: {type: float, default: 0.2, min: 0, max: 1, widget: slider, label: Warmth}
nodes:
- {id: creases, type: fractal_sum_base, params: {roughness: 0.45, min_level: 1, max_level: 6}}
- {id: swirl_src, type: fluid, params: {scale: 2}}
- {id: swirl_soft, type: blur_hq_grayscale, in: {Source: swirl_src}, params: {Intensity: 4}}
- {id: meander, type: warp, in: {input1: creases, inputgradient: swirl_soft}, params: {intensity: "=mul(get_float1('turbulence'), 1.5)"}}
- {id: vein_band, type: histogram_select, in: {input: meander}, params: {range: "=add(0.01, mul(get_float1('veins'), 0.03))"}}
- {id: minor, type: creased, params: {scale: 3}}
- {id: minor_band, type: histogram_select, in: {input: minor}, params: {range: 0.015}}
- {id: vein_all, type: blend, in: {source: minor_band, destination: vein_band}, params: {blendingmode: max, opacitymult: 0.45}}
- {id: cloud, type: clouds_3, params: {scale: 2}}
- {id: stone_col, type: gradient, in: {input1: cloud}, params: {gradientrgba: [[0, [0.82, 0.82, 0.83]], [1, [0.95, 0.94, 0.93]]]}}
- {id: cream, type: uniform, params: {outputcolor: [0.96, 0.86, 0.7, 1]}}
- {id: warm_col, type: blend, in: {source: cream, destination: stone_col}, params: {blendingmode: multiply, opacitymult: "=get_float1('warmth')"}}
- {id: vein_col, type: uniform, params: {outputcolor: [0.3, 0.31, 0.33, 1]}}
- {id: base_color, type: blend, in: {source: vein_col, destination: warm_col, opacity: vein_all}, params: {opacitymult: "=add(0.3, mul(get_float1('veins'), 0.6))"}}
- {id: height_map, type: levels, in: {input1: vein_all}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.45, 0.45, 0.45, 0.45], levelouthigh: [0.5, 0.5, 0.5, 0.5]}}
- {id: rough_map, type: levels, in: {input1: vein_all}, params: {leveloutlow: [0.08, 0.08, 0.08, 0.08], levelouthigh: [0.22, 0.22, 0.22, 0.22]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 2}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
