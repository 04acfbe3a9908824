# Denim: a 3/1 twill of indigo warp over white weft (steep diagonal ridges from a stripes pattern
# crossed with vertical warp threads), slub irregularity and fading where the cloth is worn.
# Exposed parameters: `density` (twill lines across), `fade` (worn, washed-out areas),
# `indigo` (the dye colour).
graph: fabric_denim
params:
  density: {type: int, default: 64, min: 16, max: 160, widget: slider, label: Density}
  fade: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Fade}
  indigo: {type: float4, default: [0.1, 0.17, 0.36, 1], widget: color, label: Indigo}
nodes:
- {id: twill, type: stripes, params: {Stripes: "=get_integer1('density')", Width: 0.6, Softness: 0.6, Shift: "=div(get_integer1('density'), 2)"}}
- {id: warp_threads, type: anisotropic_noise, params: {X_Amount: 160, Y_Amount: 8, rotate: true, Smoothness: 0.6}}
- {id: slubs, type: anisotropic_noise, params: {X_Amount: 32, Y_Amount: 2, rotate: true}}
- {id: weave, type: blend, in: {source: warp_threads, destination: twill}, params: {blendingmode: multiply, opacitymult: 0.4}}
- {id: cloth, type: blend, in: {source: slubs, destination: weave}, params: {blendingmode: overlay, opacitymult: 0.3}}
- {id: height_map, type: levels, in: {input1: cloth}, params: {leveloutlow: [0.3, 0.3, 0.3, 0.3], levelouthigh: [0.7, 0.7, 0.7, 0.7]}}
- {id: normal_map, type: normal, in: {input1: cloth}, params: {intensity: 2}}
- {id: weft_specks, type: white_noise}
- {id: weft_mask, type: levels, in: {input1: weft_specks}, params: {levelinlow: [0.7, 0.7, 0.7, 0.7]}}
- {id: weft_show, type: blend, in: {source: weft_mask, destination: cloth}, params: {blendingmode: multiply}}
- {id: wear_clouds, type: clouds_2, params: {scale: 2}}
- {id: fade_mask, type: levels, in: {input1: wear_clouds}, params: {levelinlow: "=sub(0.9, mul(get_float1('fade'), 0.7))", levelouthigh: "=get_float1('fade')"}}
- {id: dye, type: uniform, params: {outputcolor: "=get_float4('indigo')"}}
- {id: faded_dye, type: uniform, params: {outputcolor: [0.42, 0.52, 0.66, 1]}}
- {id: dye_mix, type: blend, in: {source: faded_dye, destination: dye, opacity: fade_mask}}
- {id: thread_shade, type: gradient, in: {input1: cloth}, params: {gradientrgba: [[0, 0.55], [1, 1.15]]}}
- {id: shaded, type: blend, in: {source: thread_shade, destination: dye_mix}, params: {blendingmode: multiply}}
- {id: weft_white, type: uniform, params: {outputcolor: [0.8, 0.8, 0.78, 1]}}
- {id: color_mix, type: blend, in: {source: weft_white, destination: shaded, opacity: weft_show}, params: {opacitymult: 0.5}}
- {id: rough_map, type: levels, in: {input1: cloth}, params: {leveloutlow: [0.9, 0.9, 0.9, 0.9], levelouthigh: [0.78, 0.78, 0.78, 0.78]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
